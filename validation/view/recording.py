"""Send a run to a Rerun recording stream in bulk (`send_columns`, one call per component).

Logging row by row costs ~100 µs per call; a 105-satellite, 71-day fleet at 60 s is 10⁷ samples,
so everything here is shaped as whole columns: one Points3D entity per density case with one
point per satellite in every row, and one Scalars entity per quantity and case with one column
per satellite. Positions in km (Rerun stores float32: under 0.5 m at orbit radius), times on a
UTC timestamp timeline and an `elapsed` duration timeline.
"""

from __future__ import annotations

from typing import Callable

import numpy as np
import pandas as pd
import pyarrow as pa
import rerun as rr

from ..config.errors import InputError
from ..runs.folder import load_planned
from . import paths
from .blueprint import Extent, default_blueprint
from .earth import (
    WGS84_A_KM,
    WGS84_B_KM,
    gmst_rad,
    graticule_strips_km,
    z_rotation_quaternions_xyzw,
)
from .facts import ViewFacts
from .fleet import (
    Fleet,
    change_rows,
    decimation_rows,
    fleets_from_table,
    successive_separations_deg,
)
from .planned import ghost_positions_km, planned_on_grid
from .style import EARTH_RGBA, GRATICULE_RGBA, PLANNED_RGBA, drag_colours, satellite_palette

# (times_s (K,), successive separations (n_sat - 1, K) rad) -> accumulated utility (K,) rad·s;
# validation.planners.li_mason.utility.accumulated_utility with utility and target bound fits
Utility = Callable[[np.ndarray, np.ndarray], np.ndarray]

SAT_RADIUS = rr.components.Radius.ui_points(6.0)
GHOST_RADIUS = rr.components.Radius.ui_points(4.0)
TRAIL_RADIUS = rr.components.Radius.ui_points(1.0)
# Trail points every ~2 min, in strips spanning ~6 min: the viewer joins the strips of the last
# orbit (blueprint time range); stamping each strip at its first sample makes the track reach
# the satellite, running at most one strip's span ahead of it.
TRAIL_SPACING_S = 120.0
TRAIL_STRIP_SPAN_S = 360.0
KG_M3_TO_G_KM3 = 1e12
# the Arrow type Rerun gives LineStrip3D, read off its own converter
_LINE_STRIP_TYPE = rr.components.LineStrip3DBatch(np.zeros((1, 2, 3), np.float32)) \
    .as_arrow_array().type


def time_columns(fleet: Fleet, rows: np.ndarray | None = None) -> list[rr.TimeColumn]:
    utc = fleet.time_utc if rows is None else fleet.time_utc[rows]
    elapsed = fleet.elapsed_s if rows is None else fleet.elapsed_s[rows]
    return [rr.TimeColumn(paths.UTC, timestamp=utc), rr.TimeColumn(paths.ELAPSED, duration=elapsed)]


def log_scene_frame(rec: rr.RecordingStream) -> None:
    rec.log("/", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)


def log_earth(rec: rr.RecordingStream, fleet: Fleet | None = None,
              rows: np.ndarray | None = None) -> None:
    """WGS84 ellipsoid and graticule; turning with GMST on the fleet's grid (`rows` of it)
    when given."""
    rec.log(paths.EARTH, rr.Ellipsoids3D(half_sizes=[[WGS84_A_KM, WGS84_A_KM, WGS84_B_KM]],
                                         colors=[EARTH_RGBA], fill_mode=rr.components.FillMode.Solid),
            static=True)
    rec.log(paths.GRATICULE, rr.LineStrips3D(graticule_strips_km(), colors=[GRATICULE_RGBA],
                                             radii=[rr.components.Radius.ui_points(0.7)]),
            static=True)
    if fleet is not None:
        utc = fleet.time_utc if rows is None else fleet.time_utc[rows]
        quaternions = z_rotation_quaternions_xyzw(gmst_rad(utc)).astype(np.float32)
        rec.send_columns(paths.EARTH, indexes=time_columns(fleet, rows),
                         columns=rr.Transform3D.columns(quaternion=quaternions))


