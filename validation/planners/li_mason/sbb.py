"""Singular bang-bang (SBB) planner, Li & Mason Sec. III: one maximum-drag manoeuvre per satellite.

Satellite 0 starts at t = 0 and holds maximum area for t1; satellite i starts at s_i and holds it
for t_i. For a given t1 the other 2(n-1) unknowns follow from Eq 11, solved pairwise with the
Taylor model (Eqs 5-7) and whatever density the problem carries: when satellite i ends its
manoeuvre at T_i = s_i + t_i its speed equals satellite i-1's (so the pair's mean motions agree
from then on) and their separation theta_{i-1} equals theta_target. A 1-D search over t1 then
maximises Eq 12; the paper notes the curve is concave and we check that on the samples.

Constant-density closed form (derived here, used as the root solver's first guess and as the test
oracle). Write kappa(A) = C_D rho A / (2 m), dk = kappa(A_max) - kappa(A_min). Eq 8 gives
d(1/v)/dt = -kappa(A), so 1/v is linear in the time integral of kappa and

    durations:  t_i = t1 for every satellite                                     (exact for Eq 8)

because equal final speeds need equal integrals of kappa. Let w(t) = 1/v0 - kappa_min t be the
nominal-area background and c_j(t) = clamp(t - s_j, 0, t1) satellite j's time at maximum area,
so 1/v_j = w - dk c_j and n_j = v_j^3 / mu (Eq 2). Expanding (w - dk c)^-3 to second order in
eps = dk c / w ~ 3e-4,

    theta_i = int (n_i - n_{i+1}) dt = (3 dk / mu) int w^-4 (c_i - c_{i+1}) (1 + 2 dk (c_i + c_{i+1}) / w) dt.

The weight c_i - c_{i+1} is a trapezoid of area t1 d_i (stagger d_i = s_{i+1} - s_i >= t1),
symmetric about t_c = s_i + (t1 + d_i) / 2, and the weighted mean of c_i + c_{i+1} on it is exactly
t1. Evaluating the slowly varying w at t_c, with v_c = v0 / (1 - kappa_min v0 t_c),

    stagger:    d_i = theta_target mu / (3 dk t1 v_c^4 (1 + 2 dk t1 v_c)),          (*)

implicit in d_i only through v_c (a ~1e-4 effect; fixed-point iteration converges at once).
The leading order is d = theta_target / (alpha t1), alpha = 3 dk v0^4 / mu (the differential
along-track acceleration at maximum area); (*) corrects it by ~1e-3 and is good to ~1e-6.
Drift times are d_i - t1 and the time to target is sum(d_i) + t1. Requiring drift >= 0 bounds
t1 <= sqrt(theta_target / alpha) (back-to-back manoeuvres); the horizon bounds t1 from below.

With the planning-model corrections (`taylor.PhasingProblem`) kappa carries the co-rotation
factor F(v0) and alpha the J2 drift gradient G(v0), both at the initial orbit: the closed form
stays the root solve's first guess, which uses the corrected Taylor model itself.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy.optimize import brentq, minimize_scalar, root

from ...config.errors import InfeasiblePlan
from .schedule import Plan
from .taylor import PhasingProblem, mean_motion, propagate
from .utility import total_utility

_DAY = 86400.0


@dataclass(frozen=True)
class SbbTimes:
    """Start and duration of each satellite's single maximum-drag manoeuvre (seconds)."""

    starts_s: np.ndarray
    durations_s: np.ndarray

    @property
    def ends_s(self) -> np.ndarray:
        return self.starts_s + self.durations_s

    @property
    def drifts_s(self) -> np.ndarray:
        """t_idrift: from the end of satellite i's manoeuvre to the start of satellite i+1's."""
        return self.starts_s[1:] - self.ends_s[:-1]

    @property
    def staggers_s(self) -> np.ndarray:
        return np.diff(self.starts_s)

    @property
    def final_time_s(self) -> float:
        return float(self.ends_s.max())


def drag_rates(problem: PhasingProblem) -> tuple[float, float]:
    """(kappa_min, dk) in 1/m at the problem's initial altitude and t = 0."""
    sc = problem.spacecraft
    altitude = np.array([problem.initial_altitude_m])
    rho = float(problem.density(altitude, 0.0)[0])
    if problem.corotating_atmosphere:
        rho *= problem.drag_factor(problem.initial_speed_m_s)
    kappa_min = sc.drag_coefficient * rho * sc.area_min_m2 / (2 * sc.mass_kg)
    dk = sc.drag_coefficient * rho * (sc.area_max_m2 - sc.area_min_m2) / (2 * sc.mass_kg)
    return kappa_min, dk


