"""Taylor-series drag model of Li & Mason 2014 (Eqs 2-8), circular orbits, SI units.

Sign convention (the "satellite paradox", Li & Mason Sec. II): drag lowers a circular orbit and
the orbital speed *rises*, at the rate the drag force would give if it pushed forward. So Eq 1 is
used without its minus sign and every speed rate below is positive.

Eqs 6 and 7 are printed for a pair of satellites. Both are linear in the per-satellite terms
``A rho v^4``, so we apply them to each satellite's along-track phase ``phi`` (and mean motion
``n = dphi/dt``) about a common inertial reference; the pair equations are the differences
``theta = phi_1 - phi_2``, bit for bit what the paper writes.

Densities are callables ``rho(altitude_m, t_s)`` that accept a numpy array of altitudes; the three
Figure 2 variants are `ConstantDensity`, any atmosphere callable (evaluated once per step at the
step's start state), and `ExponentialDensity` (which is one such callable).

Planning-model corrections (`PhasingProblem.corotating_atmosphere`, `.j2_drift`; default off,
equations in `planners.corrections`): the drag of Eq 8 is multiplied by the co-rotating
atmosphere's orbit-averaged factor F(v), and the phase advances at the J2 secular rate of the
mean argument of latitude N(v) = n g(a) instead of n = v^3 / mu (Eq 2), so Eq 7's rate is
dN/dt = (dn/dt) G(a). Both are evaluated at each satellite's state (r = mu / v^2).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable, Protocol

import numpy as np

from ...config.constants import EARTH_MU_M3_S2 as MU_EARTH_M3_S2
from ...config.constants import WGS84_EQUATORIAL_RADIUS_M as EARTH_RADIUS_M
from ..corrections import (  # noqa: F401  (J2_EARTH: its old home)
    J2_EARTH,
    corotation_drag_factor,
    j2_arglat_coefficient_m2,
    j2_arglat_rate_factor,
    j2_drift_gradient_factor,
)

# --- circular-orbit relations (Eq 2) --------------------------------------------------------

def circular_speed(radius_m):
    """v = sqrt(mu / r) for a circular orbit."""
    return np.sqrt(MU_EARTH_M3_S2 / radius_m)


def radius_from_speed(speed_m_s):
    """Inverse of `circular_speed`: r = mu / v^2."""
    return MU_EARTH_M3_S2 / np.square(speed_m_s)


def altitude_from_speed(speed_m_s):
    """Altitude above the equatorial radius (the model's spherical Earth)."""
    return radius_from_speed(speed_m_s) - EARTH_RADIUS_M


def speed_from_altitude(altitude_m):
    return circular_speed(EARTH_RADIUS_M + np.asarray(altitude_m, dtype=float))


def mean_motion(speed_m_s):
    """Eq 2: n = v^3 / mu (rad/s)."""
    return np.power(speed_m_s, 3) / MU_EARTH_M3_S2


def j2_nodal_rate(radius_m, inclination_rad):
    """Secular RAAN rate of a circular orbit under J2: -3/2 n J2 (R_E / r)^2 cos i (rad/s).

    Not part of Li & Mason's model; it gives the Taylor plan a RAAN-spread prediction to set
    beside the replay's (the paper reports ~1 deg over 2 months).
    """
    n = np.sqrt(MU_EARTH_M3_S2 / np.power(radius_m, 3))
    return -1.5 * n * J2_EARTH * np.square(EARTH_RADIUS_M / radius_m) * np.cos(inclination_rad)


# Start altitudes the model is meant for: low circular orbits where drag phases a fleet in weeks
# to months. Below 200 km a CubeSat re-enters within days (the lifetime fit ends at 150 km);
# above 1000 km the air is ~1e-3 of its 400 km density and drag no longer phases anything, while
# the planner's constant density would still pretend it does.
VALID_ALTITUDE_M = (200e3, 1000e3)

# --- drag dynamics (Eqs 4, 5, 7, 8) ----------------------------------------------------------

def speed_rate(speed_m_s, area_m2, density_kg_m3, drag_coefficient, mass_kg):
    """Eq 8 (first line): dv/dt = +C_D A rho v^2 / (2 m); positive by the satellite paradox."""
    return 0.5 * drag_coefficient * area_m2 * density_kg_m3 * np.square(speed_m_s) / mass_kg


def eq4_speed(v0_m_s, t_s, area_m2, density_kg_m3, drag_coefficient, mass_kg):
    """Eq 4: v(t) = 2 m v0 / (2 m - C_D A rho v0 t), exact for constant A and rho."""
    return 2 * mass_kg * v0_m_s / (2 * mass_kg - drag_coefficient * area_m2 * density_kg_m3 * v0_m_s * t_s)


def eq4_phase(v0_m_s, t_s, area_m2, density_kg_m3, drag_coefficient, mass_kg):
    """The along-track angle swept in t under Eq 4, integral of v^3 / mu (rad), exact.

    With x = 1 - c v0 t (c = C_D A rho / 2m), v = v0 / x and the integral is
    v0^2 (x^-2 - 1) / (2 c mu), written as v0^3 t (2 - c v0 t) / (2 mu x^2): no cancellation
    for the tiny c v0 t of a day (~1e-6), and c = 0 (no drag) gives n0 t.
    """
    cvt = 0.5 * drag_coefficient * area_m2 * density_kg_m3 * v0_m_s * t_s / mass_kg
    return np.power(v0_m_s, 3) * t_s * (2 - cvt) / (2 * MU_EARTH_M3_S2 * np.square(1 - cvt))


def eq4_phase_j2(v0_m_s, t_s, area_m2, density_kg_m3, drag_coefficient, mass_kg, inclination_rad):
    """The J2 part of the phase swept in t under Eq 4 (rad): int n (g(a) - 1) dt, exact.

    n (g - 1) = K v^7 with K = (3/2) J2 R_E^2 (4 cos^2 i - 1) / mu^3 (`corrections`), and with
    x = 1 - c v0 t, int v^7 dt = v0^7 t (1 + x + ... + x^5) / (6 x^6), as `eq4_phase` free of
    cancellation; c = 0 gives K v0^7 t.
    """
    k = j2_arglat_coefficient_m2(inclination_rad) / MU_EARTH_M3_S2**3
    x = 1 - 0.5 * drag_coefficient * area_m2 * density_kg_m3 * v0_m_s * t_s / mass_kg
    return k * np.power(v0_m_s, 7) * t_s * (
        1 + x * (1 + x * (1 + x * (1 + x * (1 + x))))) / (6 * np.power(x, 6))


def eq5_speed_step(speed_m_s, area_m2, density_kg_m3, dt_s, drag_coefficient, mass_kg):
    """Eq 5: v_{i+1} = v_i (1 + C_D A_i rho_i v_i dt / (2 m)), the first-order Taylor step of Eq 4."""
    return speed_m_s * (1 + drag_coefficient * area_m2 * density_kg_m3 * speed_m_s * dt_s / (2 * mass_kg))


def mean_motion_rate(speed_m_s, area_m2, density_kg_m3, drag_coefficient, mass_kg):
    """One satellite's share of Eq 7's coefficient: dn/dt = 3 C_D A rho v^4 / (2 mu m).

    d(v^3/mu)/dt = 3 v^2 (dv/dt) / mu with dv/dt from Eq 8.
    """
    return (3 * drag_coefficient * area_m2 * density_kg_m3 * np.power(speed_m_s, 4)
            / (2 * MU_EARTH_M3_S2 * mass_kg))


def eq6_phase_step(phase_rad, mean_motion_rad_s, mean_motion_rate_rad_s2, dt_s):
    """Eq 6 per satellite: phi_{i+1} = phi_i + n_i dt + (1/2) ndot_i dt^2."""
    return phase_rad + mean_motion_rad_s * dt_s + 0.5 * mean_motion_rate_rad_s2 * dt_s**2


def eq7_rate_step(mean_motion_rad_s, mean_motion_rate_rad_s2, dt_s):
    """Eq 7 per satellite: n_{i+1} = n_i + ndot_i dt."""
    return mean_motion_rad_s + mean_motion_rate_rad_s2 * dt_s


def separation_rate(speed_a_m_s, speed_b_m_s):
    """Eq 3: dtheta/dt = (v_A^3 - v_B^3) / mu, positive when A (the faster, lower one) gains."""
    return mean_motion(speed_a_m_s) - mean_motion(speed_b_m_s)


# --- densities --------------------------------------------------------------------------------

class DensityModel(Protocol):
    def __call__(self, altitude_m: np.ndarray, t_s: float) -> np.ndarray: ...


@dataclass(frozen=True)
class ConstantDensity:
    """The paper's assumption from Sec. II onward (2.5e-12 kg/m^3 in the Appendix)."""

    density_kg_m3: float = 2.5e-12

    def __call__(self, altitude_m, t_s=0.0):
        return np.full(np.shape(altitude_m), self.density_kg_m3)


@dataclass(frozen=True)
class ExponentialDensity:
    """rho(h) = rho0 exp(-(h - h0) / H), the 'exponential atmosphere model fit' of Figure 2.

    Default H = 55 km: the Harris-Priester minimum-activity table gives 53.3 km between 380 and
    400 km and 54.5 km between 400 and 420 km (shared/reference/harris-priester-min-max.csv).
    """

    density_ref_kg_m3: float = 2.5e-12
    altitude_ref_m: float = 400e3
    scale_height_m: float = 55e3

    def __call__(self, altitude_m, t_s=0.0):
        return self.density_ref_kg_m3 * np.exp(-(np.asarray(altitude_m) - self.altitude_ref_m)
                                               / self.scale_height_m)

    @classmethod
    def fit(cls, altitudes_m, densities_kg_m3, altitude_ref_m: float = 400e3) -> "ExponentialDensity":
        """Least-squares fit of log rho against altitude, e.g. to atmosphere-model samples."""
        ln_rho_ref, slope = fit_log_linear(np.asarray(altitudes_m) - altitude_ref_m, densities_kg_m3)
        if slope >= 0:
            raise ValueError("densities do not fall with altitude; no exponential fit")
        return cls(math.exp(ln_rho_ref), altitude_ref_m, -1.0 / slope)


def fit_log_linear(x, y) -> tuple[float, float]:
    """(ln a, b) minimising sum (ln y - ln a - b x)^2, i.e. the fit y = a exp(b x).

    Fitting in log space weights every sample by its relative error, which is what an
    exponential law over orders of magnitude needs.
    """
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    if x.shape != y.shape or x.size < 2:
        raise ValueError("need at least two (x, y) samples of the same length")
    if np.any(y <= 0) or not np.all(np.isfinite(y)):
        raise ValueError("an exponential fit needs finite, positive y")
    x_mid = x.mean()  # centring keeps the normal equations well conditioned
    b, ln_a_mid = np.polyfit(x - x_mid, np.log(y), 1)
    return float(ln_a_mid - b * x_mid), float(b)


# --- problem and propagation -----------------------------------------------------------------

@dataclass(frozen=True)
class Spacecraft:
    """Li & Mason Appendix: 3U CubeSat (Planet Flock 1 'Dove')."""

    mass_kg: float = 4.9
    drag_coefficient: float = 2.2
    area_min_m2: float = 0.0371
    area_max_m2: float = 0.225


@dataclass(frozen=True)
class PhasingProblem:
    """One acquisition problem: a fleet co-deployed in one circular orbit to be spread out.

    `initial_altitude_m` is primary and the speed follows from it (7668.56 m/s at 400 km against
    the Appendix's rounded 7668 m/s), so the Orekit replay can start from the same orbit.
    `horizon_days` bounds the time to target and is also the window over which Eq 12 is scored.
    `step_s` is the Taylor step: one ISS orbit (~92.5 min), the paper's choice for Figure 2.
    """

    spacecraft: Spacecraft = field(default_factory=Spacecraft)
    n_sat: int = 5
    theta_target_deg: float = 20.0
    initial_altitude_m: float = 400e3
    inclination_deg: float = 51.6  # ISS deployment; the RAAN-spread estimate and the corrections
    horizon_days: float = 60.0
    density: Callable = field(default_factory=ConstantDensity)
    step_s: float = 5550.0
    corotating_atmosphere: bool = False  # drag x F(v), `corrections.corotation_drag_factor`
    j2_drift: bool = False  # phase rate n g(a), `corrections.j2_arglat_rate_factor`

    def __post_init__(self):
        if self.n_sat < 2:
            raise ValueError(f"n_sat={self.n_sat}: phasing needs at least 2 satellites")
        if not 0 < self.spacecraft.area_min_m2 < self.spacecraft.area_max_m2:
            raise ValueError("need 0 < area_min_m2 < area_max_m2")

    @property
    def theta_target_rad(self) -> float:
        return math.radians(self.theta_target_deg)

    @property
    def horizon_s(self) -> float:
        return self.horizon_days * 86400.0

    @property
    def initial_speed_m_s(self) -> float:
        return float(speed_from_altitude(self.initial_altitude_m))

    @property
    def inclination_rad(self) -> float:
        return math.radians(self.inclination_deg)

    def drag_factor(self, speed_m_s):
        """F(v) with `corotating_atmosphere`, else 1: the factor on Eq 8's drag. Arithmetic
        only (r = mu / v^2), so CasADi speeds work too."""
        if not self.corotating_atmosphere:
            return 1.0
        return corotation_drag_factor(speed_m_s, MU_EARTH_M3_S2 / speed_m_s**2, self.inclination_rad)

    def phase_rate(self, speed_m_s):
        """The phase rate: Eq 2's n = v^3 / mu, times g(a) with `j2_drift`."""
        n = mean_motion(speed_m_s)
        if not self.j2_drift:
            return n
        return n * j2_arglat_rate_factor(MU_EARTH_M3_S2 / speed_m_s**2, self.inclination_rad)

    def drift_gradient(self, speed_m_s):
        """G(a) with `j2_drift`, else 1: the factor on Eq 7's dn/dt (dN/dv = (dn/dv) G)."""
        if not self.j2_drift:
            return 1.0
        return j2_drift_gradient_factor(MU_EARTH_M3_S2 / speed_m_s**2, self.inclination_rad)

    def effective_density(self, speed_m_s, t_s):
        """rho F(v): the model's density at the satellites' altitudes times the drag factor."""
        rho = self.density(altitude_from_speed(speed_m_s), t_s)
        if not self.corotating_atmosphere:
            return rho
        return rho * self.drag_factor(speed_m_s)


@dataclass(frozen=True)
class TaylorTrajectory:
    """Per-satellite states at `times_s`; `areas_m2[:, k]` holds on [times_s[k], times_s[k+1])."""

    times_s: np.ndarray
    speed_m_s: np.ndarray  # (n_sat, K)
    phase_rad: np.ndarray  # (n_sat, K), about a common inertial reference
    mean_motion_rad_s: np.ndarray  # (n_sat, K), Eq 7 state
    areas_m2: np.ndarray  # (n_sat, K-1)

    @property
    def separations_rad(self) -> np.ndarray:
        """Successive separations theta_i = phi_i - phi_{i+1}, shape (n_sat-1, K)."""
        return self.phase_rad[:-1] - self.phase_rad[1:]


def time_grid(breaks_s, until_s: float, step_s: float) -> np.ndarray:
    """Regular steps of `step_s` from 0 to `until_s`, split at every area switch.

    Splitting keeps each step at one area, so the model is a smooth function of the switch
    times (the SBB root solve relies on that).
    """
    regular = np.arange(0.0, until_s, step_s)
    extra = np.asarray(breaks_s, dtype=float)
    nodes = np.unique(np.concatenate([regular, extra[(extra > 0) & (extra < until_s)], [until_s]]))
    keep = np.concatenate([[True], np.diff(nodes) > 1e-6])  # drop near-duplicate nodes
    return nodes[keep]


def areas_on_grid(breaks_s, areas_m2, times_s, area_nominal_m2: float) -> np.ndarray:
    """Area of each satellite on each step of `times_s`; outside the plan the nominal area holds."""
    breaks_s = np.asarray(breaks_s, dtype=float)
    areas_m2 = np.atleast_2d(np.asarray(areas_m2, dtype=float))
    mid = 0.5 * (times_s[1:] + times_s[:-1])
    idx = np.searchsorted(breaks_s, mid, side="right") - 1
    inside = (idx >= 0) & (idx < areas_m2.shape[1])
    out = np.full((areas_m2.shape[0], mid.size), area_nominal_m2)
    out[:, inside] = areas_m2[:, idx[inside]]
    return out


def propagate(problem: PhasingProblem, breaks_s, areas_m2, until_s: float,
              start_speeds_m_s=None, start_phases_rad=None) -> TaylorTrajectory:
    """Propagate satellites with Eqs 5-7 through a piecewise-constant area plan.

    `areas_m2` is (n, M) on the M intervals of `breaks_s`; n may be any number of satellites
    (each evolves independently; only differences couple them). Density is taken at the start
    of each step, from that satellite's altitude and the step's start time. By default every
    satellite starts at the problem's speed and phase 0 (co-located); a fleet under way passes
    its speeds (n,) and phases (n,) (a replan, `sbb.retarget_times`).
    """
    sc = problem.spacecraft
    times = time_grid(breaks_s, until_s, problem.step_s)
    areas = areas_on_grid(breaks_s, areas_m2, times, sc.area_min_m2)
    n = areas.shape[0]
    v = np.empty((n, times.size))
    phi = np.empty_like(v)
    nn = np.empty_like(v)
    v[:, 0] = problem.initial_speed_m_s if start_speeds_m_s is None else start_speeds_m_s
    phi[:, 0] = 0.0 if start_phases_rad is None else start_phases_rad
    nn[:, 0] = problem.phase_rate(v[:, 0])
    dts = np.diff(times)
    cd, m = sc.drag_coefficient, sc.mass_kg
    for k, dt in enumerate(dts):
        vk = v[:, k]
        rho = problem.effective_density(vk, times[k])
        ndot = mean_motion_rate(vk, areas[:, k], rho, cd, m)
        if problem.j2_drift:
            ndot = ndot * problem.drift_gradient(vk)
        v[:, k + 1] = eq5_speed_step(vk, areas[:, k], rho, dt, cd, m)
        phi[:, k + 1] = eq6_phase_step(phi[:, k], nn[:, k], ndot, dt)
        nn[:, k + 1] = eq7_rate_step(nn[:, k], ndot, dt)
    return TaylorTrajectory(times, v, phi, nn, areas)
