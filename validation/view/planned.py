"""Planned phases beside achieved ones: a run folder's plan (`planned_trajectory.parquet`) on the
view's grid. Pure functions.

A plan is a DataFrame with columns `elapsed_s`, `satellite`, `arglat_deg` (the planned mean
argument of latitude) and, optionally, `sma_km` (the planned orbit radius): the tidy schema of
`planners.plan`, on the planner's own grid, however coarse (Li & Mason step one orbit, Sin 2017
days). Single angles cannot be interpolated there (a satellite turns ~360° per orbit), so
everything is built from the planned successive separations (`runs.comparison`), which move
slowly and are interpolated linearly onto the run's samples as `comparison.parquet` does.

Ghosts: where each satellite would be had the fleet kept the planned separations, on its own
achieved orbit. The plans' models are Keplerian (plan.py): their absolute phases drift from the
replay's by the J2 rate, degrees a day for every satellite alike, which would carry all ghosts
away from the fleet while saying nothing about the phasing. So the planned formation is centred
on the achieved one: each satellite's ghost is its achieved position turned about its orbit
normal by its planned-minus-achieved phase relative to the fleet (fleet mean removed), and put
at the planned radius when the plan has one.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from ..config.errors import InputError
from .fleet import Fleet, successive_separations_deg

PLANNED_COLUMNS = ("elapsed_s", "satellite", "arglat_deg")
TIME_TOLERANCE_S = 1e-6      # the plan's end on a sample of the run's grid still covers it


@dataclass(frozen=True)
class PlannedPhases:
    """The plan on (the window it covers of) the fleet's grid."""

    rows: np.ndarray              # indices into the fleet's time grid covered by the plan
    columns: np.ndarray           # fleet columns (satellites) the plan covers, fleet order
    separations_deg: np.ndarray   # (len(rows), len(columns) - 1) planned θ_i
    pairs: list[str]              # 'A-B' per separation column
    sma_km: np.ndarray | None     # (len(rows), len(columns)) planned radius, when planned


def planned_on_grid(planned: pd.DataFrame, fleet: Fleet) -> PlannedPhases | None:
    """The plan interpolated onto the fleet's samples where it covers every planned satellite;
    None when it covers none of them."""
    missing = [c for c in PLANNED_COLUMNS if c not in planned.columns]
    if missing:
        raise InputError("planned", f"missing column(s) {', '.join(missing)}",
                         f"give a DataFrame with columns {', '.join(PLANNED_COLUMNS)}")
    planned = planned.assign(satellite=planned["satellite"].astype(str))
    unknown = sorted(set(planned["satellite"]) - set(fleet.names))
    if unknown:
        raise InputError("planned.satellite", f"not in the run's fleet: {', '.join(unknown)}",
                         f"use the run's satellite names ({', '.join(fleet.names)})")
    columns = np.array([k for k, name in enumerate(fleet.names)
                        if name in set(planned["satellite"])], dtype=int)
    if len(columns) == 0:
        return None
    names = [fleet.names[k] for k in columns]

    def wide(column: str) -> pd.DataFrame:
        # the plan's steps at which every planned satellite has a value, fleet order
        table = planned.pivot(index="elapsed_s", columns="satellite", values=column)[names]
        return table.dropna().sort_index()

    arglat = wide("arglat_deg")
    t_plan = arglat.index.to_numpy(dtype=float)
    rows = np.flatnonzero((fleet.elapsed_s >= t_plan[0] - TIME_TOLERANCE_S)
                          & (fleet.elapsed_s <= t_plan[-1] + TIME_TOLERANCE_S))
    if len(rows) == 0:
        return None
    t = fleet.elapsed_s[rows]
    separations, pairs = successive_separations_deg(arglat.to_numpy(dtype=float), names)
    sma_km = None
    if "sma_km" in planned.columns:
        sma = wide("sma_km").reindex(arglat.index).to_numpy(dtype=float)
        sma_km = _interp_columns(t, t_plan, sma)
    return PlannedPhases(rows=rows, columns=columns,
                         separations_deg=_interp_columns(t, t_plan, separations),
                         pairs=pairs, sma_km=sma_km)


def _interp_columns(t: np.ndarray, t_plan: np.ndarray, values: np.ndarray) -> np.ndarray:
    out = np.empty((len(t), values.shape[1]))
    for k, column in enumerate(values.T):
        out[:, k] = np.interp(t, t_plan, column)
    return out


def phases_from_first_deg(separations_deg: np.ndarray) -> np.ndarray:
    """(T, n) u_k − u_0 from (T, n − 1) successive separations θ_i = u_i − u_{i+1}."""
    drop = -np.cumsum(separations_deg, axis=1)
    return np.concatenate([np.zeros((len(separations_deg), 1)), drop], axis=1)


def ghost_phase_errors_deg(fleet: Fleet, plan: PlannedPhases) -> np.ndarray:
    """(rows, columns) planned minus achieved phase of each satellite, relative to the fleet's
    mean phase: how far to turn each achieved position to put the fleet in the planned formation
    about the same centre."""
    achieved, _ = successive_separations_deg(
        fleet.arglat_mean_deg[plan.rows][:, plan.columns], [fleet.names[k] for k in plan.columns])
    error = phases_from_first_deg(plan.separations_deg) - phases_from_first_deg(achieved)
    return error - error.mean(axis=1, keepdims=True)


def ghost_positions_km(fleet: Fleet, plan: PlannedPhases) -> np.ndarray:
    """(rows, columns, 3) GCRF positions of the ghosts (module docstring)."""
    r = fleet.xyz_km[plan.rows][:, plan.columns]
    v = fleet.vxyz_km_s[plan.rows][:, plan.columns]
    normal = np.cross(r, v)
    normal /= np.linalg.norm(normal, axis=-1, keepdims=True)
    error = np.radians(ghost_phase_errors_deg(fleet, plan))[..., None]
    # Rodrigues about the orbit normal; the normal is perpendicular to r, so no axial term
    ghosts = r * np.cos(error) + np.cross(normal, r) * np.sin(error)
    if plan.sma_km is not None:
        ghosts *= (plan.sma_km / np.linalg.norm(ghosts, axis=-1))[..., None]
    return ghosts
