"""Nonlinear program of Andenmatten et al. 2018 (Sect. 4.3) with CasADi + IPOPT.

Same objective and constraints as the LP, but r, w, theta come from the discrete nonlinear model
itself (multiple shooting: states are variables, each day is an equality). Derivatives are exact
(CasADi algorithmic differentiation, exact Hessian).

Smooth reformulation: max_i (-dr_i(T)) becomes an epigraph variable d with d >= -dr_i(T), and the
spacing max-norm becomes an epigraph variable e with -e <= (D theta(T) - Delta_des)_i <= e,
0 <= e <= eps_theta. The rate bound eps_omega = 1e-18 rad/s is ~1e-12 of the rate deviations and
below IPOPT's attainable tolerance, so it is imposed as N-1 equalities w_i(T) = w_{i+1}(T) (the
N-th row of D is their sum; keeping it would make the Jacobian rank-deficient). The IPOPT answer
is re-simulated with the numpy model and judged by `meets_terminal_constraints`, so a residual
above eps_omega is reported, not assumed away.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import casadi as ca
import numpy as np

from .density import log_density_knots
from .lp import (
    InfeasibleLP,
    build_problem,
    meets_terminal_constraints,
    plan_open_loop,
    solve_soft_lp,
)
from .model import (
    FleetState,
    Sin2017Params,
    desired_separation_rad,
    initial_state,
    propagate,
    relative_rate_rad_s,
    spacing_error_rad,
    step_deviations,
)

# Variable units: altitude change in km and rate change in urad/s keep every state O(1-10).
DR_UNIT_M = 1e3
DW_UNIT_RAD_S = 1e-6

# sb: no banner on stdout (a dragval run or nightly log is ours); it changes no number
IPOPT_OPTIONS = {"tol": 1e-10, "constr_viol_tol": 1e-12, "max_iter": 3000, "print_level": 0,
                 "mu_strategy": "adaptive", "sb": "yes"}


def _daily_step(p: Sin2017Params, r_base_m: float, omega_base_rad_s: float,
                n_sat: int) -> ca.Function:
    """One day for the whole fleet in scaled units, (x_r, x_w, dtheta, u) -> next, as 1 x N rows.

    Built for one satellite in SX and mapped over the fleet: the table interpolation (pw_lin on
    the shipped ln-density knots) then appears once in the graph instead of N*T times, which
    keeps CasADi's derivative construction to seconds at N = 105.
    """
    h, log_rho = log_density_knots()
    xr, xw, xt, u = (ca.SX.sym(name) for name in ("xr", "xw", "xt", "u"))
    scale = p.density_scale
    if p.density_constant_kg_m3 is None:
        density = lambda alt: scale * ca.exp(ca.pw_lin(alt, ca.DM(h), ca.DM(log_rho)))  # noqa: E731
    else:
        density = lambda alt: scale * p.density_constant_kg_m3  # noqa: E731
    nr, nw, nt, _, _ = step_deviations(
        xr * DR_UNIT_M, xw * DW_UNIT_RAD_S, xt, u, r_base_m, omega_base_rad_s, density, p)
    one = ca.Function("step", [xr, xw, xt, u], [nr / DR_UNIT_M, nw / DW_UNIT_RAD_S, nt])
    return one.map(n_sat)


def default_guess(p: Sin2017Params) -> np.ndarray:
    """The open-loop LP plan, or the elastic LP's plan when the LP is infeasible."""
    try:
        return plan_open_loop(p).u_m2
    except InfeasibleLP:
        return solve_soft_lp(build_problem(initial_state(p), p)).u_m2


@dataclass(frozen=True)
class NLPResult:
    params: Sin2017Params
    u_m2: np.ndarray
    drop_m: float                      # re-simulated with the numpy model
    spacing_error_rad: np.ndarray
    relative_rate_rad_s: np.ndarray
    feasible: bool                     # judged on the re-simulation
    ipopt_status: str
    iterations: int
    solve_time_s: float
    build_time_s: float


