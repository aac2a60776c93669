"""Run an ensemble: the plan made once, then members x cases x satellites as independent tasks.

Tasks run on local threads in this process's one JVM (sharing its environment and
atmospheres: no per-member JVM start or data reload) or on a Dask client, whose workers
rebuild everything from plain arguments (`runs.replay.compute_piece`) and give the same bits.
A member's satellites are scored as soon as they are all done (`outputs.member_tables`) and
the member kept as two small pieces in the staging folder; its trajectories are dropped. A
killed ensemble resumes with the members that have no sound pieces, and a larger ensemble
of the same scenario takes over a smaller one's members (`ensemble_key`).
"""

from __future__ import annotations

import functools
import threading
import time
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path
from typing import Callable

import pandas as pd

from ..config.errors import InputError
from ..config.scenario import PlannerSchedule, Scenario
from ..config.schedule import AreaProfile, dispersed_profile, intervals_from_frame
from ..config.timeutil import iso_utc, to_absolute_date
from ..orekit import runtime
from ..runs.comparison import scoring_for
from ..runs.folder import (
    ENSEMBLE,
    ENSEMBLE_SERIES,
    ENSEMBLE_WRITTEN,
    MANIFEST,
    PLANNED_SCHEDULE,
    PLANNED_TRAJECTORY,
    RESOLVED,
    PartialRun,
    RunKey,
    RunLock,
    check_out,
)
from ..runs.progress import interruptible_result, worker_pool
from ..runs.replay import (
    check_resources,
    check_scenario,
    compute_piece,
    manifest_head,
    run_key,
    satellite_table,
    shared_environment,
)
from ..runs.specs import density_specs, member_orbit
from ..runs.storage import write_json_atomic, write_parquet_atomic, write_yaml_atomic
from . import outputs
from .dispersions import MemberDraw, sample_member

# what a member's scoring reads from a trajectory (runs.comparison); the rest is dropped at once
KEPT_COLUMNS = ["time_utc", "elapsed_s", "case", "satellite", "sat_index", "arglat_mean_deg",
                "sma_mean_km", "raan_deg"]


def flown_profile(draw: MemberDraw, scenario: Scenario, sat_index: int,
                  profile: AreaProfile) -> AreaProfile:
    """A member's satellite's effective area profile (config.schedule.dispersed_profile): what
    the truth flies for the commanded `profile`."""
    sat = draw.satellites[sat_index]
    return dispersed_profile(profile, factor=draw.density_scale * sat.drag_coefficient_scale,
                             high_drag_scale=sat.high_drag_area_scale,
                             multipliers=draw.density_multipliers, step_s=draw.multiplier_step_s,
                             end_s=scenario.duration_days * 86400.0)


def member_state(draw: MemberDraw, scenario: Scenario, sat_index: int, base: Path):
    """A member's satellite's initial state moved in its local orbital frame; None: the
    satellite's own state, untouched."""
    sat = draw.satellites[sat_index]
    if not sat.moves_state:
        return None
    from ..orekit.state_offsets import offset_state

    return offset_state(member_orbit(scenario, sat_index, base),
                        to_absolute_date(scenario.epoch_utc), shared_environment(scenario),
                        sat.offset_rtn_m)


def apply_draw(draw: MemberDraw, scenario: Scenario, sat_index: int, profile: AreaProfile,
               base: Path):
    """A member's satellite as flown: (`flown_profile`, `member_state`)."""
    return (flown_profile(draw, scenario, sat_index, profile),
            member_state(draw, scenario, sat_index, base))


def truth_failure(exc: BaseException) -> str | None:
    """The first line of a Java exception's message (the truth failed: e.g. the integrator's
    minimal step reached as a satellite in a dense member's air re-enters, or NRLMSISE-00's
    'infinite value' below its range), else None (an interruption, or a bug: the run's)."""
    from jpype import JException

    if not isinstance(exc, JException) or "InterruptedException" in type(exc).__name__:
        return None
    return (str(exc).strip().splitlines() or [type(exc).__name__])[0][:300]


