"""Closed-loop Monte-Carlo ensembles: member m is one closed loop on a truth that carries
member m's dispersions, the planner and its navigation seeing only what they would in reality.

    run_closed_loop_ensemble(scenario, base, out, threads=2)   # operations + monte_carlo

Member m's truth (`runs.plant.FleetTruth`) flies every commanded area through the member's drag
dispersions (density scale, Gauss-Markov multiplier, C_D and high-drag authority per
satellite: `ensemble.run.flown_profile`) from the member's initial states (`ensemble.run.
member_state`): the draws `ensemble.dispersions.sample_member` gives an open-loop ensemble.
The planner plans with the nominal spacecraft and its own (or estimated) density; its
navigation errors come from `member_navigation_seed(operations.navigation.seed, m)`, so each
member's fixes are independent and depend on nothing but the seed and m.

Members run on local threads in one JVM (each member's loop is sequential, its satellites one
after another); each member is scored per density case as soon as its loops are flown and kept
as three pieces (its rows, its 6-hourly series, its replans), its trajectories dropped. A
killed ensemble resumes with the members that have no sound pieces; the same seed gives the
same ensemble.parquet whatever the thread count. The folder: ensemble.parquet (per member and
case: the draws, `metrics.loop_scores`, the navigation seed), ensemble_series.parquet,
replans.parquet (every member's replans: member, case, REPLAN_COLUMNS), ensemble.md (5/50/95 %
percentiles and P(criterion), `metrics`' criterion, with its Wilson interval), figures/.
"""

from __future__ import annotations

import copy
import threading
import time
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path
from typing import Callable

import numpy as np
import pandas as pd

from ..config.scenario import Scenario
from ..config.timeutil import iso_utc
from ..ensemble import outputs
from ..ensemble.dispersions import MemberDraw, draw_columns, sample_member
from ..ensemble.run import (
    ensemble_key,
    flown_profile,
    member_counter,
    member_state,
    monte_carlo_block,
    truth_failure,
    unfinished_members,
)
from ..orekit import runtime
from ..runs.comparison import separation_series
from ..runs.folder import (
    CLOSED_LOOP_ENSEMBLE_WRITTEN,
    ENSEMBLE,
    ENSEMBLE_MD,
    ENSEMBLE_SERIES,
    FIGURES,
    MANIFEST,
    REPLANS,
    RESOLVED,
    PartialRun,
    RunLock,
    check_out,
)
from ..runs.progress import interruptible_result, worker_pool
from ..runs.replay import manifest_head
from ..runs.storage import (
    write_json_atomic,
    write_parquet_atomic,
    write_text_atomic,
    write_yaml_atomic,
)
from .loop import DAY_S, REPLAN_COLUMNS, ClosedLoopResult, run_closed_loop
from .metrics import DRIFT_LIMIT_DEG_DAY, loop_scores, phasing_target
from .runfolder import check_closed_loop

# ensemble.md rows: column of ensemble.parquet, label
SCORES = (
    ("max_error_deg", "worst separation error at the horizon end (deg)"),
    ("max_drift_deg_day", "worst drift at the horizon end (deg/day)"),
    ("max_free_drift_deg_day", "worst free drift over the day after the horizon (deg/day)"),
    ("mean_altitude_spent_km", "mean altitude spent (km)"),
    ("max_altitude_spent_km", "largest altitude spent in the fleet (km)"),
    ("horizon_end_days", "horizon end (days)"),
    ("replans", "replans"),
    ("infeasible_verdicts", "infeasible verdicts"),
    ("final_density_scale", "final density scale estimate"),
)
CRITERION = ("every separation within {tolerance} deg of the target at the horizon end and "
             f"drifting by less than {DRIFT_LIMIT_DEG_DAY:g} deg/day")


def member_navigation_seed(seed: int, member: int) -> int:
    """Member `member`'s navigation seed: a 63-bit integer from `SeedSequence(seed,
    spawn_key=(member,))`, so it depends on the navigation seed and the member alone."""
    state = np.random.SeedSequence(seed, spawn_key=(member,)).generate_state(1, np.uint64)[0]
    return int(state >> np.uint64(1))


