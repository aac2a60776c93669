"""One density case of a run table as time × satellite arrays: what the logger sends in bulk.

Rerun's `send_columns` wants one contiguous array per component, so the long table
(one row per satellite × sample) is reshaped once here instead of being grouped per satellite.
Pure functions of pandas frames and numpy arrays.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from ..runs import comparison

# (T, N) columns taken from the table as they are; units are in the names
_WIDE = ("sma_mean_km", "area_m2", "density_kg_m3", "arglat_mean_deg")


@dataclass(frozen=True)
class Fleet:
    """One case on a common time grid; arrays are (T,) or (T, N[, 3]), satellites in fleet order."""

    case: str
    names: list[str]
    sat_index: np.ndarray
    elapsed_s: np.ndarray
    time_utc: np.ndarray          # datetime64[ns], UTC without a zone: what Rerun's timestamps take
    xyz_km: np.ndarray            # GCRF
    sma_mean_km: np.ndarray
    area_m2: np.ndarray
    density_kg_m3: np.ndarray
    arglat_mean_deg: np.ndarray
    vxyz_km_s: np.ndarray | None = None   # only for planned ghosts: 3 more columns to reshape

    @property
    def n_times(self) -> int:
        return len(self.elapsed_s)

    @property
    def n_sats(self) -> int:
        return len(self.names)

    def rows(self, keep: np.ndarray) -> "Fleet":
        """The same fleet on a subset of the time grid (`keep`: indices or a boolean mask)."""
        fields = {k: v[keep] for k, v in vars(self).items()
                  if isinstance(v, np.ndarray) and k != "sat_index"}
        return Fleet(case=self.case, names=self.names, sat_index=self.sat_index,
                     **{"vxyz_km_s": None, **fields})


def fleet_from_table(case_traj: pd.DataFrame, *, velocities: bool = False) -> Fleet:
    """Reshape one case of a trajectory table; every satellite must share one time grid
    (replay samples all of them at the same instants)."""
    if case_traj.empty:
        raise ValueError("empty trajectory table")
    cases = pd.unique(case_traj["case"])
    if len(cases) != 1:
        raise ValueError(f"expected one density case, got {list(cases)}")
    if not _satellite_major(case_traj):
        case_traj = case_traj.sort_values(["sat_index", "elapsed_s"], kind="stable")
    sat = case_traj["sat_index"].to_numpy()
    starts = np.flatnonzero(np.r_[True, sat[1:] != sat[:-1]])
    n = len(starts)
    if len(case_traj) % n:
        raise ValueError("satellites have different numbers of samples")
    t_count = len(case_traj) // n
    grid = case_traj["elapsed_s"].to_numpy().reshape(n, t_count)
    if not np.all(grid == grid[:1]):
        raise ValueError("satellites are not sampled on one time grid")

    def wide(column: str) -> np.ndarray:
        return np.ascontiguousarray(case_traj[column].to_numpy(dtype=float).reshape(n, t_count).T)

    def vectors_km(columns: tuple[str, str, str]) -> np.ndarray:
        out = np.empty((t_count, n, 3))
        for k, column in enumerate(columns):
            out[:, :, k] = case_traj[column].to_numpy(dtype=float).reshape(n, t_count).T
        out *= 1e-3
        return out

    times = case_traj["time_utc"].iloc[:t_count]
    time_utc = times.dt.tz_convert("UTC").dt.tz_localize(None).to_numpy().astype("datetime64[ns]")
    return Fleet(
        case=str(cases[0]), names=[str(v) for v in case_traj["satellite"].iloc[starts]],
        sat_index=sat[starts].astype(int), elapsed_s=grid[0].astype(float), time_utc=time_utc,
        xyz_km=vectors_km(("x_m", "y_m", "z_m")),
        vxyz_km_s=vectors_km(("vx_m_s", "vy_m_s", "vz_m_s")) if velocities else None,
        **{c: wide(c) for c in _WIDE})


def _satellite_major(case_traj: pd.DataFrame) -> bool:
    """Rows in blocks of one satellite each, in fleet order, each block in time order: how
    replay writes them, so the (costly) sort can be skipped."""
    sat = case_traj["sat_index"].to_numpy()
    starts = np.flatnonzero(np.r_[True, sat[1:] != sat[:-1]])
    n = len(starts)
    if len(sat) % n or np.any(np.diff(sat[starts]) <= 0):
        return False
    t_count = len(sat) // n
    if np.any(starts != np.arange(n) * t_count):
        return False
    t = case_traj["elapsed_s"].to_numpy().reshape(n, t_count)
    return bool(np.all(np.diff(t[0]) > 0) and np.all(t == t[:1]))


def fleets_from_table(traj: pd.DataFrame, cases: list[str], *, velocities: bool = False) -> list[Fleet]:
    return [fleet_from_table(case_rows(traj, label), velocities=velocities) for label in cases]


def case_rows(traj: pd.DataFrame, case: str) -> pd.DataFrame:
    """One case's rows; a slice, not a copy, when they are contiguous (replay writes them so):
    a 10⁷-row table is ~2 GB."""
    rows = np.flatnonzero((traj["case"] == case).to_numpy())
    if len(rows) == 0:
        raise ValueError(f"no rows for case {case!r}")
    if rows[-1] - rows[0] + 1 == len(rows):
        return traj.iloc[rows[0]:rows[-1] + 1]
    return traj.iloc[rows]


def decimation_rows(n_times: int, decimate: int) -> np.ndarray:
    """Every `decimate`-th sample, and always the last one, so a view ends where the run ends."""
    if decimate < 1:
        raise ValueError("decimate must be >= 1")
    keep = np.arange(0, n_times, decimate)
    return keep if keep[-1] == n_times - 1 else np.append(keep, n_times - 1)


def successive_separations_deg(arglat_deg: np.ndarray, names: list[str]) -> tuple[np.ndarray, list[str]]:
    """(T, N-1) θ_i = u_i − u_{i+1} from (T, N) angles of the satellites `names` (fleet order),
    and the pairs 'A-B': runs.comparison's definition, which also holds on a decimated or a
    planner's coarse grid (the difference moves slowly where single angles no longer unwrap)."""
    table = comparison.successive_separations_deg(pd.DataFrame(arglat_deg, columns=names))
    return table.to_numpy(), list(table.columns)


def change_rows(values: np.ndarray) -> np.ndarray:
    """Rows where any column differs from the previous row, plus the first: where a
    piecewise-constant quantity (drag area, and so the drag-mode colour) has to be logged."""
    changed = np.any(values[1:] != values[:-1], axis=tuple(range(1, values.ndim)))
    return np.concatenate([[0], np.flatnonzero(changed) + 1])
