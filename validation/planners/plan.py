"""What every planner hands over: `PlanResult`, and one tidy schema for its prediction.

Planned trajectory (`PlanResult.trajectory`, checked by `check_planned_trajectory`): long and
tidy, one row per planner time step x satellite, sorted by `sat_index`, then `elapsed_s`, every
satellite at every time step:

============== ======================= ===================================================
column         dtype                   meaning
============== ======================= ===================================================
time_utc       datetime64[ns, UTC]     epoch + elapsed_s (planners know no leap seconds)
elapsed_s      float64                 seconds since the scenario epoch
satellite      str (object)            the fleet's name, ``scenario.fleet.members()[k].name``
sat_index      int32                   k, the satellite's place in the fleet
arglat_deg     float64                 planned mean argument of latitude, degrees in [0, 360)
sma_km         float64                 planned mean semi-major axis (orbit radius), km
area_m2        float64                 commanded drag area from this step on, m^2
============== ======================= ===================================================

`arglat_deg` has the definition of the replay's achieved `arglat_mean_deg`: absolute, wrapped
to [0, 360). It is the fleet's common initial argument of latitude (`fleet.orbit.
arg_latitude_deg`) plus the along-track angle the planner's model integrates, mean motion
included (Li & Mason: the Taylor phase phi_k, or the optimal-control separations theta_i =
phi_i - phi_{i+1} summed below satellite 0's integrated mean motion; Sin 2017: theta_i =
omega_base t + dtheta_i). The papers' models are Keplerian: beside a replay the absolute angle
drifts by the J2 secular rate they ignore (degrees per day, the same for every satellite; with
`planner.options.j2_drift` the models carry it), so compare *differences* between satellites
(successive separations), as `runs.comparison` does.

`sma_km` is the radius of the model's circular orbit: Li & Mason's mu / v^2; Sin 2017's
r_earth + altitude on its own 6371 km sphere, which starts at the scenario's semi-major axis, so
the planned *drop* in km is the model's. The last row of each satellite holds the area in force
right after the plan's last step (the nominal area once the plan has ended).

Planned schedule (`PlanResult.schedule_table`, `planned_schedule`): one row per constant-area
interval, `satellite` (name), `sat_index` (int32), `start_utc`, `end_utc` (datetime64[ns, UTC]),
`area_m2`, sorted by `sat_index`, then `start_utc`. `PlanResult.schedule` stays the table
`config.schedule.intervals_from_frame` reads (0-based index, ISO strings).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from datetime import datetime
from typing import Sequence

import numpy as np
import pandas as pd

from ..config.constants import EARTH_MU_M3_S2
from ..config.timeutil import parse_utc

TRAJECTORY_COLUMNS = ("time_utc", "elapsed_s", "satellite", "sat_index", "arglat_deg", "sma_km",
                      "area_m2")
SCHEDULE_COLUMNS = ("satellite", "sat_index", "start_utc", "end_utc", "area_m2")
_FLOAT = np.dtype("float64")
_INDEX = np.dtype("int32")
_UTC = pd.DatetimeTZDtype("ns", "UTC")
# time_utc is epoch + elapsed_s rounded to the nanosecond; allow a microsecond of float error
_TIME_TOL_NS = 1000


class PlannedTrajectoryError(ValueError):
    """A planned trajectory or schedule that breaks the schema; the message lists every fault."""


@dataclass
class PlanResult:
    """One plan. `schedule` and `planned` keep their historical shapes (replay and the paper
    tables read them); `trajectory` is the tidy planned trajectory of the module docstring."""

    method: str
    schedule: pd.DataFrame  # satellite (0-based int), start_utc, end_utc (ISO 'Z'), area_m2
    planned: pd.DataFrame  # the planner's own frame (method-specific columns, time_s first)
    plan: object = None  # the planner's native result, for tables and figures
    info: dict = field(default_factory=dict)
    detail: object = None  # e.g. the SBB search with its utility-versus-t1 curve
    trajectory: pd.DataFrame | None = None  # TRAJECTORY_COLUMNS, see check_planned_trajectory

    def schedule_table(self, scenario=None) -> pd.DataFrame:
        """The tidy planned schedule (SCHEDULE_COLUMNS), satellite names from `scenario`'s
        fleet or, without one, from `trajectory`."""
        if scenario is not None:
            names = [m.name for m in scenario.fleet.members()]
        elif self.trajectory is not None:
            names = self.trajectory.drop_duplicates("sat_index").sort_values("sat_index")[
                "satellite"].tolist()
        else:
            raise ValueError("schedule_table needs the scenario (this plan has no trajectory)")
        return planned_schedule(self.schedule, names)


def _epoch(epoch_utc: str | datetime) -> np.datetime64:
    value = parse_utc(epoch_utc) if isinstance(epoch_utc, str) else epoch_utc
    return np.datetime64(pd.Timestamp(value).tz_convert("UTC").tz_localize(None), "ns")


def _utc(epoch: np.datetime64, elapsed_s: np.ndarray) -> pd.DatetimeIndex:
    offset = np.round(np.asarray(elapsed_s, dtype=float) * 1e9).astype("int64")
    return pd.DatetimeIndex(epoch + offset.astype("timedelta64[ns]")).tz_localize("UTC")


def wrap_deg(angle_deg) -> np.ndarray:
    """Angles in [0, 360) (np.mod alone returns 360.0 for tiny negative angles)."""
    out = np.mod(np.asarray(angle_deg, dtype=float), 360.0)
    return np.where(out >= 360.0, 0.0, out)


def trajectory_frame(epoch_utc: str | datetime, names: Sequence[str], elapsed_s, arglat_deg,
                     sma_km, area_m2) -> pd.DataFrame:
    """The tidy planned trajectory from per-satellite arrays.

    `elapsed_s` (K,) seconds since the epoch, strictly increasing; `arglat_deg` (n, K) absolute
    degrees (any turn count: wrapped here), `sma_km` (n, K), `area_m2` (n, K) the area in force
    from each sample on; `names` the fleet's n names in fleet order.
    """
    t = np.asarray(elapsed_s, dtype=float)
    u, a, s = (np.atleast_2d(np.asarray(x, dtype=float)) for x in (arglat_deg, sma_km, area_m2))
    n, k = len(names), t.size
    for label, x in (("arglat_deg", u), ("sma_km", a), ("area_m2", s)):
        if x.shape != (n, k):
            raise ValueError(f"{label} has shape {x.shape}, not (satellites, samples) = {(n, k)}")
    return pd.DataFrame({
        "time_utc": _utc(_epoch(epoch_utc), np.tile(t, n)),
        "elapsed_s": np.tile(t, n),
        "satellite": pd.Series(np.repeat(np.asarray(list(names), dtype=object), k), dtype=object),
        "sat_index": np.repeat(np.arange(n, dtype=_INDEX), k),
        "arglat_deg": wrap_deg(u).ravel(),
        "sma_km": a.ravel(),
        "area_m2": s.ravel(),
    }, columns=list(TRAJECTORY_COLUMNS))


def _is_text(column: pd.Series) -> bool:
    if isinstance(column.dtype, pd.StringDtype):
        return True
    return column.dtype == object and all(isinstance(v, str) for v in column)


def _names_by_index(frame: pd.DataFrame, faults: list[str], satellites) -> list[str] | None:
    pairs = frame[["sat_index", "satellite"]].drop_duplicates()
    n = int(frame["sat_index"].nunique())
    if len(pairs) != n or pairs["satellite"].nunique() != n:
        faults.append("satellite and sat_index do not name each other one to one")
        return None
    index = np.sort(pairs["sat_index"].to_numpy())
    if not np.array_equal(index, np.arange(n)):
        faults.append(f"sat_index is not 0 ... {n - 1}")
        return None
    names = pairs.sort_values("sat_index")["satellite"].tolist()
    if satellites is not None and names != list(satellites):
        faults.append(f"satellites {names[:5]}... are not the fleet's {list(satellites)[:5]}...")
    return names


def check_planned_trajectory(frame: pd.DataFrame, satellites: Sequence[str] | None = None) -> pd.DataFrame:
    """`frame` if it follows the planned-trajectory schema (module docstring), else raise
    PlannedTrajectoryError listing every fault: columns (exactly TRAJECTORY_COLUMNS, in order),
    dtypes, finite values, arglat in [0, 360), positive sma and area, sorted by sat_index then
    strictly increasing elapsed_s >= 0, every satellite at every time, time_utc = epoch +
    elapsed_s, names unique per index (and equal to `satellites`, in fleet order, if given).

    >>> t = trajectory_frame("2014-02-11T00:00:00Z", ["a", "b"], [0.0, 60.0],
    ...                      [[0.0, 3.8], [359.0, 362.8]], [[6778.0] * 2] * 2, [[0.0371] * 2] * 2)
    >>> check_planned_trajectory(t, ["a", "b"])["arglat_deg"].round(1).tolist()
    [0.0, 3.8, 359.0, 2.8]
    """
    if not isinstance(frame, pd.DataFrame):
        raise PlannedTrajectoryError(f"a planned trajectory is a DataFrame, not {type(frame).__name__}")
    faults: list[str] = []
    if tuple(frame.columns) != TRAJECTORY_COLUMNS:
        raise PlannedTrajectoryError(f"columns are {list(frame.columns)}, not {list(TRAJECTORY_COLUMNS)}")
    if frame.empty:
        raise PlannedTrajectoryError("a planned trajectory has rows")
    if frame["time_utc"].dtype != _UTC:
        faults.append(f"time_utc is {frame['time_utc'].dtype}, not datetime64[ns, UTC]")
    for name in ("elapsed_s", "arglat_deg", "sma_km", "area_m2"):
        if frame[name].dtype != _FLOAT:
            faults.append(f"{name} is {frame[name].dtype}, not float64")
        elif not np.all(np.isfinite(frame[name].to_numpy())):
            faults.append(f"{name} has NaN or infinite values")
    if frame["sat_index"].dtype != _INDEX:
        faults.append(f"sat_index is {frame['sat_index'].dtype}, not int32")
    if not _is_text(frame["satellite"]):
        faults.append("satellite is not text (the fleet's names)")
    if faults:
        raise PlannedTrajectoryError("; ".join(faults))

    u = frame["arglat_deg"].to_numpy()
    if np.any((u < 0) | (u >= 360)):
        faults.append("arglat_deg is outside [0, 360)")
    if np.any(frame["sma_km"].to_numpy() <= 0):
        faults.append("sma_km is not positive")
    if np.any(frame["area_m2"].to_numpy() <= 0):
        faults.append("area_m2 is not positive")
    names = _names_by_index(frame, faults, satellites)
    if names is not None:
        n = len(names)
        if len(frame) % n:
            faults.append("not every satellite has every time step")
        else:
            idx = frame["sat_index"].to_numpy().reshape(n, -1)
            t = frame["elapsed_s"].to_numpy().reshape(n, -1)
            if not np.all(idx == np.arange(n)[:, None]):
                faults.append("rows are not sorted by sat_index (then elapsed_s)")
            elif not np.all(t == t[:1]):
                faults.append("not every satellite has every time step")
            elif np.any(np.diff(t[0]) <= 0):
                faults.append("elapsed_s does not increase strictly within a satellite")
            elif t[0, 0] < 0:
                faults.append("elapsed_s starts before the epoch")
    if not faults:
        ns = frame["time_utc"].dt.tz_localize(None).to_numpy().astype("datetime64[ns]").astype("int64")
        epoch_ns = ns - np.round(frame["elapsed_s"].to_numpy() * 1e9).astype("int64")
        if np.ptp(epoch_ns) > _TIME_TOL_NS:
            faults.append("time_utc is not epoch + elapsed_s")
    if faults:
        raise PlannedTrajectoryError("; ".join(faults))
    return frame


def planned_schedule(schedule: pd.DataFrame, names: Sequence[str]) -> pd.DataFrame:
    """Tidy schedule (SCHEDULE_COLUMNS) from a `PlanResult.schedule` table (0-based
    `satellite`, ISO `start_utc`/`end_utc`, `area_m2`) and the fleet's names."""
    names = list(names)
    index = schedule["satellite"].to_numpy().astype(_INDEX)
    if np.any((index < 0) | (index >= len(names))):
        raise PlannedTrajectoryError(f"schedule names satellites outside 0 ... {len(names) - 1}")
    table = pd.DataFrame({
        "satellite": pd.Series([names[k] for k in index], dtype=object),
        "sat_index": index,
        "start_utc": pd.to_datetime(schedule["start_utc"].astype(str).to_numpy(), utc=True, format="ISO8601").as_unit("ns"),
        "end_utc": pd.to_datetime(schedule["end_utc"].astype(str).to_numpy(), utc=True, format="ISO8601").as_unit("ns"),
        "area_m2": schedule["area_m2"].to_numpy(dtype=float),
    }, columns=list(SCHEDULE_COLUMNS))
    table = table.sort_values(["sat_index", "start_utc"], kind="stable").reset_index(drop=True)
    return check_planned_schedule(table, names)