@dataclass(frozen=True)
class FailedPiece:
    """A member's satellite whose truth Orekit could not fly: its case is kept, off target."""

    case: str
    sat_index: int
    failure: str


def _flown(fly: Callable[[], pd.DataFrame], case: str, sat_index: int):
    """`fly()`'s trajectory columns, or the FailedPiece of a truth that failed."""
    try:
        return fly()[KEPT_COLUMNS]
    except Exception as exc:
        failure = truth_failure(exc)
        if failure is None:
            raise
        return FailedPiece(case, sat_index, failure)


def member_piece(scenario_doc: dict, base: str, case: str, sat_index: int, intervals,
                 draw: MemberDraw):
    """One member's satellite in one density case, from plain arguments (what a Dask worker
    runs): the trajectory columns its scoring needs, or a FailedPiece."""
    return _flown(lambda: compute_piece(scenario_doc, base, case, sat_index, intervals,
                                        adjust=functools.partial(apply_draw, draw)),
                  case, sat_index)


@dataclass(frozen=True)
class _Task:
    member: int
    case: str
    sat_index: int


def _pieces(member: int) -> tuple[str, str]:
    return f"member_{member:05d}", f"member_{member:05d}_series"


def _sound_member(staging: PartialRun, member: int, rows: int, names: tuple[str, ...]) -> bool:
    """The member's pieces load, are its own, and the first (its summary) has `rows` rows."""
    try:
        frames = [pd.read_parquet(staging.piece(n)) for n in names]
        # (a member whose every case failed has an empty series)
        return (len(frames[0]) == rows
                and all(bool((f["member"] == member).all()) for f in frames))
    except Exception:  # pyarrow raises several kinds for a damaged file
        return False


def unfinished_members(staging: PartialRun, members: int, rows: int,
                       pieces: Callable[[int], tuple[str, ...]] = _pieces) -> list[int]:
    """Members without all their sound pieces (`pieces(m)`: their names, the summary first,
    written last); a damaged one is deleted, warned about, recomputed."""
    return staging.unfinished(range(members), pieces,
                              lambda m: _sound_member(staging, m, rows, pieces(m)), "member")


def ensemble_key(scenario: Scenario, base: Path, intervals=None) -> RunKey:
    """The run key of an ensemble with its member count left out: member m's bits depend on the
    seed and m, never on how many members there are (dispersions), so a larger ensemble of the
    same scenario, code and data reuses a smaller one's members (finished or interrupted)."""
    block = scenario.monte_carlo.model_copy(update={"members": 0})
    return run_key(scenario.model_copy(update={"monte_carlo": block}), base, intervals)


def _reuse_committed(out: Path, staging: PartialRun, members: int) -> int:
    """Pieces, for the members that have none, from the finished ensemble in `out` when it has
    this ensemble's key; returns how many members were taken over."""
    import json

    try:
        manifest = json.loads((out / MANIFEST).read_text())
        if manifest.get("kind") != "ensemble" or RunKey.from_manifest(manifest) != staging.key:
            return 0
        summary = pd.read_parquet(out / ENSEMBLE)
        series = pd.read_parquet(out / ENSEMBLE_SERIES)
    except Exception:  # none there, or damaged: nothing to reuse (the run recomputes)
        return 0
    done = staging.finished_pieces()
    taken = 0
    by_member = dict(list(series.groupby("member", sort=True)))
    for m, rows in summary.groupby("member", sort=True):
        names = _pieces(int(m))
        if int(m) >= members or any(n in done for n in names) or int(m) not in by_member:
            continue
        write_parquet_atomic(staging.piece(names[1]), by_member[int(m)].reset_index(drop=True))
        write_parquet_atomic(staging.piece(names[0]), rows.reset_index(drop=True))
        taken += 1
    return taken


def monte_carlo_block(scenario: Scenario, single: str):
    """The scenario's `monte_carlo` block; without one, the InputError that names `single`, the
    call that runs the scenario once."""
    if scenario.monte_carlo is None:
        raise InputError("monte_carlo", "is missing: there is no ensemble to run",
                         f"add a monte_carlo block, or use {single}")
    return scenario.monte_carlo


