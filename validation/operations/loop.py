"""The closed loop: Orekit truth, navigation, replanning, and the truth again.

    result = run_closed_loop(scenario, base, operations, "nrlmsise00", threads=2)
    result.trajectory   # the replay's columns (runs.replay), the schedule actually flown
    result.replans      # one row per replan: its snapshot, density scale, verdict and plan

At every replanning instant t_j (every `replan_every_days` until the planner's horizon ends)
the truth (`runs.plant.FleetTruth`) stops; the navigation model turns its Eckstein-Hechler mean
elements into the planner's `FleetSnapshot`; the density scale is estimated (or assumed); the
planner replans the remaining horizon (`planners.replan`); its schedule holds from the command
time t_j + latency_h until the next schedule's. A replan the planner proves infeasible is kept
as such with the shortest horizon it does plan in (bisection, `snapshot.shortest_feasible_
horizon_s`); the loop then flies the plan for that longer horizon (the target date moves, and
every later replan aims at it), never a relaxed one. A solver that fails without a proof leaves
the previous schedule in force, recorded. The bisection looks as far as the truth runs: give
the scenario a `duration_days` beyond the planner's `horizon_days` to let the loop fly a longer
horizon than the paper's.

With an arrival margin the planner is asked to arrive that long before the horizon end (the
target date does not move): a big last manoeuvre, flown with what the planner's model misses
of the air and the satellites, would leave its error as drift; arriving early leaves the last
days small corrections. Through the margin (the last replans) it plans to the horizon end (a
Li & Mason planner told per-satellite drag meets its target at the end of whatever horizon it
is asked, not at a free earlier t_f: `planners.replan.LiMasonOptimalReplanner`). The
margin has its own cadence (`margin_replan_every_days`, e.g. twice a day where the cadence is
daily: the last correction is then half a day's prediction of the air). With
`margin_hold` each replan in the margin asks for the target at the next replan's command: the
fleet is held on target, not let to wander and brought back by the end, so the last replan
corrects what one cadence's errors left, not days of accumulated differential decay (a
replan that cannot re-arrive so soon plans to the horizon end instead). The density
estimate has its own window through the margin (`margin_window_days`): its replans look a few
days ahead at most, and a window of days would plan them with air that has since changed. The
margin is a wish and the target date the requirement: when the early arrival is proven
infeasible but the shortest feasible horizon still ends by the target date, the loop flies that
plan (the verdict is kept), later replans aim at that arrival, and the date holds; only a
shortest horizon past the date moves it (with the margin after it again).

With `calibration_h` each satellite first flies its maximum area that long, half the fleet
in the first interval between replans and the other half in the second, and the first plan comes
at the third replan instant: the per-satellite fit reads a satellite's high-drag authority only
from its own high drag, which a plan may fly for the first time weeks in, each replan until then
planning with the authority it assumed (1) and moving the date later when the satellite turns
out weaker.

With a latency the planner still plans from its navigation instant t_j (the previous schedule
flies until t_j + latency_h): the loop measures what the delay costs such a planner. With
`predict_latency` it plans from the state at t_j + latency_h that it predicts (`predict_state`:
the navigation state flown on with the schedule in force and its drag estimate), as an operator
whose command waits for the next contact would.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
import pandas as pd

from ..config.constants import EARTH_MU_M3_S2
from ..config.operations import EstimatedDensity, Operations
from ..config.scenario import Scenario
from ..config.schedule import AreaProfile
from ..planners.registry import horizon_days
from ..planners.replan import replan_or_shortest, replanner
from .estimate import fit_density_scale, fit_drag_history, predicted_decay_m
from .navigation import NavigationModel

DAY_S = 86400.0
# A fitted scale outside this is a failed fit (no decay seen yet, or noise dominating it), not
# the air: the estimate keeps its previous value then.
SCALE_RANGE = (0.05, 20.0)
# A fitted high-drag authority outside this is a failed fit too (1: the planner's spacecraft)
AUTHORITY_RANGE = (0.05, 3.0)


class FlownSchedule:
    """Per satellite, the areas commanded so far: (start_s, area) runs, later commands
    replacing earlier ones from their own start on."""

    def __init__(self, n_sat: int, nominal_m2: float):
        self.nominal_m2 = nominal_m2
        self.runs: list[list[tuple[float, float]]] = [[] for _ in range(n_sat)]
        self._profiles: list[AreaProfile] | None = None  # until the next command

    def command(self, from_s: float, breaks_abs_s: np.ndarray, areas_m2: np.ndarray) -> None:
        """From `from_s` on, area `areas_m2[i, k]` on [breaks[k], breaks[k+1]), nominal after."""
        self._profiles = None
        for i, runs in enumerate(self.runs):
            kept = [r for r in runs if r[0] < from_s]
            k = int(np.searchsorted(breaks_abs_s, from_s, side="right")) - 1
            first = areas_m2[i, k] if 0 <= k < areas_m2.shape[1] else self.nominal_m2
            new = [(from_s, float(first))]
            for j in range(max(k + 1, 0), areas_m2.shape[1]):
                new.append((float(breaks_abs_s[j]), float(areas_m2[i, j])))
            new.append((float(breaks_abs_s[-1]), self.nominal_m2))
            self.runs[i] = kept + [r for r in new if r[0] >= from_s]

    def profiles(self) -> list[AreaProfile]:
        """`AreaProfile`s: one switch per real change of area, as the replay's (kept until the
        next command: the estimators ask for the areas ~150 times a replan)."""
        if self._profiles is not None:
            return self._profiles
        out = []
        for runs in self.runs:
            by_start = dict(runs)  # a later command at the same instant wins
            switch, areas, current = [], [], self.nominal_m2
            for start in sorted(by_start):
                if by_start[start] != current:
                    current = by_start[start]
                    switch.append(start)
                    areas.append(current)
            out.append(AreaProfile(self.nominal_m2, tuple(switch), tuple(areas)))
        self._profiles = out
        return out

    def area_at(self, t_s) -> np.ndarray:
        """(n, len(t_s)) areas at the instants `t_s`."""
        t = np.atleast_1d(np.asarray(t_s, float))
        return np.vstack([p.area_at(t) for p in self.profiles()])


@dataclass
class ClosedLoopResult:
    scenario: Scenario
    case: str
    operations: Operations
    trajectory: pd.DataFrame   # runs.replay's trajectory columns
    replans: pd.DataFrame      # REPLAN_COLUMNS
    profiles: list             # the AreaProfile each satellite flew

    def schedule(self) -> pd.DataFrame:
        """The flown schedule as a planner's schedule table (satellite, ISO start/end, area)."""
        from ..config.timeutil import iso_utc

        epoch, rows = self.scenario.epoch_utc, []
        end = self.scenario.duration_days * DAY_S
        for k, prof in enumerate(self.profiles):
            starts = list(prof.switch_s)
            for j, (t0, area) in enumerate(zip(starts, prof.areas_m2)):
                t1 = starts[j + 1] if j + 1 < len(starts) else end
                if area != prof.nominal_m2 and t1 > t0:
                    rows.append((k, iso_utc(epoch + pd.Timedelta(seconds=t0)),
                                 iso_utc(epoch + pd.Timedelta(seconds=t1)), float(area)))
        return pd.DataFrame(rows, columns=["satellite", "start_utc", "end_utc", "area_m2"])


