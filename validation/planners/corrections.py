"""Planning-model corrections shared by both planner families (issue #17 item 3), SI units.

Both are options (`registry.PLANNING_MODEL_OPTIONS`), off by default so the paper reproductions
stay as published. All functions use arithmetic only, so they take floats, numpy arrays and
CasADi expressions alike (the optimal-control dynamics and the Sin 2017 NLP are CasADi graphs).

**Co-rotating atmosphere** (`corotating_atmosphere`). The planners drag with the inertial
speed v; Orekit's drag, like the real one, acts on the velocity relative to an atmosphere that
co-rotates with the Earth, v_rel = v - w_E x r (Vallado, *Fundamentals of Astrodynamics and
Applications*, 4th ed., Eq 8-27). For a circular orbit of radius r and inclination i, with
argument of latitude u, orbit-frame unit vectors (r^, t^ along v, h^ normal) and z^ the Earth's
axis (z^.h^ = cos i, z^.t^ = sin i cos u, z^.r^ = sin i sin u):

    (w_E x r).t^ = w_E r cos i          (no dependence on u)
    (w_E x r).r^ = 0
    (w_E x r).h^ = -w_E r sin i cos u

so v_rel = v (1 - eps) t^ + v delta cos u h^, eps = w_E r cos i / v, delta = w_E r sin i / v. The
drag acceleration -(1/2)(C_D A / m) rho |v_rel| v_rel has the along-track component

    a_t(u) = -(1/2)(C_D A / m) rho v^2 (1 - eps) sqrt((1 - eps)^2 + delta^2 cos^2 u),

and its orbit average (the secular da/dt = 2 <a_t> / n of a circular orbit, Gauss) is the
Keplerian one times

    F = (1 - eps)^2 M(beta^2),   beta = delta / (1 - eps),
    M(m) = (1 / 2 pi) int_0^2pi sqrt(1 + m cos^2 u) du = (2 / pi) E(-m)

(E the complete elliptic integral of the second kind, parameter -m). (1 - eps)^2 is the
first-order factor Sin 2017 already use (v_rel = r (w - w_E cos i)); M(beta^2) ~ 1 + beta^2 / 4 is
the latitude variation of |w_E x r|^2. The normal component tilts the plane (i, RAAN) and does
not enter the along-track drift. At 400 km, 51.6 deg: eps = 0.0400, delta = 0.0505, F = 0.9222; at
475 km polar: eps = 0, F = 1.0011. M is summed from its binomial series (five terms: m <= 0.006
for any orbit these planners accept, so the first dropped term is below 1e-13).

**J2 drift of the mean argument of latitude** (`j2_drift`). The planners drift satellites
apart at the two-body mean motion n = sqrt(mu / a^3). Under J2 the mean argument of latitude of
a circular orbit advances at the sum of the secular perigee and mean-anomaly rates (Vallado,
Eqs 9-41 and 9-42, e = 0, p = a):

    du/dt = dw/dt + dM/dt = n [1 + (3/2) J2 (R_E / a)^2 (4 cos^2 i - 1)] = n g(a),

and the differential drift per unit of semi-major axis, which is what a drag plan controls,

    d(du/dt)/da = -(3 n / 2 a) [1 + (7/2) J2 (R_E / a)^2 (4 cos^2 i - 1)] = (dn/da) G(a).

At 400 km, 51.6 deg, G - 1 = +1.8e-3 (20 deg of separation: 0.04 deg); at 475 km polar -3.3e-3.
J2 leaves the secular da/dt of drag unchanged to first order, so only the angle rates change.

**J2 mean start** (`j2_mean_start`). Both rates hold for *mean* elements, while a scenario
gives its orbit as osculating (Orekit starts from it, and the replay reads Eckstein-Hechler mean
elements). For a circular orbit the first-order J2 short-period term of the semi-major axis is
(Kozai 1959, AJ 64, 367, Eq for a_s with e = 0; Vallado Sec. 9.7)

    a_osc - a_mean = (3/2) J2 (R_E^2 / a) sin^2 i cos 2u,

6.0 km at 400 km, 51.6 deg, u = 0 (the replay's mean a starts 5.98 km below its osculating one)
and 9.6 km at 475 km polar (9.65 km in the replay). The along-track drift per unit of
differential drag goes as a^-2 (a_t = k mu / a, d(du/dt)/da ~ a^-5/2, da/dt = 2 a_t / n), so
planning from the osculating radius underestimates it by 2 (a_osc - a_mean) / a: 1.8e-3 and
2.8e-3 respectively.
"""

from __future__ import annotations

import math

from ..config.constants import EARTH_MU_M3_S2
from ..config.constants import WGS84_EQUATORIAL_RADIUS_M as J2_RADIUS_M

