"""Discrete drag model of Sin, Arcak & Packard 2017 (as recreated by Andenmatten et al. 2018).

One explicit step per day with the area u as the input:

    r(k+1)     = r(k) + dt S^R(r, w) u(k)
    w(k+1)     = w(k) + dt S^W(r, w) u(k)
    theta(k+1) = theta(k) + dt w(k) + 1/2 dt^2 S^W(r, w) u(k)

The 2018 report prints ``1/2 dt`` in the theta update; that is dimensionally wrong (rad/s, not
rad) and the recreation's code uses ``dt^2``, so we use the kinematically exact 1/2 dt^2 (a rate
that changes linearly over the step).

Precision: the fleet starts from one orbit and every constraint is on *differences* between
satellites (w ~ 1.1e-3 rad/s has a spacing of ~2e-19 rad/s between doubles, while the rate
tolerance is 1e-18 rad/s). The state is therefore kept as deviations (dr, dw, dtheta) from a common
base circular orbit; deviations are O(1e-6) rad/s so they resolve 1e-18 rad/s with ~4 digits to
spare, and the common part ``w_base * t`` never enters a difference.

All functions are pure; `drag_sensitivities` and `step_deviations` use arithmetic only so the NLP
can call them with CasADi symbols.

Planning-model options (`Sin2017Params`, default off; equations in `planners.corrections`), all
in `drag_sensitivities` and the base rate, so the LP, MPC and NLP share them:
`corotating_atmosphere` replaces the first-order v_rel^2 = r^2 (w - w_E cos i)^2 by the
orbit-averaged v^2 F (which adds the latitude variation of |w_E x r|^2: +1.1e-3 at 475 km polar,
where the first-order term vanishes); `j2_drift` makes w the J2 secular rate of the mean argument
of latitude, n g(r), so S^W = (dw/dr) S^R gains G(r) (-3.3e-3 there); drag then uses the
two-body speed sqrt(mu / r) rather than r w. `density_constant_kg_m3` replaces the
Harris-Priester table by one density (`planner.density_kg_m3`), the atmosphere of a
constant-density replay.

Per-satellite drag (`drag_low`, `drag_authority`; None: the paper's identical satellites): the
closed loop's estimate of each satellite's drag relative to the spacecraft (its C_D, and how much
of the area above the minimum it really presents), as Li & Mason's optimal control takes it:
satellite i flying area u decays as the model's spacecraft flying the effective area
drag_low_i (A_min + drag_authority_i (u - A_min)) (`effective_area_m2`). The map is affine in u,
so the LP stays an LP: its terminal coefficients carry the gain drag_low_i drag_authority_i and a
constant per satellite (`TerminalCoefficients.bias_*`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Callable

import numpy as np
import scipy.sparse as sp

from ...config.constants import EARTH_MU_M3_S2
from ..corrections import corotation_drag_factor, j2_arglat_rate_factor, j2_drift_gradient_factor
from .density import density_kg_m3, scale_height_m, table


@dataclass(frozen=True)
class Sin2017Params:
    """The recreation's constants (SI). Degrees and days appear only in `with_edges`."""

    n_sat: int = 105
    n_steps: int = 71  # horizon T, in steps of dt_s
    dt_s: float = 86400.0
    altitude0_m: float = 475e3
    inclination_rad: float = math.pi / 2
    eps_theta_rad: float = math.radians(0.1)
    eps_omega_rad_s: float = 1e-18
    cd: float = 2.2
    mass_kg: float = 4.9
    area_min_m2: float = 0.0371
    area_max_m2: float = 0.225
    mu_m3_s2: float = EARTH_MU_M3_S2
    r_earth_m: float = 6371e3
    omega_earth_rad_s: float = 7.2921150e-5
    corotating_atmosphere: bool = False
    j2_drift: bool = False
    density_constant_kg_m3: float | None = None  # None: the simplified Harris-Priester table
    # multiplies the model's density: the closed loop's estimate of the true air (1: the paper's)
    density_scale: float = 1.0
    # per satellite (module docstring): low-drag factor and high-drag authority; None: 1
    drag_low: tuple[float, ...] | None = None
    drag_authority: tuple[float, ...] | None = None

    def __post_init__(self):
        if self.n_sat < 2:
            raise ValueError(f"n_sat={self.n_sat}: a fleet needs at least 2 satellites")
        if self.n_steps < 1:
            raise ValueError(f"n_steps={self.n_steps}: the horizon needs at least one step")
        if not 0 < self.area_min_m2 < self.area_max_m2:
            raise ValueError("need 0 < area_min_m2 < area_max_m2")
        if self.eps_theta_rad < 0 or self.eps_omega_rad_s < 0:
            raise ValueError("tolerances must be >= 0")
        if not self.density_scale > 0:
            raise ValueError("density_scale must be > 0")
        if (self.drag_low is None) != (self.drag_authority is None):
            raise ValueError("drag_low and drag_authority are given together or not at all")
        for name in ("drag_low", "drag_authority"):
            value = getattr(self, name)
            if value is not None:
                if len(value) != self.n_sat or not all(v > 0 for v in value):
                    raise ValueError(f"{name} is one positive factor per satellite ({self.n_sat})")
                object.__setattr__(self, name, tuple(float(v) for v in value))

    @property
    def per_satellite(self) -> bool:
        return self.drag_low is not None

    def with_edges(self, *, n_sat: int | None = None, duration_days: float | None = None,
                   eps_theta_deg: float | None = None, **si_fields) -> "Sin2017Params":
        """A copy with edge-unit overrides (days, degrees) converted to SI."""
        changes = dict(si_fields)
        if n_sat is not None:
            changes["n_sat"] = int(n_sat)
        if duration_days is not None:
            steps = duration_days * 86400.0 / self.dt_s
            if abs(steps - round(steps)) > 1e-9:
                raise ValueError(f"duration_days={duration_days} is not a whole number of steps")
            changes["n_steps"] = int(round(steps))
        if eps_theta_deg is not None:
            changes["eps_theta_rad"] = math.radians(eps_theta_deg)
        return replace(self, **changes)

    @property
    def r0_m(self) -> float:
        return self.r_earth_m + self.altitude0_m

    @property
    def omega0_rad_s(self) -> float:
        n = math.sqrt(self.mu_m3_s2 / self.r0_m**3)
        return n * j2_arglat_rate_factor(self.r0_m, self.inclination_rad) if self.j2_drift else n

    def density_kg_m3(self, altitude_m):
        """The model's density at altitude(s) above its sphere: the table, or the constant."""
        if self.density_constant_kg_m3 is None:
            rho = density_kg_m3(altitude_m)
        else:
            rho = np.full(np.shape(altitude_m), self.density_constant_kg_m3)
        return rho if self.density_scale == 1.0 else rho * self.density_scale


