"""The default layout: the fleet in 3D (a tab per density case) beside the time series."""

from __future__ import annotations

import numpy as np
import rerun.blueprint as rrb

from . import paths

EYE_DISTANCE_KM = 21000.0
EYE_ELEVATION_DEG = 65.0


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


def default_blueprint(cases: list[str], trail_window_s: float, *,
                      utility: bool = False) -> rrb.Blueprint:
    scenes = [rrb.Spatial3DView(name=f"fleet, {case} (GCRF, km)", origin="/",
                                contents=[f"{paths.EARTH}/**", f"{paths.case_root(case)}/**"],
                                overrides={paths.trails(case): trail_ranges(trail_window_s)},
                                eye_controls=eye_over_pole())
              for case in cases]
    series = [("successive separation (deg)", paths.SEPARATION),
              ("mean altitude, a_mean − R_E (km)", paths.MEAN_ALTITUDE),
              ("drag area (m²)", paths.AREA),
              ("density (g/km³ = 10⁻¹² kg/m³)", paths.DENSITY)]
    if utility:
        series.append(("accumulated utility (rad·s)", paths.UTILITY))
    plots = [rrb.TimeSeriesView(name=name, origin=origin, axis_x=whole_run_axis())
             for name, origin in series]
    return rrb.Blueprint(
        rrb.Horizontal(rrb.Tabs(*scenes), rrb.Vertical(*plots), column_shares=[3, 2]),
        rrb.TimePanel(timeline=paths.UTC),
        collapse_panels=True,
    )
