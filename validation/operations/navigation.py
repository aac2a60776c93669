"""The navigation model: the truth's mean elements as orbit determination reports them.

The planner's state is an orbit-determination solution's mean elements, so the errors are put
on those: a radial error is an error of the mean semi-major axis, an along-track error one of
the mean argument of latitude (sigma / a rad); a cross-track error moves the orbit plane, which
neither planner family models, so it is drawn (the streams stay aligned whatever the sigmas)
and returned but changes nothing the planners read. Errors are independent per fix and
satellite, from one seeded numpy Generator: the same seed gives the same bits.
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
    _rng: np.random.Generator = field(init=False, repr=False)

    def __post_init__(self):
        if min(self.radial_sigma_m, self.along_track_sigma_m, self.cross_track_sigma_m) < 0:
            raise ValueError("navigation sigmas are >= 0")
        self._rng = np.random.default_rng(self.seed)

    @classmethod
    def from_block(cls, navigation) -> "NavigationModel":
        """From the schema's `operations.navigation` block."""
        return cls(navigation.radial_sigma_m, navigation.along_track_sigma_m,
                   navigation.cross_track_sigma_m, navigation.seed)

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


__all__ = ["NavigationModel"]