def differential_acceleration(problem: PhasingProblem) -> float:
    """alpha = 3 dk v0^4 / mu (rad/s^2): leading-order along-track acceleration of a satellite at
    maximum area relative to one at nominal area (from Eq 7; times G with `j2_drift`)."""
    _, dk = drag_rates(problem)
    v0 = problem.initial_speed_m_s
    alpha = 3 * dk * v0 * mean_motion(v0)
    return alpha * problem.drift_gradient(v0) if problem.j2_drift else alpha


def closed_form(problem: PhasingProblem, t1_s: float, second_order: bool = True) -> SbbTimes:
    """Constant-density SBB times for a given t1, by (*) of the module docstring."""
    kappa_min, dk = drag_rates(problem)
    v0 = problem.initial_speed_m_s
    alpha = differential_acceleration(problem)
    starts = [0.0]
    for _ in range(problem.n_sat - 1):
        d = problem.theta_target_rad / (alpha * t1_s)
        if second_order:
            for _ in range(4):
                v_c = v0 / (1 - kappa_min * v0 * (starts[-1] + 0.5 * (t1_s + d)))
                d = problem.theta_target_rad * v0**4 / (alpha * t1_s * v_c**4 * (1 + 2 * dk * t1_s * v_c))
        starts.append(starts[-1] + d)
    return SbbTimes(np.array(starts), np.full(problem.n_sat, float(t1_s)))


def t1_range(problem: PhasingProblem) -> tuple[float, float]:
    """Admissible t1 (s): drift >= 0 above, time to target <= horizon below (leading order).

    Raises InfeasiblePlan when even back-to-back manoeuvres miss the horizon.
    """
    scale = problem.theta_target_rad / differential_acceleration(problem)  # t1 * d (s^2)
    t1_hi = math.sqrt(scale)
    n = problem.n_sat
    fastest = n * t1_hi
    if fastest > problem.horizon_s:
        raise InfeasiblePlan(
            "planner.horizon_days",
            f"the SBB plan needs at least {fastest / _DAY:.1f} days to put {n} satellites "
            f"{problem.theta_target_deg:g} deg apart (back-to-back maximum-drag manoeuvres), "
            f"more than the {problem.horizon_days:g}-day horizon",
            f"lengthen the horizon beyond {fastest / _DAY:.1f} days or lower theta_target_deg")
    # time to target T(t1) = (n - 1) scale / t1 + t1 = horizon, smaller root
    h = problem.horizon_s
    t1_lo = (h - math.sqrt(h * h - 4 * (n - 1) * scale)) / 2
    return t1_lo, t1_hi


def solve_times(problem: PhasingProblem, t1_s: float) -> SbbTimes:
    """SBB starts and durations for a given t1 from the Taylor model and Eq 11 (any density)."""
    sc = problem.spacecraft
    guess = closed_form(problem, t1_s)
    starts, durations = [0.0], [float(t1_s)]
    _, dk = drag_rates(problem)
    speed_scale = dk * problem.initial_speed_m_s**2 * _DAY  # speed gained by a day at max area
    for i in range(1, problem.n_sat):
        prev = (starts[-1], durations[-1])

        def residual(x):
            s, t = x[0] * _DAY, x[1] * _DAY
            end = s + t
            breaks = np.array(sorted({0.0, prev[0], prev[0] + prev[1], s, end}))
            mid = 0.5 * (breaks[1:] + breaks[:-1])
            areas = np.where(np.vstack([(mid > prev[0]) & (mid < prev[0] + prev[1]),
                                        (mid > s) & (mid < end)]), sc.area_max_m2, sc.area_min_m2)
            traj = propagate(problem, breaks, areas, end)
            return [(traj.speed_m_s[1, -1] - traj.speed_m_s[0, -1]) / speed_scale,
                    (traj.separations_rad[0, -1] - problem.theta_target_rad) / problem.theta_target_rad]

        x0 = [(starts[-1] + guess.staggers_s[i - 1]) / _DAY, guess.durations_s[i] / _DAY]
        sol = root(residual, x0, method="hybr", options={"xtol": 1e-10})
        if not sol.success or max(abs(r) for r in sol.fun) > 1e-8:
            raise RuntimeError(f"SBB root solve for satellite {i} at t1 = {t1_s / _DAY:.4f} days "
                               f"failed: {sol.message}")
        starts.append(sol.x[0] * _DAY)
        durations.append(sol.x[1] * _DAY)
    return SbbTimes(np.array(starts), np.array(durations))