REPLAN_COLUMNS = ("replan", "elapsed_s", "command_s", "status", "solver", "reason", "horizon_days",
                  "shortest_feasible_days", "horizon_end_days", "density_scale", "solve_time_s",
                  "snapshot_along_track_rad", "snapshot_sma_m", "snapshot_area_m2",
                  "navigation_error_m", "plan_breaks_s", "plan_areas_m2", "applied",
                  "drag_low", "drag_authority")


@dataclass
class DragEstimate:
    """What the planner believes of the drag: its density times `scale`, and per satellite its
    low-drag factor `low` and high-drag authority `authority` (ones unless `per_satellite`)."""

    scale: float
    low: np.ndarray
    authority: np.ndarray
    per_satellite: bool = False

    def decay_rate_m_s(self, planner, offset_m, area_m2, nominal_m2: float):
        """The believed da/dt (n, m) m/s at semi-major-axis offsets and areas (n, m)."""
        if not self.per_satellite:
            return self.scale * planner.decay_rate_m_s(offset_m, area_m2)
        base = planner.decay_rate_m_s(offset_m, np.full_like(area_m2, nominal_m2))
        extra = planner.decay_rate_m_s(offset_m, area_m2) - base
        return self.scale * self.low[:, None] * (base + self.authority[:, None] * extra)

    def rate(self, planner, sma_reference_m: float, nominal_m2: float):
        """`decay_rate_m_s` as `estimate.predicted_decay_m` takes it: (t, a, area) -> m/s."""
        return lambda t, a, area: self.decay_rate_m_s(planner, a - sma_reference_m, area,
                                                      nominal_m2)

    def snapshot(self, snap):
        """`snap` carrying the per-satellite factors (unchanged without them)."""
        if not self.per_satellite:
            return snap
        return replace(snap, drag_low=self.low, drag_authority=self.authority)


