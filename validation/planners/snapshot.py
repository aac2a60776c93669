"""What a planner replans from, and what a replan returns.

`FleetSnapshot` is the fleet as navigation reports it at one instant, in plain SI values: the
along-track angle of every satellite relative to satellite 0 (mean argument of latitude
differences, unwrapped, so a Sin 2017 ring of 105 satellites spans almost 2 pi), the mean
semi-major axes, and the areas in force. The planners' models live on their own spheres (Li &
Mason 6378.137 km, Sin 2017 6371 km) and start from the scenario's orbit, so the snapshot also
holds `sma_reference_m`, the same measurement of the fleet's deployment orbit: a model's radius
is its own start radius plus `sma_m - sma_reference_m`. The deployment snapshot
(`deployment_snapshot`) has every offset exactly zero, and a replan from it is today's plan.

`Replan` is the typed answer: a plan (areas on breaks, seconds from the snapshot instant), or
`infeasible` with the planner's reason; never a relaxed plan posing as the asked one.
`shortest_feasible_horizon_s` finds, by bisection with the planner's own feasibility test,
the shortest remaining horizon for which it does plan.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

PLANNED = "planned"
INFEASIBLE = "infeasible"


@dataclass(frozen=True)
class FleetSnapshot:
    """The fleet at `elapsed_s` (seconds since the scenario epoch), SI units, fleet order.

    `along_track_rad[0]` is 0; `along_track_rad[i]` is satellite i's mean argument of latitude
    minus satellite 0's, unwrapped (continuous since deployment; negative = behind)."""

    elapsed_s: float
    along_track_rad: np.ndarray
    sma_m: np.ndarray
    sma_reference_m: float
    area_m2: np.ndarray
    # the navigation's estimate of each satellite's drag relative to the planner's spacecraft
    # (operations.estimate.fit_drag_history): low-drag factor, high-drag authority; None: 1
    drag_low: np.ndarray | None = None
    drag_authority: np.ndarray | None = None

    def __post_init__(self):
        for name in ("along_track_rad", "sma_m", "area_m2", "drag_low", "drag_authority"):
            if getattr(self, name) is None:
                continue
            value = np.asarray(getattr(self, name), dtype=float)
            value.setflags(write=False)
            object.__setattr__(self, name, value)
        n = self.sma_m.size
        for name in ("drag_low", "drag_authority"):
            value = getattr(self, name)
            if value is not None and (value.shape != (n,) or not np.all(value > 0)):
                raise ValueError(f"a snapshot's {name} is one positive factor per satellite")
        if n < 2 or self.along_track_rad.shape != (n,) or self.area_m2.shape != (n,):
            raise ValueError("a snapshot needs one angle, semi-major axis and area per satellite "
                             f"(>= 2), got {self.along_track_rad.shape}, {self.sma_m.shape}, "
                             f"{self.area_m2.shape}")
        if not (np.all(np.isfinite(self.along_track_rad)) and np.all(self.sma_m > 0)
                and np.all(self.area_m2 > 0) and math.isfinite(self.elapsed_s)):
            raise ValueError("a snapshot's angles are finite and its radii and areas positive")

    @property
    def n_sat(self) -> int:
        return self.sma_m.size

    @property
    def sma_offset_m(self) -> np.ndarray:
        """Each satellite's mean semi-major axis minus the deployment orbit's."""
        return self.sma_m - self.sma_reference_m

    @property
    def separations_rad(self) -> np.ndarray:
        """Successive separations theta_i = phi_i - phi_{i+1} (Li & Mason's sign: the leader,
        satellite 0, ahead of the others, as drag puts the first-manoeuvring satellite)."""
        return self.along_track_rad[:-1] - self.along_track_rad[1:]


def deployment_snapshot(n_sat: int, sma_m: float, area_m2: float) -> FleetSnapshot:
    """The co-located fleet at the epoch: zero separations and offsets, nominal area."""
    return FleetSnapshot(0.0, np.zeros(n_sat), np.full(n_sat, float(sma_m)), float(sma_m),
                         np.full(n_sat, float(area_m2)))


@dataclass(frozen=True)
class Replan:
    """One replan's outcome. `breaks_s` (K+1,) from 0, seconds after the snapshot instant;
    `areas_m2` (n, K) on [breaks_s[k], breaks_s[k+1]); after the last break: nominal area.
    `status` is PLANNED or INFEASIBLE (then breaks and areas are None and `reason` says why);
    `solver` the solver's own status text; `info` the planner's numbers (plain values)."""

    status: str
    method: str
    horizon_s: float
    solver: str
    breaks_s: np.ndarray | None = None
    areas_m2: np.ndarray | None = None
    reason: str = ""
    solve_time_s: float = 0.0
    info: dict = field(default_factory=dict)

    def __post_init__(self):
        if self.status not in (PLANNED, INFEASIBLE):
            raise ValueError(f"status {self.status!r} is neither {PLANNED!r} nor {INFEASIBLE!r}")
        if self.status == PLANNED:
            if self.breaks_s is None or self.areas_m2 is None:
                raise ValueError("a planned replan has breaks and areas")
            if np.asarray(self.areas_m2).shape[1] != np.asarray(self.breaks_s).size - 1:
                raise ValueError("areas_m2 needs one column per interval between breaks")
        elif self.breaks_s is not None or self.areas_m2 is not None:
            raise ValueError("an infeasible replan has no plan: it is never relaxed into one")

    @property
    def feasible(self) -> bool:
        return self.status == PLANNED

    def area_at(self, t_s, nominal_m2: float) -> np.ndarray:
        """Areas (n, len(t_s)) at `t_s` seconds after the snapshot; nominal after the plan."""
        t = np.atleast_1d(np.asarray(t_s, dtype=float))
        k = np.searchsorted(self.breaks_s, t, side="right") - 1
        inside = (k >= 0) & (k < self.areas_m2.shape[1])
        out = np.full((self.areas_m2.shape[0], t.size), float(nominal_m2))
        out[:, inside] = self.areas_m2[:, k[inside]]
        return out


def shortest_feasible_horizon_s(feasible: Callable[[float], bool], low_s: float, high_s: float,
                                step_s: float) -> float | None:
    """The shortest horizon in (low_s, high_s], low_s plus a whole number of `step_s`, for which
    `feasible(horizon_s)` holds, by bisection; None when even `high_s` is infeasible. `low_s` is
    the horizon already proven infeasible. Assumes feasibility is monotone in the horizon, as
    in the planners' models: a longer horizon can fly the shorter one's plan and then hold the
    formation, which the terminal constraints accept once rates are matched."""
    lo = 0
    hi = int(math.floor((high_s - low_s) / step_s + 1e-9))
    if hi < 1 or not feasible(low_s + hi * step_s):
        return None
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if feasible(low_s + mid * step_s):
            hi = mid
        else:
            lo = mid
    return low_s + hi * step_s


__all__ = ["FleetSnapshot", "Replan", "PLANNED", "INFEASIBLE", "deployment_snapshot",
           "shortest_feasible_horizon_s"]
