"""dragval: what does a differential-drag schedule really achieve? Replay it in Orekit.

Library API for notebooks:

    from validation import load_scenario, run_scenario, load_run, metrics

    scenario, base = load_scenario("scenarios/demo.yaml")
    run = load_run(run_scenario(scenario, base, Path("runs/demo")))   # plans, then replays

`replay` flies a scenario's own schedule (or the `intervals` given); `run_scenario` also plans
when the scenario names a planner.

Layers, each importing only those before it: `config` (schema, schedules, errors, times,
constants) → `planners` (pure) | `orekit` (the truth model) → `runs` (replay, run folders,
metrics) → `reports` (paper tables), `ops` (nightly), `view` (Rerun) → `cli`.
"""

import importlib

# Where each public name lives, imported on first use (PEP 562): `import validation` and every
# `dragval` command (which imports validation.cli, so this package first) no longer pay for the
# whole library (pandas, scipy, the planners: 1.3-2 s of a fresh `dragval run`,
# reports/benchmarks/cold_start_cpu.md). `from validation import replay` works as before.
_PUBLIC = {
    "load_scenario": ("validation.config.scenario", "load_scenario"),
    "run_scenario": ("validation.runs.pipeline", "run_scenario"),
    "replay": ("validation.runs.replay", "replay"),
    "load_run": ("validation.runs.folder", "load_run"),
    "metrics": ("validation.runs.metrics", None),  # a module
}

__all__ = list(_PUBLIC)


def __getattr__(name: str):
    if name not in _PUBLIC:
        raise AttributeError(f"module 'validation' has no attribute '{name}'")
    module, attr = _PUBLIC[name]
    value = importlib.import_module(module)
    if attr is not None:
        value = getattr(value, attr)
    globals()[name] = value  # later lookups skip this function
    return value


def __dir__() -> list[str]:
    return sorted([*globals(), *_PUBLIC])
