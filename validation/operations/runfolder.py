"""A closed loop as a run folder: what `dragval run` writes for a scenario with `operations`.

    check_closed_loop(scenario, base)           # every check, before any propagation
    run_closed_loop_folder(scenario, base, out)  # -> out/

The folder obeys the run-folder contract (runs.folder: lock, staging, key, commit, a foreign
--out refused). Each density case is one closed loop (`loop.run_closed_loop`), kept in the
staging folder as soon as it is flown (its trajectories, replans and flown schedule), so an
interrupted run resumes with the cases not yet flown. The folder holds trajectories.parquet,
replans.parquet (every replan of every case: REPLAN_COLUMNS and the case), flown_schedule.
parquet (the schedule each case's loop commanded), metrics.json (the replay's metrics and
comparison, plus per case `closed_loop`: `metrics.loop_scores`), the comparison files (the
achieved half: a closed loop has no single plan) and figures/.
"""

from __future__ import annotations

import time
from datetime import datetime, timezone
from pathlib import Path
from typing import Callable

import pandas as pd

from ..config.errors import InputError
from ..config.scenario import Scenario
from ..config.timeutil import iso_utc
from ..orekit import runtime
from ..runs.folder import (
    CLOSED_LOOP_WRITTEN,
    FLOWN_SCHEDULE,
    MANIFEST,
    METRICS,
    REPLANS,
    RESOLVED,
    TRAJECTORIES,
    PartialRun,
    RunLock,
    check_out,
)
from ..runs.replay import check_scenario, manifest_head, run_key
from ..runs.size import samples_per_satellite
from ..runs.storage import write_json_atomic, write_parquet_atomic, write_yaml_atomic
from .loop import REPLAN_COLUMNS, run_closed_loop
from .metrics import loop_scores

DAY_S = 86400.0
# the planners whose models take each satellite's own drag (operations.density.per_satellite)
PER_SATELLITE = ("li-mason-optimal", "sin2017-lp", "sin2017-mpc")


def check_operations(scenario: Scenario):
    """The closed loop's own checks, without Orekit (the schema made its own: a planner, the
    cadence on the sample grid, the latency): the horizon, whole-day Sin 2017 replans, the
    planner's options and model range. Returns the replanner. The target's feasibility is not
    one: a replan the planner proves infeasible is the loop's verdict, not bad input."""
    from ..planners.registry import SIN2017_METHODS, horizon_days
    from ..planners.replan import replanner

    ops = scenario.operations
    if ops is None:
        raise InputError("operations", "is missing: there is no closed loop to fly",
                         "add an operations block, or use runs.pipeline.run_scenario")
    days = horizon_days(scenario)
    if ops.arrival_margin_days >= days:
        raise InputError("operations.arrival_margin_days", f"is {ops.arrival_margin_days:g} d, not "
                         f"shorter than the {days:g}-day horizon", "give a shorter margin")
    if getattr(ops.density, "per_satellite", False) and scenario.planner.method not in PER_SATELLITE:
        raise InputError("operations.density.per_satellite", "is true, but only Li & Mason's "
                         "optimal control and Sin 2017's LP and MPC plan each satellite's own drag, "
                         f"not {scenario.planner.method}",
                         "set per_satellite: false, or planner.method: " + " / ".join(PER_SATELLITE))
    if scenario.planner.method in SIN2017_METHODS:
        if ops.predict_latency and ops.latency_h > 0:
            raise InputError("operations.predict_latency", "is true, but a Sin 2017 replan covers "
                             "whole days and cannot start at the command time",
                             "set predict_latency: false, or latency_h: 0")
        for field in ("replan_every_days", "margin_replan_every_days"):
            days = getattr(ops, field)
            if days is not None and abs(days - round(days)) > 1e-9:
                raise InputError(f"operations.{field}", f"is {days:g} d; a Sin 2017 replan "
                                 "covers whole days", "replan every 1, 2, ... days")
    return replanner(scenario)  # options, the model's orbit range: InputErrors


def check_closed_loop(scenario: Scenario, base: Path, *, allow_large: bool = False):
    """Every check a closed-loop run makes before it propagates: `check_operations` and the
    replay's (`runs.replay.check_scenario`, which starts Orekit). Returns the replanner."""
    planner = check_operations(scenario)
    check_scenario(scenario, base, allow_large=allow_large)
    return planner


def _pieces(case: str) -> tuple[str, str, str]:
    return f"{case}__trajectory", f"{case}__schedule", f"{case}__replans"  # replans: last


def _sound(staging: PartialRun, case: str, rows: int) -> bool:
    trajectory, schedule, replans = _pieces(case)
    try:
        t = pd.read_parquet(staging.piece(trajectory))
        pd.read_parquet(staging.piece(schedule))
        r = pd.read_parquet(staging.piece(replans))
        return len(t) == rows and bool((t["case"] == case).all()) and len(r) > 0
    except Exception:  # pyarrow raises several kinds for a damaged file
        return False


def _unfinished(staging: PartialRun, cases: list[str], rows: int) -> list[str]:
    return staging.unfinished(cases, _pieces, lambda case: _sound(staging, case, rows),
                              "closed loop")