def member_loop(scenario: Scenario, base: Path, case: str, draw: MemberDraw, *,
                navigation_seed: int, planner=None, threads: int = 1,
                on_replan=None) -> ClosedLoopResult:
    """One member's closed loop in density case `case`: the truth with `draw`'s dispersions,
    the scenario's operations with navigation seed `navigation_seed`."""
    from ..runs.plant import FleetTruth

    ops = scenario.operations
    ops = ops.model_copy(update={"navigation": ops.navigation.model_copy(
        update={"seed": int(navigation_seed)})})
    density = next(d for d in scenario.truth.density if d.label == case)
    n = len(scenario.fleet.members())
    runtime.start()  # the moved initial states are Orekit's
    truth = FleetTruth(scenario, density, threads, base,
                       initial_states=[member_state(draw, scenario, k, base) for k in range(n)],
                       flown=lambda k, profile: flown_profile(draw, scenario, k, profile))
    return run_closed_loop(scenario, base, ops, case, threads=threads, planner=planner,
                           on_replan=on_replan, truth=truth)


def _pieces(member: int) -> tuple[str, str, str]:
    # the summary first (its row count is checked) and written last (it marks the member done)
    return f"member_{member:05d}", f"member_{member:05d}_series", f"member_{member:05d}_replans"


_MEMBER_WIDE = ("density_scale", "density_multiplier_mean", "density_multiplier_min",
                "density_multiplier_max", "density_multipliers")


def member_columns(draw: MemberDraw) -> dict:
    """A member's draws as one row: member-wide values as they are, per-satellite ones as
    lists in fleet order (`ensemble.dispersions.draw_columns`)."""
    per_sat = [draw_columns(draw, k) for k in range(len(draw.satellites))]
    return {key: per_sat[0][key] if key in _MEMBER_WIDE else [c[key] for c in per_sat]
            for key in per_sat[0]}


@dataclass
class FailedLoop:
    """A member's loop whose truth could not be flown (a Java exception from Orekit, e.g.
    NRLMSISE-00's 'infinite value' for a satellite decayed out of its range): the member is kept,
    off target, with the error and the replans made before it."""

    case: str
    failure: str
    replans: pd.DataFrame


def _member_tables(scenario: Scenario, draw: MemberDraw, nav_seed: int,
                   results: list) -> tuple[pd.DataFrame, ...]:
    tolerance = scenario.comparison.tolerance_deg
    target, _ = phasing_target(scenario)
    rows, series, replans = [], [], []
    for res in results:
        head = {"member": np.int32(draw.member), "case": res.case, **member_columns(draw),
                "navigation_seed": np.int64(nav_seed)}
        if isinstance(res, FailedLoop):
            rows.append({**head, "target_deg": target, "tolerance_deg": float(tolerance),
                         "on_target": False, "failure": res.failure})
            replans.append(res.replans.assign(case=res.case))
            continue
        rows.append({**head, **loop_scores(res, tolerance), "failure": "",
                     "truth_days": float(res.trajectory["elapsed_s"].max()) / DAY_S})
        series.append(outputs.member_series(draw.member, res.trajectory,
                                            separation_series(res.trajectory), None))
        replans.append(res.replans.assign(case=res.case))
    rep = pd.concat(replans, ignore_index=True)[["case", *REPLAN_COLUMNS]]
    rep.insert(0, "member", np.int32(draw.member))
    series = pd.concat(series, ignore_index=True) if series else outputs.empty_series()
    return pd.DataFrame(rows), series, rep


