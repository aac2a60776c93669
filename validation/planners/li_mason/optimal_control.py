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
import threading
import time
from dataclasses import dataclass, replace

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


def _dynamics(problem: PhasingProblem, utility, parametric: bool = False):
    """CasADi function xdot(x, u) in Appendix units; x = [dw (n), Theta (n-1), q], u in [0, 1].

    `parametric`: xdot(x, u, p) with p = [v0 (m/s), rho (kg/m^3), low (n), authority (n)] in
    place of the problem's initial speed and density (the replan solver's parameters), and each
    satellite's drag area low_i (A_min + authority_i u_i (A_max - A_min)): its own low-drag
    factor and high-drag authority (`StartState`), the arithmetic otherwise the same."""
    sc = problem.spacecraft
    n = problem.n_sat
    x = ca.SX.sym("x", 2 * n)
    u = ca.SX.sym("u", n)
    p = ca.SX.sym("p", 2 + 2 * n)
    if parametric:
        omega0, rho = p[0] / SPEED_SCALE_M_S, p[1]
    else:
        omega0, rho = problem.initial_speed_m_s / SPEED_SCALE_M_S, problem.density.density_kg_m3
    omega = omega0 + x[:n]
    if parametric:
        area = p[2:2 + n] * (sc.area_min_m2 + p[2 + n:] * u * (sc.area_max_m2 - sc.area_min_m2))
    else:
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
    return ca.Function("xdot", [x, u, p] if parametric else [x, u], [ca.vertcat(domega, dtheta, dq)])


def _rk4_interval(xdot, substeps: int):
    """interval(x, u, h[, p]): `substeps` RK4 steps of `xdot` over h (p: a parametric xdot's)."""
    x = ca.MX.sym("x", xdot.size1_in(0))
    u = ca.MX.sym("u", xdot.size1_in(1))
    h = ca.MX.sym("h")
    p = [ca.MX.sym("p", xdot.size1_in(2))] if xdot.n_in() > 2 else []
    dt = h / substeps
    y = x
    for _ in range(substeps):
        k1 = xdot(y, u, *p)
        k2 = xdot(y + dt / 2 * k1, u, *p)
        k3 = xdot(y + dt / 2 * k2, u, *p)
        k4 = xdot(y + dt * k3, u, *p)
        y = y + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return ca.Function("interval", [x, u, h, *p], [y])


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
    # each satellite's drag relative to the problem's spacecraft (FleetSnapshot's): its area
    # is drag_low (A_min + drag_authority u (A_max - A_min)); None: 1 (the spacecraft's own)
    drag_low: np.ndarray | None = None
    drag_authority: np.ndarray | None = None

    def drag_factors(self, n_sat: int) -> list[float]:
        """[low (n), authority (n)], ones where not given."""
        one = np.ones(n_sat)
        return [*(one if self.drag_low is None else np.asarray(self.drag_low, float)),
                *(one if self.drag_authority is None else np.asarray(self.drag_authority, float))]

    def node(self, problem: PhasingProblem) -> np.ndarray:
        """X(0) in the transcription's units: speed deviations, separations in deg, q = 0."""
        dw = (np.asarray(self.speeds_m_s, float) - problem.initial_speed_m_s) / SPEED_SCALE_M_S
        return np.concatenate([dw, np.degrees(np.asarray(self.separations_rad, float)), [0.0]])

    def guess_on_grid(self, problem: PhasingProblem, step, n_intervals: int):
        """(t_f, controls, node states) of the guess, the nodes simulated with the
        transcription's own interval map from X(0), so the guess meets the continuity rows."""
        sc = problem.spacecraft
        if self.guess_breaks_s is None:
            tf = max(0.5 * problem.horizon_s, min(self.min_final_time_s, problem.horizon_s))
            u = np.zeros((problem.n_sat, n_intervals))
        else:
            breaks = np.asarray(self.guess_breaks_s, float)
            tf = float(min(max(breaks[-1], 0.05 * problem.horizon_s, self.min_final_time_s),
                           problem.horizon_s))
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
    the analytic time bound (it assumes co-located satellites) and the SBB guess. Such a replan
    is solved by the `ReplanSolver` for the problem's shape, built once and reused.
    """
    if not isinstance(problem.density, ConstantDensity):
        raise ValueError("the optimal-control planner assumes constant density (as the paper)")
    with _CASADI:
        if start is not None:
            return replan_solver(problem, utility, lifetime, n_intervals, rk4_substeps,
                                 ipopt_options).solve(problem, start)
        return _solve_from_deployment(problem, utility, lifetime, n_intervals, rk4_substeps,
                                      initial_guess, ipopt_options)


# CasADi's symbolic core is not thread-safe, and an ensemble's members replan on threads (two
# of them expanding NLPs at once crashed in SXElem::is_constant): every solve holds this lock.
_CASADI = threading.RLock()


def _solve_from_deployment(problem, utility, lifetime, n_intervals, rk4_substeps, initial_guess,
                           ipopt_options) -> Plan:
    """The paper's problem from co-located satellites (`solve_optimal_control` without `start`)."""
    started = time.perf_counter()
    bound = check_horizon(problem)
    if initial_guess is None:
        try:
            initial_guess = plan_sbb(problem, utility, lifetime, n_curve=9).plan
        except InfeasiblePlan:
            initial_guess = _fallback_guess(problem)
    step = _rk4_interval(_dynamics(problem, utility), rk4_substeps)
    opti = ca.Opti()
    nlp = _transcribe(opti, problem, utility, lifetime, n_intervals, step, (), 0,
                      0.25 * bound / TIME_SCALE_S, problem.horizon_s / TIME_SCALE_S,
                      problem.initial_speed_m_s, problem.density.density_kg_m3)
    opti.solver("ipopt", {**IPOPT_OPTIONS, **(ipopt_options or {})})
    return nlp.solve(problem, _guess_on_grid(initial_guess, problem, utility, n_intervals),
                     rk4_substeps, started)