def run_closed_loop_folder(scenario: Scenario, base: Path, out: Path, *, threads: int | None = None,
                           on_replan: Callable[[str, dict], None] | None = None,
                           allow_large: bool = False) -> Path:
    """Fly `scenario`'s closed loop in every density case and write the run folder `out`
    (module docstring). `on_replan(case, row)` sees each replan as it is made (REPLAN_COLUMNS);
    `threads`: satellites propagated in parallel (default the scenario's)."""
    out = Path(out)
    check_out(out, scenario.name)
    planner = check_closed_loop(scenario, base, allow_large=allow_large)
    cases = [d.label for d in scenario.truth.density]
    n_sat = len(scenario.fleet.members())
    workers = threads or scenario.execution.threads
    with RunLock(out):
        staging = PartialRun(out, run_key(scenario, base), scenario.name)
        todo = _unfinished(staging, cases, n_sat * samples_per_satellite(scenario))
        started = datetime.now(timezone.utc)
        wall0, cpu0 = time.perf_counter(), time.process_time()
        for case in todo:
            hook = None if on_replan is None else (lambda row, c=case: on_replan(c, row))
            res = run_closed_loop(scenario, base, scenario.operations, case, threads=workers,
                                  planner=planner, on_replan=hook)
            trajectory, schedule, replans = _pieces(case)
            write_parquet_atomic(staging.piece(trajectory), res.trajectory)
            write_parquet_atomic(staging.piece(schedule), res.schedule().assign(case=case))
            write_parquet_atomic(staging.piece(replans), res.replans.assign(case=case))
        timing = {"started_utc": iso_utc(started), "wall_s": time.perf_counter() - wall0,
                  "cpu_s_main_process": time.process_time() - cpu0, "threads": workers}
        _assemble(scenario, staging, cases, len(todo), timing)
        return staging.commit(CLOSED_LOOP_WRITTEN)


def write_scores(folder: Path, trajectories: pd.DataFrame, replans: pd.DataFrame,
                 scenario: Scenario) -> None:
    """metrics.json, the comparison files and figures of a closed-loop folder
    (runs.folder.write_comparison), with each case's `closed_loop` scores added to metrics.json."""
    import json

    from ..runs.folder import write_comparison
    from .loop import ClosedLoopResult

    write_comparison(folder, trajectories, scenario, None)
    metrics = json.loads((folder / METRICS).read_text())
    for case in metrics:
        res = ClosedLoopResult(scenario, case, scenario.operations,
                               trajectories[trajectories["case"] == case],
                               replans[replans["case"] == case].reset_index(drop=True), [])
        metrics[case]["closed_loop"] = loop_scores(res, scenario.comparison.tolerance_deg)
    write_json_atomic(folder / METRICS, metrics)


def rebuild_closed_loop_scores(path: Path) -> Path:
    """`dragval compare` of a closed-loop folder: its scores written again from its own
    trajectories, replans and resolved scenario, under the folder's lock."""
    from ..config.scenario import parse_scenario
    from ..runs.folder import RunLock, load_run

    run = load_run(path)
    with RunLock(run.path):
        write_scores(run.path, run.trajectories, pd.read_parquet(run.path / REPLANS),
                     parse_scenario(run.scenario))
    return run.path


def _assemble(scenario: Scenario, staging: PartialRun, cases: list[str], computed: int,
              timing: dict) -> None:
    rt = runtime.start()
    result = staging.start_result()
    read = lambda name: pd.read_parquet(staging.piece(name))  # noqa: E731
    trajectories = pd.concat([read(_pieces(c)[0]) for c in cases], ignore_index=True)
    schedules = pd.concat([read(_pieces(c)[1]) for c in cases], ignore_index=True)
    replans = pd.concat([read(_pieces(c)[2]) for c in cases], ignore_index=True)
    write_parquet_atomic(result / TRAJECTORIES, trajectories)
    write_parquet_atomic(result / FLOWN_SCHEDULE, schedules)
    write_parquet_atomic(result / REPLANS, replans[["case", *REPLAN_COLUMNS]])
    write_yaml_atomic(result / RESOLVED, scenario.resolved_dict())
    write_scores(result, trajectories, replans, scenario)
    sat_days = len(scenario.fleet.members()) * scenario.duration_days
    write_json_atomic(result / MANIFEST, {
        "kind": "closed_loop",
        **manifest_head(scenario, staging, rt, timing),
        "sample_step_s": scenario.sample_step_s,
        "rows": int(len(trajectories)),
        "replans": int(len(replans)),
        "sat_days_total": len(cases) * sat_days,
        "sat_days_computed": computed * sat_days,
        "sat_days_resumed": (len(cases) - computed) * sat_days,
        "ms_per_sat_day_wall": 1e3 * timing["wall_s"] / (computed * sat_days) if computed else None,
        "jvm_helpers": bool(rt.compiled_helpers),
    })


__all__ = ["check_operations", "check_closed_loop", "run_closed_loop_folder", "write_scores",
           "rebuild_closed_loop_scores"]