def log_sats(rec: rr.RecordingStream, fleet: Fleet, colours_from: Fleet, colour_rows: np.ndarray,
             facts: ViewFacts) -> None:
    """Positions on `fleet`'s grid; drag-mode colours on `colours_from`'s grid at `colour_rows`
    only (the area is piecewise constant, and the viewer takes the latest colour)."""
    path = paths.sats(fleet.case)
    n, t = fleet.n_sats, fleet.n_times
    rec.log(path, rr.Points3D.from_fields(labels=fleet.names, radii=[SAT_RADIUS]), static=True)
    positions = fleet.xyz_km.reshape(-1, 3).astype(np.float32)
    rec.send_columns(path, indexes=time_columns(fleet),
                     columns=rr.Points3D.columns(positions=positions).partition(np.full(t, n)))
    colours = drag_colours(colours_from.area_m2[colour_rows], facts.area_nominal_m2, facts.area_max_m2)
    rec.send_columns(path, indexes=time_columns(colours_from, colour_rows),
                     columns=rr.Points3D.columns(colors=colours.reshape(-1, 4))
                     .partition(np.full(len(colour_rows), n)))


def trail_strip_rows(elapsed_s: np.ndarray) -> np.ndarray:
    """(strips, points per strip) sample indices, consecutive strips sharing an end point."""
    step_s = float(np.median(np.diff(elapsed_s))) if len(elapsed_s) > 1 else TRAIL_SPACING_S
    stride = max(1, int(round(TRAIL_SPACING_S / step_s)))
    segments = max(1, int(round(TRAIL_STRIP_SPAN_S / (stride * step_s))))
    starts = np.arange(0, max(len(elapsed_s) - 1, 1), stride * segments)
    rows = starts[:, None] + stride * np.arange(segments + 1)[None, :]
    return np.minimum(rows, len(elapsed_s) - 1)


def log_trails(rec: rr.RecordingStream, fleet: Fleet) -> None:
    rows = trail_strip_rows(fleet.elapsed_s)
    strips = fleet.xyz_km[rows]                                   # (strips, points, N, 3)
    per_strip = rows.shape[1]
    strips = np.ascontiguousarray(strips.transpose(0, 2, 1, 3), dtype=np.float32)
    path = paths.trails(fleet.case)
    rec.log(path, rr.LineStrips3D.from_fields(radii=[TRAIL_RADIUS],
                                              colors=satellite_palette(fleet.n_sats)), static=True)
    rec.send_columns(path, indexes=time_columns(fleet, rows[:, 0]),
                     columns=rr.LineStrips3D.columns(strips=strips_array(strips.reshape(-1, 3),
                                                                         per_strip))
                     .partition(np.full(len(rows), fleet.n_sats)))


def strips_array(points: np.ndarray, per_strip: int) -> pa.ListArray:
    """Equal-length strips as one Arrow array. Rerun's converter walks the strips in Python
    (~1.5 µs each, seconds for 10⁶ strips); an array of its own type is taken as it is."""
    points = np.ascontiguousarray(points, dtype=np.float32)
    offsets = np.arange(0, len(points) + 1, per_strip, dtype=np.int32)
    xyz = pa.FixedSizeListArray.from_arrays(pa.array(points.reshape(-1)),
                                            type=_LINE_STRIP_TYPE.value_type)
    return pa.ListArray.from_arrays(offsets, xyz, type=_LINE_STRIP_TYPE)