def check_planned_schedule(frame: pd.DataFrame, satellites: Sequence[str] | None = None) -> pd.DataFrame:
    """`frame` if it follows the planned-schedule schema (module docstring): columns, dtypes,
    start < end, positive areas, sorted by sat_index then start_utc, no overlap within a
    satellite; else PlannedTrajectoryError."""
    if tuple(frame.columns) != SCHEDULE_COLUMNS:
        raise PlannedTrajectoryError(f"columns are {list(frame.columns)}, not {list(SCHEDULE_COLUMNS)}")
    faults = []
    for name in ("start_utc", "end_utc"):
        if frame[name].dtype != _UTC:
            faults.append(f"{name} is {frame[name].dtype}, not datetime64[ns, UTC]")
    if frame["sat_index"].dtype != _INDEX:
        faults.append(f"sat_index is {frame['sat_index'].dtype}, not int32")
    if frame["area_m2"].dtype != _FLOAT or not np.all(frame["area_m2"].to_numpy() > 0):
        faults.append("area_m2 is not positive float64")
    if not _is_text(frame["satellite"]):
        faults.append("satellite is not text (the fleet's names)")
    if faults:
        raise PlannedTrajectoryError("; ".join(faults))
    if satellites is not None:
        names = list(satellites)
        if any(names[k] != s for k, s in zip(frame["sat_index"], frame["satellite"])):
            faults.append("satellite names do not match sat_index in the fleet")
    if not (frame["start_utc"] < frame["end_utc"]).all():
        faults.append("an interval does not end after it starts")
    for _, rows in frame.groupby("sat_index", sort=False):
        if not rows["start_utc"].is_monotonic_increasing or (
                rows["start_utc"].iloc[1:].to_numpy() < rows["end_utc"].iloc[:-1].to_numpy()).any():
            faults.append("intervals of one satellite overlap or are not sorted by start_utc")
            break
    if not frame["sat_index"].is_monotonic_increasing:
        faults.append("rows are not sorted by sat_index")
    if faults:
        raise PlannedTrajectoryError("; ".join(faults))
    return frame


