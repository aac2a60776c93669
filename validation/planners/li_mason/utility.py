"""Separation utilities f(theta) (Li & Mason Eq 13, Figure 3) and total utility (Eqs 9, 12).

The paper gives only the shapes: Eq 13 asks f(0) = 0 and f(theta_target) = theta_target; the
inverse parabola and the linear profile penalise overshoot, the hyperbolic tangent (HBT) does not.
Our constants are dataclass fields (dimensionless, relative to theta_target) so a scenario can set
them; `theta_target_rad` is passed at call time so it has one owner, the problem.

Every utility takes ``xp`` (``numpy`` or ``casadi``): both spell tanh and sqrt the same way, so
the optimal-control transcription uses the very code that scores the plans.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np

RAD_S_TO_DEG_DAYS = math.degrees(1.0) / 86400.0


@dataclass(frozen=True)
class HyperbolicTangentUtility:
    """HBT (Figure 3c): f = theta_t (g(theta) - g(0)) / (g(theta_t) - g(0)),
    g(theta) = tanh(steepness (theta / theta_t - centre_fraction)).

    The affine normalisation meets Eq 13 exactly; beyond the target f keeps rising towards
    f_max = theta_t (1 - g(0)) / (g(theta_t) - g(0)), so overshoot is never penalised.
    Defaults: centre at 3/4 of the target, steepness 10, so that f(0.5 theta_t) = 0.007 theta_t
    ("small separations have very little value"), f(0.75 theta_t) = theta_t / 2 and
    f(0.9 theta_t) = 0.96 theta_t (18 deg of 20 has "approximately the same value as the
    nominal"). With these the optimal-control solution is bang-bang, as the paper reports; with a
    gentler (0.5, 6) it coasts for weeks at ~70 % of the target. README: sensitivity.
    """

    steepness: float = 10.0
    centre_fraction: float = 0.75
    name: str = "hbt"

    def _g(self, x, xp):
        return xp.tanh(self.steepness * (x - self.centre_fraction))

    def __call__(self, theta_rad, theta_target_rad: float, xp=np):
        g0 = math.tanh(-self.steepness * self.centre_fraction)
        g1 = math.tanh(self.steepness * (1 - self.centre_fraction))
        return theta_target_rad * (self._g(theta_rad / theta_target_rad, xp) - g0) / (g1 - g0)

    def f_max(self, theta_target_rad: float) -> float:
        g0 = math.tanh(-self.steepness * self.centre_fraction)
        g1 = math.tanh(self.steepness * (1 - self.centre_fraction))
        return theta_target_rad * (1 - g0) / (g1 - g0)


@dataclass(frozen=True)
class LinearUtility:
    """Linear profile (Figure 3b): f = theta up to the target, then falling with
    `overshoot_slope` (1 = symmetric tent, the shape the paper's figure suggests).

    The corner at the target is rounded, |x| -> sqrt(x^2 + d^2) - d with
    d = `corner_fraction` * theta_t: every plan ends exactly on the corner, where a kink leaves
    IPOPT without a usable gradient. f(theta_t) = theta_t stays exact and f(0) = d.
    """

    overshoot_slope: float = 1.0
    corner_fraction: float = 1e-3
    name: str = "linear"

    def __call__(self, theta_rad, theta_target_rad: float, xp=np):
        x = theta_rad - theta_target_rad
        d = self.corner_fraction * theta_target_rad
        # numpy and CasADi spell sqrt alike, so one expression serves both
        rounded_abs = xp.sqrt(x * x + d * d) - d
        return (theta_target_rad + 0.5 * (1 - self.overshoot_slope) * x
                - 0.5 * (1 + self.overshoot_slope) * rounded_abs)

    def f_max(self, theta_target_rad: float) -> float:
        return theta_target_rad


@dataclass(frozen=True)
class InverseParabolicUtility:
    """Inverse parabola (Figure 3a): f = theta_t (1 - (1 - theta/theta_t)^2), vertex at the target,
    so returns diminish towards it and overshoot costs as much as undershoot."""

    name: str = "inverse_parabolic"

    def __call__(self, theta_rad, theta_target_rad: float, xp=np):
        x = theta_rad / theta_target_rad
        return theta_target_rad * x * (2 - x)

    def f_max(self, theta_target_rad: float) -> float:
        return theta_target_rad


UTILITIES = {u.name: u for u in (HyperbolicTangentUtility(), LinearUtility(), InverseParabolicUtility())}


@dataclass(frozen=True)
class UtilityBreakdown:
    """Eq 12 in rad*s: `acquisition` = sum_i int f(theta_i) dt, `lifetime` = (n-1) L f_max."""

    acquisition_rad_s: float
    lifetime_rad_s: float

    @property
    def total_rad_s(self) -> float:
        return self.acquisition_rad_s + self.lifetime_rad_s

    @property
    def total_deg_days(self) -> float:
        return self.total_rad_s * RAD_S_TO_DEG_DAYS

    @property
    def acquisition_deg_days(self) -> float:
        return self.acquisition_rad_s * RAD_S_TO_DEG_DAYS

    @property
    def lifetime_deg_days(self) -> float:
        return self.lifetime_rad_s * RAD_S_TO_DEG_DAYS


def accumulated_utility(times_s, separations_rad, utility, theta_target_rad: float) -> np.ndarray:
    """Running sum_i int_0^t f(theta_i) dt (rad*s) by the trapezoid rule on the samples' grid."""
    times_s = np.asarray(times_s, dtype=float)
    f_total = np.sum(utility(np.atleast_2d(separations_rad), theta_target_rad), axis=0)
    steps = 0.5 * (f_total[1:] + f_total[:-1]) * np.diff(times_s)
    return np.concatenate([[0.0], np.cumsum(steps)])


def total_utility(times_s, separations_rad, final_speed_m_s: float, utility,
                  theta_target_rad: float, lifetime: Callable) -> UtilityBreakdown:
    """Eq 12 over the samples' window: acquisition integral plus (n_sat - 1) L(v_final) f_max.

    `separations_rad` is (n_sat - 1, K) successive separations; `lifetime(v)` returns seconds.
    Scoring every plan and every replay over one common window makes them comparable. Were L
    exactly consistent with the dynamics (dL/dt = -1 at nominal area) the total would not depend
    on the window once the target is held; the default L is consistent at 400 km only, and the
    total grows ~1.4 % per 15 days of window (README, sensitivity), ratios between plans do not.
    """
    separations_rad = np.atleast_2d(separations_rad)
    acquisition = accumulated_utility(times_s, separations_rad, utility, theta_target_rad)[-1]
    pairs = separations_rad.shape[0]
    life = pairs * float(lifetime(final_speed_m_s)) * utility.f_max(theta_target_rad)
    return UtilityBreakdown(float(acquisition), life)
