"""The default layout: one tab per density case, each the case's fleet in 3D beside its own
time series (a 2 × 2 grid: separations, mean altitude, drag area, density; utility below).

One case per tab, so no plot mixes the lines of two cases. Rerun draws a plot's legend inside
the plot, over the data, and cuts off the entries that do not fit. So each plot's legend goes to
a corner its lines leave empty (`Extent` keeps a coarse picture of them); where every corner has
data, it goes top left and the plot's y range leaves that band empty, the data below it (for a
legend up to half the plot's height). A legend that cannot be placed so (a large fleet) is
hidden; hovering a line still names it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import rerun.blueprint as rrb

from . import paths

EYE_DISTANCE_KM = 21000.0
EYE_ELEVATION_DEG = 65.0

# (origin quantity, title, unit) of the plots of every case, in grid order
QUANTITIES = [(paths.SEPARATION, "successive separation", "deg"),
              (paths.MEAN_ALTITUDE, "mean altitude, a_mean − R_E", "km"),
              (paths.AREA, "drag area", "m²"),
              (paths.DENSITY, "density", "g/km³ = 10⁻¹² kg/m³")]
UTILITY_PLOT = (paths.UTILITY, "accumulated utility", "rad·s")

# Legend and plot sizes in the viewer, logical pixels, measured on screenshots of Rerun 0.41 in
# a 1600 × 900 window: a legend is ~33 px plus 6.6 px per character wide and 23 px per entry
# high; a cell of the 2 × 2 grid draws its data in ~450 × 350 px.
LEGEND_ENTRY_PX = 23.0
LEGEND_FRAME_PX = 10.0
LEGEND_CHAR_PX = 6.6
LEGEND_MARKER_PX = 33.0
PLOT_WIDTH_PX = 450.0
PLOT_HEIGHT_PX = 350.0
GAP_FRACTION = 0.04                  # between a legend and the nearest data
MAX_LEGEND_FRACTION = 0.5            # room made above the data for a legend, at most
CORNERS = (rrb.Corner2D.LeftTop, rrb.Corner2D.RightTop, rrb.Corner2D.LeftBottom,
           rrb.Corner2D.RightBottom)
PICTURE_SAMPLES = 240                # instants of an Extent's picture, over the whole run


@dataclass(frozen=True)
class Extent:
    """What one plot of one case holds: its legend entries and, when known, a picture of its
    lines: each series at PICTURE_SAMPLES instants spread evenly over the run (NaN where the
    series has no data, e.g. after a plan's horizon)."""

    names: tuple[str, ...]
    picture: np.ndarray | None = None        # (PICTURE_SAMPLES, len(names))

    @classmethod
    def of(cls, span_s: tuple[float, float], t_s: np.ndarray, values: np.ndarray,
           names: list[str], *, steps: bool = False) -> "Extent":
        """Series `values` (len(t_s), len(names)) at `t_s`, in a run spanning `span_s`; `steps`:
        each value holds until the next (the viewer's StepAfter)."""
        grid = np.linspace(span_s[0], span_s[1], PICTURE_SAMPLES)
        values = np.asarray(values, dtype=float).reshape(len(t_s), len(names))
        if steps:
            at = np.searchsorted(t_s, grid, side="right") - 1
            picture = np.where((at >= 0)[:, None], values[np.maximum(at, 0)], np.nan)
        else:
            picture = np.stack([np.interp(grid, t_s, v, left=np.nan, right=np.nan)
                                for v in values.T], axis=1).reshape(len(grid), len(names))
        return cls(tuple(names), picture)

    @property
    def entries(self) -> int:
        """Legend entries: the viewer gives series of one name a single entry."""
        return len(set(self.names))

    @property
    def limits(self) -> tuple[float, float] | None:
        if self.picture is None or not np.isfinite(self.picture).any():
            return None
        return float(np.nanmin(self.picture)), float(np.nanmax(self.picture))

    def __add__(self, other: "Extent") -> "Extent":
        both = self.picture is not None and other.picture is not None
        return Extent(self.names + other.names,
                      np.concatenate([self.picture, other.picture], axis=1) if both else None)


def legend_fraction(entries: int) -> float:
    """The share of a plot's height the legend covers."""
    return (entries * LEGEND_ENTRY_PX + LEGEND_FRAME_PX) / PLOT_HEIGHT_PX


def legend_width_fraction(names: tuple[str, ...]) -> float:
    longest = max((len(n) for n in names), default=0)
    return min(1.0, (LEGEND_MARKER_PX + LEGEND_CHAR_PX * longest) / PLOT_WIDTH_PX)


def legend_fits(entries: int) -> bool:
    """Every entry inside the plot (the viewer cuts off the rest)."""
    return legend_fraction(entries) <= 1.0 - GAP_FRACTION


def _span(limits: tuple[float, float]) -> float:
    span = limits[1] - limits[0]
    # a constant series (the constant-density case) still gets some height
    return span if span > 0 else max(abs(limits[1]), 1.0) * 0.1


def free_corner(extent: Extent) -> rrb.Corner2D | None:
    """The first corner (CORNERS order) where the legend covers none of the lines at Rerun's
    automatic range (the data's), or None."""
    limits = extent.limits
    if limits is None:
        return None
    y = (extent.picture - limits[0]) / _span(limits)                    # 0 … 1
    x = np.linspace(0.0, 1.0, len(y))[:, None] + np.zeros_like(y)
    width = legend_width_fraction(extent.names) + GAP_FRACTION
    height = legend_fraction(extent.entries) + GAP_FRACTION
    for corner in CORNERS:
        left, top = corner.name.startswith("Left"), corner.name.endswith("Top")
        in_x = x <= width if left else x >= 1.0 - width
        in_y = y >= 1.0 - height if top else y <= height
        if not np.any(in_x & in_y & np.isfinite(y)):
            return corner
    return None


@dataclass(frozen=True)
class LegendPlacement:
    visible: bool
    corner: rrb.Corner2D
    y_range: tuple[float, float] | None      # None: Rerun's automatic range


def legend_placement(extent: Extent) -> LegendPlacement:
    """A free corner when there is one; else the top left, above the data (y range stretched
    so the data stay below the legend's band); hidden when it does not fit in the plot, or
    when making room for it would squeeze the data into less than half the plot."""
    hidden = LegendPlacement(False, CORNERS[0], None)
    if not legend_fits(extent.entries):
        return hidden
    corner = free_corner(extent)
    if corner is not None:
        return LegendPlacement(True, corner, None)
    if legend_fraction(extent.entries) > MAX_LEGEND_FRACTION:
        return hidden
    limits = extent.limits
    if limits is None:           # the data are not known yet (streaming): Rerun's defaults
        return LegendPlacement(True, CORNERS[0], None)
    span = _span(limits)
    bottom = limits[0] - GAP_FRACTION * span
    data_share = 1.0 - legend_fraction(extent.entries) - GAP_FRACTION
    return LegendPlacement(True, CORNERS[0],
                           (bottom, bottom + span * (1.0 + GAP_FRACTION) / data_share))


def trail_ranges(window_s: float) -> rrb.VisibleTimeRanges:
    """Show the last `window_s` of an entity on both timelines: the trails are short segments,
    and this range is what joins the last orbit's worth of them into a track."""
    start = rrb.TimeRangeBoundary.cursor_relative(seconds=-window_s)
    end = rrb.TimeRangeBoundary.cursor_relative(seconds=0.0)
    return rrb.VisibleTimeRanges([rrb.VisibleTimeRange(paths.UTC, start=start, end=end),
                                  rrb.VisibleTimeRange(paths.ELAPSED, start=start, end=end)])


def eye_over_pole() -> rrb.EyeControls3D:
    """From ~4 Earth radii, EYE_ELEVATION_DEG above the GCRF equator, z up. Seen from high
    latitude an inclined orbit is an ellipse whose northern half passes in front of the Earth,
    and the J2 drift of the node only turns it about z: the view stays the same for a 71-day run.
    (Face-on, a 400 km orbit hugs the limb and the fleet sits on the silhouette.)"""
    elevation = np.radians(EYE_ELEVATION_DEG)
    position = EYE_DISTANCE_KM * np.array([0.0, -np.cos(elevation), np.sin(elevation)])
    return rrb.EyeControls3D(position=tuple(float(v) for v in position),
                             look_target=(0.0, 0.0, 0.0), eye_up=(0.0, 0.0, 1.0))


def whole_run_axis() -> rrb.TimeAxis:
    """Every plot spans the whole run (the viewer otherwise opens on a minute around the cursor)."""
    everything = rrb.TimeRange(start=rrb.TimeRangeBoundary.infinite(),
                               end=rrb.TimeRangeBoundary.infinite())
    return rrb.TimeAxis(view_range=everything)


def time_series_view(title: str, origin: str, extent: Extent) -> rrb.TimeSeriesView:
    legend = legend_placement(extent)
    return rrb.TimeSeriesView(
        name=title, origin=origin, axis_x=whole_run_axis(),
        axis_y=rrb.ScalarAxis(range=legend.y_range) if legend.y_range is not None else None,
        plot_legend=rrb.PlotLegend(corner=legend.corner, visible=legend.visible))


def case_tab(case: str, trail_window_s: float, extents: dict[str, Extent], *,
             utility: bool, planned: bool) -> rrb.Horizontal:
    key = "; white: planned" if planned else ""
    scene = rrb.Spatial3DView(name=f"fleet, {case} (GCRF, km{key})", origin="/",
                              contents=[f"{paths.EARTH}/**", f"{paths.case_root(case)}/**"],
                              overrides={paths.trails(case): trail_ranges(trail_window_s)},
                              eye_controls=eye_over_pole())
    quantities = QUANTITIES + ([UTILITY_PLOT] if utility else [])
    with_plan = (paths.SEPARATION, paths.UTILITY) if planned else ()
    plots = []
    for quantity, title, unit in quantities:
        key = "; faint: planned" if quantity in with_plan else ""
        plots.append(time_series_view(f"{title}, {case} ({unit}{key})", paths.plot(quantity, case),
                                      extents.get(quantity, Extent(()))))
    return rrb.Horizontal(scene, rrb.Grid(*plots, grid_columns=2), column_shares=[2, 3],
                          name=case)


def default_blueprint(cases: list[str], trail_window_s: float, *, utility: bool = False,
                      planned: bool = False, extents: dict[str, dict[str, Extent]] | None = None,
                      names: list[str] | None = None) -> rrb.Blueprint:
    """`extents[case][quantity]` as logged (recording.log_case); a case without them (streaming,
    before its data) expects one legend entry per satellite of `names` in each plot."""
    guess = {q: Extent(tuple(names or ())) for q, _, _ in QUANTITIES}
    tabs = [case_tab(case, trail_window_s, (extents or {}).get(case, guess), utility=utility,
                     planned=planned)
            for case in cases]
    return rrb.Blueprint(
        rrb.Tabs(*tabs),
        rrb.TimePanel(timeline=paths.UTC, state="collapsed"),
        collapse_panels=True,
    )
