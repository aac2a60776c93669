"""Sin 2017 open-loop LP, solved exactly with HiGHS (scipy.optimize.linprog, method="highs").

Variables: areas u (satellite-major, N*H) and the altitude drop d = max_i(-dr_i(H)), in metres.
Minimising d is the recreation's "minimise t with t >= -r_i(T)", written on the drop rather than
on r(T) ~ 6.8e6 m so that 1 m is not lost below the solver's relative tolerance.

Scaling. Coefficients span ~1e-7 (rate rows, rad/s per m^2) to ~1e2 (spacing rows, rad per m^2),
so rows and columns are equilibrated (Ruiz, geometric) before HiGHS sees them, and every reported
number is unscaled and recomputed from u by `model.predict_terminal`, not read back from the LP.
The solver's primal tolerance applies to scaled rows; `LPPlan.tolerance` gives it back in physical
units per constraint family, and `check_plan` compares violations with that.

eps_omega = 1e-18 rad/s. The rate rows are built on deviations (see `model`), where 1e-18 rad/s is
~1e-12 of the row's coefficients, i.e. representable. After row scaling the bound is ~1e-11,
below HiGHS's feasibility tolerance, so HiGHS enforces |D w(T)| <= eps_omega + tol_rate with
tol_rate ~1e-16..1e-17 rad/s (reported per solve): the constraint is effectively "equal rates".
A residual rate of 1e-16 rad/s drifts the spacing by 3e-9 rad per year, 1e-6 of eps_theta.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Callable

import numpy as np
import scipy.sparse as sp
from scipy.optimize import linprog

from ...errors import InfeasiblePlan
from .model import (FleetState, Sin2017Params, TerminalCoefficients, desired_separation_rad,
                    initial_state, min_area_reference, predict_terminal, relative_rate_rad_s,
                    separation_matrix, spacing_error_rad, terminal_coefficients)

SPACING = "spacing"  # |D theta(T) - Delta_des|_inf <= eps_theta
RATE = "rate"        # |D w(T)|_inf <= eps_omega
ALTITUDE = "altitude"
BOUNDS = "area bounds"
FAMILY_TEXT = {
    SPACING: "terminal spacing |D theta(T) - Delta_des|_inf <= eps_theta",
    RATE: "terminal relative rate |D omega(T)|_inf <= eps_omega",
}

HIGHS_OPTIONS = {"primal_feasibility_tolerance": 1e-9, "dual_feasibility_tolerance": 1e-9}

# Soft (elastic) LP penalty, km of altitude per rad of spacing slack. An exact penalty must
# exceed the constraint's multiplier; the costliest case, a one-day horizon, trades ~1e2 km per
# rad, so 1e5 recovers the hard solution whenever it exists.
SPACING_PENALTY_KM_PER_RAD = 1e5


# Cap on the tolerance-driven row weighting (a zero-width bound would ask for infinity).
MAX_ROW_BOOST = 1e6


class PlannerError(RuntimeError):
    """The solver failed for a reason other than a proven infeasibility."""


class InfeasibleLP(InfeasiblePlan):
    """HiGHS proved the LP infeasible; `family` names the constraint family that binds."""

    def __init__(self, family: str, problem_text: str, fix: str,
                 min_eps_theta_rad: float | None = None):
        self.family = family
        self.min_eps_theta_rad = min_eps_theta_rad
        super().__init__(family, problem_text, fix)


@dataclass(frozen=True)
class LPProblem:
    """Terminal constraints in physical units for one planning horizon from `state`."""

    params: Sin2017Params
    state: FleetState
    coeffs: TerminalCoefficients
    spacing_offset_rad: np.ndarray   # D theta(H) - Delta_des at u = 0
    rate_offset_rad_s: np.ndarray    # D w(H) at u = 0

    @property
    def n_sat(self) -> int:
        return self.state.n_sat

    @property
    def horizon(self) -> int:
        return self.coeffs.horizon


def build_problem(state: FleetState, p: Sin2017Params, horizon: int | None = None) -> LPProblem:
    """LP data with S^R, S^W frozen on a fresh minimum-area reference from `state`."""
    h = p.n_steps if horizon is None else horizon
    ref = min_area_reference(state, h, p)
    coeffs = terminal_coefficients(ref.s_r, ref.s_w, p)
    zero_dr, zero_dw, zero_dth = predict_terminal(state, np.zeros((state.n_sat, h)), coeffs, p)
    return LPProblem(p, state, coeffs, spacing_error_rad(zero_dth), relative_rate_rad_s(zero_dw))


@dataclass(frozen=True)
class LPPlan:
    """A solved plan; predictions are recomputed from u with the frozen-sensitivity model."""

    u_m2: np.ndarray
    predicted_drop_m: float
    spacing_error_rad: np.ndarray
    relative_rate_rad_s: np.ndarray
    slack_spacing_rad: np.ndarray
    slack_rate_rad_s: np.ndarray
    status: int
    message: str
    solve_time_s: float
    shape: tuple[int, int]
    tolerance: dict = field(default_factory=dict)   # family -> physical tolerance
    violation: dict = field(default_factory=dict)   # family -> physical excess over the bound

    @property
    def relaxed(self) -> bool:
        return bool(np.any(self.slack_spacing_rad > 0) or np.any(self.slack_rate_rad_s > 0))


def _block_rows(a: np.ndarray) -> sp.csr_matrix:
    """N x (N*H) matrix whose row i holds a[i, :] in satellite i's columns."""
    n, h = a.shape
    return sp.csr_matrix((a.ravel(), (np.repeat(np.arange(n), h), np.arange(n * h))),
                         shape=(n, n * h))