def member_counter(members: int, todo: int, members_done: Callable[[int, int], None] | None):
    """A callable to call after each finished member: `members_done(finished, members)`, called
    once now with the members already finished (resumed)."""
    finished = [members - todo]
    lock = threading.Lock()

    def count() -> None:
        with lock:
            finished[0] += 1
            if members_done is not None:
                members_done(finished[0], members)

    if members_done is not None:
        members_done(finished[0], members)
    return count


def with_members(scenario: Scenario, members: int | None) -> Scenario:
    """`scenario` with `members` ensemble members (a quicker regeneration); None: as it is."""
    if members is None:
        return scenario
    if members < 1:
        raise InputError("--members", f"{members} is not a number of members >= 1", "give 1 or more")
    block = scenario.monte_carlo.model_copy(update={"members": int(members)})
    return Scenario.model_validate({**scenario.resolved_dict(), "monte_carlo": block.model_dump()})


def run_ensemble(scenario: Scenario, base: Path, out: Path, *,
                 progress: Callable[[float, float], None] | None = None,
                 threads: int | None = None, executor=None, plan=None,
                 allow_large: bool = False,
                 on_member: Callable[[int], None] | None = None,
                 members_done: Callable[[int, int], None] | None = None) -> Path:
    """Plan `scenario` once (when it names a planner, or use `plan`), replay every member of
    its `monte_carlo` block and write the ensemble run folder `out` (folder.ENSEMBLE_WRITTEN,
    the plan's tables and figures/). `progress(done, total)` in satellite-days; `on_member(m)`
    after member m's pieces are on disk; `members_done(finished, members)` at the start
    (the resumed ones) and after each member. `executor`: a Dask client (or anything with
    `submit`); default local threads."""
    from ..planners.adapters import plan_scenario

    block = monte_carlo_block(scenario, "runs.pipeline.run_scenario")
    out = Path(out)
    check_out(out, scenario.name)
    check_resources(scenario, allow_large)
    intervals = planned = None
    extra: dict[str, pd.DataFrame] = {}
    if isinstance(scenario.schedule, PlannerSchedule):
        plan = plan or plan_scenario(scenario)
        intervals = intervals_from_frame(plan.schedule)
        planned = plan.trajectory
        extra = {PLANNED_SCHEDULE: plan.schedule_table(scenario), PLANNED_TRAJECTORY: planned}
    profiles = check_scenario(scenario, base, intervals, allow_large=allow_large)
    densities = density_specs(scenario, base)
    n_sats = len(scenario.fleet.members())
    with RunLock(out):
        staging = PartialRun(out, ensemble_key(scenario, base, intervals), scenario.name)
        _reuse_committed(out, staging, block.members)
        todo = unfinished_members(staging, block.members, len(densities) * n_sats)
        started = datetime.now(timezone.utc)
        wall0, cpu0 = time.perf_counter(), time.process_time()
        workers = threads or scenario.execution.threads
        total = block.members * len(densities) * n_sats * scenario.duration_days
        done = [total - len(todo) * len(densities) * n_sats * scenario.duration_days]
        scoring = scoring_for(scenario)
        lock = threading.Lock()

        def finished_task():
            with lock:
                done[0] += scenario.duration_days
                if progress is not None:
                    progress(done[0], total)

        def keep(member: int, draw: MemberDraw, pieces: list) -> None:
            failures = {p.case: f"satellite {p.sat_index}: {p.failure}" for p in pieces
                        if isinstance(p, FailedPiece)}
            summary, series = outputs.member_tables(
                scenario, draw, [p for p in pieces if not isinstance(p, FailedPiece)
                                 and p["case"].iloc[0] not in failures],
                planned, scoring, failures)
            names = _pieces(member)
            write_parquet_atomic(staging.piece(names[1]), series)
            write_parquet_atomic(staging.piece(names[0]), summary)  # last: marks it finished
            if on_member is not None:
                on_member(member)
            count_member()

        count_member = member_counter(block.members, len(todo), members_done)
        if progress is not None:
            progress(done[0], total)
        tasks = {m: [_Task(m, d.label, k) for d in densities for k in range(n_sats)] for m in todo}
        draws = {m: sample_member(block, m, n_sats, scenario.duration_days) for m in todo}
        if executor is None:
            _run_local(scenario, base, profiles, densities, tasks, draws, keep, finished_task,
                       workers)
        else:
            _run_on(executor, scenario, base, intervals, tasks, draws, keep, finished_task)
        timing = {"started_utc": iso_utc(started), "wall_s": time.perf_counter() - wall0,
                  "cpu_s_main_process": time.process_time() - cpu0,
                  "threads": workers if executor is None else None,
                  "executor": None if executor is None else type(executor).__name__}
        _assemble(scenario, staging, planned, scoring, len(todo), timing, extra)
        return staging.commit(ENSEMBLE_WRITTEN)


