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

from .config.scenario import load_scenario
from .runs import metrics
from .runs.folder import load_run
from .runs.pipeline import run_scenario
from .runs.replay import replay

__all__ = ["load_scenario", "run_scenario", "replay", "load_run", "metrics"]
