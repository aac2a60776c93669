"""Optimal-control planner, Li & Mason Sec. III (their Bocop problem), with CasADi + IPOPT.

Problem: state equations Eq 8 at constant density, area bounds Eq 10, boundary conditions Eq 11,
free final time t_f, maximise Eq 12 for one of the three utilities.

Transcription: direct multiple shooting on a uniform grid of `n_intervals` intervals over
[0, t_f] (t_f a decision variable), area piecewise constant per interval, `rk4_substeps` RK4
steps per interval; states at every node are decision variables. Variables are those of the
Appendix: tau = t / 4e7 s, omega = v / 1000, Theta = theta in degrees; speeds are carried as the
deviation omega - omega_0 (same unit) because the Eq 11 speed match is a 1e-7 condition on
omega ~ 7.7 and would otherwise drown in the constant part. Rates Eq 3 are formed as
(omega_i - omega_j)(omega_i^2 + omega_i omega_j + omega_j^2), free of cancellation.

Objective, the same Eq 12 window that scores every plan (see `utility.total_utility`): the
acquisition integral to t_f, then the fleet holds the target at nominal area until the horizon
(Eq 4 gives the speed there exactly), plus (n - 1) L(v_horizon) f_max. This differs from Eq 12
taken at t_f by (n - 1)(f(theta_t) - f_max)(horizon - t_f) plus the lifetime model's departure
from dL/dt = -1, both small (zero for linear and inverse parabola).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import casadi as ca
import numpy as np

from ...config.errors import InfeasiblePlan
from ..corrections import j2_arglat_coefficient_m2
from .sbb import differential_acceleration, plan_sbb
from .schedule import Plan
from .taylor import MU_EARTH_M3_S2, ConstantDensity, PhasingProblem, eq4_speed

TIME_SCALE_S = 4e7  # Appendix: tau = t / 4e7 s
SPEED_SCALE_M_S = 1e3  # Appendix: omega = v / 1000
DEG = 180.0 / math.pi


class SolverFailure(RuntimeError):
    """IPOPT stopped without a solution, for a reason other than proven infeasibility."""


def minimum_time_bound_s(problem: PhasingProblem) -> float:
    """Necessary time to target for any area history, linearised (alpha t^2 / 4 per unit drag).

    The first and last satellites must end at equal speeds, i.e. with equal time C at maximum
    area; their relative angle is then at most alpha C (T - C) <= alpha T^2 / 4 and must reach
    (n - 1) theta_target.
    """
    return 2 * math.sqrt((problem.n_sat - 1) * problem.theta_target_rad / differential_acceleration(problem))


def check_horizon(problem: PhasingProblem) -> float:
    """`minimum_time_bound_s`, after raising InfeasiblePlan when it exceeds the horizon."""
    bound = minimum_time_bound_s(problem)
    if bound > problem.horizon_s * 1.005:  # linearised bound, ~1e-3 accurate: keep a margin
        raise InfeasiblePlan(
            "planner.horizon_days",
            f"any drag plan needs at least {bound / 86400:.1f} days to put {problem.n_sat} satellites "
            f"{problem.theta_target_deg:g} deg apart, more than the {problem.horizon_days:g}-day horizon",
            f"lengthen the horizon beyond {bound / 86400:.1f} days or lower theta_target_deg")
    return bound


def _dynamics(problem: PhasingProblem, utility):
    """CasADi function xdot(x, u) in Appendix units; x = [dw (n), Theta (n-1), q], u in [0, 1]."""
    sc = problem.spacecraft
    rho = problem.density.density_kg_m3
    n = problem.n_sat
    omega0 = problem.initial_speed_m_s / SPEED_SCALE_M_S
    x = ca.SX.sym("x", 2 * n)
    u = ca.SX.sym("u", n)
    omega = omega0 + x[:n]
    area = sc.area_min_m2 + u * (sc.area_max_m2 - sc.area_min_m2)
    # Eq 8, dv/dt = C_D rho A v^2 / (2 m), in tau and omega
    domega = TIME_SCALE_S * SPEED_SCALE_M_S * sc.drag_coefficient * rho * area * omega**2 / (2 * sc.mass_kg)
    if problem.corotating_atmosphere:
        domega = domega * problem.drag_factor(SPEED_SCALE_M_S * omega)
    # Eq 8, dtheta_i/dt = (v_i^3 - v_{i+1}^3) / mu, in tau and degrees
    a, b = omega[:-1], omega[1:]
    dtheta = (TIME_SCALE_S * DEG * SPEED_SCALE_M_S**3 / MU_EARTH_M3_S2) * (a - b) * (a * a + a * b + b * b)
    if problem.j2_drift:
        # N(v) - n(v) = K v^7, K = (3/2) J2 R_E^2 (4 cos^2 i - 1) / mu^3 (`corrections`)
        k = j2_arglat_coefficient_m2(problem.inclination_rad) / MU_EARTH_M3_S2**3
        a7_b7 = (a - b) * sum(a**(6 - j) * b**j for j in range(7))
        dtheta = dtheta + (TIME_SCALE_S * DEG * SPEED_SCALE_M_S**7 * k) * a7_b7
    theta_t = problem.theta_target_rad
    dq = ca.sum1(DEG * utility(x[n:2 * n - 1] / DEG, theta_t, xp=ca))  # deg per tau
    return ca.Function("xdot", [x, u], [ca.vertcat(domega, dtheta, dq)])


def _rk4_interval(xdot, substeps: int):
    x = ca.MX.sym("x", xdot.size1_in(0))
    u = ca.MX.sym("u", xdot.size1_in(1))
    h = ca.MX.sym("h")
    dt = h / substeps
    y = x
    for _ in range(substeps):
        k1 = xdot(y, u)
        k2 = xdot(y + dt / 2 * k1, u)
        k3 = xdot(y + dt / 2 * k2, u)
        k4 = xdot(y + dt * k3, u)
        y = y + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return ca.Function("interval", [x, u, h], [y])


def _fallback_guess(problem: PhasingProblem) -> Plan:
    """Equal-duration staggered manoeuvres spanning the horizon: meets Eq 11's speed match and
    overshoots the target, so IPOPT starts near the feasible set when no SBB plan exists."""
    sc, n, horizon = problem.spacecraft, problem.n_sat, problem.horizon_s
    starts = np.arange(n) / (n - 1) * horizon / 2
    breaks = np.unique(np.concatenate([[0.0], starts, starts + horizon / 2]))
    mid = 0.5 * (breaks[1:] + breaks[:-1])
    on = (mid[None, :] > starts[:, None]) & (mid[None, :] < starts[:, None] + horizon / 2)
    return Plan("guess", "", breaks, np.where(on, sc.area_max_m2, sc.area_min_m2), horizon)


def _guess_on_grid(guess: Plan, problem: PhasingProblem, utility, n_intervals: int):
    """Controls (fraction of each interval at the guess's area) and node states of a plan."""
    sc = problem.spacecraft
    tf = guess.final_time_s
    grid = np.linspace(0.0, tf, n_intervals + 1)
    # exact interval averages of the piecewise-constant guess area
    cum = np.concatenate([np.zeros((guess.n_sat, 1)),
                          np.cumsum(guess.areas_m2 * np.diff(guess.breaks_s), axis=1)], axis=1)
    at_grid = np.array([np.interp(grid, guess.breaks_s, c) for c in cum])
    mean_area = np.diff(at_grid, axis=1) / np.diff(grid)
    u = np.clip((mean_area - sc.area_min_m2) / (sc.area_max_m2 - sc.area_min_m2), 0, 1)
    traj = guess.trajectory(problem, tf)
    speeds = np.array([np.interp(grid, traj.times_s, s) for s in traj.speed_m_s])
    thetas = np.array([np.interp(grid, traj.times_s, s) for s in traj.separations_rad])
    f = np.sum(utility(thetas, problem.theta_target_rad), axis=0) * DEG
    q = np.concatenate([[0.0], np.cumsum(0.5 * (f[1:] + f[:-1]) * np.diff(grid / TIME_SCALE_S))])
    x = np.vstack([(speeds - problem.initial_speed_m_s) / SPEED_SCALE_M_S, thetas * DEG, q])
    return tf, u, x


@dataclass(frozen=True)
class StartState:
    """A fleet under way: every satellite's speed (m/s) and the n - 1 successive separations
    (rad), with a guess of the remaining plan: `guess_areas_m2` (n, K) on `guess_breaks_s`
    (seconds from now, K + 1) ending at the guessed time to target. Without a guess IPOPT
    starts from nominal area over half the horizon."""

    speeds_m_s: np.ndarray
    separations_rad: np.ndarray
    guess_breaks_s: np.ndarray | None = None
    guess_areas_m2: np.ndarray | None = None
    min_final_time_s: float = 0.0

    def node(self, problem: PhasingProblem) -> np.ndarray:
        """X(0) in the transcription's units: speed deviations, separations in deg, q = 0."""
        dw = (np.asarray(self.speeds_m_s, float) - problem.initial_speed_m_s) / SPEED_SCALE_M_S
        return np.concatenate([dw, np.degrees(np.asarray(self.separations_rad, float)), [0.0]])

    def guess_on_grid(self, problem: PhasingProblem, step, n_intervals: int):
        """(t_f, controls, node states) of the guess, the nodes simulated with the
        transcription's own interval map from X(0), so the guess meets the continuity rows."""
        sc = problem.spacecraft
        if self.guess_breaks_s is None:
            tf = 0.5 * problem.horizon_s
            u = np.zeros((problem.n_sat, n_intervals))
        else:
            breaks = np.asarray(self.guess_breaks_s, float)
            tf = float(min(max(breaks[-1], 0.05 * problem.horizon_s), problem.horizon_s))
            mid = (np.arange(n_intervals) + 0.5) * tf / n_intervals
            k = np.clip(np.searchsorted(breaks, mid, side="right") - 1, 0, breaks.size - 2)
            area = np.where(mid < breaks[-1], np.asarray(self.guess_areas_m2, float)[:, k],
                            sc.area_min_m2)
            u = np.clip((area - sc.area_min_m2) / (sc.area_max_m2 - sc.area_min_m2), 0, 1)
        x = np.empty((2 * problem.n_sat, n_intervals + 1))
        x[:, 0] = self.node(problem)
        h = tf / TIME_SCALE_S / n_intervals
        for j in range(n_intervals):
            x[:, j + 1] = np.asarray(step(x[:, j], u[:, j], h)).ravel()
        return tf, u, x


def solve_optimal_control(problem: PhasingProblem, utility, lifetime, n_intervals: int = 150,
                          rk4_substeps: int = 2, initial_guess: Plan | None = None,
                          ipopt_options: dict | None = None, start: StartState | None = None) -> Plan:
    """Maximise Eq 12 subject to Eqs 8, 10, 11; returns the piecewise-constant area plan.

    `initial_guess` defaults to the best SBB plan for this utility (the HBT optimum is nearly
    bang-bang, so it starts IPOPT close), or to `_fallback_guess` when no SBB plan fits the
    horizon. Raises InfeasiblePlan when the horizon is provably too short or IPOPT proves the
    problem infeasible, SolverFailure for any other unsuccessful exit.

    `start` replans from a fleet already under way (`StartState`: speeds, separations and a
    guess of the remaining plan, e.g. the previous replan's); the deployment-only parts drop out:
    the analytic time bound (it assumes co-located satellites) and the SBB guess.
    """
    if not isinstance(problem.density, ConstantDensity):
        raise ValueError("the optimal-control planner assumes constant density (as the paper)")
    started = time.perf_counter()
    if start is None:
        bound = check_horizon(problem)
        if initial_guess is None:
            try:
                initial_guess = plan_sbb(problem, utility, lifetime, n_curve=9).plan
            except InfeasiblePlan:
                initial_guess = _fallback_guess(problem)

    n, N = problem.n_sat, n_intervals
    sc = problem.spacecraft
    theta_t_deg = problem.theta_target_deg
    tau_h = problem.horizon_s / TIME_SCALE_S
    step = _rk4_interval(_dynamics(problem, utility), rk4_substeps)

    opti = ca.Opti()
    X = opti.variable(2 * n, N + 1)
    U = opti.variable(n, N)
    tau_f = opti.variable()
    h = tau_f / N
    x_start = 0 if start is None else start.node(problem)
    opti.subject_to(X[:, 0] == x_start)
    opti.subject_to(step.map(N)(X[:, :N], U, h) == X[:, 1:])  # multiple-shooting continuity
    opti.subject_to(opti.bounded(0, ca.vec(U), 1))  # Eq 10
    opti.subject_to(X[n:2 * n - 1, N] == theta_t_deg)  # Eq 11: final separations
    opti.subject_to(X[:n - 1, N] == X[1:n, N])  # Eq 11: equal final speeds
    # from a state under way the fleet may be a day from its target: only t_f > 0 is known
    tau_lo = 0.25 * bound / TIME_SCALE_S if start is None else start.min_final_time_s / TIME_SCALE_S
    opti.subject_to(opti.bounded(tau_lo, tau_f, tau_h))

    theta_t = problem.theta_target_rad
    f_target_deg = DEG * float(utility(np.array(theta_t), theta_t))
    f_max_deg = DEG * utility.f_max(theta_t)
    v_final = problem.initial_speed_m_s + SPEED_SCALE_M_S * X[0, N]
    coast_s = (tau_h - tau_f) * TIME_SCALE_S
    rho_coast = problem.density.density_kg_m3
    if problem.corotating_atmosphere:  # F at the coast's start speed (~6e-5 less after 20 days)
        rho_coast = rho_coast * problem.drag_factor(v_final)
    v_horizon = eq4_speed(v_final, coast_s, sc.area_min_m2, rho_coast,
                          sc.drag_coefficient, sc.mass_kg)
    objective = (X[2 * n - 1, N] + (n - 1) * f_target_deg * (tau_h - tau_f)
                 + (n - 1) * f_max_deg * lifetime(v_horizon, xp=ca) / TIME_SCALE_S)  # deg*tau
    opti.minimize(-objective)

    if start is None:
        tf0, u0, x0 = _guess_on_grid(initial_guess, problem, utility, N)
    else:
        tf0, u0, x0 = start.guess_on_grid(problem, step, N)
    opti.set_initial(tau_f, tf0 / TIME_SCALE_S)
    opti.set_initial(U, u0)
    opti.set_initial(X, x0)
    options = {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes",
               "ipopt.tol": 1e-10, "ipopt.constr_viol_tol": 1e-10, "ipopt.max_iter": 3000,
               "ipopt.max_cpu_time": 55.0,
               "ipopt.acceptable_tol": 1e-7, "ipopt.acceptable_constr_viol_tol": 1e-9}
    options.update(ipopt_options or {})
    opti.solver("ipopt", options)
    try:
        sol = opti.solve()
    except RuntimeError as exc:
        status = opti.stats().get("return_status", "unknown")
        if status in ("Infeasible_Problem_Detected", "Restoration_Failed"):
            raise InfeasiblePlan("planner.horizon_days", f"IPOPT found no plan meeting Eq 11 within "
                                 f"{problem.horizon_days:g} days ({status})",
                                 "lengthen the horizon or lower theta_target_deg") from exc
        raise SolverFailure(f"IPOPT ended with {status}") from exc
    elapsed = time.perf_counter() - started

    tf_s = float(sol.value(tau_f)) * TIME_SCALE_S
    u = np.clip(np.atleast_2d(sol.value(U)), 0, 1)
    # the interior point stops ~1e-9 inside its bounds; those are bang commands, not new areas
    u[u < 1e-7] = 0.0
    u[u > 1 - 1e-7] = 1.0
    x = np.atleast_2d(sol.value(X))
    speeds = problem.initial_speed_m_s + SPEED_SCALE_M_S * x[:n]
    breaks = np.linspace(0.0, tf_s, N + 1)
    info = {
        "status": opti.stats()["return_status"], "iterations": opti.stats()["iter_count"],
        "solve_time_s": elapsed,
        "objective_deg_days": float(sol.value(objective)) * TIME_SCALE_S / 86400,
        "discretisation": f"multiple shooting, {N} uniform intervals over free t_f, piecewise-"
                          f"constant area, {rk4_substeps} RK4 steps per interval",
        "node_times_s": breaks, "node_speeds_m_s": speeds, "node_theta_deg": x[n:2 * n - 1],
        "final_theta_error_deg": (x[n:2 * n - 1, -1] - theta_t_deg).tolist(),
        "final_speed_spread_m_s": float(np.ptp(speeds[:, -1])),
    }
    return Plan("optimal", utility.name, breaks,
                sc.area_min_m2 + u * (sc.area_max_m2 - sc.area_min_m2), tf_s, info)