def drag_gain_bias(p: Sin2017Params) -> tuple[np.ndarray, np.ndarray]:
    """Per satellite (gain, bias m^2) with effective area = gain u + bias (module docstring)."""
    low, authority = np.asarray(p.drag_low, float), np.asarray(p.drag_authority, float)
    return low * authority, low * (1.0 - authority) * p.area_min_m2


def effective_area_m2(u_m2, p: Sin2017Params):
    """The area each satellite's drag amounts to on the model's spacecraft: u itself unless
    `p.per_satellite`; u is (N,) or (N, H), numpy (the NLP plans identical satellites only)."""
    if not p.per_satellite:
        return u_m2
    gain, bias = drag_gain_bias(p)
    u = np.asarray(u_m2, float)
    shape = (-1,) + (1,) * (u.ndim - 1)
    return gain.reshape(shape) * u + bias.reshape(shape)


def drag_sensitivities(r_m, omega_rad_s, rho_kg_m3, p: Sin2017Params):
    """(S^R, S^W): rates of r [m/s] and w [rad/s^2] per m^2 of area (Sin 2017, from Vallado).

    Works on floats, numpy arrays and CasADi expressions alike. Options: module docstring.
    """
    if not (p.corotating_atmosphere or p.j2_drift):
        v_rel = r_m * (omega_rad_s - p.omega_earth_rad_s * math.cos(p.inclination_rad))
        v_rel2 = v_rel**2
    else:
        # w carries g(r) with j2_drift; the drag's speed is the two-body one
        v = (p.mu_m3_s2 / r_m) ** 0.5
        if p.corotating_atmosphere:
            v_rel2 = v**2 * corotation_drag_factor(v, r_m, p.inclination_rad, p.omega_earth_rad_s)
        else:
            v_rel2 = (v - r_m * p.omega_earth_rad_s * math.cos(p.inclination_rad)) ** 2
    k = (p.cd / p.mass_kg) * rho_kg_m3 * v_rel2
    s_r = -k * (r_m**3 / p.mu_m3_s2) ** 0.5
    s_w = 1.5 * k / r_m
    if p.j2_drift:
        s_w = s_w * j2_drift_gradient_factor(r_m, p.inclination_rad)
    return s_r, s_w