def _ruiz(a: sp.csr_matrix, iterations: int = 12) -> tuple[np.ndarray, np.ndarray]:
    """Row and column factors R, C so that R A C has row and column max-norms near 1."""
    m, n = a.shape
    r, c = np.ones(m), np.ones(n)
    work = abs(a).tocsr()
    for _ in range(iterations):
        row_max = work.max(axis=1).toarray().ravel()
        col_max = work.max(axis=0).toarray().ravel()
        dr = 1 / np.sqrt(np.where(row_max > 0, row_max, 1.0))
        dc = 1 / np.sqrt(np.where(col_max > 0, col_max, 1.0))
        r, c = r * dr, c * dc
        work = sp.diags(dr) @ work @ sp.diags(dc)
    return r, c


@dataclass
class _Assembly:
    """A_ub x <= b_ub in physical units, with the column and row-block layout kept for reading."""

    c: np.ndarray
    a: sp.csr_matrix
    b: np.ndarray
    lo: np.ndarray
    hi: np.ndarray
    cols: dict
    rows: dict
    row_eps: np.ndarray  # half-width the row's bound must be resolved to (inf: no constraint)


def _assemble(prob: LPProblem, *, spacing: str, rate: str, objective: str) -> _Assembly:
    """Build the LP. spacing in {hard, soft, minimise, off}, rate in {hard, soft, off},
    objective in {drop, none}."""
    p, n, h = prob.params, prob.n_sat, prob.horizon
    d = separation_matrix(n)
    nu = n * h
    cols = {"u": slice(0, nu)}
    extra = []  # (name, width, lo, hi, cost)
    if objective == "drop":
        extra.append(("d", 1, -np.inf, np.inf, 1e-3))  # per km
    if spacing == "minimise":
        extra.append(("e", 1, 0.0, np.inf, 1.0))
    if spacing == "soft":
        extra.append(("s_theta", n, 0.0, np.inf, SPACING_PENALTY_KM_PER_RAD))
    if rate == "soft":
        # a rate error drifts the spacing by s * H dt over the rest of the horizon: same price
        extra.append(("s_omega", n, 0.0, np.inf, SPACING_PENALTY_KM_PER_RAD * h * p.dt_s))
    start = nu
    for name, width, *_ in extra:
        cols[name] = slice(start, start + width)
        start += width
    ncol = start

    def widen(block: sp.spmatrix, **other) -> sp.csr_matrix:
        """Place a u-block and extra columns (name -> matrix) side by side."""
        parts = [sp.csr_matrix(block)]
        for name, width, *_ in extra:
            parts.append(sp.csr_matrix(other.get(name, sp.csr_matrix((block.shape[0], width)))))
        return sp.hstack(parts, format="csr")

    blocks, rhs, widths, rows, at = [], [], [], {}, 0
    eye = sp.identity(n, format="csr")
    ones = sp.csr_matrix(np.ones((n, 1)))

    def add(name, mat, vec, eps=np.inf):
        nonlocal at
        blocks.append(mat)
        rhs.append(vec)
        widths.append(np.full(mat.shape[0], eps))
        rows[name] = slice(at, at + mat.shape[0])
        at += mat.shape[0]

    if objective == "drop":
        add(ALTITUDE, widen(-_block_rows(prob.coeffs.a_r), d=-ones), prob.state.dr_m)
    for fam, mode, g, off, eps, slack in (
            (SPACING, spacing, d @ _block_rows(prob.coeffs.a_theta), prob.spacing_offset_rad,
             p.eps_theta_rad, "s_theta"),
            (RATE, rate, d @ _block_rows(prob.coeffs.a_w), prob.rate_offset_rad_s,
             p.eps_omega_rad_s, "s_omega")):
        if mode == "off":
            continue
        if mode == "minimise":
            e = -ones
            add(fam, sp.vstack([widen(g, e=e), widen(-g, e=e)]), np.concatenate([-off, off]))
            continue
        slack_cols = {slack: -eye} if mode == "soft" else {}
        add(fam, sp.vstack([widen(g, **slack_cols), widen(-g, **slack_cols)]),
            np.concatenate([eps - off, eps + off]), eps)

    c = np.zeros(ncol)
    lo, hi = np.full(ncol, p.area_min_m2), np.full(ncol, p.area_max_m2)
    for name, width, lo_x, hi_x, cost in extra:
        c[cols[name]], lo[cols[name]], hi[cols[name]] = cost, lo_x, hi_x
    return _Assembly(c, sp.vstack(blocks, format="csr"), np.concatenate(rhs), lo, hi, cols, rows,
                     np.concatenate(widths))