def _pair_residual(problem: PhasingProblem, speeds, phases, lead: tuple[float, float],
                   start_s: float, duration_s: float, speed_scale: float) -> list[float]:
    """Eq 11's residuals (speed match, separation - target; scaled as `solve_times`') of a pair
    under way: satellite i-1 (speed, phase) flying `lead` = (start, duration) at maximum area,
    satellite i from `start_s` for `duration_s`, both from now."""
    sc = problem.spacecraft
    end = start_s + duration_s
    breaks = np.array(sorted({0.0, lead[0], lead[0] + lead[1], start_s, end}))
    mid = 0.5 * (breaks[1:] + breaks[:-1])
    areas = np.where(np.vstack([(mid > lead[0]) & (mid < lead[0] + lead[1]),
                                (mid > start_s) & (mid < end)]), sc.area_max_m2, sc.area_min_m2)
    until = max(end, lead[0] + lead[1], problem.step_s)
    traj = propagate(problem, breaks, areas, until, speeds, phases)
    k = int(np.argmin(np.abs(traj.times_s - end)))
    return [(traj.speed_m_s[1, k] - traj.speed_m_s[0, k]) / speed_scale,
            (traj.separations_rad[0, k] - problem.theta_target_rad) / problem.theta_target_rad]


def retarget_times(problem: PhasingProblem, speeds_m_s, separations_rad, previous: SbbTimes,
                   tolerance: float = 1e-8, kept_tolerance: float = 1e-4) -> SbbTimes:
    """The SBB plan's remaining manoeuvres re-targeted from a fleet under way (a replan).

    `speeds_m_s` (n,) and `separations_rad` (n - 1,) are the fleet now; `previous` the plan in
    force, its times shifted to now (negative: in the past). The leader keeps what remains of
    its manoeuvre (its length t1 is the utility's choice, made at deployment). Then pair by pair,
    as `solve_times`, Eq 11 from the state now: a satellite whose manoeuvre has not begun gets
    its start and duration solved; one under way has only its end left to choose, which matches
    the speeds, and the separation that leaves must be the target; one whose manoeuvre is over
    keeps flying nominal when its pair already meets Eq 11, else gets a new manoeuvre.

    Raises InfeasiblePlan when a pair cannot meet Eq 11 with one remaining manoeuvre inside the
    horizon (a start before now, a negative duration, an end past the horizon, a separation an
    under-way satellite can no longer fix, or no root): never a relaxed plan. `tolerance` is
    the root's (as `solve_times`'); `kept_tolerance` bounds the Eq 11 residuals a finished pair
    or an under-way satellite's separation may carry (1e-4 of 20 deg is 0.002 deg: the model's
    own plan, re-solved on a Taylor grid restarted at the snapshot, leaves ~3e-6; one manoeuvre
    of the trailing satellite corrects only one sign of a speed error, so larger residuals are
    a verdict, not a correction)."""
    speeds = np.asarray(speeds_m_s, float)
    phases = np.concatenate([[0.0], -np.cumsum(np.asarray(separations_rad, float))])
    _, dk = drag_rates(problem)
    speed_scale = dk * problem.initial_speed_m_s**2 * _DAY
    horizon = problem.horizon_s
    lead_start = max(float(previous.starts_s[0]), 0.0)
    lead_left = float(previous.ends_s[0]) - lead_start
    starts = [lead_start if lead_left > 0 else 0.0]
    durations = [max(lead_left, 0.0)]

    def refuse(i: int, why: str):
        raise InfeasiblePlan(
            "planner.horizon_days",
            f"the SBB re-targeting cannot bring satellite {i} to Eq 11 with its pair ({why}) "
            f"within the remaining {horizon / _DAY:.2f} days",
            "replan with li-mason-optimal, or lengthen the horizon")

    for i in range(1, problem.n_sat):
        lead = (starts[-1], durations[-1])
        pair = (speeds[i - 1:i + 1], phases[i - 1:i + 1])
        s_prev, e_prev = float(previous.starts_s[i]), float(previous.ends_s[i])

        def res(s, t):
            return _pair_residual(problem, *pair, lead, s, t, speed_scale)

        if e_prev <= 0.0 and max(abs(r) for r in res(0.0, 0.0)) <= kept_tolerance:
            starts.append(0.0)
            durations.append(0.0)
            continue
        if s_prev <= 0.0 < e_prev:  # under way: its end is the one unknown
            # one smooth unknown: a bracketing solve (hybr stalls on the Taylor grid's jitter);
            # the speed residual grows by 1 per day at maximum area
            speed = lambda t: res(0.0, t)[0]  # noqa: E731
            lo, hi = max(e_prev - _DAY, 0.0), e_prev + _DAY
            if speed(lo) * speed(hi) > 0:
                refuse(i, "no end time within a day of the plan's matches the speeds")
            s, t = 0.0, float(brentq(speed, lo, hi, xtol=1e-3))
            miss = res(s, t)
            if abs(miss[1]) > kept_tolerance:
                refuse(i, f"under way: matching the speeds leaves the separation "
                          f"{math.degrees(miss[1] * problem.theta_target_rad):.4g} deg off")
        else:
            guess = [max(s_prev, 0.0) / _DAY, max(e_prev - max(s_prev, 0.0), _DAY / 24) / _DAY]
            sol = root(lambda x: res(x[0] * _DAY, x[1] * _DAY), guess, method="hybr",
                       options={"xtol": 1e-10})
            s, t = float(sol.x[0]) * _DAY, float(sol.x[1]) * _DAY
            if not sol.success or max(abs(r) for r in sol.fun) > tolerance:
                refuse(i, f"no root: {sol.message}")
        if s < -1.0:
            refuse(i, f"its manoeuvre would have to start {-s / 3600:.2f} h ago")
        if t < 0.0:
            refuse(i, "its pair would need a negative time at maximum area")
        if s + t > horizon:
            refuse(i, f"its manoeuvre would end on day {(s + t) / _DAY:.2f}")
        starts.append(max(s, 0.0))
        durations.append(t)
    return SbbTimes(np.array(starts), np.array(durations))


