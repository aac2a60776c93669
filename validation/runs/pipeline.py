"""One scenario, end to end: plan (when the scenario names a planner), then replay.

`run_scenario` is what `dragval run`, `dragval tables` and the nightly runner call.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Callable

from ..config.errors import InputError
from ..config.scenario import PlannerSchedule, Scenario
from ..config.schedule import intervals_from_frame
from .folder import PLANNED_SCHEDULE, PLANNED_TRAJECTORY, check_out
from .replay import replay
from .size import check_resources

if TYPE_CHECKING:
    from ..planners.plan import PlanResult


def run_scenario(scenario: Scenario, base: Path, out: Path, *,
                 progress: Callable[[float, float], None] | None = None,
                 on_piece=None, threads: int | None = None, executor=None,
                 plan: PlanResult | None = None, allow_large: bool = False) -> Path:
    """Plan (if asked, or use `plan`) and replay `scenario` into the run folder `out`.

    A planned run folder also holds planned_schedule.parquet and planned_trajectory.parquet
    (the tidy tables of planners.plan), and its comparison files compare against the plan.
    `out` and the run's size are checked before planning (replay checks them again)."""
    if scenario.monte_carlo is not None or scenario.operations is not None:
        block = "monte_carlo" if scenario.monte_carlo is not None else "operations"
        raise InputError(block, "asks for more than one deterministic replay, which is what "
                         "run_scenario makes", "use validation.ensemble.run.run_ensemble "
                         "(monte_carlo), validation.operations.runfolder.run_closed_loop_folder "
                         "(operations) or validation.operations.ensemble.run_closed_loop_ensemble "
                         "(both)")
    intervals = extra = None
    if isinstance(scenario.schedule, PlannerSchedule):
        check_out(Path(out), scenario.name)
        check_resources(scenario, allow_large)
        if plan is None:
            # the planners (scipy, casadi) load only for a run that plans: a schedule-only
            # run starts faster (reports/benchmarks/cold_start_cpu.md)
            from ..planners.adapters import plan_scenario

            plan = plan_scenario(scenario)
        intervals = intervals_from_frame(plan.schedule)
        extra = {PLANNED_SCHEDULE: plan.schedule_table(scenario),
                 PLANNED_TRAJECTORY: plan.trajectory}
    return replay(scenario, base, out, progress=progress, on_piece=on_piece, threads=threads,
                  executor=executor, intervals=intervals, extra_tables=extra,
                  allow_large=allow_large)
