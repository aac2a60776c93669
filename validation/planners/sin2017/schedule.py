"""Area plans (satellites x days) as a UTC schedule table for replay (e.g. in Orekit)."""

from __future__ import annotations

from datetime import timedelta

import numpy as np
import pandas as pd

from ...config.timeutil import iso_utc, parse_utc

COLUMNS = ["satellite", "start_utc", "end_utc", "area_m2"]

# Days whose areas differ by less than this are one command: 1e-9 m^2 is far below any attitude
# actuator's resolution and absorbs the LP's unscaling round-off at the area bounds.
MERGE_TOL_M2 = 1e-9


def plan_to_schedule(u_m2: np.ndarray, epoch_utc: str, dt_s: float = 86400.0,
                     merge_tol_m2: float = MERGE_TOL_M2) -> pd.DataFrame:
    """One row per constant-area interval: satellite (0-based), start/end ISO 'Z', area_m2.

    Consecutive steps whose area stays within merge_tol_m2 of the interval's first step are
    merged; the interval keeps that first step's area.
    """
    u = np.asarray(u_m2, dtype=float)
    if u.ndim != 2:
        raise ValueError(f"u_m2 must be satellites x steps, got shape {u.shape}")
    epoch = parse_utc(epoch_utc)
    rows = []
    for sat, areas in enumerate(u):
        start = 0
        for k in range(1, len(areas) + 1):
            if k == len(areas) or abs(areas[k] - areas[start]) > merge_tol_m2:
                rows.append((sat, iso_utc(epoch + timedelta(seconds=start * dt_s)),
                             iso_utc(epoch + timedelta(seconds=k * dt_s)), float(areas[start])))
                start = k
    return pd.DataFrame(rows, columns=COLUMNS)


def schedule_to_plan(schedule: pd.DataFrame, epoch_utc: str, n_steps: int,
                     dt_s: float = 86400.0) -> np.ndarray:
    """Inverse of `plan_to_schedule` on the step grid (satellites x n_steps)."""
    epoch = parse_utc(epoch_utc)
    n_sat = int(schedule["satellite"].max()) + 1
    u = np.full((n_sat, n_steps), np.nan)
    for row in schedule.itertuples(index=False):
        k0 = round((parse_utc(row.start_utc) - epoch).total_seconds() / dt_s)
        k1 = round((parse_utc(row.end_utc) - epoch).total_seconds() / dt_s)
        u[row.satellite, k0:k1] = row.area_m2
    if np.isnan(u).any():
        raise ValueError("schedule leaves gaps on the step grid")
    return u
