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

from .config.lazy import lazy_exports

# Each public name is imported on first use (validation.config.lazy): `import validation` and
# every `dragval` command (which imports validation.cli, so this package first) do not pay for
# the whole library. `from validation import replay` works as before.
_PUBLIC = {
    "load_scenario": ("validation.config.scenario", "load_scenario"),
    "run_scenario": ("validation.runs.pipeline", "run_scenario"),
    "replay": ("validation.runs.replay", "replay"),
    "load_run": ("validation.runs.folder", "load_run"),
    "metrics": ("validation.runs.metrics", None),  # a module
}

__all__ = list(_PUBLIC)
__getattr__, __dir__ = lazy_exports(__name__, _PUBLIC)