def run_closed_loop_ensemble(scenario: Scenario, base: Path, out: Path, *,
                             threads: int | None = None,
                             progress: Callable[[float, float], None] | None = None,
                             on_member: Callable[[int], None] | None = None,
                             members_done: Callable[[int, int], None] | None = None,
                             allow_large: bool = False) -> Path:
    """Fly every member of `scenario`'s `monte_carlo` block as a closed loop in every density
    case and write the ensemble run folder `out` (module docstring). `threads`: members in
    parallel (default the scenario's execution.threads); `progress(done, total)` in member
    loops; `on_member(m)` after member m's pieces are on disk; `members_done(finished, members)`
    at the start (the resumed ones) and after each member."""
    block = monte_carlo_block(scenario, "operations.runfolder.run_closed_loop_folder")
    out = Path(out)
    check_out(out, scenario.name)
    planner = _member_planner(scenario, base, allow_large)
    cases = [d.label for d in scenario.truth.density]
    workers = threads or scenario.execution.threads
    with RunLock(out):
        staging = PartialRun(out, ensemble_key(scenario, base), scenario.name)
        todo = unfinished_members(staging, block.members, len(cases), _pieces)
        started = datetime.now(timezone.utc)
        wall0, cpu0 = time.perf_counter(), time.process_time()
        total = block.members * len(cases)
        done = [total - len(todo) * len(cases)]
        lock = threading.Lock()
        count_member = member_counter(block.members, len(todo), members_done)
        if progress is not None:
            progress(done[0], total)

        stop = threading.Event()  # set on the first failure or interruption

        def member(m: int) -> None:
            if stop.is_set():
                return
            try:
                def flown() -> None:
                    with lock:
                        done[0] += 1
                        if progress is not None:
                            progress(done[0], total)

                draw, seed, results = _fly_member(scenario, base, planner, m, stop, flown)
                if stop.is_set():  # the run is over: its lock may be someone else's by now
                    return
                summary, series, replans = _member_tables(scenario, draw, seed, results)
                names = _pieces(m)
                write_parquet_atomic(staging.piece(names[1]), series)
                write_parquet_atomic(staging.piece(names[2]), replans)
                write_parquet_atomic(staging.piece(names[0]), summary)  # last: marks it finished
                if on_member is not None:
                    on_member(m)
                count_member()
            except BaseException:
                stop.set()  # before the pool's next worker takes up another member
                raise

        try:
            _run_members(todo, member, workers)
        except BaseException:
            stop.set()
            raise
        timing = {"started_utc": iso_utc(started), "wall_s": time.perf_counter() - wall0,
                  "cpu_s_main_process": time.process_time() - cpu0, "threads": workers}
        _assemble(scenario, staging, todo, timing)
        return staging.commit(CLOSED_LOOP_ENSEMBLE_WRITTEN)


def _member_planner(scenario: Scenario, base: Path, allow_large: bool = False):
    """The scenario's replanner after every check a closed-loop run makes, its paper plan solved."""
    planner = check_closed_loop(scenario, base, allow_large=allow_large)
    if hasattr(planner, "paper_plan"):
        # a member's first fix is not the deployment's (navigation, initial-state errors), and
        # the Li & Mason replan from it starts IPOPT from the paper's plan: solve it once here
        # (a deterministic computation: every member, and the single loop, get the same bits)
        planner.paper_plan(len(scenario.fleet.members()))
    return planner


def _fly_member(scenario: Scenario, base: Path, planner, m: int,
                stop: threading.Event | None = None, flown: Callable[[], None] | None = None):
    """Member m's (draw, navigation seed, results): its closed loop in every density case, a
    `FailedLoop` where its truth fails (unless `stop` is set: then the error is the run's);
    `flown()` after each case."""
    block = scenario.monte_carlo
    draw = sample_member(block, m, len(scenario.fleet.members()), scenario.duration_days)
    seed = member_navigation_seed(scenario.operations.navigation.seed, m)
    results = []
    for density in scenario.truth.density:
        made: list[dict] = []
        try:
            results.append(member_loop(scenario, base, density.label, draw, navigation_seed=seed,
                                       planner=copy.copy(planner), on_replan=made.append))
        except Exception as exc:
            failure = None if stop is not None and stop.is_set() else truth_failure(exc)
            if failure is None:
                raise
            results.append(FailedLoop(density.label, failure,
                                      pd.DataFrame(made, columns=list(REPLAN_COLUMNS))))
        if flown is not None:
            flown()
    return draw, seed, results


