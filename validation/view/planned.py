"""Planned phases beside achieved ones: the hook planners fill in.

A plan is a DataFrame with columns `elapsed_s`, `satellite`, `arglat_deg` (the planned mean
argument of latitude, any time grid dense enough to unwrap: under ~45 min between samples at
400 km). It is put on the run's grid, turned into successive separations with the same
definition as the achieved ones, and into "ghost" positions: the achieved position turned about
the achieved orbit normal by the phase error, i.e. where the satellite would be on its real orbit
had it kept the planned phase. Pure functions.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from ..config.errors import InputError
from ..runs import metrics
from .fleet import Fleet

PLANNED_COLUMNS = ("elapsed_s", "satellite", "arglat_deg")


@dataclass(frozen=True)
class PlannedPhases:
    """Planned mean argument of latitude on (a window of) the fleet's grid."""

    rows: np.ndarray           # indices into the fleet's time grid covered by the plan
    columns: np.ndarray        # fleet columns (satellites) the plan covers, fleet order
    arglat_deg: np.ndarray     # (len(rows), len(columns)), unwrapped


def planned_on_grid(planned: pd.DataFrame, fleet: Fleet) -> PlannedPhases | None:
    """The plan interpolated onto the fleet's samples where it covers every planned satellite;
    None when it covers none of them."""
    missing = [c for c in PLANNED_COLUMNS if c not in planned.columns]
    if missing:
        raise InputError("planned", f"missing column(s) {', '.join(missing)}",
                         f"give a DataFrame with columns {', '.join(PLANNED_COLUMNS)}")
    by_sat = {str(k): g.sort_values("elapsed_s") for k, g in planned.groupby("satellite")}
    unknown = sorted(set(by_sat) - set(fleet.names))
    if unknown:
        raise InputError("planned.satellite", f"not in the run's fleet: {', '.join(unknown)}",
                         f"use the run's satellite names ({', '.join(fleet.names)})")
    columns = np.array([k for k, name in enumerate(fleet.names) if name in by_sat], dtype=int)
    if len(columns) == 0:
        return None
    plans = [by_sat[fleet.names[k]] for k in columns]
    start = max(p["elapsed_s"].iloc[0] for p in plans)
    end = min(p["elapsed_s"].iloc[-1] for p in plans)
    rows = np.flatnonzero((fleet.elapsed_s >= start) & (fleet.elapsed_s <= end))
    if len(rows) == 0:
        return None
    t = fleet.elapsed_s[rows]
    u = np.stack([np.interp(t, p["elapsed_s"].to_numpy(float),
                            metrics.unwrapped_deg(p["arglat_deg"].to_numpy(float)))
                  for p in plans], axis=1)
    return PlannedPhases(rows=rows, columns=columns, arglat_deg=u)


def ghost_positions_km(fleet: Fleet, plan: PlannedPhases) -> np.ndarray:
    """(rows, columns, 3) GCRF positions at the planned phase on each achieved orbit."""
    r = fleet.xyz_km[plan.rows][:, plan.columns]
    v = fleet.vxyz_km_s[plan.rows][:, plan.columns]
    normal = np.cross(r, v)
    normal /= np.linalg.norm(normal, axis=-1, keepdims=True)
    error_deg = plan.arglat_deg - fleet.arglat_mean_deg[plan.rows][:, plan.columns]
    error = np.radians((error_deg + 180.0) % 360.0 - 180.0)[..., None]
    # Rodrigues about the orbit normal; the normal is perpendicular to r, so no axial term
    return r * np.cos(error) + np.cross(normal, r) * np.sin(error)
