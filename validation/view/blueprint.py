"""The default layout: the fleet in 3D (a tab per density case) beside the time series."""

from __future__ import annotations

import rerun.blueprint as rrb

from . import paths


def trail_ranges(window_s: float) -> rrb.VisibleTimeRanges:
    """Show the last `window_s` of an entity on both timelines: the trails are short segments,
    and this range is what joins the last orbit's worth of them into a track."""
    start = rrb.TimeRangeBoundary.cursor_relative(seconds=-window_s)
    end = rrb.TimeRangeBoundary.cursor_relative(seconds=0.0)
    return rrb.VisibleTimeRanges([rrb.VisibleTimeRange(paths.UTC, start=start, end=end),
                                  rrb.VisibleTimeRange(paths.ELAPSED, start=start, end=end)])


def whole_run_axis() -> rrb.TimeAxis:
    """Every plot spans the whole run and zooms together with the others."""
    everything = rrb.TimeRange(start=rrb.TimeRangeBoundary.infinite(),
                               end=rrb.TimeRangeBoundary.infinite())
    return rrb.TimeAxis(view_range=everything, link=rrb.components.LinkAxis.LinkToGlobal)


def default_blueprint(cases: list[str], trail_window_s: float, *, utility: bool = False) -> rrb.Blueprint:
    # looking down on the orbit plane of an ISS-like orbit from ~4 Earth radii, z up
    eye = rrb.EyeControls3D(position=(14000.0, -20000.0, 14000.0), look_target=(0.0, 0.0, 0.0),
                            eye_up=(0.0, 0.0, 1.0))
    scenes = [rrb.Spatial3DView(name=f"fleet, {case} (GCRF, km)", origin="/",
                                contents=[f"{paths.EARTH}/**", f"{paths.case_root(case)}/**"],
                                overrides={paths.trails(case): trail_ranges(trail_window_s)},
                                eye_controls=eye)
              for case in cases]
    series = [("successive separation (deg)", paths.SEPARATION), ("altitude (km)", paths.ALTITUDE),
              ("drag area (m²)", paths.AREA), ("density (kg/km³ = 10⁻¹² kg/m³)", paths.DENSITY)]
    if utility:
        series.append(("accumulated utility (rad·s)", paths.UTILITY))
    plots = [rrb.TimeSeriesView(name=name, origin=origin, axis_x=whole_run_axis())
             for name, origin in series]
    return rrb.Blueprint(
        rrb.Horizontal(rrb.Tabs(*scenes), rrb.Vertical(*plots), column_shares=[3, 2]),
        rrb.TimePanel(timeline=paths.UTC),
        collapse_panels=True,
    )