def _fix_window(est: EstimatedDensity, fixes, t_s: float):
    """The fixes of the estimate's trailing window as (times (K,), sma (n, K)); None while
    less than `minimum_days` of decay has been seen."""
    window = [(t, a) for t, a in fixes if t >= t_s - est.window_days * DAY_S - 1e-6]
    if len(window) < 2 or window[-1][0] - window[0][0] < est.minimum_days * DAY_S - 1e-6:
        return None
    return np.array([t for t, _ in window]), np.column_stack([a for _, a in window])


def _density_scale(est: EstimatedDensity, fixes, schedule: FlownSchedule, rate, sma_ref: float,
                   t_s: float, previous: float) -> float:
    window = _fix_window(est, fixes, t_s)
    if window is None:
        return previous
    times, sma = window
    pred = predicted_decay_m(times, sma, schedule.area_at, lambda t, a, area: rate(a - sma_ref, area))
    scale = fit_density_scale(sma, pred)
    if not (math.isfinite(scale) and SCALE_RANGE[0] <= scale <= SCALE_RANGE[1]):
        return previous
    return scale


def _drag_estimate(est: EstimatedDensity, fixes, schedule: FlownSchedule, planner, sma_ref: float,
                   t_s: float, previous: DragEstimate) -> DragEstimate:
    """`previous` refitted: each satellite's factors over every fix since deployment, jointly
    with the fleet's density scale in each interval between fixes (`estimate.
    fit_drag_history`), then the fleet's density scale over the trailing window with those
    factors (the scale the planner plans with). A satellite's C_D and authority do not change,
    the air does: a window of a few days cannot tell a satellite's low-drag decay from a
    high-drag duty it flew every day alike, the whole history (its early, long manoeuvres) can,
    each manoeuvre read against the air of its own day. A fit that fails keeps the previous
    value."""
    if _fix_window(est, fixes, t_s) is None:
        return previous
    times = np.array([t for t, _ in fixes])
    sma = np.column_stack([a for _, a in fixes])
    unit = lambda t, a, area: planner.decay_rate_m_s(a - sma_ref, area)  # noqa: E731
    nominal = predicted_decay_m(
        times, sma, lambda t: np.full((sma.shape[0], np.size(t)), schedule.nominal_m2), unit)
    total = predicted_decay_m(times, sma, schedule.area_at, unit)
    _, alpha, beta = fit_drag_history(sma, nominal, total - nominal, previous.low,
                                      previous.authority)
    low, authority = previous.low.copy(), previous.authority.copy()
    for i in range(alpha.size):
        if math.isfinite(alpha[i]) and SCALE_RANGE[0] <= alpha[i] <= SCALE_RANGE[1]:
            low[i] = alpha[i]
            ratio = beta[i] / alpha[i]
            if math.isfinite(ratio) and AUTHORITY_RANGE[0] <= ratio <= AUTHORITY_RANGE[1]:
                authority[i] = ratio
    factors = DragEstimate(1.0, low, authority, per_satellite=True)
    scale = _density_scale(est, fixes, schedule, lambda offset, area: factors.decay_rate_m_s(
        planner, offset, area, schedule.nominal_m2), sma_ref, t_s, previous.scale)
    return replace(factors, scale=scale)