def _run_highs(asm: _Assembly):
    """Scale, solve, unscale. Returns (x, result, row_tol_physical, seconds)."""
    r, cfac = _ruiz(asm.a)
    # A bound narrower than the solver's tolerance (eps_omega) would be invisible to it: weight
    # such rows up until the tolerance, mapped back to physical units, is a tenth of the bound.
    tol = HIGHS_OPTIONS["primal_feasibility_tolerance"]
    with np.errstate(divide="ignore"):
        boost = np.clip(10 * tol / (r * asm.row_eps), 1.0, MAX_ROW_BOOST)
    r = r * boost
    a_s = (sp.diags(r) @ asm.a @ sp.diags(cfac)).tocsr()
    bounds = np.column_stack([asm.lo / cfac, asm.hi / cfac])
    bounds = [(None if not np.isfinite(lo) else lo, None if not np.isfinite(hi) else hi)
              for lo, hi in bounds]
    t0 = time.perf_counter()
    res = linprog(asm.c * cfac, A_ub=a_s, b_ub=asm.b * r, bounds=bounds, method="highs",
                  options=HIGHS_OPTIONS)
    seconds = time.perf_counter() - t0
    x = None if res.x is None else res.x * cfac
    return x, res, tol / r, seconds


def _plan_from(prob: LPProblem, asm: _Assembly, x, res, row_tol, seconds) -> LPPlan:
    p, n, h = prob.params, prob.n_sat, prob.horizon
    # A bound met to tolerance may sit 1e-12 m^2 outside; the plan we hand out must not.
    u = np.clip(x[asm.cols["u"]].reshape(n, h), p.area_min_m2, p.area_max_m2)
    dr, dw, dth = predict_terminal(prob.state, u, prob.coeffs, p)
    zeros = np.zeros(n)
    s_th = np.maximum(x[asm.cols["s_theta"]], 0) if "s_theta" in asm.cols else zeros
    s_w = np.maximum(x[asm.cols["s_omega"]], 0) if "s_omega" in asm.cols else zeros
    tol = {fam: float(np.max(row_tol[sl])) for fam, sl in asm.rows.items()}
    err, rate = spacing_error_rad(dth), relative_rate_rad_s(dw)
    violation = {SPACING: float(max(np.max(np.abs(err) - p.eps_theta_rad - s_th), 0.0)),
                 RATE: float(max(np.max(np.abs(rate) - p.eps_omega_rad_s - s_w), 0.0))}
    return LPPlan(u, float(np.max(-dr)), err, rate, s_th, s_w, int(res.status), str(res.message),
                  seconds, asm.a.shape, tol, violation)


def _check_status(res, what: str):
    if res.status not in (0, 2):
        raise PlannerError(f"HiGHS did not finish the {what} (status {res.status}): {res.message}")


def is_lp_feasible(prob: LPProblem, *, spacing: str = "hard", rate: str = "hard") -> bool:
    """Feasibility alone (zero objective) of the chosen constraint families with area bounds."""
    _, res, _, _ = _run_highs(_assemble(prob, spacing=spacing, rate=rate, objective="none"))
    _check_status(res, "feasibility LP")
    return res.status == 0


def min_spacing_error_rad(prob: LPProblem) -> float:
    """Smallest achievable max|D theta(H) - Delta_des| with the rate constraint kept hard."""
    asm = _assemble(prob, spacing="minimise", rate="hard", objective="none")
    x, res, _, _ = _run_highs(asm)
    _check_status(res, "minimum-spacing-error LP")
    if res.status == 2:
        return math.inf
    return float(x[asm.cols["e"]][0])


