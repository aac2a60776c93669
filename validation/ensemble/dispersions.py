"""A `monte_carlo` block's draws, from its seed alone (pure numpy).

Each member m draws from its own streams, `np.random.SeedSequence(seed, spawn_key=(m, s))`
(the children `SeedSequence(seed).spawn(...)` would give, without the spawn counter): so a
member's values depend neither on the number of members nor on the thread, worker or order in
which members run, and adding satellites or days changes no other stream. Streams and the
order of draws within each:

* s = 0: the member's density scale: one standard normal z, scale = exp(scale_log_sigma z);
* s = 1: the Gauss-Markov multiplier: one standard normal per step (x_0 = sigma w_0,
  x_(j+1) = phi x_j + sqrt(1 - phi²) sigma w_(j+1)), multiplier exp(x_j);
* s = (2, k) for fleet member k: a uniform for the C_D scale, a uniform for the high-drag
  area scale, then three standard normals (radial, along-track, cross-track position error).

Every draw is made whatever its sigma or range, so switching one dispersion on or off leaves
the others' values unchanged; a sigma of 0 or a range [1, 1] gives exactly 1 (or 0 m).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

_DAY = 86400.0


@dataclass(frozen=True)
class SatelliteDraw:
    drag_coefficient_scale: float
    high_drag_area_scale: float
    offset_rtn_m: tuple[float, float, float]  # radial, along-track, cross-track position error

    @property
    def moves_state(self) -> bool:
        return any(x != 0 for x in self.offset_rtn_m)


@dataclass(frozen=True)
class MemberDraw:
    """One member's dispersions: plain values, so a Dask worker gets them as they are."""

    member: int
    density_scale: float
    multiplier_step_s: float
    density_multipliers: tuple[float, ...]  # m_j on [j step, (j + 1) step)
    satellites: tuple[SatelliteDraw, ...]


def _stream(seed: int, *key: int) -> np.random.Generator:
    return np.random.default_rng(np.random.SeedSequence(seed, spawn_key=key))


def gauss_markov_log(w: np.ndarray, sigma: float, phi: float) -> np.ndarray:
    """x_j of the stationary first-order Gauss-Markov process from standard normals w."""
    x = np.empty(len(w))
    if len(w):
        x[0] = sigma * w[0]
    gain = sigma * math.sqrt(max(1.0 - phi * phi, 0.0))
    for j in range(1, len(w)):
        x[j] = phi * x[j - 1] + gain * w[j]
    return x


def _uniform(u: float, bounds) -> float:
    low, high = bounds
    return float(low) if low == high else float(low + (high - low) * u)


def sample_member(block, member: int, n_satellites: int, duration_days: float) -> MemberDraw:
    """Member `member`'s draws for a `config.scenario.MonteCarlo` block, a fleet of
    `n_satellites` and a run of `duration_days` (module docstring: streams and order)."""
    d = block.density
    z = _stream(block.seed, member, 0).standard_normal()
    step_s = d.markov_step_days * _DAY
    steps = max(1, math.ceil(duration_days * _DAY / step_s - 1e-9))
    w = _stream(block.seed, member, 1).standard_normal(steps)
    phi = math.exp(-d.markov_step_days / d.markov_correlation_days)
    multipliers = np.exp(gauss_markov_log(w, d.markov_log_sigma, phi))
    sigma = block.initial_state_sigma
    sats = []
    for k in range(n_satellites):
        rng = _stream(block.seed, member, 2, k)
        u_cd, u_area = rng.random(2)
        e = rng.standard_normal(3)
        offset = (float(sigma.radial_m * e[0]), float(sigma.along_track_m * e[1]),
                  float(sigma.cross_track_m * e[2]))
        sats.append(SatelliteDraw(_uniform(u_cd, block.drag_coefficient_scale_range),
                                  _uniform(u_area, block.high_drag_area_scale_range),
                                  tuple(0.0 if x == 0 else x for x in offset)))
    return MemberDraw(member, float(math.exp(d.scale_log_sigma * z)), step_s,
                      tuple(float(m) for m in multipliers), tuple(sats))


def draw_columns(draw: MemberDraw, sat_index: int) -> dict:
    """The values a member's row in ensemble.parquet records for one satellite."""
    s = draw.satellites[sat_index]
    m = np.asarray(draw.density_multipliers)
    return {"density_scale": draw.density_scale,
            "density_multiplier_mean": float(m.mean()), "density_multiplier_min": float(m.min()),
            "density_multiplier_max": float(m.max()),
            "density_multipliers": list(draw.density_multipliers),
            "drag_coefficient_scale": s.drag_coefficient_scale,
            "high_drag_area_scale": s.high_drag_area_scale,
            "radial_error_m": s.offset_rtn_m[0], "along_track_error_m": s.offset_rtn_m[1],
            "cross_track_error_m": s.offset_rtn_m[2]}