def wide(frame: pd.DataFrame, column: str) -> pd.DataFrame:
    """elapsed_s x satellite table of one column of a planned trajectory, fleet order."""
    names = frame.drop_duplicates("sat_index").sort_values("sat_index")["satellite"].tolist()
    return frame.pivot(index="elapsed_s", columns="satellite", values=column)[names]


def arglat_unwrapped_deg(frame: pd.DataFrame) -> pd.DataFrame:
    """The planned argument of latitude of each satellite, continuous in time (elapsed_s x
    satellite, degrees), on any time grid: between samples the turns are counted from the mean
    motion sqrt(mu / a^3) of the planned `sma_km` (trapezoid), so daily planner steps (~15
    revolutions) unwrap as well as one-minute ones. Needs the model's advance over a step to be
    within 180 deg of that estimate (true of both planner families by many orders)."""
    u = wide(frame, "arglat_deg")
    a_m = wide(frame, "sma_km").to_numpy() * 1e3
    t = u.index.to_numpy()
    n_deg_s = np.degrees(np.sqrt(EARTH_MU_M3_S2 / a_m**3))
    expected = 0.5 * (n_deg_s[1:] + n_deg_s[:-1]) * np.diff(t)[:, None]
    step = np.diff(u.to_numpy(), axis=0)
    step = expected + (np.mod(step - expected + 180.0, 360.0) - 180.0)
    out = np.vstack([u.to_numpy()[:1], u.to_numpy()[:1] + np.cumsum(step, axis=0)])
    return pd.DataFrame(out, index=u.index, columns=u.columns)


__all__ = ["PlanResult", "PlannedTrajectoryError", "TRAJECTORY_COLUMNS", "SCHEDULE_COLUMNS",
           "trajectory_frame", "check_planned_trajectory", "planned_schedule",
           "check_planned_schedule", "arglat_unwrapped_deg", "wide", "wrap_deg"]