def _run_local(scenario, base, profiles, densities, tasks, draws, keep, finished_task, workers):
    by_label = {d.label: d for d in densities}

    def work(task: _Task) -> pd.DataFrame:
        profile, state = apply_draw(draws[task.member], scenario, task.sat_index,
                                    profiles[task.sat_index], base)
        table = _flown(lambda: satellite_table(scenario, base, by_label[task.case],
                                               task.sat_index, profile, initial_state=state),
                       task.case, task.sat_index)
        finished_task()
        return table

    with worker_pool(workers, "dragval-ensemble") as pool:
        futures = {m: [pool.submit(work, t) for t in ts] for m, ts in tasks.items()}
        for m, fs in futures.items():
            keep(m, draws[m], [interruptible_result(f) for f in fs])
            futures[m] = None  # its trajectories can go


def _run_on(executor, scenario, base, intervals, tasks, draws, keep, finished_task):
    doc = scenario.resolved_dict()
    futures = {m: [executor.submit(member_piece, doc, str(base), t.case, t.sat_index, intervals,
                                   draws[m]) for t in ts] for m, ts in tasks.items()}
    for m, fs in futures.items():
        tables = []
        for f in fs:
            tables.append(f.result())
            finished_task()
        keep(m, draws[m], tables)
        futures[m] = None


def _assemble(scenario: Scenario, staging: PartialRun, planned, scoring, computed: int,
              timing: dict, extra: dict[str, pd.DataFrame]) -> None:
    rt = runtime.start()
    block = scenario.monte_carlo
    result = staging.start_result()
    summaries, series = [], []
    for m in range(block.members):
        a, b = _pieces(m)
        summaries.append(pd.read_parquet(staging.piece(a)))
        series.append(pd.read_parquet(staging.piece(b)))
    ensemble = pd.concat(summaries, ignore_index=True)
    series_table = pd.concat(series, ignore_index=True)
    write_yaml_atomic(result / RESOLVED, scenario.resolved_dict())
    for name, table in extra.items():
        write_parquet_atomic(result / name, table)
    outputs.write_outputs(result, scenario, ensemble, series_table, planned, scoring)
    sats, cases = len(scenario.fleet.members()), len(scenario.truth.density)
    days = scenario.duration_days
    sat_days = computed * sats * cases * days
    write_json_atomic(result / MANIFEST, {
        "kind": "ensemble",
        **manifest_head(scenario, staging, rt, timing),
        "members": block.members,
        "seed": block.seed,
        "members_computed": computed,
        "members_resumed": block.members - computed,
        "sat_days_total": block.members * sats * cases * days,
        "sat_days_computed": sat_days,
        "ms_per_sat_day_wall": 1e3 * timing["wall_s"] / sat_days if sat_days else None,
    })


__all__ = ["run_ensemble", "member_counter", "monte_carlo_block", "ensemble_key", "apply_draw", "flown_profile", "member_state",
           "member_piece", "with_members", "unfinished_members", "truth_failure", "FailedPiece",
           "KEPT_COLUMNS"]