def diagnose_infeasibility(prob: LPProblem) -> InfeasibleLP:
    """Name the binding family by feasibility of each family alone with the area bounds."""
    p = prob.params
    days = prob.horizon * p.dt_s / 86400.0
    spacing_ok = is_lp_feasible(prob, spacing="hard", rate="off")
    rate_ok = is_lp_feasible(prob, spacing="off", rate="hard")
    if not rate_ok:
        fam = RATE
        text = (f"LP infeasible: {FAMILY_TEXT[RATE]} cannot be met within "
                f"{p.area_min_m2} <= u <= {p.area_max_m2} m^2 over {days:g} days"
                + ("" if spacing_ok else f" (nor can {FAMILY_TEXT[SPACING]})"))
        return InfeasibleLP(fam, text, "lengthen the horizon or relax eps_omega")
    e_min = min_spacing_error_rad(prob)
    scope = "even on its own" if not spacing_ok else "together with the rate constraint"
    text = (f"LP infeasible: {FAMILY_TEXT[SPACING]} cannot be met {scope} over {days:g} days "
            f"for N={prob.n_sat}; the smallest achievable eps_theta is {math.degrees(e_min):.6g} deg "
            f"(asked {math.degrees(p.eps_theta_rad):.6g} deg)")
    return InfeasibleLP(SPACING, text, "raise eps_theta, lengthen the horizon or reduce N", e_min)


def solve_lp(prob: LPProblem) -> LPPlan:
    """Hard LP. Raises InfeasibleLP (with the binding family) or PlannerError; never a bare point."""
    asm = _assemble(prob, spacing="hard", rate="hard", objective="drop")
    x, res, row_tol, seconds = _run_highs(asm)
    _check_status(res, "LP")
    if res.status == 2:
        raise diagnose_infeasibility(prob)
    plan = _plan_from(prob, asm, x, res, row_tol, seconds)
    _assert_within_tolerance(plan)
    return plan


def solve_soft_lp(prob: LPProblem) -> LPPlan:
    """Elastic LP: terminal spacing and rate rows get penalised slacks, so it is always feasible."""
    asm = _assemble(prob, spacing="soft", rate="soft", objective="drop")
    x, res, row_tol, seconds = _run_highs(asm)
    _check_status(res, "soft LP")
    if res.status != 0:
        raise PlannerError(f"soft LP reported infeasible, which the slacks rule out: {res.message}")
    plan = _plan_from(prob, asm, x, res, row_tol, seconds)
    _assert_within_tolerance(plan)
    return plan


def _assert_within_tolerance(plan: LPPlan, factor: float = 10.0):
    """HiGHS said optimal: make sure the unscaled plan agrees before anyone uses it."""
    for fam, excess in plan.violation.items():
        if excess > factor * plan.tolerance[fam]:
            raise PlannerError(f"HiGHS reported optimal but {FAMILY_TEXT[fam]} is exceeded by "
                               f"{excess:.3g} (> {factor} x tolerance {plan.tolerance[fam]:.3g})")


def plan_open_loop(p: Sin2017Params) -> LPPlan:
    """The paper's open-loop plan from the common initial orbit."""
    return solve_lp(build_problem(initial_state(p), p))


def is_feasible(p: Sin2017Params) -> bool:
    """Whether the open-loop LP for these parameters has a solution."""
    try:
        plan_open_loop(p)
    except InfeasibleLP:
        return False
    return True


def bisect_boundary(feasible: Callable[[float], bool], good: float, bad: float, *,
                    integer: bool = False, tol: float = 0.0) -> float:
    """The feasible end of the boundary between `good` (feasible) and `bad` (infeasible).

    Assumes feasibility is monotone between the two; both ends are checked.
    """
    if not feasible(good):
        raise ValueError(f"the 'feasible' end {good} is infeasible")
    if feasible(bad):
        raise ValueError(f"the 'infeasible' end {bad} is feasible")
    while abs(good - bad) > (1 if integer else tol):
        mid = (good + bad) // 2 if integer else 0.5 * (good + bad)
        if feasible(mid):
            good = mid
        else:
            bad = mid
    return good


def smallest_feasible_eps_theta_deg(p: Sin2017Params, hi_deg: float = 10.0,
                                    tol_deg: float = 1e-4) -> float:
    """Smallest eps_theta (deg) for which the open-loop LP is feasible, by bisection."""
    return bisect_boundary(lambda e: is_feasible(p.with_edges(eps_theta_deg=e)),
                           hi_deg, 0.0, tol=tol_deg)


def shortest_feasible_duration_days(p: Sin2017Params, lo_days: int = 1,
                                    hi_days: int | None = None) -> int:
    """Shortest whole-day horizon with a feasible open-loop LP, by bisection."""
    hi = hi_days or round(p.n_steps * p.dt_s / 86400)
    return int(bisect_boundary(lambda t: is_feasible(p.with_edges(duration_days=t)),
                               hi, lo_days - 1 if lo_days > 1 else 0, integer=True)) \
        if hi else hi


def largest_feasible_fleet(p: Sin2017Params, lo: int = 2, hi: int = 1000) -> int:
    """Largest N with a feasible open-loop LP over p's horizon, by bisection."""
    return int(bisect_boundary(lambda n: is_feasible(p.with_edges(n_sat=int(n))), lo, hi,
                               integer=True))