def step_deviations(dr, domega, dtheta, u, r_base_m, omega_base_rad_s,
                    rho_of_altitude: Callable, p: Sin2017Params):
    """One day of the discrete nonlinear model, on deviations from the base orbit.

    Returns (dr, dw, dtheta, S^R, S^W) with S evaluated at the start of the step; u is the
    commanded area, which drags as `effective_area_m2`.
    """
    u = effective_area_m2(u, p)
    r = r_base_m + dr
    s_r, s_w = drag_sensitivities(r, omega_base_rad_s + domega, rho_of_altitude(r - p.r_earth_m), p)
    return (dr + p.dt_s * s_r * u,
            domega + p.dt_s * s_w * u,
            dtheta + p.dt_s * domega + 0.5 * p.dt_s**2 * s_w * u,
            s_r, s_w)


@dataclass(frozen=True)
class FleetState:
    """Fleet state as deviations from a common circular base orbit (see module docstring)."""

    r_base_m: float
    omega_base_rad_s: float
    dr_m: np.ndarray
    domega_rad_s: np.ndarray
    dtheta_rad: np.ndarray
    elapsed_s: float = 0.0

    @property
    def n_sat(self) -> int:
        return len(self.dr_m)

    @property
    def r_m(self) -> np.ndarray:
        return self.r_base_m + self.dr_m

    @property
    def omega_rad_s(self) -> np.ndarray:
        return self.omega_base_rad_s + self.domega_rad_s

    @property
    def theta_rad(self) -> np.ndarray:
        """Absolute along-track angle (loses ~1e-12 rad to the large common part)."""
        return self.omega_base_rad_s * self.elapsed_s + self.dtheta_rad

    @classmethod
    def from_absolute(cls, r_m, omega_rad_s, theta_rad, elapsed_s: float = 0.0) -> "FleetState":
        """From absolute radii, rates and angles, e.g. mean elements of an Orekit replay.

        Pass theta unwrapped (continuous in time), not reduced modulo 2 pi.
        """
        r = np.asarray(r_m, float)
        w = np.asarray(omega_rad_s, float)
        th = np.asarray(theta_rad, float)
        r_base, w_base = float(r[0]), float(w[0])
        return cls(r_base, w_base, r - r_base, w - w_base, th - w_base * elapsed_s, elapsed_s)


def initial_state(p: Sin2017Params) -> FleetState:
    """All satellites together on one circular orbit at altitude0 (theta = 0)."""
    zero = np.zeros(p.n_sat)
    return FleetState(p.r0_m, p.omega0_rad_s, zero, zero.copy(), zero.copy())


def plant_step(state: FleetState, u_m2, p: Sin2017Params) -> FleetState:
    """The discrete nonlinear model as a plant: apply one day of areas u (one per satellite)."""
    dr, dw, dth, _, _ = step_deviations(state.dr_m, state.domega_rad_s, state.dtheta_rad,
                                        np.asarray(u_m2, float), state.r_base_m,
                                        state.omega_base_rad_s, p.density_kg_m3, p)
    return replace(state, dr_m=dr, domega_rad_s=dw, dtheta_rad=dth,
                   elapsed_s=state.elapsed_s + p.dt_s)


@dataclass(frozen=True)
class Trajectory:
    """States at steps 0..H (N x (H+1)) and sensitivities used on steps 0..H-1 (N x H)."""

    dr_m: np.ndarray
    domega_rad_s: np.ndarray
    dtheta_rad: np.ndarray
    s_r: np.ndarray
    s_w: np.ndarray


