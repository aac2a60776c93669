"""Entity paths and timelines of a dragval recording: one place, shared by logger, blueprint
and tests."""

from __future__ import annotations

import rerun as rr

UTC = "utc"            # timestamp timeline
ELAPSED = "elapsed"    # duration timeline, seconds since the run epoch

EARTH = "/earth"
GRATICULE = "/earth/graticule"

# time series, one entity per quantity and case, one scalar column per satellite (or pair)
SEPARATION = "/plots/separation_deg"
# mean semi-major axis minus the equatorial radius: the decay, without the ±10 km swing of
# geodetic altitude with latitude (which is in the run table)
MEAN_ALTITUDE = "/plots/mean_altitude_km"
AREA = "/plots/area_m2"
DENSITY = "/plots/density_g_km3"   # g/km³ = 1e-12 kg/m³: readable tick labels
UTILITY = "/plots/utility_rad_s"


def case_root(case: str) -> str:
    return f"/cases/{rr.escape_entity_path_part(case)}"


def sats(case: str) -> str:
    return f"{case_root(case)}/sats"


def trails(case: str) -> str:
    return f"{case_root(case)}/trails"


def planned(case: str) -> str:
    return f"{case_root(case)}/planned"


def plot(quantity: str, case: str, kind: str | None = None) -> str:
    path = f"{quantity}/{rr.escape_entity_path_part(case)}"
    return f"{path}/{kind}" if kind else path