def plan_from_times(times: SbbTimes, problem: PhasingProblem, utility_name: str, info=None) -> Plan:
    """Piecewise-constant plan: maximum area on each satellite's [start, end), nominal elsewhere."""
    sc = problem.spacecraft
    breaks = np.unique(np.concatenate([[0.0], times.starts_s, times.ends_s]))
    mid = 0.5 * (breaks[1:] + breaks[:-1])
    on = (mid[None, :] > times.starts_s[:, None]) & (mid[None, :] < times.ends_s[:, None])
    areas = np.where(on, sc.area_max_m2, sc.area_min_m2)
    return Plan("sbb", utility_name, breaks, areas, times.final_time_s, dict(info or {}))


def score_times(times: SbbTimes, problem: PhasingProblem, utility, lifetime):
    """Eq 12 of an SBB plan through the Taylor model over the problem's horizon."""
    plan = plan_from_times(times, problem, utility.name)
    traj = plan.trajectory(problem)
    return total_utility(traj.times_s, traj.separations_rad, float(traj.speed_m_s[0, -1]), utility,
                         problem.theta_target_rad, lifetime)


@dataclass
class SbbResult:
    plan: Plan
    times: SbbTimes
    curve: pd.DataFrame  # t1_days, total/acquisition/lifetime deg*days, final_time_days
    concave: bool
    max_second_difference_deg_days: float


def plan_sbb(problem: PhasingProblem, utility, lifetime, n_curve: int = 21) -> SbbResult:
    """Best SBB plan for Eq 12 over t1, plus the utility-against-t1 curve and its concavity."""
    started = time.perf_counter()
    t1_lo, t1_hi = t1_range(problem)
    # the leading-order bounds are ~1e-3 off; stay inside so every sample is admissible
    lo, hi = t1_lo * 1.002, t1_hi * 0.995

    def evaluate(t1):
        times = solve_times(problem, t1)
        return times, score_times(times, problem, utility, lifetime)

    rows = []
    for t1 in np.linspace(lo, hi, n_curve):
        times, score = evaluate(t1)
        rows.append({"t1_days": t1 / _DAY, "total_deg_days": score.total_deg_days,
                     "acquisition_deg_days": score.acquisition_deg_days,
                     "lifetime_deg_days": score.lifetime_deg_days,
                     "final_time_days": times.final_time_s / _DAY,
                     "min_drift_days": times.drifts_s.min() / _DAY})
    curve = pd.DataFrame(rows)
    second = np.diff(curve["total_deg_days"].to_numpy(), 2)
    # concave: no second difference above the root solver's noise (~1e-9 relative)
    concave = bool(np.all(second <= 1e-7 * curve["total_deg_days"].abs().max()))

    best = int(curve["total_deg_days"].idxmax())
    bracket = (curve["t1_days"].iloc[max(best - 1, 0)] * _DAY, curve["t1_days"].iloc[min(best + 1, n_curve - 1)] * _DAY)
    opt = minimize_scalar(lambda t1: -evaluate(t1)[1].total_rad_s, bounds=bracket, method="bounded",
                          options={"xatol": 1.0})
    times, score = evaluate(opt.x)
    if np.any(times.drifts_s < -1e-6):
        raise RuntimeError("best SBB plan has overlapping manoeuvres; widen the admissible t1 range")
    info = {"t1_s": float(opt.x), "starts_s": times.starts_s.tolist(),
            "durations_s": times.durations_s.tolist(), "drifts_s": times.drifts_s.tolist(),
            "total_deg_days": score.total_deg_days, "solve_time_s": time.perf_counter() - started,
            "discretisation": f"Taylor step {problem.step_s:g} s split at every switch; "
                              "switch times continuous"}
    return SbbResult(plan_from_times(times, problem, utility.name, info), times, curve, concave,
                     float(second.max()))