def propagate(state: FleetState, u_m2: np.ndarray, p: Sin2017Params) -> Trajectory:
    """Run the discrete nonlinear model over u (N x H, m^2)."""
    u = np.asarray(u_m2, float)
    n, h = u.shape
    out = {name: np.empty((n, h + 1)) for name in ("dr", "dw", "dth")}
    s_r, s_w = np.empty((n, h)), np.empty((n, h))
    out["dr"][:, 0], out["dw"][:, 0], out["dth"][:, 0] = (state.dr_m, state.domega_rad_s,
                                                         state.dtheta_rad)
    for k in range(h):
        (out["dr"][:, k + 1], out["dw"][:, k + 1], out["dth"][:, k + 1],
         s_r[:, k], s_w[:, k]) = step_deviations(out["dr"][:, k], out["dw"][:, k],
                                                 out["dth"][:, k], u[:, k], state.r_base_m,
                                                 state.omega_base_rad_s, p.density_kg_m3, p)
    return Trajectory(out["dr"], out["dw"], out["dth"], s_r, s_w)


def propagate_frozen(state: FleetState, u_m2: np.ndarray, s_r: np.ndarray, s_w: np.ndarray,
                     p: Sin2017Params) -> Trajectory:
    """The model with S^R, S^W frozen (N x H, e.g. on `min_area_reference`): the linear
    time-varying prediction the LP plans with, at every step (its end is `predict_terminal`)."""
    u = np.asarray(effective_area_m2(np.asarray(u_m2, float), p), float)
    dr = state.dr_m[:, None] + np.hstack([np.zeros((u.shape[0], 1)), np.cumsum(p.dt_s * s_r * u, axis=1)])
    dw = state.domega_rad_s[:, None] + np.hstack([np.zeros((u.shape[0], 1)),
                                                  np.cumsum(p.dt_s * s_w * u, axis=1)])
    steps = p.dt_s * dw[:, :-1] + 0.5 * p.dt_s**2 * s_w * u
    dth = state.dtheta_rad[:, None] + np.hstack([np.zeros((u.shape[0], 1)), np.cumsum(steps, axis=1)])
    return Trajectory(dr, dw, dth, np.asarray(s_r, float), np.asarray(s_w, float))


def min_area_reference(state: FleetState, horizon: int, p: Sin2017Params) -> Trajectory:
    """Reference on which S^R, S^W are frozen: every satellite at minimum area to the horizon."""
    return propagate(state, np.full((state.n_sat, horizon), p.area_min_m2), p)


@dataclass(frozen=True)
class TerminalCoefficients:
    """Terminal deviation = offset + bias + sum_k coeff[i, k] u[i, k], for each satellite i
    (u the commanded area; the bias is per-satellite drag's constant part, else 0)."""

    a_r: np.ndarray      # m per m^2
    a_w: np.ndarray      # rad/s per m^2
    a_theta: np.ndarray  # rad per m^2
    bias_r: np.ndarray | None = None      # m
    bias_w: np.ndarray | None = None      # rad/s
    bias_theta: np.ndarray | None = None  # rad
    horizon: int = field(init=False)

    def __post_init__(self):
        object.__setattr__(self, "horizon", self.a_r.shape[1])
        for name in ("bias_r", "bias_w", "bias_theta"):
            if getattr(self, name) is None:
                object.__setattr__(self, name, np.zeros(self.a_r.shape[0]))


def terminal_coefficients(s_r: np.ndarray, s_w: np.ndarray, p: Sin2017Params) -> TerminalCoefficients:
    """Linear-time-varying terminal map with S frozen on a reference.

    Area on day k changes w for the remaining H-k-1 full days and, through the 1/2 dt^2 term,
    theta within day k itself: hence the weight dt^2 S^W_k (H - k - 1/2).
    """
    h = s_r.shape[1]
    remaining = h - np.arange(h) - 0.5
    a = (p.dt_s * s_r, p.dt_s * s_w, p.dt_s**2 * s_w * remaining)
    if not p.per_satellite:
        return TerminalCoefficients(*a)
    gain, bias = drag_gain_bias(p)
    return TerminalCoefficients(*(c * gain[:, None] for c in a),
                                *(np.sum(c, axis=1) * bias for c in a))


