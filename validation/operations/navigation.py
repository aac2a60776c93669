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
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..planners.snapshot import FleetSnapshot


@dataclass
class NavigationModel:
    """1-sigma errors in metres (radial, along-track, cross-track) and the stream's seed."""

    radial_sigma_m: float = 0.0
    along_track_sigma_m: float = 0.0
    cross_track_sigma_m: float = 0.0
    seed: int = 0
    fit_window_h: float = 0.0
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
                   navigation.cross_track_sigma_m, navigation.seed, navigation.fit_window_h)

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
                       model_decay_m, sma_reference_m: float, area_m2) -> tuple[FleetSnapshot, np.ndarray]:
        """`observe` from a window of fixes: `times_s` (K,) ending at `elapsed_s`, the truth's
        mean semi-major axes there (n, K), and the planner's predicted decay over them (n, K,
        scaled; `fit_sma_m`). Every fix gets its own errors (K draws of (n, 3)); the angle is
        the last fix's, the semi-major axis the fit's. Returns the last fix's errors (n, 3)."""
        t = np.asarray(times_s, float)
        sma = np.atleast_2d(np.asarray(sma_samples_m, float))
        err = self._rng.standard_normal((t.size, sma.shape[0], 3)) * np.array(
            [self.radial_sigma_m, self.along_track_sigma_m, self.cross_track_sigma_m])
        fitted = fit_sma_m(t, sma + err[:, :, 0].T, model_decay_m)
        du = err[-1, :, 1] / fitted
        angles = np.asarray(along_track_rad, float) + du - du[0]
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


__all__ = ["NavigationModel", "fit_sma_m"]