def predict_state(snap, schedule: FlownSchedule, belief: DragEstimate, planner, nominal_m2: float,
                  duration_s: float, step_s: float = 60.0):
    """`snap` flown on for `duration_s` with the areas `schedule` holds and the decay `belief`
    gives (midpoint steps of at most `step_s`): semi-major axes decay, relative angles advance
    by the satellites' mean-motion differences (their Keplerian n; the J2 part of the rate is
    common to satellites this close). The snapshot at `snap.elapsed_s + duration_s`."""
    steps = max(1, int(math.ceil(duration_s / step_s)))
    h = duration_s / steps
    a = np.asarray(snap.sma_m, float).copy()
    theta = np.asarray(snap.along_track_rad, float).copy()
    for k in range(steps):
        t = snap.elapsed_s + (k + 0.5) * h
        area = schedule.area_at([t])
        rate = lambda a_: belief.decay_rate_m_s(  # noqa: E731
            planner, (a_ - snap.sma_reference_m)[:, None], area, nominal_m2)[:, 0]
        mid = a + 0.5 * h * rate(a)
        n = np.sqrt(EARTH_MU_M3_S2 / mid**3)
        theta += (n - n[0]) * h
        a = a + h * rate(mid)
    end = snap.elapsed_s + duration_s
    return replace(snap, elapsed_s=end, sma_m=a, along_track_rad=theta,
                   area_m2=schedule.area_at([end])[:, 0])