def log_series(rec: rr.RecordingStream, path: str, fleet: Fleet, rows: np.ndarray | None,
               values: np.ndarray, names: list[str], colours: np.ndarray, *,
               steps: bool = False, width: float = 1.5) -> Extent:
    """Scalars with one column per series; `steps` draws a piecewise-constant quantity logged
    only where it changes. Returns what the plot's legend and range need."""
    mode = rr.components.InterpolationMode.StepAfter if steps else None
    rec.log(path, rr.SeriesLines(names=names, colors=colours, widths=[width] * len(names),
                                 interpolation_mode=mode), static=True)
    rec.send_columns(path, indexes=time_columns(fleet, rows),
                     columns=rr.Scalars.columns(scalars=np.ascontiguousarray(values,
                                                                             dtype=np.float64)))
    t_s = fleet.elapsed_s if rows is None else fleet.elapsed_s[rows]
    return Extent.of((fleet.elapsed_s[0], fleet.elapsed_s[-1]), t_s, values, names, steps=steps)


# what one case's plots hold: quantity (paths.SEPARATION, ...) -> Extent, for the blueprint
Extents = dict[str, Extent]


def add_extent(extents: Extents, quantity: str, extent: Extent) -> None:
    extents[quantity] = extents[quantity] + extent if quantity in extents else extent


def log_case(rec: rr.RecordingStream, full: Fleet, facts: ViewFacts, *, decimate: int = 1,
             planned: pd.DataFrame | None = None, utility: Utility | None = None,
             extra_colour_rows: np.ndarray | None = None) -> Extents:
    """Everything about one density case, on every `decimate`-th sample; the drag-area changes
    keep their exact instants. `extra_colour_rows` (full-grid rows) must carry colours too
    (see stream.py). `full` needs velocities when a plan is given."""
    fleet = decimated(full, decimate)
    colour_rows = change_rows(full.area_m2)
    if extra_colour_rows is not None:
        colour_rows = np.union1d(colour_rows, extra_colour_rows)
    log_sats(rec, fleet, full, colour_rows, facts)
    log_trails(rec, fleet)

    case = full.case
    palette = satellite_palette(full.n_sats)
    extents: Extents = {}
    separations, pairs = successive_separations_deg(fleet.arglat_mean_deg, fleet.names)
    if full.n_sats > 1:
        extents[paths.SEPARATION] = log_series(rec, paths.plot(paths.SEPARATION, case, "achieved"),
                                               fleet, None, separations, pairs, palette[:-1])
    extents[paths.MEAN_ALTITUDE] = log_series(rec, paths.plot(paths.MEAN_ALTITUDE, case), fleet,
                                              None, fleet.sma_mean_km - WGS84_A_KM, full.names,
                                              palette)
    extents[paths.DENSITY] = log_series(rec, paths.plot(paths.DENSITY, case), fleet, None,
                                        fleet.density_kg_m3 * KG_M3_TO_G_KM3, full.names, palette)
    area_rows = np.union1d(change_rows(full.area_m2), [full.n_times - 1])
    extents[paths.AREA] = log_series(rec, paths.plot(paths.AREA, case), full, area_rows,
                                     full.area_m2[area_rows], full.names, palette, steps=True)
    if utility is not None and full.n_sats > 1:
        extents[paths.UTILITY] = log_series(
            rec, paths.plot(paths.UTILITY, case, "achieved"), fleet, None,
            _accumulated(utility, fleet.elapsed_s, separations), ["achieved"], palette[:1])
    if planned is not None:
        for quantity, extent in log_planned(rec, fleet, planned, utility).items():
            add_extent(extents, quantity, extent)
    return extents


def decimated(full: Fleet, decimate: int) -> Fleet:
    keep = decimation_rows(full.n_times, decimate)
    return full if len(keep) == full.n_times else full.rows(keep)