# IPOPT's settings for every solve; `ipopt_options` adds to them
IPOPT_OPTIONS = {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes",
                 "ipopt.tol": 1e-10, "ipopt.constr_viol_tol": 1e-10, "ipopt.max_iter": 3000,
                 "ipopt.max_cpu_time": 55.0,
                 "ipopt.acceptable_tol": 1e-7, "ipopt.acceptable_constr_viol_tol": 1e-9}


@dataclass
class _Transcription:
    """The multiple-shooting NLP on an `Opti`: its variables and objective."""

    opti: ca.Opti
    X: ca.MX
    U: ca.MX
    tau_f: ca.MX
    objective: ca.MX
    utility_name: str

    def solve(self, problem: PhasingProblem, guess, rk4_substeps: int, started: float) -> Plan:
        """IPOPT from `guess` = (t_f, controls, node states); the plan, or InfeasiblePlan /
        SolverFailure."""
        opti, X, U, tau_f = self.opti, self.X, self.U, self.tau_f
        n, sc = problem.n_sat, problem.spacecraft
        N = U.shape[1]
        tf0, u0, x0 = guess
        opti.set_initial(tau_f, tf0 / TIME_SCALE_S)
        opti.set_initial(U, u0)
        opti.set_initial(X, x0)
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
            "objective_deg_days": float(sol.value(self.objective)) * TIME_SCALE_S / 86400,
            "discretisation": f"multiple shooting, {N} uniform intervals over free t_f, piecewise-"
                              f"constant area, {rk4_substeps} RK4 steps per interval",
            "node_times_s": breaks, "node_speeds_m_s": speeds, "node_theta_deg": x[n:2 * n - 1],
            "final_theta_error_deg": (x[n:2 * n - 1, -1] - problem.theta_target_deg).tolist(),
            "final_speed_spread_m_s": float(np.ptp(speeds[:, -1])),
        }
        return Plan("optimal", self.utility_name, breaks,
                    sc.area_min_m2 + u * (sc.area_max_m2 - sc.area_min_m2), tf_s, info)


def _transcribe(opti: ca.Opti, problem: PhasingProblem, utility, lifetime, N: int, step, step_p,
                x_start, tau_lo, tau_h, v0_m_s, rho_kg_m3) -> _Transcription:
    """Eqs 8 (`step`, with the extra inputs `step_p`), 10, 11 and Eq 12's objective on `opti`.
    The start node `x_start`, t_f's bounds `tau_lo`, `tau_h`, the initial speed and the density
    are numbers, or `opti` parameters for a solver that is reused (`ReplanSolver`)."""
    n, sc = problem.n_sat, problem.spacecraft
    X = opti.variable(2 * n, N + 1)
    U = opti.variable(n, N)
    tau_f = opti.variable()
    h = tau_f / N
    opti.subject_to(X[:, 0] == x_start)
    opti.subject_to(step.map(N)(X[:, :N], U, h, *step_p) == X[:, 1:])  # multiple-shooting continuity
    opti.subject_to(opti.bounded(0, ca.vec(U), 1))  # Eq 10
    opti.subject_to(X[n:2 * n - 1, N] == problem.theta_target_deg)  # Eq 11: final separations
    opti.subject_to(X[:n - 1, N] == X[1:n, N])  # Eq 11: equal final speeds
    opti.subject_to(opti.bounded(tau_lo, tau_f, tau_h))

    theta_t = problem.theta_target_rad
    f_target_deg = DEG * float(utility(np.array(theta_t), theta_t))
    f_max_deg = DEG * utility.f_max(theta_t)
    v_final = v0_m_s + SPEED_SCALE_M_S * X[0, N]
    coast_s = (tau_h - tau_f) * TIME_SCALE_S
    rho_coast = rho_kg_m3
    if problem.corotating_atmosphere:  # F at the coast's start speed (~6e-5 less after 20 days)
        rho_coast = rho_coast * problem.drag_factor(v_final)
    v_horizon = eq4_speed(v_final, coast_s, sc.area_min_m2, rho_coast,
                          sc.drag_coefficient, sc.mass_kg)
    objective = (X[2 * n - 1, N] + (n - 1) * f_target_deg * (tau_h - tau_f)
                 + (n - 1) * f_max_deg * lifetime(v_horizon, xp=ca) / TIME_SCALE_S)  # deg*tau
    opti.minimize(-objective)
    return _Transcription(opti, X, U, tau_f, objective, utility.name)