# Earth rotation rate, IERS Conventions (2010) Table 1.1 (Orekit's Constants.WGS84_EARTH_ANGULAR_VELOCITY)
OMEGA_EARTH_RAD_S = 7.292115e-5
# unnormalised J2, EGM96 (EIGEN-6S, the truth's field: -sqrt(5) C20 = 1.0826e-3, the same to 1e-7)
J2_EARTH = 1.08262668e-3

# Coefficients c_k of M(m) = sum_k c_k m^k: binom(1/2, k) binom(2k, k) / 4^k (the mean of
# cos^2k u is binom(2k, k) / 4^k).
_M_SERIES = (1.0, 1.0 / 4.0, -3.0 / 64.0, 5.0 / 256.0, -175.0 / 16384.0)


def _mean_sqrt_one_plus_m_cos2(m):
    """M(m): the orbit average of sqrt(1 + m cos^2 u), by its binomial series (|m| << 1)."""
    out = _M_SERIES[-1]
    for c in reversed(_M_SERIES[:-1]):
        out = out * m + c
    return out


def corotation_drag_factor(speed_m_s, radius_m, inclination_rad, omega_earth_rad_s=OMEGA_EARTH_RAD_S):
    """F: orbit-averaged along-track drag in a co-rotating atmosphere over (1/2)(C_D A/m) rho v^2.

    Circular orbit of inertial speed v and radius r (module docstring); 1 for w_E = 0.
    """
    # the inclination is a number (math), radius and speed may be CasADi symbols
    w_r = omega_earth_rad_s * radius_m
    eps = w_r * math.cos(inclination_rad) / speed_m_s
    delta = w_r * math.sin(inclination_rad) / speed_m_s
    one_minus_eps = 1 - eps
    beta2 = (delta / one_minus_eps) ** 2
    return one_minus_eps**2 * _mean_sqrt_one_plus_m_cos2(beta2)


def j2_arglat_coefficient_m2(inclination_rad):
    """(3/2) J2 R_E^2 (4 cos^2 i - 1), m^2: g(a) - 1 of `j2_arglat_rate_factor` times a^2."""
    return 1.5 * J2_EARTH * J2_RADIUS_M**2 * (4 * math.cos(inclination_rad) ** 2 - 1)


def _j2_term(radius_m, inclination_rad):
    """(3/2) J2 (R_E / a)^2 (4 cos^2 i - 1), the J2 part of du/dt over n."""
    return j2_arglat_coefficient_m2(inclination_rad) / radius_m**2


def j2_arglat_rate_factor(radius_m, inclination_rad):
    """g(a) = (du/dt) / n for a circular orbit under J2 (Vallado Eqs 9-41 + 9-42, e = 0)."""
    return 1 + _j2_term(radius_m, inclination_rad)


def j2_drift_gradient_factor(radius_m, inclination_rad):
    """G(a) = (d(du/dt)/da) / (dn/da): d/da of n g(a) = (dn/da)(g + a g' / (-3/2)) = (dn/da)
    (1 + (7/3)(g - 1)), since g - 1 goes as a^-2."""
    return 1 + (7.0 / 3.0) * _j2_term(radius_m, inclination_rad)


def j2_mean_semi_major_axis_m(semi_major_axis_m, inclination_rad, arg_latitude_rad):
    """The J2 mean semi-major axis of an osculating circular orbit (module docstring, Kozai)."""
    return semi_major_axis_m - (1.5 * J2_EARTH * J2_RADIUS_M**2 / semi_major_axis_m
                                * math.sin(inclination_rad) ** 2 * math.cos(2 * arg_latitude_rad))


def mean_start_radius_m(orbit, radius_m: float) -> float:
    """`planner.options.j2_mean_start`: the J2 mean semi-major axis of a scenario's osculating
    circular `fleet.orbit` (inclination_deg, arg_latitude_deg) of radius `radius_m`."""
    return j2_mean_semi_major_axis_m(radius_m, math.radians(orbit.inclination_deg),
                                     math.radians(orbit.arg_latitude_deg))


def j2_arglat_rate_rad_s(radius_m, inclination_rad, mu_m3_s2=EARTH_MU_M3_S2):
    """du/dt = sqrt(mu / a^3) g(a), rad/s."""
    return (mu_m3_s2 / radius_m**3) ** 0.5 * j2_arglat_rate_factor(radius_m, inclination_rad)


__all__ = ["OMEGA_EARTH_RAD_S", "J2_EARTH", "J2_RADIUS_M", "j2_arglat_coefficient_m2",
           "corotation_drag_factor", "j2_arglat_rate_factor", "j2_drift_gradient_factor",
           "j2_arglat_rate_rad_s", "j2_mean_semi_major_axis_m", "mean_start_radius_m"]
