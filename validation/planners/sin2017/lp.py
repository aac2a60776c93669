"""Sin 2017 open-loop LP, solved exactly with HiGHS (scipy.optimize.linprog, method="highs").

Variables: areas u (satellite-major, N*H) and the altitude drop d = max_i(-dr_i(H)), in metres.
Minimising d is the recreation's "minimise t with t >= -r_i(T)", written on the drop rather than
on r(T) ~ 6.8e6 m so that a metre is not lost below the solver's relative tolerance.

Scaling. Coefficients span ~1e-7 (rate rows, rad/s per m^2) to ~1e2 (spacing rows, rad per m^2),
so rows and columns are equilibrated (Ruiz, max-norm) before HiGHS sees them. Every reported
number is unscaled and recomputed from u by `model.predict_terminal`, not read back from the LP,
and `LPPlan.tolerance` gives the solver's primal tolerance back in physical units per family.

eps_omega = 1e-18 rad/s. Equilibration alone leaves that bound at ~1e-11 in scaled units, below
HiGHS's 1e-9 tolerance, so HiGHS would accept rates ~1e-17 rad/s, ten times the bound. Two things
keep it meaningful: the rows are written on deviations (see `model`), where 1e-18 rad/s is ~1e-12
of the row's size and well above rounding; and rows whose bound is narrower than the tolerance
are weighted up until the tolerance, mapped back, is FEASIBILITY_RTOL (1 %) of the bound. The
achieved |D w(T)| is then <= 1.01e-18 rad/s. (Physically the bound means "equal rates": 1e-18
rad/s drifts the spacing by 3e-11 rad per year.)

HiGHS status is always read: infeasible -> `InfeasibleLP` naming the binding family (after a
presolve-free re-solve agrees), any other non-optimal status -> `PlannerError`, and an "optimal"
answer whose unscaled plan breaks a bound by more than 10x the tolerance -> `PlannerError`.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp
from scipy.optimize import linprog

from ...config.errors import InfeasiblePlan
from .model import (  # noqa: F401
    FleetState,
    Sin2017Params,
    TerminalCoefficients,
    bisect_boundary,
    initial_state,
    min_area_reference,
    predict_terminal,
    relative_rate_rad_s,
    separation_matrix,
    spacing_error_rad,
    terminal_coefficients,
)

SPACING = "spacing"  # |D theta(T) - Delta_des|_inf <= eps_theta
RATE = "rate"        # |D w(T)|_inf <= eps_omega
ALTITUDE = "altitude"
FAMILY_TEXT = {
    SPACING: "terminal spacing |D theta(T) - Delta_des|_inf <= eps_theta",
    RATE: "terminal relative rate |D omega(T)|_inf <= eps_omega",
}

HIGHS_OPTIONS = {"primal_feasibility_tolerance": 1e-9, "dual_feasibility_tolerance": 1e-9}

# Soft (elastic) LP penalty, km of altitude per rad of spacing slack. An exact penalty must
# exceed the constraint's multiplier; the costliest case, a one-day horizon, trades ~1e2 km per
# rad, so 1e5 recovers the hard solution whenever it exists.
SPACING_PENALTY_KM_PER_RAD = 1e5

# Terminal bounds are resolved by the solver to this fraction of their width, and a plan counts
# as meeting a bound when it is within (1 + FEASIBILITY_RTOL) of it.
FEASIBILITY_RTOL = 1e-2
# Rounding floors of the deviation state (see model): below these a difference is noise.
THETA_FLOOR_RAD = 1e-12
OMEGA_FLOOR_RAD_S = 1e-21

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
    """Row and column factors R, C so that R A C has row and column max-norms near 1.

    On the matrix's stored entries (each scaled as (|a_ij| dr_i) dc_j, as diag(dr) A diag(dc)
    would): scipy's sparse products and axis maxima cost more than HiGHS's solve here."""
    m, n = a.shape
    r, c = np.ones(m), np.ones(n)
    work = abs(a).tocsr()
    work.sum_duplicates()
    rows = np.repeat(np.arange(m), np.diff(work.indptr))
    cols, data = work.indices, work.data
    # maxima by segments: the rows' entries are contiguous; the columns' once sorted by column
    row_has = np.flatnonzero(np.diff(work.indptr))
    by_col = np.argsort(cols, kind="stable")
    col_sorted = cols[by_col]
    col_starts = np.flatnonzero(np.r_[True, col_sorted[1:] != col_sorted[:-1]]) if cols.size else cols
    for _ in range(iterations):
        row_max, col_max = np.zeros(m), np.zeros(n)
        if data.size:
            row_max[row_has] = np.maximum.reduceat(data, work.indptr[row_has])
            col_max[col_sorted[col_starts]] = np.maximum.reduceat(data[by_col], col_starts)
        dr = 1 / np.sqrt(np.where(row_max > 0, row_max, 1.0))
        dc = 1 / np.sqrt(np.where(col_max > 0, col_max, 1.0))
        r, c = r * dr, c * dc
        data = data * dr[rows] * dc[cols]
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
    slack_units: dict    # slack column name -> physical value of one unit, per row


def _assemble(prob: LPProblem, *, spacing: str, rate: str, objective: str) -> _Assembly:
    """Build the LP. spacing in {hard, soft, minimise, off}, rate in {hard, soft, off},
    objective in {drop, none}."""
    p, n, h = prob.params, prob.n_sat, prob.horizon
    d = separation_matrix(n)
    nu = n * h
    g = {SPACING: d @ _block_rows(prob.coeffs.a_theta), RATE: d @ _block_rows(prob.coeffs.a_w)}
    # Slack unit = the row's largest area coefficient, so a slack looks like an area to the
    # scaler; a unit slack in physical terms would leave the row's real content at ~1e-8.
    unit = {fam: np.maximum(abs(g[fam]).max(axis=1).toarray().ravel(), 1e-300) for fam in g}
    extra = []  # (name, width, lo, hi, cost per column)
    if objective == "drop":
        extra.append(("d", 1, -np.inf, np.inf, 1e-3))  # per km
    if spacing == "minimise":
        extra.append(("e", 1, 0.0, np.inf, 1.0))
    if spacing == "soft":
        extra.append(("s_theta", n, 0.0, np.inf, SPACING_PENALTY_KM_PER_RAD * unit[SPACING]))
    if rate == "soft":
        # a rate error drifts the spacing by s * H dt over the rest of the horizon: same price
        extra.append(("s_omega", n, 0.0, np.inf,
                      SPACING_PENALTY_KM_PER_RAD * h * p.dt_s * unit[RATE]))
    cols, start = {"u": slice(0, nu)}, nu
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
    ones = sp.csr_matrix(np.ones((n, 1)))

    def add(name, mat, vec, eps=np.inf):
        nonlocal at
        blocks.append(mat)
        rhs.append(vec)
        widths.append(np.full(mat.shape[0], eps))
        rows[name] = slice(at, at + mat.shape[0])
        at += mat.shape[0]

    if objective == "drop":
        add(ALTITUDE, widen(-_block_rows(prob.coeffs.a_r), d=-ones),
            prob.state.dr_m + prob.coeffs.bias_r)
    for fam, mode, off, eps, slack in (
            (SPACING, spacing, prob.spacing_offset_rad, p.eps_theta_rad, "s_theta"),
            (RATE, rate, prob.rate_offset_rad_s, p.eps_omega_rad_s, "s_omega")):
        if mode == "off":
            continue
        if mode == "minimise":
            add(fam, sp.vstack([widen(g[fam], e=-ones), widen(-g[fam], e=-ones)]),
                np.concatenate([-off, off]))
            continue
        slack_cols = {slack: -sp.diags(unit[fam])} if mode == "soft" else {}
        add(fam, sp.vstack([widen(g[fam], **slack_cols), widen(-g[fam], **slack_cols)]),
            np.concatenate([eps - off, eps + off]), eps)

    c = np.zeros(ncol)
    lo, hi = np.full(ncol, p.area_min_m2), np.full(ncol, p.area_max_m2)
    for name, width, lo_x, hi_x, cost in extra:
        c[cols[name]], lo[cols[name]], hi[cols[name]] = cost, lo_x, hi_x
    units = {"s_theta": unit[SPACING], "s_omega": unit[RATE]}
    return _Assembly(c, sp.vstack(blocks, format="csr"), np.concatenate(rhs), lo, hi, cols, rows,
                     np.concatenate(widths), units)


def _run_highs(asm: _Assembly, method: str = "highs"):
    """Scale, solve, unscale. Returns (x, result, row_tol_physical, seconds)."""
    r, cfac = _ruiz(asm.a)
    # A bound narrower than the solver's tolerance (eps_omega) would be invisible to it: weight
    # such rows up until the tolerance, mapped back to physical units, is FEASIBILITY_RTOL of it.
    tol = HIGHS_OPTIONS["primal_feasibility_tolerance"]
    with np.errstate(divide="ignore"):
        boost = np.clip(tol / (r * FEASIBILITY_RTOL * asm.row_eps), 1.0, MAX_ROW_BOOST)
    r = r * boost
    a_s = (sp.diags(r) @ asm.a @ sp.diags(cfac)).tocsr()
    bounds = np.column_stack([asm.lo / cfac, asm.hi / cfac])
    bounds = [(None if not np.isfinite(lo) else lo, None if not np.isfinite(hi) else hi)
              for lo, hi in bounds]
    t0 = time.perf_counter()
    res = linprog(asm.c * cfac, A_ub=a_s, b_ub=asm.b * r, bounds=bounds, method=method,
                  options=HIGHS_OPTIONS)
    if res.status == 2:
        # HiGHS presolve has called razor-thin but feasible last-day MPC problems infeasible
        # (the rate rows are ~1e-18 wide); an infeasibility counts only if the plain solve agrees.
        res = linprog(asm.c * cfac, A_ub=a_s, b_ub=asm.b * r, bounds=bounds, method=method,
                      options={**HIGHS_OPTIONS, "presolve": False})
    seconds = time.perf_counter() - t0
    x = None if res.x is None else res.x * cfac
    return x, res, tol / r, seconds


def _plan_from(prob: LPProblem, asm: _Assembly, x, res, row_tol, seconds) -> LPPlan:
    p, n, h = prob.params, prob.n_sat, prob.horizon
    # A bound met to tolerance may sit 1e-12 m^2 outside; the plan we hand out must not.
    u = np.clip(x[asm.cols["u"]].reshape(n, h), p.area_min_m2, p.area_max_m2)
    dr, dw, dth = predict_terminal(prob.state, u, prob.coeffs, p)
    zeros = np.zeros(n)

    def slack(name):
        if name not in asm.cols:
            return zeros
        return np.maximum(x[asm.cols[name]], 0) * asm.slack_units[name]

    s_th, s_w = slack("s_theta"), slack("s_omega")
    tol = {fam: float(np.max(row_tol[sl])) for fam, sl in asm.rows.items()}
    err, rate = spacing_error_rad(dth), relative_rate_rad_s(dw)
    violation = {SPACING: float(max(np.max(np.abs(err) - p.eps_theta_rad - s_th), 0.0)),
                 RATE: float(max(np.max(np.abs(rate) - p.eps_omega_rad_s - s_w), 0.0))}
    return LPPlan(u, float(np.max(-dr)), err, rate, s_th, s_w, int(res.status), str(res.message),
                  seconds, asm.a.shape, tol, violation)


def meets_terminal_constraints(dtheta_rad: np.ndarray, domega_rad_s: np.ndarray,
                               p: Sin2017Params) -> bool:
    """Whether a final state meets the hard spacing and rate bounds (to FEASIBILITY_RTOL)."""
    slack = 1 + FEASIBILITY_RTOL
    spacing = np.abs(spacing_error_rad(dtheta_rad))
    rate = np.abs(relative_rate_rad_s(domega_rad_s))
    return bool(np.all(spacing <= p.eps_theta_rad * slack + THETA_FLOOR_RAD)
                and np.all(rate <= p.eps_omega_rad_s * slack + OMEGA_FLOOR_RAD_S))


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


def try_solve_lp(prob: LPProblem, method: str = "highs") -> LPPlan | None:
    """Hard LP, or None when HiGHS proves it infeasible (no diagnosis: cheap, for MPC loops).

    method: "highs" (HiGHS picks; dual simplex here), "highs-ds" or "highs-ipm". The LP's optimal
    set is not a single point, so the method decides which optimal u is returned.
    """
    asm = _assemble(prob, spacing="hard", rate="hard", objective="drop")
    x, res, row_tol, seconds = _run_highs(asm, method)
    _check_status(res, "LP")
    if res.status == 2:
        return None
    plan = _plan_from(prob, asm, x, res, row_tol, seconds)
    _assert_within_tolerance(plan)
    return plan


def solve_lp(prob: LPProblem, method: str = "highs") -> LPPlan:
    """Hard LP. Raises InfeasibleLP (with the binding family) or PlannerError; never a bare point."""
    plan = try_solve_lp(prob, method)
    if plan is None:
        raise diagnose_infeasibility(prob)
    return plan


def solve_soft_lp(prob: LPProblem, method: str = "highs") -> LPPlan:
    """Elastic LP: terminal spacing and rate rows get penalised slacks, so it is always feasible."""
    asm = _assemble(prob, spacing="soft", rate="soft", objective="drop")
    x, res, row_tol, seconds = _run_highs(asm, method)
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
    """Whether the open-loop LP for these parameters has a solution (no diagnosis)."""
    return try_solve_lp(build_problem(initial_state(p), p)) is not None


def smallest_feasible_eps_theta_deg(p: Sin2017Params, hi_deg: float = 10.0,
                                    tol_deg: float = 1e-4) -> float:
    """Smallest eps_theta (deg) for which the open-loop LP is feasible, by bisection."""
    return bisect_boundary(lambda e: is_feasible(p.with_edges(eps_theta_deg=e)),
                           hi_deg, 0.0, tol=tol_deg)


def shortest_feasible_duration_days(p: Sin2017Params, lo_days: int = 1,
                                    hi_days: int | None = None) -> int:
    """Shortest whole-day horizon in [lo_days, hi_days] with a feasible open-loop LP (bisection)."""
    hi = hi_days if hi_days is not None else round(p.n_steps * p.dt_s / 86400)
    feasible = lambda t: is_feasible(p.with_edges(duration_days=int(t)))  # noqa: E731
    if feasible(lo_days):
        return lo_days
    return int(bisect_boundary(feasible, hi, lo_days, integer=True))


def largest_feasible_fleet(p: Sin2017Params, lo: int = 2, hi: int = 1000) -> int:
    """Largest N in [lo, hi] with a feasible open-loop LP over p's horizon (bisection)."""
    feasible = lambda n: is_feasible(p.with_edges(n_sat=int(n)))  # noqa: E731
    if feasible(hi):
        return hi
    return int(bisect_boundary(feasible, lo, hi, integer=True))