class ReplanSolver:
    """The replan NLP of one problem shape, built once and solved again and again.

    A closed loop replans every day from a new state, horizon and density scale, and nothing
    else changes; building the NLP (and IPOPT's derivatives) each time cost as much as solving
    it. Here the start node, t_f's bounds, the initial speed, the density and each satellite's
    drag factors are `Opti` parameters, and the graph is expanded to scalar operations once (`expand`), which makes each
    IPOPT iteration's Jacobian and Hessian ~4x cheaper (benchmarks/bench_replan.py: 1.6 s ->
    0.33 s a replan). Not thread-safe: `solve_optimal_control` solves under a lock."""

    def __init__(self, template: PhasingProblem, utility, lifetime, n_intervals: int,
                 rk4_substeps: int, ipopt_options: dict | None = None):
        self.n_intervals, self.rk4_substeps = n_intervals, rk4_substeps
        self.utility = utility
        opti = ca.Opti()
        self.p_x0 = opti.parameter(2 * template.n_sat)
        self.p_tau = opti.parameter(2)  # t_f's bounds, tau
        # v0 (m/s), rho (kg/m^3), each satellite's low-drag factor and high-drag authority
        self.p_model = opti.parameter(2 + 2 * template.n_sat)
        self.step = _rk4_interval(_dynamics(template, utility, parametric=True), rk4_substeps)
        # the coast after t_f (Eq 12's window) is satellite 0's at its own nominal drag
        self.nlp = _transcribe(opti, template, utility, lifetime, n_intervals, self.step,
                               (self.p_model,), self.p_x0, self.p_tau[0], self.p_tau[1],
                               self.p_model[0], self.p_model[1] * self.p_model[2])
        # IPOPT's default barrier start (0.1) is for a cold start: from yesterday's plan a
        # smaller one halves the iterations (70 -> 40 in bench_replan's case)
        opti.solver("ipopt", {**IPOPT_OPTIONS, "expand": True, "ipopt.mu_init": 1e-3,
                              **(ipopt_options or {})})

    def solve(self, problem: PhasingProblem, start: StartState) -> Plan:
        started = time.perf_counter()
        opti = self.nlp.opti
        model = [problem.initial_speed_m_s, problem.density.density_kg_m3,
                 *start.drag_factors(problem.n_sat)]
        opti.set_value(self.p_x0, start.node(problem))
        opti.set_value(self.p_tau, [start.min_final_time_s / TIME_SCALE_S,
                                    problem.horizon_s / TIME_SCALE_S])
        opti.set_value(self.p_model, model)
        guess = start.guess_on_grid(problem, lambda x, u, h: self.step(x, u, h, model),
                                    self.n_intervals)
        return self.nlp.solve(problem, guess, self.rk4_substeps, started)


def _shape(problem: PhasingProblem) -> PhasingProblem:
    """`problem` without what a `ReplanSolver` takes as parameters."""
    return replace(problem, initial_altitude_m=0.0, horizon_days=1.0, density=ConstantDensity(1.0))


_solvers: dict = {}


def replan_solver(problem: PhasingProblem, utility, lifetime, n_intervals: int, rk4_substeps: int,
                  ipopt_options: dict | None = None) -> ReplanSolver:
    """The `ReplanSolver` for `problem`'s shape (built on first use, kept for the process)."""
    key = (_shape(problem), utility, lifetime, n_intervals, rk4_substeps,
           tuple(sorted((ipopt_options or {}).items())))
    with _CASADI:
        if key not in _solvers:
            _solvers[key] = ReplanSolver(problem, utility, lifetime, n_intervals, rk4_substeps,
                                         ipopt_options)
        return _solvers[key]