def predict_terminal(state: FleetState, u_m2: np.ndarray, c: TerminalCoefficients, p: Sin2017Params):
    """(dr, dw, dtheta) at the horizon predicted by the frozen-sensitivity model."""
    u = np.asarray(u_m2, float)
    return (state.dr_m + c.bias_r + np.sum(c.a_r * u, axis=1),
            state.domega_rad_s + c.bias_w + np.sum(c.a_w * u, axis=1),
            state.dtheta_rad + c.horizon * p.dt_s * state.domega_rad_s + c.bias_theta
            + np.sum(c.a_theta * u, axis=1))


def separation_matrix(n: int) -> sp.csr_matrix:
    """Sequential separations: row i is x_i - x_{i+1}, the last row x_N - x_1."""
    rows = np.repeat(np.arange(n), 2)
    cols = np.column_stack([np.arange(n), np.roll(np.arange(n), -1)]).ravel()
    vals = np.tile([1.0, -1.0], n)
    return sp.csr_matrix((vals, (rows, cols)), shape=(n, n))


def desired_separation_rad(n: int) -> np.ndarray:
    """Delta_des for sequential separations; sums to zero like every row-sum of D theta."""
    out = np.full(n, 2 * math.pi / n)
    out[-1] = -2 * math.pi * (n - 1) / n
    return out


def spacing_error_rad(dtheta_rad: np.ndarray) -> np.ndarray:
    """D theta - Delta_des (the common part of theta cancels in D)."""
    return separation_matrix(len(dtheta_rad)) @ dtheta_rad - desired_separation_rad(len(dtheta_rad))


def relative_rate_rad_s(domega_rad_s: np.ndarray) -> np.ndarray:
    """D w: sequential rate differences."""
    return separation_matrix(len(domega_rad_s)) @ domega_rad_s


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


# The daily step holds the density of the day's first altitude all day: a fair model while one
# day lowers the orbit by at most this part of the density scale height (the paper's N = 5 LP
# from 475 km: 0.007; its plan from 350 km: 0.098; from 6550 km, i.e. 179 km, already the
# minimum area gives 1.5 and the LP's answer is inf and nan).
MAX_DAY_DROP_SCALE_HEIGHTS = 0.1


def worst_day_drop_scale_heights(p: Sin2017Params, u_m2=None) -> float:
    """Largest one-day altitude loss, in density scale heights, of any satellite flying the
    areas u_m2 (N x H) from altitude0; inf when the model runs away.

    The default is one satellite at minimum area over the horizon: every plan descends at least
    that fast, and it is the reference the LP's sensitivities are frozen on.
    """
    u = np.full((1, p.n_steps), p.area_min_m2) if u_m2 is None else np.asarray(u_m2, float)
    zero = np.zeros(u.shape[0])
    with np.errstate(all="ignore"):
        traj = propagate(FleetState(p.r0_m, p.omega0_rad_s, zero, zero.copy(), zero.copy()), u, p)
        altitude_m = p.altitude0_m + traj.dr_m
        ratio = -np.diff(altitude_m, axis=1) / scale_height_m(altitude_m[:, :-1])
    return float(np.max(ratio)) if np.all(np.isfinite(ratio)) else math.inf


def valid_altitude_range_m(p: Sin2017Params) -> tuple[float, float]:
    """Start altitudes (above the model's sphere) for which the daily model holds at minimum
    area over p's horizon (worst day within MAX_DAY_DROP_SCALE_HEIGHTS), up to the top of the
    density table (above it the density is extrapolated). Empty (low > high) when even the top
    fails, e.g. for a feather-light spacecraft. A plan's own areas are judged after planning."""
    h_tab = table()[0]
    bottom, top = float(h_tab[0]), float(h_tab[-1])

    def holds(altitude0_m: float) -> bool:
        return worst_day_drop_scale_heights(replace(p, altitude0_m=altitude0_m)) <= MAX_DAY_DROP_SCALE_HEIGHTS

    if not holds(top):
        return math.inf, top
    if holds(bottom):
        return bottom, top
    return bisect_boundary(holds, top, bottom, tol=100.0), top