def solve_nlp(p: Sin2017Params, u_guess: np.ndarray | None = None,
              max_wall_time_s: float = 600.0, enforce_rate: bool = True,
              state0: FleetState | None = None) -> NLPResult:
    """Solve the NLP from `u_guess` (N x T m^2; default: `default_guess`), starting from
    `state0` (default: the co-located deployment, `initial_state`).

    enforce_rate=False drops the terminal-rate equalities. That is not the paper's problem; it
    reproduces what a solver with an absolute constraint tolerance of ~1e-6 (MATLAB fmincon's
    default, used by the recreation) does with a 1e-18 rad/s bound: it never sees it.
    """
    if p.per_satellite:
        raise ValueError("the NLP plans identical satellites: per-satellite drag (drag_low, "
                         "drag_authority) is the LP's and the MPC's")
    t0 = time.perf_counter()
    n, t_steps = p.n_sat, p.n_steps
    state0 = initial_state(p) if state0 is None else state0
    if u_guess is None:
        u_guess = default_guess(p)
    guess = propagate(state0, u_guess, p)
    step = _daily_step(p, state0.r_base_m, state0.omega_base_rad_s, n)

    u = ca.MX.sym("u", n, t_steps)
    xr = ca.MX.sym("xr", n, t_steps)   # dr(k+1) / DR_UNIT
    xw = ca.MX.sym("xw", n, t_steps)   # dw(k+1) / DW_UNIT
    xt = ca.MX.sym("xt", n, t_steps)   # dtheta(k+1), rad
    d = ca.MX.sym("d")                 # drop, km
    e = ca.MX.sym("e")                 # max spacing error, rad

    g, lbg, ubg = [], [], []
    start = tuple(ca.DM(np.asarray(v, float)[None, :]) for v in (
        state0.dr_m / DR_UNIT_M, state0.domega_rad_s / DW_UNIT_RAD_S, state0.dtheta_rad))
    for k in range(t_steps):
        prev = start if k == 0 else (xr[:, k - 1].T, xw[:, k - 1].T, xt[:, k - 1].T)
        nr, nw, nt = step(*prev, u[:, k].T)
        g += [xr[:, k] - nr.T, xw[:, k] - nw.T, xt[:, k] - nt.T]
        lbg += [0.0] * 3 * n
        ubg += [0.0] * 3 * n
    # epigraph of the objective: d >= -dr_i(T) in km
    g.append(d + xr[:, -1])
    lbg += [0.0] * n
    ubg += [np.inf] * n
    # epigraph of the spacing max-norm
    err = ca.vertcat(*[xt[i, -1] - xt[(i + 1) % n, -1] for i in range(n)]) \
        - ca.DM(desired_separation_rad(n))
    g += [err + e, err - e]
    lbg += [0.0] * n + [-np.inf] * n
    ubg += [np.inf] * n + [0.0] * n
    if enforce_rate:  # equal terminal rates (see module docstring)
        g.append(xw[:-1, -1] - xw[1:, -1])
        lbg += [0.0] * (n - 1)
        ubg += [0.0] * (n - 1)

    x = ca.vertcat(ca.vec(u), ca.vec(xr), ca.vec(xw), ca.vec(xt), d, e)
    nu = n * t_steps
    lbx = np.concatenate([np.full(nu, p.area_min_m2), np.full(3 * nu, -np.inf), [-np.inf, 0.0]])
    ubx = np.concatenate([np.full(nu, p.area_max_m2), np.full(3 * nu, np.inf),
                          [np.inf, p.eps_theta_rad]])
    x0 = np.concatenate([
        np.asarray(u_guess).ravel(order="F"),
        (guess.dr_m[:, 1:] / DR_UNIT_M).ravel(order="F"),
        (guess.domega_rad_s[:, 1:] / DW_UNIT_RAD_S).ravel(order="F"),
        guess.dtheta_rad[:, 1:].ravel(order="F"),
        [np.max(-guess.dr_m[:, -1]) / DR_UNIT_M, p.eps_theta_rad]])

    solver = ca.nlpsol("sin2017_nlp", "ipopt", {"x": x, "f": d, "g": ca.vertcat(*g)},
                       {"ipopt": {**IPOPT_OPTIONS, "max_wall_time": max_wall_time_s},
                        "print_time": False})
    build_s = time.perf_counter() - t0
    t1 = time.perf_counter()
    sol = solver(x0=x0, lbx=lbx, ubx=ubx, lbg=np.array(lbg), ubg=np.array(ubg))
    solve_s = time.perf_counter() - t1
    stats = solver.stats()

    u_opt = np.clip(np.asarray(sol["x"][:nu]).reshape((n, t_steps), order="F"),
                    p.area_min_m2, p.area_max_m2)
    sim = propagate(state0, u_opt, p)
    return NLPResult(p, u_opt, float(np.max(-sim.dr_m[:, -1])),
                     spacing_error_rad(sim.dtheta_rad[:, -1]),
                     relative_rate_rad_s(sim.domega_rad_s[:, -1]),
                     meets_terminal_constraints(sim.dtheta_rad[:, -1], sim.domega_rad_s[:, -1], p),
                     str(stats["return_status"]), int(stats["iter_count"]), solve_s, build_s)


def nlp_scaling(p: Sin2017Params, fleet_sizes=(2, 5, 10, 20, 35, 50, 75, 105),
                time_limit_s: float = 120.0) -> list[dict]:
    """Solve for growing N until one solve fails or exceeds `time_limit_s`; report each."""
    rows = []
    for n in fleet_sizes:
        q = p.with_edges(n_sat=n)
        try:
            res = solve_nlp(q, max_wall_time_s=time_limit_s)
        except Exception as exc:  # the LP warm start can itself be infeasible
            rows.append({"n_sat": n, "status": f"{type(exc).__name__}: {exc}"[:200],
                         "solve_time_s": float("nan"), "drop_km": float("nan"), "feasible": False})
            break
        rows.append({"n_sat": n, "status": res.ipopt_status, "solve_time_s": res.solve_time_s,
                     "build_time_s": res.build_time_s, "iterations": res.iterations,
                     "drop_km": res.drop_m / 1e3, "feasible": res.feasible,
                     "max_spacing_err_deg": float(np.degrees(np.max(np.abs(res.spacing_error_rad)))),
                     "max_rate_rad_s": float(np.max(np.abs(res.relative_rate_rad_s)))})
        if not res.feasible or res.solve_time_s > time_limit_s:
            break
    return rows