def _window(truth, t_s: float, window_s: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The truth's sampled fixes in [t_s - window_s, t_s]: times (K,), mean semi-major axes and
    mean arguments of latitude (n, K), the last the state at t_s (every satellite is sampled on
    the same grid)."""
    from ..orekit.sampling import COLUMNS

    t_col, a_col = COLUMNS.index("elapsed_s"), COLUMNS.index("sma_mean_m")
    u_col = COLUMNS.index("arglat_mean_rad")
    rows = [truth.values(k) for k in range(truth.n_sat)]
    times = rows[0][:, t_col]
    keep = (times >= t_s - window_s - 1e-6) & (times <= t_s + 1e-6)
    sma = np.vstack([r[keep, a_col] for r in rows])
    arglat = np.vstack([r[keep, u_col] for r in rows])
    if not np.isclose(times[keep][-1], t_s, atol=1e-3):
        raise RuntimeError(f"the truth's last sample is at {times[keep][-1]} s, not at {t_s} s")
    return times[keep], sma, arglat


def run_closed_loop(scenario: Scenario, base: Path, operations: Operations, case: str | None = None,
                    threads: int = 2, planner=None, on_replan=None,
                    stop_after_s: float | None = None, truth=None) -> ClosedLoopResult:
    """Fly `scenario`'s planner in closed loop on the Orekit truth of density case `case` (a
    `truth.density` label; default the first). `planner` defaults to `replan.replanner(scenario)`
    (pass one to reuse its caches); `on_replan(row)` sees each replan's record as it is made;
    `stop_after_s` ends the loop and the truth there (tests: the first segment alone); `truth`
    replaces the Orekit truth by any object with `runs.plant.FleetTruth`'s interface (tests fly
    the loop's logic on a planner model)."""
    from ..runs.plant import FleetTruth
    from ..runs.replay import _table

    densities = {d.label: d for d in scenario.truth.density}
    case = case or next(iter(densities))
    if case not in densities:
        raise ValueError(f"density case {case!r} is not one of {sorted(densities)}")
    cadence_s = operations.replan_every_days * DAY_S
    margin_cadence_s = operations.margin_cadence_days * DAY_S
    after_s = (math.inf if operations.truth_after_horizon_days is None
               else operations.truth_after_horizon_days * DAY_S)
    for name, step in (("replan_every_days", cadence_s), ("margin_replan_every_days", margin_cadence_s),
                       ("truth_after_horizon_days", 0.0 if math.isinf(after_s) else after_s)):
        if abs(step / scenario.sample_step_s - round(step / scenario.sample_step_s)) > 1e-9:
            raise ValueError(f"{name} is not a whole number of sample steps")
    latency_s = operations.latency_h * 3600.0
    margin_s = operations.arrival_margin_days * DAY_S
    duration_s = scenario.duration_days * DAY_S
    end_s = duration_s if stop_after_s is None else min(float(stop_after_s), duration_s)
    horizon_end_s = horizon_days(scenario) * DAY_S
    arrive_s = horizon_end_s - margin_s  # what the planner is asked for (module docstring)
    planner = planner or replanner(scenario)
    truth = truth or FleetTruth(scenario, densities[case], threads, base)
    nav = NavigationModel.from_block(operations.navigation)
    sc = scenario.spacecraft
    schedule = FlownSchedule(truth.n_sat, sc.area_nominal_m2)
    estimated = isinstance(operations.density, EstimatedDensity)
    per_satellite = estimated and operations.density.per_satellite
    belief = DragEstimate(1.0, np.ones(truth.n_sat), np.ones(truth.n_sat), per_satellite)
    fixes, rows, previous = [], [], None
    t_s, j = 0.0, 0
    calibration_s, calibrated = operations.calibration_h * 3600.0, 0
    while t_s < min(horizon_end_s, end_s) - 1e-6:
        areas = schedule.area_at([t_s])[:, 0]
        if nav.fit_window_h > 0 and t_s > 0:
            times, sma, arglat = _window(truth, t_s, nav.fit_window_h * 3600.0)
            decay = predicted_decay_m(times, sma, schedule.area_at,
                                      belief.rate(planner, truth.sma_reference_m, sc.area_nominal_m2))
            snap, err = nav.observe_fitted(t_s, truth.along_track_rad, times, sma, decay,
                                           truth.sma_reference_m, areas, arglat)
        else:
            snap, err = nav.observe(t_s, truth.along_track_rad, truth.sma_m,
                                    truth.sma_reference_m, areas)
        fixes.append((t_s, snap.sma_m))
        if calibrated < 2 and calibration_s > 0:
            # half the fleet at its maximum area in each of the first two intervals between
            # fixes, the other half at nominal area: each interval's air is then read from the
            # nominal half (the fit has a fleet scale per interval) and the authorities from
            # the high half; all at once, scale and authorities would be one unknown too many
            high = np.arange(truth.n_sat) % 2 == calibrated
            schedule.command(t_s, np.array([t_s, t_s + calibration_s]),
                             np.where(high, sc.area_max_m2, sc.area_nominal_m2)[:, None])
            stop = min(t_s + cadence_s, end_s)
            truth.fly(stop, schedule.profiles())
            t_s, calibrated = stop, calibrated + 1
            continue
        in_margin = margin_s > 0 and t_s >= arrive_s - 1e-6
        density = operations.density
        if estimated and density.margin_window_days and in_margin:
            density = density.model_copy(update={"window_days": density.margin_window_days})
        if per_satellite:
            belief = _drag_estimate(density, fixes, schedule, planner,
                                    truth.sma_reference_m, t_s, belief)
            snap = belief.snapshot(snap)
        elif estimated:
            belief = replace(belief, scale=_density_scale(
                density, fixes, schedule, planner.decay_rate_m_s,
                truth.sma_reference_m, t_s, belief.scale))
        scale = belief.scale
        command_s = t_s + latency_s
        t_plan = t_s  # the instant the plan starts from
        if operations.predict_latency and latency_s > 0:
            snap = predict_state(snap, schedule, belief, planner, sc.area_nominal_m2, latency_s)
            t_plan = command_s
        remaining = horizon_end_s - t_plan
        early = arrive_s - t_plan >= cadence_s - 1e-6 and arrive_s < horizon_end_s - 1e-6
        asked = arrive_s - t_plan if early else remaining
        result = None
        if operations.margin_hold and in_margin:
            # on target again by the next replan's command, if the planner can
            held = min(t_s + margin_cadence_s + latency_s, horizon_end_s) - t_plan
            if held < remaining - 1e-6:
                attempt = planner.replan(snap, held, scale, previous)
                if attempt.feasible:
                    result, shortest, asked = attempt, None, held
        if result is None:
            result, shortest = replan_or_shortest(planner, snap, asked, scale, previous,
                                                  duration_s - t_plan)
        status, applied = result.status, result
        if not result.feasible and shortest is not None:
            if not (early and t_plan + shortest <= horizon_end_s + 1e-6):
                # the date itself is out of reach: it moves, the margin after it again
                horizon_end_s = t_plan + shortest + (margin_s if early else 0.0)
            arrive_s = t_plan + shortest if early else horizon_end_s - margin_s
            applied = planner.replan(snap, shortest, scale, previous)
        if applied.feasible:
            schedule.command(command_s, t_plan + applied.breaks_s, applied.areas_m2)
            previous = applied
        row = {"replan": j, "elapsed_s": t_s, "command_s": command_s, "status": status,
               "solver": result.solver, "reason": result.reason,
               "horizon_days": asked / DAY_S,
               "shortest_feasible_days": math.nan if shortest is None else shortest / DAY_S,
               "horizon_end_days": horizon_end_s / DAY_S, "density_scale": scale,
               "solve_time_s": result.solve_time_s + (applied.solve_time_s if applied is not result else 0.0),
               "snapshot_along_track_rad": snap.along_track_rad.tolist(),
               "snapshot_sma_m": snap.sma_m.tolist(), "snapshot_area_m2": snap.area_m2.tolist(),
               "navigation_error_m": err.ravel().tolist(),
               "plan_breaks_s": [] if not applied.feasible else applied.breaks_s.tolist(),
               "plan_areas_m2": "" if not applied.feasible else json.dumps(applied.areas_m2.tolist()),
               "applied": bool(applied.feasible),
               "drag_low": belief.low.tolist() if per_satellite else [],
               "drag_authority": belief.authority.tolist() if per_satellite else []}
        rows.append(row)
        if on_replan is not None:
            on_replan(row)
        # through the margin (arrived early, holding to the horizon end) its own cadence
        holding = margin_s > 0 and t_s >= arrive_s - 1e-6
        stop = min(t_s + (margin_cadence_s if holding else cadence_s), end_s)
        truth.fly(stop, schedule.profiles())
        t_s, j = stop, j + 1
    end_s = min(end_s, horizon_end_s + after_s)  # the free flight the scores read, no more
    if t_s < end_s - 1e-6:
        truth.fly(end_s, schedule.profiles())
    profiles = schedule.profiles()
    names = [m.name for m in scenario.fleet.members()]
    trajectory = pd.concat([_table(truth.values(k), scenario, case, k, names[k], profiles[k])
                            for k in range(truth.n_sat)], ignore_index=True)
    return ClosedLoopResult(scenario, case, operations, trajectory,
                            pd.DataFrame(rows, columns=list(REPLAN_COLUMNS)), profiles)


__all__ = ["run_closed_loop", "load_closed_loop", "predict_state", "ClosedLoopResult",
           "FlownSchedule", "REPLAN_COLUMNS"]


def load_closed_loop(path: str | Path) -> tuple[Scenario, Path, Operations]:
    """A closed-loop scenario YAML: the scenario, its folder and its `operations` block (bad
    input, e.g. a bad field of the block, is an InputError naming `operations.<field>`)."""
    from ..config.errors import InputError
    from ..config.scenario import load_scenario

    scenario, base = load_scenario(path)
    if scenario.operations is None:
        raise InputError("operations", "is missing: a closed loop needs its operations block",
                         "add operations: {replan_every_days: 1}")
    return scenario, base, scenario.operations
