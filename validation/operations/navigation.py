"""The navigation model: the truth's mean elements as orbit determination reports them.

The planner's state is an orbit-determination solution's mean elements, so the errors are put
on those: a radial error is an error of the mean semi-major axis, an along-track error one of
the mean argument of latitude (sigma / a rad); a cross-track error moves the orbit plane, which
neither planner family models, so it is drawn (the streams stay aligned whatever the sigmas)
and returned but changes nothing the planners read. Errors are independent per fix and
satellite, from one seeded numpy Generator: the same seed gives the same bits.

Orbit determination over a window (`fit_window_h` > 0): one Eckstein-Hechler mean-element fix
is not a mean state of the 10x10 truth; its semi-major axis still carries the tesseral terms
the zonal-only theory leaves in (tens of metres, a fraction of a day in period), and a planner
that matches speeds from it matches them only to that (52 m of semi-major axis is 0.064 deg/day
at 400 km). So, as orbit determination does, the semi-major axis is fitted to every sampled fix
of the trailing window, each with its own noise: a - s P = c + d (t - t_end), where s P is the
planner's own predicted decay for the areas flown (it carries the manoeuvres' changes of slope,
which a bare line would smear into the end value) and c + d (t - t_end) what the model misses;
the estimate at t_end is c + s P(t_end) (`fit_sma_m`). The angle stays the last fix's.

With `fit_angles` the window's along-track fixes enter the same fit (`fit_sma_angles`): the
angle between two satellites advances by the integral of their mean-motion difference, -3/2
n/a times their semi-major-axis difference, so the angles measure that difference without the
short-period terms of the semi-major-axis fixes (60-80 m rms about the model on the Li &
Mason ensemble's densest members). With the fit's free rate term the gain is a factor ~2, not
more (tests: 4-5 m rms where the fixes of a alone give 10 m). The semi-major axes still set the
fleet's mean level, the angles the differences; the angle at t_end is the fit's, not the last
fix's (~270 m along track where one fix is 1 km).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..config.constants import EARTH_MU_M3_S2
from ..planners.snapshot import FleetSnapshot


@dataclass
class NavigationModel:
    """1-sigma errors in metres (radial, along-track, cross-track) and the stream's seed."""

    radial_sigma_m: float = 0.0
    along_track_sigma_m: float = 0.0
    cross_track_sigma_m: float = 0.0
    seed: int = 0
    fit_window_h: float = 0.0
    fit_angles: bool = False
    _rng: np.random.Generator = field(init=False, repr=False)

    def __post_init__(self):
        if min(self.radial_sigma_m, self.along_track_sigma_m, self.cross_track_sigma_m,
               self.fit_window_h) < 0:
            raise ValueError("navigation sigmas and the fit window are >= 0")
        self._rng = np.random.default_rng(self.seed)

    @classmethod
    def from_block(cls, navigation) -> "NavigationModel":
        """From the schema's `operations.navigation` block."""
        return cls(navigation.radial_sigma_m, navigation.along_track_sigma_m,
                   navigation.cross_track_sigma_m, navigation.seed, navigation.fit_window_h,
                   navigation.fit_angles)

    def errors_m(self, n_sat: int) -> np.ndarray:
        """The next fix's errors, (n_sat, 3): radial, along-track, cross-track, metres."""
        z = self._rng.standard_normal((n_sat, 3))
        return z * np.array([self.radial_sigma_m, self.along_track_sigma_m, self.cross_track_sigma_m])

    def observe(self, elapsed_s: float, along_track_rad, sma_m, sma_reference_m: float,
                area_m2) -> tuple[FleetSnapshot, np.ndarray]:
        """(snapshot the planner sees, errors drawn (n, 3) m) from the truth's relative mean
        along-track angles (rad, satellite 0 = 0, unwrapped) and mean semi-major axes (m).

        The reference (the deployment's mean semi-major axis) is the one every later fix is
        compared with; it is measured once, error-free: an offset common to all fixes would
        shift every altitude alike, which the planners' differential models barely see."""
        sma = np.asarray(sma_m, float)
        err = self.errors_m(sma.size)
        if not err.any():  # zero sigmas: the truth's own bits, not truth + 0.0 * noise
            return FleetSnapshot(elapsed_s, np.asarray(along_track_rad, float), sma,
                                 sma_reference_m, np.asarray(area_m2, float)), err
        du = err[:, 1] / sma
        angles = np.asarray(along_track_rad, float) + du - du[0]
        return FleetSnapshot(elapsed_s, angles, sma + err[:, 0], sma_reference_m,
                             np.asarray(area_m2, float)), err

    def observe_fitted(self, elapsed_s: float, along_track_rad, times_s, sma_samples_m,
                       model_decay_m, sma_reference_m: float, area_m2,
                       arglat_samples_rad=None) -> tuple[FleetSnapshot, np.ndarray]:
        """`observe` from a window of fixes: `times_s` (K,) ending at `elapsed_s`, the truth's
        mean semi-major axes there (n, K), and the planner's predicted decay over them (n, K,
        scaled; `fit_sma_m`). Every fix gets its own errors (K draws of (n, 3)); the angle is
        the last fix's, the semi-major axis the fit's. With `fit_angles`, `arglat_samples_rad`
        (n, K: the truth's mean arguments of latitude at the fixes) enter the fit too
        (`fit_sma_angles`), and the angle is the fit's. Returns the last fix's errors (n, 3)."""
        t = np.asarray(times_s, float)
        sma = np.atleast_2d(np.asarray(sma_samples_m, float))
        err = self._rng.standard_normal((t.size, sma.shape[0], 3)) * np.array(
            [self.radial_sigma_m, self.along_track_sigma_m, self.cross_track_sigma_m])
        observed = sma + err[:, :, 0].T
        relative = np.asarray(along_track_rad, float)
        if self.fit_angles and arglat_samples_rad is not None:
            u = np.unwrap(np.atleast_2d(np.asarray(arglat_samples_rad, float)), axis=1)
            u = u + err[:, :, 1].T / sma
            fitted, angle_end = fit_sma_angles(t, observed, u, model_decay_m,
                                               self.radial_sigma_m, self.along_track_sigma_m)
            if np.all(np.isfinite(angle_end)):
                fit_rel = angle_end - angle_end[0]
                # the fit knows the angles modulo a revolution; the count is the truth's
                angles = fit_rel + math.tau * np.round((relative - fit_rel) / math.tau)
                return FleetSnapshot(elapsed_s, angles, fitted, sma_reference_m,
                                     np.asarray(area_m2, float)), err[-1]
        fitted = fit_sma_m(t, observed, model_decay_m)
        du = err[-1, :, 1] / fitted
        angles = relative + du - du[0]
        return FleetSnapshot(elapsed_s, angles, fitted, sma_reference_m,
                             np.asarray(area_m2, float)), err[-1]


