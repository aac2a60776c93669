"""Orbital lifetime as a function of circular speed, L(v) = c1 exp(c2 v) (Li & Mason Figure 1).

The paper fitted STK lifetime-tool output and did not publish c1, c2. `fit_lifetime` fits any
(speed, lifetime) samples, whatever produced them (the lead's Orekit decay runs, STK, or
`analytic_lifetime` below). The default constants are PROVISIONAL: the fit to
`analytic_lifetime` at nominal area, an exponential atmosphere through 2.5e-12 kg/m^3 at 400 km
with a 55 km scale height, start altitudes 350-450 km, end at 150 km.

Why the trade-off is robust to those choices: near the reference altitude
dL/dv * (dv/dt at nominal area) = -1 for this model, i.e. L is consistent with the planner's own
dynamics, so one extra day at maximum area costs about A_max/A_min - 1 = 5.1 days of lifetime
whatever the scale height; the scale height moves L itself, not that exchange rate.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .taylor import (
    EARTH_RADIUS_M,
    MU_EARTH_M3_S2,
    ExponentialDensity,
    Spacecraft,
    fit_log_linear,
    speed_from_altitude,
)


def fit_lifetime(velocities_m_s, lifetimes_s) -> tuple[float, float]:
    """(c1 [s], c2 [s/m]) of L = c1 exp(c2 v) by log-linear least squares."""
    ln_c1, c2 = fit_log_linear(velocities_m_s, lifetimes_s)
    return math.exp(ln_c1), c2


def analytic_lifetime(altitude_m: float, density: ExponentialDensity, spacecraft: Spacecraft,
                      floor_altitude_m: float = 150e3) -> float:
    """Seconds to decay from a circular orbit at `altitude_m` to `floor_altitude_m` at nominal area.

    Circular decay under drag: da/dt = -rho(h) (C_D A / m) sqrt(mu a), the semi-major-axis form of
    Eq 8; integrated as t = int da / |da/dt|.
    """
    # Imported here: scipy.integrate is 0.4 s of imports, and every run folder's comparison
    # imports this module for LifetimeModel.
    from scipy.integrate import quad

    ballistic = spacecraft.drag_coefficient * spacecraft.area_min_m2 / spacecraft.mass_kg

    def dt_da(a):
        return 1.0 / (density(a - EARTH_RADIUS_M) * ballistic * math.sqrt(MU_EARTH_M3_S2 * a))

    value, _ = quad(dt_da, EARTH_RADIUS_M + floor_altitude_m, EARTH_RADIUS_M + altitude_m,
                    limit=200, epsrel=1e-10)
    return value


def analytic_lifetime_samples(altitudes_m=None, density: ExponentialDensity | None = None,
                              spacecraft: Spacecraft | None = None,
                              floor_altitude_m: float = 150e3) -> tuple[np.ndarray, np.ndarray]:
    """(speeds m/s, lifetimes s) from `analytic_lifetime` at each start altitude (350-450 km)."""
    altitudes_m = np.arange(350e3, 450e3 + 1, 10e3) if altitudes_m is None else np.asarray(altitudes_m)
    density = ExponentialDensity() if density is None else density
    spacecraft = Spacecraft() if spacecraft is None else spacecraft
    lifetimes = np.array([analytic_lifetime(h, density, spacecraft, floor_altitude_m) for h in altitudes_m])
    return speed_from_altitude(altitudes_m), lifetimes


@dataclass(frozen=True)
class LifetimeModel:
    """L(v) = c1 exp(c2 v), seconds for v in m/s. Defaults: provisional, see module docstring;
    `tests/planners/test_li_mason_lifetime.py` re-derives them from `analytic_lifetime_samples`."""

    c1_s: float = 1.9643295952395989e+115
    c2_s_per_m: float = -0.032395718584578924

    def __call__(self, speed_m_s, xp=np):
        # c1 ~ 1e115 and exp(c2 v) ~ 1e-108: add the logarithms rather than multiply the factors
        return xp.exp(math.log(self.c1_s) + self.c2_s_per_m * speed_m_s)

    @classmethod
    def from_samples(cls, velocities_m_s, lifetimes_s) -> "LifetimeModel":
        return cls(*fit_lifetime(velocities_m_s, lifetimes_s))


# The Orekit-derived constants: `dragval lifetime-fit` (J2 + NRLMSISE-00 decay at nominal area
# from 2014-02-11 to a 150 km floor, 350-450 km; reports/li_mason_2014/lifetime_fit.json),
# L(400 km) = 199 days (the 400 km decay run itself took 225: the log-linear fit over 350-450 km
# misses it by 11 %) against the provisional model's 292. Scenarios name their constants; this
# is what the Li & Mason report scores Table 1 with beside the provisional ones.
OREKIT_FIT = LifetimeModel(c1_s=2.5099717093618715e+130, c2_s_per_m=-0.03698150174836782)