def rerun_members(scenario: Scenario, base: Path, members: list[int], *,
                  threads: int = 2) -> pd.DataFrame:
    """Members `members` of `scenario`'s ensemble flown again, nothing written: their rows as
    ensemble.parquet has them (the draws, `metrics.loop_scores` or the truth's failure), in
    member order. Member m has the draws and navigation seed it has in the whole ensemble, so
    a scenario that changes only its `operations` asks what those members would have done
    under other operations (benchmarks/closed_loop_oracle.py)."""
    monte_carlo_block(scenario, "operations.loop.run_closed_loop")
    planner = _member_planner(scenario, base)
    rows: dict[int, pd.DataFrame] = {}

    def member(m: int) -> None:
        draw, seed, results = _fly_member(scenario, base, planner, m)
        rows[m] = _member_tables(scenario, draw, seed, results)[0]

    _run_members(sorted(set(int(m) for m in members)), member, threads)
    return pd.concat([rows[m] for m in sorted(rows)], ignore_index=True)


def _run_members(todo: list[int], member: Callable[[int], None], workers: int) -> None:
    with worker_pool(workers, "dragval-loop") as pool:
        for future in [pool.submit(member, m) for m in todo]:
            interruptible_result(future)


def _assemble(scenario: Scenario, staging: PartialRun, todo: list[int], timing: dict) -> None:
    rt = runtime.start()
    block = scenario.monte_carlo
    result = staging.start_result()
    tables = [[pd.read_parquet(staging.piece(n)) for n in _pieces(m)] for m in range(block.members)]
    ensemble, series, replans = (pd.concat(parts, ignore_index=True) for parts in zip(*tables))
    write_parquet_atomic(result / ENSEMBLE, ensemble)
    write_parquet_atomic(result / ENSEMBLE_SERIES, series)
    write_parquet_atomic(result / REPLANS, replans)
    write_yaml_atomic(result / RESOLVED, scenario.resolved_dict())
    ops = scenario.operations
    notes = (f"Closed loop (validation.operations.ensemble): replans every "
             f"{ops.replan_every_days:g} d, {ops.density.kind} density, navigation σ along-track "
             f"{ops.navigation.along_track_sigma_m:g} m, radial {ops.navigation.radial_sigma_m:g} m "
             "(a seed per member); each member's truth carries its dispersions, its planner the "
             "nominal spacecraft. Scores at the planner's horizon end (where a verdict moved it, "
             "the end it moved to).", "")
    write_text_atomic(result / ENSEMBLE_MD, outputs.markdown(
        scenario, ensemble, scores=SCORES, criterion=CRITERION, notes=notes) + "\n")
    (result / FIGURES).mkdir(exist_ok=True)
    outputs.write_figures(result / FIGURES, ensemble, series, histogram=SCORES[0])
    sats = len(scenario.fleet.members())
    # the days each member's truth flew (operations.truth_after_horizon_days may end it before
    # duration_days; a failed truth counts whole)
    flown = ensemble.get("truth_days", pd.Series(np.nan, index=ensemble.index)).fillna(
        float(scenario.duration_days))
    computed = len(todo)
    sat_days = sats * float(flown[ensemble["member"].isin(todo)].sum())
    write_json_atomic(result / MANIFEST, {
        "kind": "closed_loop_ensemble",
        **manifest_head(scenario, staging, rt, timing),
        "members": block.members,
        "seed": block.seed,
        "members_computed": computed,
        "members_resumed": block.members - computed,
        "replans": int(len(replans)),
        "sat_days_total": sats * float(flown.sum()),
        "sat_days_computed": sat_days,
        "cpu_s_per_member_main_process": timing["cpu_s_main_process"] / computed if computed else None,
    })


__all__ = ["run_closed_loop_ensemble", "rerun_members", "member_loop", "member_navigation_seed",
           "member_columns", "SCORES", "CRITERION"]