def fit_sma_m(times_s, sma_m, model_decay_m, return_rate: bool = False):
    """Each satellite's semi-major axis at the last fix, least squares over the window: the
    residual a - P of the fixes a (n, K) from the model's predicted decay P (n, K; any offset)
    is fitted by a line c + d (t - t_K), and the estimate is c + P(t_K) (module docstring).
    With `return_rate`, also the rate there: d plus the model's last slope of P (m/s)."""
    t = np.asarray(times_s, float)
    a = np.atleast_2d(np.asarray(sma_m, float))
    p = np.atleast_2d(np.asarray(model_decay_m, float))
    if t.size < 3:  # no line through fewer fixes is better than the last one
        last = a[:, -1].copy()
        return (last, np.full(a.shape[0], np.nan)) if return_rate else last
    x = t - t[-1]
    design = np.column_stack([np.ones_like(x), x])
    residual = a - p
    finite = np.isfinite(residual)
    if finite.all():
        coef, *_ = np.linalg.lstsq(design, residual.T, rcond=None)
    else:
        # a fix whose mean elements did not converge is left out of its satellite's line
        # alone; a satellite with fewer than two finite fixes gets NaN (no line to fit)
        coef = np.full((2, a.shape[0]), np.nan)
        for i in range(a.shape[0]):
            keep = finite[i]
            if keep.sum() >= 2:
                coef[:, i] = np.linalg.lstsq(design[keep], residual[i, keep], rcond=None)[0]
    value = coef[0] + p[:, -1]
    if not return_rate:
        return value
    return value, coef[1] + (p[:, -1] - p[:, -2]) / (t[-1] - t[-2])


# The fixes' own scatter about the fit where the navigation sigma is smaller (the mean
# elements' tesseral terms): the first pass's weights, which the residuals then replace.
SCATTER_FLOOR_M = 30.0