def log_planned(rec: rr.RecordingStream, fleet: Fleet, planned: pd.DataFrame,
                utility: Utility | None = None) -> Extents:
    """Ghost markers at the planned phases (planned.py), planned separations and their utility,
    on `fleet`'s grid (it needs velocities); nothing where the plan does not cover the run."""
    plan = planned_on_grid(planned, fleet)
    if plan is None:
        return {}
    case = fleet.case
    names = [fleet.names[k] for k in plan.columns]
    ghosts = ghost_positions_km(fleet, plan)
    path = paths.planned(case)
    rec.log(path, rr.Points3D.from_fields(colors=[PLANNED_RGBA], radii=[GHOST_RADIUS],
                                          labels=[f"{name} planned" for name in names]),
            static=True)
    rec.send_columns(path, indexes=time_columns(fleet, plan.rows),
                     columns=rr.Points3D.columns(positions=ghosts.reshape(-1, 3).astype(np.float32))
                     .partition(np.full(len(plan.rows), len(plan.columns))))
    if len(names) < 2:
        return {}
    palette = satellite_palette(fleet.n_sats)
    # A pair's planned line takes the achieved one's name: the viewer then gives both one legend
    # entry (half the entries: a 5-satellite legend fits beside the data) and toggles them
    # together; thinner and half transparent, it is told apart by the plot's title and its path.
    extents = {paths.SEPARATION: log_series(
        rec, paths.plot(paths.SEPARATION, case, "planned"), fleet, plan.rows,
        plan.separations_deg, plan.pairs, _faded(palette[plan.columns[:-1]]), width=1.0)}
    if utility is not None:
        extents[paths.UTILITY] = log_series(
            rec, paths.plot(paths.UTILITY, case, "planned"), fleet, plan.rows,
            _accumulated(utility, fleet.elapsed_s[plan.rows], plan.separations_deg),
            ["planned"], _faded(palette[:1]), width=1.0)
    return extents


def _accumulated(utility: Utility, times_s: np.ndarray, separations_deg: np.ndarray) -> np.ndarray:
    """The hook's (K,) output as one scalar column."""
    return np.asarray(utility(times_s, np.radians(separations_deg.T)), dtype=float).reshape(-1, 1)


def _faded(rgba: np.ndarray) -> np.ndarray:
    """Planned lines: the satellite's colour, half transparent."""
    faded = np.array(rgba, dtype=np.uint8, copy=True)
    faded[..., 3] = 128
    return faded


def log_run(run, rec: rr.RecordingStream, decimate: int = 1, *, cases: list[str] | None = None,
            planned: pd.DataFrame | None = None, utility: Utility | None = None,
            rotate_earth: bool = True, blueprint: bool = True) -> None:
    """A finished run (validation.runs.folder.Run): the Earth, every (chosen) case, then the
    default blueprint, sized to what was logged. `planned` defaults to the run folder's own plan
    (`planned_trajectory.parquet`; none for a run with a given schedule); `utility` is the
    planners' hook (`Utility`); `rotate_earth` False leaves the Earth fixed in GCRF."""
    facts = ViewFacts.from_run(run)
    chosen = chosen_cases(facts.cases, cases)
    if planned is None:
        planned = load_planned(run.path)
    fleets = fleets_from_table(run.trajectories, chosen, velocities=planned is not None)
    log_scene_frame(rec)
    first = fleets[0]
    log_earth(rec, first if rotate_earth else None, decimation_rows(first.n_times, decimate))
    extents = {fleet.case: log_case(rec, fleet, facts, decimate=decimate, planned=planned,
                                    utility=utility)
               for fleet in fleets}
    if blueprint:
        rec.send_blueprint(default_blueprint(chosen, facts.period_s, utility=utility is not None,
                                             planned=planned is not None, extents=extents))


def chosen_cases(available: list[str], wanted: list[str] | None) -> list[str]:
    if not wanted:
        return list(available)
    unknown = [c for c in wanted if c not in available]
    if unknown:
        raise InputError("--case", f"no density case {', '.join(map(repr, unknown))} in this run",
                         f"choose from {', '.join(available)}")
    return list(dict.fromkeys(wanted))