def fit_sma_angles(times_s, sma_m, arglat_rad, model_decay_m, sma_sigma_m: float = 0.0,
                   along_track_sigma_m: float = 0.0):
    """(semi-major axes (n,), arguments of latitude (n,)) at the last fix from the window's
    semi-major-axis fixes a (n, K), mean arguments of latitude u (n, K, unwrapped in time) and
    the model's predicted decay P (n, K): per satellite a(t) = A + P(t) - P(t_K) + D x, x = t -
    t_K (as `fit_sma_m`), and u(t) = r(t) + phi + nu' (A x + D x^2 / 2 + Q(t)), Q the integral
    of P - P(t_K) from t_K, nu' = -3/2 n / a the mean motion's sensitivity to a, r(t) the
    fleet's common motion (a free value per fix: only the satellites' differences of angle are
    fitted). Weighted least squares, the weights of each kind from its residuals (a second
    pass; the first from the sigmas, floored at SCATTER_FLOOR_M). The common motion leaves the
    fleet's mean of A, D to the semi-major axes alone and their differences to both, so the
    (3n x 3n) normal equations split into one 2 x 2 system for the mean and one 3 x 3 for every
    satellite's difference from it. NaNs when a fix is not finite or K < 3."""
    t = np.asarray(times_s, float)
    a = np.atleast_2d(np.asarray(sma_m, float))
    u = np.atleast_2d(np.asarray(arglat_rad, float))
    p = np.atleast_2d(np.asarray(model_decay_m, float))
    n_sat = a.shape[0]
    if t.size < 3 or not (np.all(np.isfinite(a)) and np.all(np.isfinite(u))):
        return np.full(n_sat, np.nan), np.full(n_sat, np.nan)
    x = t - t[-1]
    shape = p - p[:, -1:]
    # Q(t_k): the integral of the shape from t_K back to t_k (trapezoid on the fixes)
    steps = 0.5 * (shape[:, 1:] + shape[:, :-1]) * np.diff(t)
    q = -np.concatenate([np.cumsum(steps[:, ::-1], axis=1)[:, ::-1], np.zeros((n_sat, 1))], axis=1)
    a_mean = float(np.mean(a[:, -1]))
    nu_prime = -1.5 * math.sqrt(EARTH_MU_M3_S2 / a_mean**3) / a_mean
    h = np.stack([np.zeros_like(x), np.ones_like(x), x])  # (3, K) on (phi, A, D)
    g = np.stack([np.ones_like(x), nu_prime * x, 0.5 * nu_prime * x * x])
    y_a = a - shape
    y_u = u - nu_prime * q
    y_u = y_u - y_u.mean(axis=0, keepdims=True)  # the common motion eliminated
    hh, gg = h @ h.T, g @ g.T

    def solve(w_a: float, w_u: float):
        b = w_a * y_a @ h.T + w_u * y_u @ g.T  # (n, 3)
        mean = b.mean(axis=0)
        x_mean = np.zeros(3)
        x_mean[1:] = np.linalg.solve(w_a * hh[1:, 1:], mean[1:])
        dev = np.linalg.solve(w_a * hh + w_u * gg, (b - mean).T).T
        return x_mean[None, :] + dev  # (n, 3): phi, A, D

    def residual_rms(sol):
        ra = y_a - (sol[:, 1:2] + sol[:, 2:3] * x[None, :])
        model_u = sol[:, 0:1] + nu_prime * (sol[:, 1:2] * x + 0.5 * sol[:, 2:3] * x * x)
        ru = y_u - (model_u - model_u.mean(axis=0, keepdims=True))
        dof_a = max(ra.size - 2 * n_sat, 1)
        dof_u = max(ru.size - 3 * (n_sat - 1), 1)
        return math.sqrt(np.sum(ra * ra) / dof_a), math.sqrt(np.sum(ru * ru) / dof_u)

    s_a = max(float(sma_sigma_m), SCATTER_FLOOR_M)
    s_u = max(float(along_track_sigma_m), SCATTER_FLOOR_M) / a.mean(axis=1).mean()
    sol = solve(1.0 / s_a**2, 1.0 / s_u**2)
    s_a, s_u = residual_rms(sol)
    if s_a > 0 and s_u > 0:
        sol = solve(1.0 / s_a**2, 1.0 / s_u**2)
    return sol[:, 1], sol[:, 0]


__all__ = ["NavigationModel", "fit_sma_m", "fit_sma_angles"]
