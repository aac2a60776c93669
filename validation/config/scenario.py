"""The scenario schema: what a dragval YAML file may say, with units in the field names.

`load_scenario(path)` returns a validated `Scenario` or raises one `InputError` naming the
field and the fix. Everything is checked here that can be checked without the JVM; checks that
need Orekit data (space-weather coverage) are `runs.replay.check_scenario`'s.
"""

from __future__ import annotations

import csv
import json
import math
import re
from collections import deque
from datetime import datetime, timedelta, timezone
from pathlib import Path
from typing import Annotated, Literal, Union

import yaml
from pydantic import Field, ValidationError, field_validator, model_validator
from pydantic.json_schema import GenerateJsonSchema

from .constants import EARTH_MU_M3_S2, WGS84_EQUATORIAL_RADIUS_M  # altitudes: above this radius
from .errors import InputError
from .operations import Operations
from .strict import Strict
from .timeutil import iso_utc, parse_utc

# Limits a real mission never reaches; beyond them Orekit either fails mid-run or quietly
# computes nonsense, so they are refused before any propagation. Each is named in its field's
# description, which `dragval schema` shows.
R_E_KM = WGS84_EQUATORIAL_RADIUS_M / 1e3
PERIGEE_FLOOR_KM = 120.0  # below it a CubeSat re-enters within about a revolution
APOGEE_CEILING_KM = 5000.0  # a drag study far above the thermosphere is a typo
MAX_SATELLITES = 1000
MAX_INTERVALS = 100_000  # per schedule, inline or CSV
MAX_FILE_BYTES = 20 * 1024 * 1024  # scenario YAML, schedule CSV, baseline YAML
MIN_SAMPLE_STEP_S = 0.1
# Orekit numbers a satellite's samples with a Java int.
MAX_SAMPLES_PER_SATELLITE = 2**31 - 1
# The Sun and Moon come from the packaged DE-440 excerpt (1989-12-28 ... 2150-01-22): SRP, third
# bodies and every density model but the constant one need them, and a run outside them dies
# mid-propagation.
EPOCH_FIRST = datetime(1990, 1, 1, tzinfo=timezone.utc)
RUN_END_LAST = datetime(2150, 1, 1, tzinfo=timezone.utc)
_SPAN_TEXT = "1990-01-01T00:00:00Z ... 2150-01-01T00:00:00Z"


class _FieldError(ValueError):
    """A refusal that knows which field, relative to the model it validates ("" for the field
    being validated), to name and what to do about it (pydantic would only name the model and
    could only give a generic fix)."""

    def __init__(self, field: str, problem: str, fix: str):
        super().__init__(problem)
        self.field = field
        self.problem = problem
        self.fix = fix


def _excerpt(text: str, limit: int = 40) -> str:
    """User text as a short, escaped quotation: it may come from any file or hold control bytes."""
    return repr(text[:limit]) + ("..." if len(text) > limit else "")


_INSIDE = ("put the {what} in the scenario's folder tree and give its path relative to the YAML "
           "(symlinks must stay inside too)")
_FILE_DESCRIPTION = ("path relative to the scenario YAML that stays inside the YAML's folder "
                     "(symlinks resolved), at most 20 MB")


def _relative_inside(v: str | None, what: str) -> str | None:
    """An input file's path as the YAML gives it: relative and without '..'. The rule is
    re-checked on the resolved path when the file is read (symlinks, `input_file`); refusing the
    obvious escapes here lets `parse_scenario` catch them without a folder."""
    if v is None:
        return v
    if any(ord(c) < 32 for c in v):
        raise _FieldError("", "holds a control character", _INSIDE.format(what=what))
    if Path(v).is_absolute() or ".." in Path(v).parts:
        raise _FieldError("", "must be a path relative to the scenario YAML, inside its folder "
                          "(no absolute path, no '..')", _INSIDE.format(what=what))
    return v


_Strict = Strict  # the blocks' shared strictness (config.strict)


class Spacecraft(_Strict):
    """Defaults are Planet's Flock 1 Dove (Li & Mason 2014, appendix)."""

    mass_kg: float = Field(4.9, ge=0.1, le=10_000, description="spacecraft mass, 0.1 ... 10,000 kg")
    drag_coefficient: float = Field(2.2, ge=0.5, le=10,
                                    description="drag coefficient C_D (dimensionless), 0.5 ... 10")
    reflectivity_coefficient: float = Field(1.3, ge=0, le=2, description="SRP reflectivity "
                                            "coefficient C_R (dimensionless), 0 ... 2")
    area_nominal_m2: float = Field(0.0371, gt=0, le=100,
                                   description="minimum (low-drag) drag area, at most 100 m²")
    area_max_m2: float = Field(0.225, gt=0, le=100,
                               description="maximum (high-drag) drag area, at most 100 m²")
    srp_area_m2: float = Field(0.0371, ge=0, le=100, description="cannonball SRP area, 0 ... 100 m²")

    @model_validator(mode="after")
    def _areas(self):
        if self.area_max_m2 < self.area_nominal_m2:
            raise ValueError("area_max_m2 is below area_nominal_m2; the maximum drag area must be "
                             "at least the nominal one")
        return self


class SpacecraftOverrides(_Strict):
    """A satellite's own spacecraft parameters, each merged over the fleet's `spacecraft`
    (`Scenario.spacecraft_of`). Planners model the fleet's `spacecraft` alone: with a planner
    the areas cannot differ (a planned area would fall outside a satellite's own bounds); mass,
    C_D, C_R and the SRP area may, and then only the replay sees them."""

    mass_kg: float | None = Field(None, ge=0.1, le=10_000, description="spacecraft mass, 0.1 ... "
                                  "10,000 kg; default the fleet's")
    drag_coefficient: float | None = Field(None, ge=0.5, le=10, description=(
        "drag coefficient C_D (dimensionless), 0.5 ... 10; default the fleet's"))
    reflectivity_coefficient: float | None = Field(None, ge=0, le=2, description=(
        "SRP reflectivity coefficient C_R (dimensionless), 0 ... 2; default the fleet's"))
    area_nominal_m2: float | None = Field(None, gt=0, le=100, description=(
        "minimum (low-drag) drag area, at most 100 m²; default the fleet's; not with a planner"))
    area_max_m2: float | None = Field(None, gt=0, le=100, description=(
        "maximum (high-drag) drag area, at most 100 m²; default the fleet's; not with a planner"))
    srp_area_m2: float | None = Field(None, ge=0, le=100, description=(
        "cannonball SRP area, 0 ... 100 m²; default the fleet's"))

    def given(self) -> dict:
        return {k: v for k, v in self.model_dump().items() if v is not None}


class OrbitOffsets(_Strict):
    """Per-satellite offsets added to the fleet orbit. The satellite's own orbit must still meet
    the fleet orbit's bounds: perigee altitude >= 120 km, apogee altitude <=
    5000 km, inclination within 0 ... 180 deg."""

    altitude_km: float = Field(0.0, ge=-APOGEE_CEILING_KM, le=APOGEE_CEILING_KM,
                               description="added to the fleet orbit's semi-major axis, ±5000 km")
    arg_latitude_deg: float = Field(0.0, ge=-360, le=360,
                                    description="added to the argument of latitude, ±360 deg")
    raan_deg: float = Field(0.0, ge=-360, le=360,
                            description="added to the right ascension of the ascending node, ±360 deg")
    inclination_deg: float = Field(0.0, ge=-180, le=180, description="added to the inclination, "
                                   "±180 deg; with the fleet's within 0 ... 180 deg")


class InitialOrbit(_Strict):
    """Initial osculating orbit in GCRF. Give exactly one of altitude_km and semi_major_axis_km;
    altitude is above the WGS84 equatorial radius (a = R_E + h). Perigee altitude a(1 - e) - R_E
    must be at least 120 km and apogee altitude a(1 + e) - R_E at most 5000 km, offsets included."""

    altitude_km: float | None = Field(None, ge=PERIGEE_FLOOR_KM, lt=3000, description=(
        "semi-major axis minus the WGS84 equatorial radius (6378.137 km), 120 ... 3000 km; or give "
        "semi_major_axis_km"))
    semi_major_axis_km: float | None = Field(None, ge=R_E_KM + PERIGEE_FLOOR_KM, lt=10000,
                                             description="osculating semi-major axis, 6498.137 ... "
                                                         "10000 km; or give altitude_km")
    eccentricity: float = Field(0.0, ge=0, lt=0.1, description="osculating eccentricity, 0 ... 0.1")
    inclination_deg: float = Field(51.6, ge=0, le=180, description="inclination to the GCRF "
                                   "equator, 0 ... 180 deg")
    raan_deg: float = Field(0.0, ge=-360, le=360,
                            description="right ascension of the ascending node, ±360 deg")
    arg_perigee_deg: float = Field(0.0, ge=-360, le=360, description="argument of perigee, ±360 deg")
    arg_latitude_deg: float = Field(0.0, ge=-360, le=360, description="true argument of latitude "
                                    "(argument of perigee + true anomaly), ±360 deg")

    @model_validator(mode="after")
    def _one_size(self):
        if (self.altitude_km is None) == (self.semi_major_axis_km is None):
            raise ValueError("give exactly one of altitude_km and semi_major_axis_km")
        return self

    def semi_major_axis_m_with(self, offsets: OrbitOffsets) -> float:
        """The semi-major axis of a satellite flying this orbit with `offsets` (the arithmetic
        the replays have always used, so that their bits stay the same)."""
        if self.semi_major_axis_km is not None:
            return (self.semi_major_axis_km + offsets.altitude_km) * 1e3
        return WGS84_EQUATORIAL_RADIUS_M + (self.altitude_km + offsets.altitude_km) * 1e3


def perigee_apogee_km(position_m, velocity_m_s) -> tuple[float, float]:
    """Perigee and apogee altitudes (above the WGS84 equatorial radius, as everywhere here) of
    the two-body orbit through a state; inf for an escape orbit's apogee."""
    r = math.sqrt(sum(x * x for x in position_m))
    v2 = sum(x * x for x in velocity_m_s)
    rv = sum(a * b for a, b in zip(position_m, velocity_m_s))
    energy = v2 / 2 - EARTH_MU_M3_S2 / r
    # eccentricity vector ((v² - mu/r) r - (r.v) v) / mu, its norm
    e_vec = [((v2 - EARTH_MU_M3_S2 / r) * p - rv * v) / EARTH_MU_M3_S2
             for p, v in zip(position_m, velocity_m_s)]
    e = math.sqrt(sum(x * x for x in e_vec))
    if energy >= 0 or e >= 1:
        h2 = r * r * v2 - rv * rv  # |r x v|²: perigee radius h²/(mu (1 + e))
        return h2 / (EARTH_MU_M3_S2 * (1 + e)) / 1e3 - R_E_KM, math.inf
    a = -EARTH_MU_M3_S2 / (2 * energy)
    return a * (1 - e) / 1e3 - R_E_KM, a * (1 + e) / 1e3 - R_E_KM


def check_flyable_state(position_m, velocity_m_s, field: str, who: str) -> None:
    """The perigee and apogee bounds of every initial orbit, for a Cartesian state."""
    perigee_km, apogee_km = perigee_apogee_km(position_m, velocity_m_s)
    if perigee_km < PERIGEE_FLOOR_KM:
        raise InputError(field, f"gives {who} a perigee altitude of {perigee_km:.1f} km, below "
                         f"the {PERIGEE_FLOOR_KM:g} km floor", "give a state of a higher orbit")
    if apogee_km > APOGEE_CEILING_KM:
        raise InputError(field, f"gives {who} an apogee altitude of {apogee_km:.1f} km, above the "
                         f"{APOGEE_CEILING_KM:g} km ceiling", "give a state of a lower orbit")


class CartesianState(_Strict):
    """A GCRF position and velocity at the scenario epoch."""

    kind: Literal["cartesian"] = Field(description="a GCRF state at the epoch")
    position_m: list[float] = Field(..., min_length=3, max_length=3,
                                    description="GCRF position x, y, z at the epoch, m")
    velocity_m_s: list[float] = Field(..., min_length=3, max_length=3,
                                      description="GCRF velocity vx, vy, vz at the epoch, m/s")

    @model_validator(mode="after")
    def _flyable(self):
        try:
            check_flyable_state(self.position_m, self.velocity_m_s, "", "the state")
        except InputError as exc:
            raise _FieldError("", exc.problem, exc.fix) from None
        return self


def _tle_checksum_ok(line: str) -> bool:
    digits = sum(int(c) if c.isdigit() else 1 if c == "-" else 0 for c in line[:68])
    return line[68].isdigit() and digits % 10 == int(line[68])


def tle_epoch(line1: str) -> datetime:
    """A TLE's epoch (columns 19-32: two-digit year, 57-99 meaning 19xx, and day of year)."""
    yy, day = int(line1[18:20]), float(line1[20:32])
    year = 1900 + yy if yy >= 57 else 2000 + yy
    return datetime(year, 1, 1, tzinfo=timezone.utc) + timedelta(days=day - 1)


MAX_TLE_AGE_DAYS = 30.0  # SGP4 drifts by kilometres a day: an older TLE is a different orbit


class TleState(_Strict):
    """A two-line element set, propagated with SGP4 (Orekit's TLEPropagator) to the scenario
    epoch; that state (TEME, turned into GCRF) starts the numerical truth as an osculating state.
    """

    kind: Literal["tle"] = Field(description="an SGP4 two-line element set")
    line1: str = Field(..., min_length=69, max_length=69,
                       description="TLE line 1, 69 characters with its checksum")
    line2: str = Field(..., min_length=69, max_length=69,
                       description="TLE line 2, 69 characters with its checksum")

    @model_validator(mode="after")
    def _format(self):
        for k, line in ((1, self.line1), (2, self.line2)):
            if not line.isascii() or not line.startswith(f"{k} "):
                raise _FieldError(f"line{k}", f"does not start with '{k} '", "copy the TLE line whole")
            if not _tle_checksum_ok(line):
                raise _FieldError(f"line{k}", "fails its checksum (column 69)",
                                  "copy the TLE line whole, from its source")
        if self.line1[2:7] != self.line2[2:7]:
            raise _FieldError("line2", "is of another satellite number than line1",
                              "give the two lines of one TLE")
        try:
            tle_epoch(self.line1)
        except ValueError:
            raise _FieldError("line1", "has no readable epoch (columns 19-32)",
                              "copy the TLE line whole") from None
        return self


class OemState(_Strict):
    """The state at the scenario epoch of a CCSDS OEM file's only object, interpolated as the
    file says (Orekit's OemParser), in GCRF."""

    kind: Literal["oem"] = Field(description="a CCSDS OEM ephemeris")
    file: str = Field(..., min_length=1, max_length=1000,
                      description=_FILE_DESCRIPTION + "; one object, covering the epoch")

    @field_validator("file")
    @classmethod
    def _inside(cls, v: str) -> str:
        return _relative_inside(v, "OEM")


InitialState = Annotated[Union[CartesianState, TleState, OemState], Field(discriminator="kind")]


class Satellite(_Strict):
    name: str = Field(..., min_length=1, pattern=r"^[A-Za-z0-9_.-]+$",
                      description="unique satellite name: letters, digits, ._-")
    offsets: OrbitOffsets = Field(OrbitOffsets(), description="added to the fleet orbit's elements")
    initial_state: InitialState | None = Field(None, description=(
        "the satellite's own initial state instead of fleet.orbit and offsets: {kind: cartesian, "
        "position_m, velocity_m_s}, {kind: tle, line1, line2} or {kind: oem, file}; not with a "
        "planner"))
    spacecraft: SpacecraftOverrides = Field(SpacecraftOverrides(), description=(
        "the satellite's own mass_kg, drag_coefficient, reflectivity_coefficient, srp_area_m2, "
        "area_nominal_m2, area_max_m2, each over the fleet's spacecraft (areas: not with a planner)"))

    @model_validator(mode="after")
    def _state_or_offsets(self):
        if self.initial_state is not None and self.offsets != OrbitOffsets():
            raise _FieldError("offsets", "is given with initial_state, which replaces the fleet "
                              "orbit and its offsets", "drop one of them")
        return self


class Fleet(_Strict):
    """Either `count` identical, co-located satellites (as when deployed together) or an explicit
    `satellites` list with optional per-satellite offsets."""

    count: int | None = Field(None, ge=1, le=MAX_SATELLITES, description=(
        "number of identical, co-located satellites (named sat0, sat1, ...), 1 ... 1000; or give "
        "satellites"))
    satellites: list[Satellite] | None = Field(None, max_length=MAX_SATELLITES,
                                               description="named satellites with their own "
                                                           "offsets, at most 1000; or give count")
    orbit: InitialOrbit = Field(InitialOrbit(altitude_km=400.0),
                                description="the fleet's initial osculating orbit (GCRF, at the epoch)")

    @model_validator(mode="after")
    def _one_form(self):
        if (self.count is None) == (self.satellites is None):
            raise ValueError("give exactly one of count and satellites")
        if self.satellites is not None:
            names = [s.name for s in self.satellites]
            if len(set(names)) != len(names):
                raise ValueError("satellite names must be unique")
            if not names:
                raise ValueError("satellites must list at least one satellite")
        return self

    @model_validator(mode="after")
    def _flyable(self):
        """Every member's own orbit, offsets applied, within the fleet orbit's bounds: valid
        offsets on a valid orbit can still put a perigee underground or flip the inclination."""
        orbit = self.orbit
        if self.satellites is None:
            flown = [("orbit", "the fleet", OrbitOffsets())]
        else:
            flown = [(f"satellites[{k}].offsets", f"satellite '{s.name}'", s.offsets)
                     for k, s in enumerate(self.satellites) if s.initial_state is None]
        for where, who, offsets in flown:
            a_km = orbit.semi_major_axis_m_with(offsets) / 1e3
            perigee_km = a_km * (1 - orbit.eccentricity) - R_E_KM
            apogee_km = a_km * (1 + orbit.eccentricity) - R_E_KM
            size = f"{where}.altitude_km" if self.satellites is not None else "orbit"
            if perigee_km < PERIGEE_FLOOR_KM:
                raise _FieldError(size, f"gives {who} a perigee altitude of {perigee_km:.1f} km, "
                                  f"below the {PERIGEE_FLOOR_KM:g} km floor",
                                  "raise the altitude (or semi-major axis) or lower the eccentricity")
            if apogee_km > APOGEE_CEILING_KM:
                raise _FieldError(size, f"gives {who} an apogee altitude of {apogee_km:.1f} km, "
                                  f"above the {APOGEE_CEILING_KM:g} km ceiling",
                                  "lower the altitude (or semi-major axis) or the eccentricity")
            inclination = orbit.inclination_deg + offsets.inclination_deg
            if not 0 <= inclination <= 180:
                raise _FieldError(f"{where}.inclination_deg", f"gives {who} an inclination of "
                                  f"{inclination:g} deg, outside 0 ... 180 deg",
                                  "keep fleet.orbit.inclination_deg plus the offset within 0 ... 180")
        return self

    def members(self) -> list[Satellite]:
        if self.satellites is not None:
            return list(self.satellites)
        width = len(str(self.count - 1))
        return [Satellite(name=f"sat{k:0{width}d}") for k in range(self.count)]


class Interval(_Strict):
    """One interval of non-nominal area. `satellite` is a 0-based index or a satellite name."""

    satellite: int | str = Field(description="0-based fleet index or satellite name")
    start_utc: str = Field(..., description="start, UTC ISO-8601 with a trailing 'Z'")
    end_utc: str = Field(..., description="end (exclusive), UTC ISO-8601 with a trailing 'Z'")
    area_m2: float | None = Field(None, gt=0, le=100, description="drag area held, within the "
                                  "spacecraft's area bounds, m²; default its area_max_m2")

    @field_validator("start_utc", "end_utc")
    @classmethod
    def _iso(cls, v: str) -> str:
        return iso_utc(parse_utc(v))


class NominalSchedule(_Strict):
    """Every satellite at its nominal area throughout."""

    kind: Literal["nominal"] = Field(description="every satellite at area_nominal_m2")


class IntervalSchedule(_Strict):
    """Intervals of non-nominal area, inline."""

    kind: Literal["intervals"] = Field(description="intervals listed in the YAML")
    intervals: list[Interval] = Field(..., max_length=MAX_INTERVALS, description=(
        "intervals of non-nominal area, at most 100,000; nominal area outside them"))


class CsvSchedule(_Strict):
    """A CSV file with header `satellite,start_utc,end_utc,area_m2`, path relative to the YAML."""

    kind: Literal["csv"] = Field(description="intervals read from a CSV file")
    file: str = Field(..., min_length=1, max_length=1000,
                      description=_FILE_DESCRIPTION + " and 100,000 intervals")

    @field_validator("file")
    @classmethod
    def _inside(cls, v: str) -> str:
        return _relative_inside(v, "CSV")


class PlannerSchedule(_Strict):
    """The schedule comes from the scenario's `planner` block."""

    kind: Literal["planner"] = Field(description="intervals planned by the planner block")


Schedule = Annotated[Union[NominalSchedule, IntervalSchedule, CsvSchedule, PlannerSchedule],
                     Field(discriminator="kind")]

from ..planners.registry import PLANNER_METHODS  # noqa: E402  (the one list; imports only errors)


class Planner(_Strict):
    """A planner from the literature; its simplified model plans, Orekit replays.

    `options` holds the method's own constants (e.g. `n_intervals` for optimal control,
    `epsilon_theta_deg` for the LP); unknown options are errors naming the option."""

    method: Literal[PLANNER_METHODS] = Field(  # type: ignore[valid-type]
        description="the planner: Li & Mason 2014 optimal control or SBB, Sin 2017 LP, MPC or NLP")
    theta_target_deg: float | None = Field(None, gt=0, lt=360, description=(
        "target successive separation in argument of latitude, 0 ... 360 deg; default 360/N (Sin) "
        "or 20 (Li & Mason)"))
    horizon_days: float | None = Field(None, gt=0, le=3650,
                                       description="planning horizon, days; default duration_days")
    density_kg_m3: float | None = Field(None, gt=0, lt=1e-6, description=(
        "the planner's constant density, kg/m³; default: Li & Mason 2.5e-12, Sin 2017 its "
        "Harris-Priester minimum column"))
    options: dict[str, Union[float, int, str, bool]] = Field({}, description=(
        "the method's own constants, typed and bounded per method (units in their names), e.g. "
        "n_intervals, rk4_substeps, step_s (Li & Mason); eps_theta_deg, eps_omega_rad_s, lp_method "
        "(Sin 2017)"))


class Utility(_Strict):
    """Li & Mason utility f(θ) (Eqs 9, 12, 13); `params` are the shape constants."""

    kind: Literal["hbt", "linear", "inverse-parabolic"] = Field(
        "hbt", description="utility shape: hyperbolic tangent, linear or inverse parabolic")
    params: dict[str, float] = Field({}, description=(
        "shape constants (dimensionless), e.g. steepness, centre_fraction for hbt"))


class Lifetime(_Strict):
    """L(v) = c1 exp(c2 v) (Li & Mason Figure 1), v in m/s, L in s."""

    c1_s: float = Field(..., gt=0, description="lifetime scale c1, s (> 0)")
    c2_s_per_m: float = Field(..., lt=0, description="exponent c2, s/m (< 0), on v in m/s")


class Comparison(_Strict):
    """How a run is scored, planned beside achieved (runs.comparison, comparison.md)."""

    target_deg: float | None = Field(
        None, gt=0, lt=360, description="successive separation to reach; default: the planner's "
        "(theta_target_deg, else 20 for Li & Mason and 360/N for Sin 2017); without a planner "
        "none, and the target scores are left blank")
    tolerance_deg: float = Field(0.5, gt=0, le=45, description="'on target' band for the time "
                                 "to target, 0 ... 45 deg")


class Gravity(_Strict):
    """Holmes-Featherstone field from EIGEN-6S (degree 0: point mass only)."""

    degree: int = Field(10, ge=0, le=120, description="EIGEN-6S degree, 0 ... 120; below 2 point "
                                                      "mass only")
    order: int = Field(10, ge=0, le=120, description="EIGEN-6S order, 0 ... degree")

    @model_validator(mode="after")
    def _order(self):
        if self.order > self.degree:
            raise ValueError("order must not exceed degree")
        return self


class Srp(_Strict):
    """Cannonball SRP with Earth's conical shadow (Orekit's eclipse model), when enabled."""

    enabled: bool = Field(True, description="solar radiation pressure on (cannonball, srp_area_m2)")


class ThirdBodies(_Strict):
    """Point-mass attraction of the Sun and Moon (DE-440)."""

    sun: bool = Field(True, description="the Sun's attraction on")
    moon: bool = Field(True, description="the Moon's attraction on")


_CASE_NAME = r"^[A-Za-z0-9_][A-Za-z0-9_.-]{0,39}$"


class _DensityCase(_Strict):
    name: str | None = Field(None, pattern=_CASE_NAME, description=(
        "the case's label in the run folder (trajectories `case`, metrics, file names); default: "
        "the model ('constant' for constant density), with '_x<density_scale>' when scaled"))
    density_scale: float = Field(1.0, gt=0, le=100, description=(
        "multiplies the density the drag force sees, 0 ... 100 (applied as C_D x scale: exact "
        "for drag, and SRP does not depend on density); density_kg_m3 stays the model's"))

    @property
    def reads_packaged_cssi(self) -> bool:
        """Reads the packaged CSSI space weather (the CLI has it parsed early: runtime.boot)."""
        return False

    def _default_label(self, model: str) -> str:
        if self.name is not None:
            return self.name
        if not getattr(self, "co_rotating", True):
            model += "_inertial"
        return model if self.density_scale == 1 else f"{model}_x{self.density_scale:g}"


_CO_ROTATING = ("the air co-rotates with the Earth (drag sees v - omega_E x r); false: it is "
                "still in GCRF (drag sees the inertial v, as Li & Mason's Taylor model assumes)")


class ConstantDensity(_DensityCase):
    """The papers' assumption: one density everywhere, co-rotating with the Earth."""

    mode: Literal["constant"] = Field(description="one density everywhere")
    rho_kg_m3: float = Field(2.5e-12, gt=0, lt=1e-6, description="the density, 0 ... 1e-6 kg/m³")
    co_rotating: bool = Field(True, description=_CO_ROTATING)

    @property
    def label(self) -> str:
        return self._default_label("constant")


class ExponentialDensity(_DensityCase):
    """Li & Mason's exponential law (their Figure 2 variant, `planners.li_mason.taylor.
    ExponentialDensity`): rho0 exp(-(h - h0) / H), h the altitude above the 6378.137 km sphere
    (|r| - R_E: the Taylor model's spherical Earth, not the ellipsoid)."""

    mode: Literal["exponential"] = Field(description="rho0 exp(-(h - h0) / H) above a sphere")
    rho0_kg_m3: float = Field(2.5e-12, gt=0, lt=1e-6,
                              description="the density at altitude_ref_km, 0 ... 1e-6 kg/m³")
    altitude_ref_km: float = Field(400.0, ge=0, le=APOGEE_CEILING_KM, description=(
        "h0, above the 6378.137 km sphere, 0 ... 5000 km"))
    scale_height_km: float = Field(55.0, ge=1, le=1e4, description="H, 1 ... 10,000 km")
    co_rotating: bool = Field(True, description=_CO_ROTATING)

    @property
    def label(self) -> str:
        return self._default_label("exponential")


class HarrisPriesterMinDensity(_DensityCase):
    """Sin 2017's density as its 2018 recreation has it (`planners.sin2017.density`): the
    minimum column of the Harris-Priester table, no diurnal bulge, ln rho linear in altitude
    between rows, altitude above the recreation's 6371 km sphere; 100 ... 1000 km."""

    mode: Literal["harris-priester-min"] = Field(
        description="the Harris-Priester minimum column against altitude above a 6371 km sphere")
    co_rotating: bool = Field(True, description=_CO_ROTATING)

    @property
    def label(self) -> str:
        return self._default_label("harris-priester-min")


_CSSI_MODELS = ("nrlmsise00", "dtm2000")


class VariableDensity(_DensityCase):
    """A thermosphere model driven by historic space weather: the packaged files (CSSI for
    NRLMSISE-00 and DTM2000, SOLFSMY/DTC for JB2008; Harris-Priester needs none) or the
    scenario's own."""

    mode: Literal["variable"] = Field(description="a thermosphere model")
    model: Literal["nrlmsise00", "jb2008", "dtm2000", "harris-priester"] = Field(
        "nrlmsise00", description="NRLMSISE-00, JB2008, DTM2000 or Harris-Priester")
    cssi_file: str | None = Field(None, min_length=1, max_length=1000, description=(
        "nrlmsise00, dtm2000: a CSSI space-weather file (SpaceWeather-All-v1.2.txt format) "
        "instead of the packaged one; " + _FILE_DESCRIPTION))
    solfsmy_file: str | None = Field(None, min_length=1, max_length=1000, description=(
        "jb2008, with dtc_file: a SOLFSMY.TXT solar-index file instead of the packaged one; "
        + _FILE_DESCRIPTION))
    dtc_file: str | None = Field(None, min_length=1, max_length=1000, description=(
        "jb2008, with solfsmy_file: a DTCFILE.TXT geomagnetic file instead of the packaged one; "
        + _FILE_DESCRIPTION))

    @field_validator("cssi_file", "solfsmy_file", "dtc_file")
    @classmethod
    def _inside(cls, v: str | None) -> str | None:
        return _relative_inside(v, "space-weather file")

    @model_validator(mode="after")
    def _files_fit_the_model(self):
        if self.cssi_file is not None and self.model not in _CSSI_MODELS:
            raise _FieldError("cssi_file", f"is for nrlmsise00 and dtm2000, not {self.model}",
                              "remove it, or use solfsmy_file and dtc_file for jb2008")
        jb = (self.solfsmy_file is not None, self.dtc_file is not None)
        if any(jb) and self.model != "jb2008":
            field = "solfsmy_file" if jb[0] else "dtc_file"
            raise _FieldError(field, f"is for jb2008, not {self.model}",
                              "remove it, or use cssi_file for nrlmsise00 and dtm2000")
        if any(jb) and not all(jb):
            raise _FieldError("dtc_file" if jb[0] else "solfsmy_file", "is missing: JB2008 reads "
                              "both files", "give solfsmy_file and dtc_file together")
        return self

    @property
    def reads_packaged_cssi(self) -> bool:
        return self.model in _CSSI_MODELS and self.cssi_file is None

    @property
    def weather_files(self) -> dict[str, str]:
        """The case's own space-weather files by field name (empty: the packaged data)."""
        return {k: v for k, v in (("cssi_file", self.cssi_file), ("solfsmy_file", self.solfsmy_file),
                                  ("dtc_file", self.dtc_file)) if v is not None}

    @property
    def label(self) -> str:
        return self._default_label(self.model)


Density = Annotated[Union[ConstantDensity, VariableDensity, ExponentialDensity,
                          HarrisPriesterMinDensity], Field(discriminator="mode")]


class Integrator(_Strict):
    """Defaults were chosen on the speed/accuracy frontier (see reports/benchmarks.md).

    The default (DormandPrince853, equinoctial, 1e-4 m, carrying the eccentric longitude)
    keeps one satellite's own along-track error after 71 days within 0.00023 deg (constant
    density), 0.00018 deg (NRLMSISE-00) and 0.0032 deg (JB2008) of a converged reference,
    margins of 43, 56 and 3.2 on 0.01 deg, with the Java helpers' resolved penumbra (no shadow
    events on the day side, checks at the geometry's pace), latched drag spans and steps stopped
    before the space weather's jumps (reports/benchmarks/frontier71_checks.json,
    reports/benchmarks.md "Round 11"; before the first two it missed the target). Cheaper
    settings: DormandPrince853 2e-4 m (6 % fewer evaluations, 0.00064 / 0.0009 / 0.0021 deg);
    DormandPrince54 1e-4 m (24 % fewer, 0.0059 /
    0.0077 deg, measured with the true longitude, reports/benchmarks/frontier71.md);
    DormandPrince853 1e-3 m (18 % fewer, 0.0027 / 0.0059 / 0.0029 deg: margins of 1.7-3.7 on
    one case, no guarantee on another)."""

    type: Literal["dormand_prince_853", "dormand_prince_54", "higham_hall_54", "adams_moulton",
                  "gragg_bulirsch_stoer"] = Field(
        "dormand_prince_853",
        description="Hipparchus integrator: adaptive Runge-Kutta 8(5,3); adaptive Runge-Kutta "
                    "5(4) of Dormand-Prince (dormand_prince_54; without the helpers' resolved "
                    "penumbra, reports/benchmarks/frontier71.md) or of Higham-Hall; adaptive "
                    "Adams-Moulton multistep (restarts with a DormandPrince853 starter after every "
                    "event); or Gragg-Bulirsch-Stoer extrapolation")
    adams_steps: int = Field(5, ge=2, le=7, description="adams_moulton: steps kept (order = steps + 1); "
                                                        "8 or more reach the minimum step even in two-body motion")
    orbit_type: Literal["cartesian", "equinoctial"] = Field(
        "equinoctial", description="state integrated: equinoctial elements make Kepler motion "
                                 "nearly linear, so the same accuracy needs fewer steps")
    position_tolerance_m: float = Field(1e-4, ge=1e-9, le=100, description="1e-9 ... 100 m")
    min_step_s: float = Field(1e-3, gt=0, description="smallest integrator step, s (> 0)")
    max_step_s: float = Field(3000.0, gt=0, le=3000,
                              description="largest integrator step, up to 3000 s")

    @model_validator(mode="after")
    def _steps(self):
        if self.min_step_s >= self.max_step_s:
            raise ValueError("min_step_s must be below max_step_s")
        return self


def _one_or_a_list(schema: dict) -> None:
    """The schema of a field that takes one item or a list of them (Truth._one_or_many), so
    that editors accept `density: {mode: constant}` as the loader does."""
    array = {k: schema.pop(k) for k in list(schema) if k != "description"}
    schema["anyOf"] = [array["items"], array]


class Truth(_Strict):
    """The Orekit truth model."""

    gravity: Gravity = Field(Gravity(), description="Earth gravity field")
    srp: Srp = Field(Srp(), description="solar radiation pressure")
    third_bodies: ThirdBodies = Field(ThirdBodies(), description="Sun and Moon attraction")
    density: list[Density] = Field(
        default_factory=lambda: [ConstantDensity(mode="constant")],
        description="one density case or a list; each case is replayed separately",
        json_schema_extra=_one_or_a_list)
    integrator: Integrator = Field(Integrator(), description="numerical integrator settings")

    @field_validator("density", mode="before")
    @classmethod
    def _one_or_many(cls, v):
        return [v] if isinstance(v, dict) else v

    @model_validator(mode="after")
    def _unique_cases(self):
        labels = [d.label for d in self.density]
        if not labels:
            raise ValueError("density must name at least one case")
        for k, label in enumerate(labels):
            if label in labels[:k]:
                raise _FieldError(f"density[{k}]", f"has the label '{label}' of density"
                                  f"[{labels.index(label)}]; each case needs its own",
                                  "give one of them a different `name` (or model or scale)")
        return self


class DensityDispersion(_Strict):
    """How wrong the density may be, as multipliers of the case's density (drag sees them;
    `density_kg_m3` in a trajectory stays the model's). Both are log-normal with median 1:
    a per-member constant exp(scale_log_sigma z) and a piecewise-constant first-order
    Gauss-Markov multiplier exp(x_j), x_0 ~ N(0, markov_log_sigma²),
    x_(j+1) = phi x_j + sqrt(1 - phi²) markov_log_sigma w_j, phi = exp(-step / correlation),
    held for markov_step_days each. Forecast error of F10.7/Ap-driven density: ~30 % RMS at
    3 days ahead, ~41 % at 10 days (JGR 2009, doi 10.1029/2009JA014285)."""

    scale_log_sigma: float = Field(0.0, ge=0, le=2, description=(
        "σ of ln(scale) of one density scale per member (log-normal, median 1), 0 ... 2; 0: none"))
    markov_log_sigma: float = Field(0.0, ge=0, le=2, description=(
        "stationary σ of ln(multiplier) of the Gauss-Markov density multiplier, 0 ... 2; 0: none"))
    markov_correlation_days: float = Field(3.0, gt=0, le=3650, description=(
        "correlation time of the Gauss-Markov multiplier, 0 ... 3650 days"))
    markov_step_days: float = Field(1.0, ge=1 / 24, le=3650, description=(
        "how long each value of the multiplier holds (a daily process: 1), 1/24 ... 3650 days"))


def _scale_range(v: list[float], low: float, high: float) -> list[float]:
    if not low <= v[0] <= v[1] <= high:
        raise _FieldError("", f"[{v[0]:g}, {v[1]:g}] is not a range low <= high within "
                          f"{low:g} ... {high:g}", f"give [low, high] with {low:g} <= low <= high "
                          f"<= {high:g} ([1, 1]: no dispersion)")
    return v


class InitialStateDispersion(_Strict):
    """Gaussian errors of each satellite's initial state in its local orbital frame
    (R = r/|r|, N = r x v/|r x v|, T = N x R). Along track the satellite moves along its own
    orbit (position and velocity turn about N: the elements stay); radially and cross-track the
    position moves at an unchanged velocity, so a radial error is also an energy error, about
    twice itself in semi-major axis (a drift of ~0.25 deg/day per 100 m at 400 km)
    (orekit.state_offsets). Two-line-element-grade states are off by about 1 km along track."""

    radial_m: float = Field(0.0, ge=0, le=10_000, description="σ of the radial error, 0 ... 10,000 m")
    along_track_m: float = Field(0.0, ge=0, le=100_000,
                                 description="σ of the along-track error, 0 ... 100,000 m")
    cross_track_m: float = Field(0.0, ge=0, le=10_000,
                                 description="σ of the cross-track error, 0 ... 10,000 m")


class MonteCarlo(_Strict):
    """An ensemble: `members` replays of the same (once planned) schedule, each with its own
    dispersions, drawn from `seed` alone (validation.ensemble.dispersions gives the order).
    Drag dispersions act through the effective drag area C_D-scale x density factors x
    (A_nom + high-drag scale x (A - A_nom)); C_D and the density model stay as they are."""

    members: int = Field(..., ge=1, le=10_000, description="ensemble members, 1 ... 10,000")
    seed: int = Field(..., ge=0, lt=2**63, description="the seed every draw comes from, 0 ... 2^63 - 1")
    density: DensityDispersion = Field(DensityDispersion(), description=(
        "per-member log-normal density scale and Gauss-Markov density multiplier"))
    drag_coefficient_scale_range: list[float] = Field(
        [1.0, 1.0], min_length=2, max_length=2, description=(
            "per satellite, C_D is scaled by a value uniform in [low, high], 0.1 ... 10"))
    high_drag_area_scale_range: list[float] = Field(
        [1.0, 1.0], min_length=2, max_length=2, description=(
            "per satellite, the drag area above the nominal one (the high-drag authority) is scaled "
            "by a value uniform in [low, high], 0 ... 2 (Planet reported ~3:1 usable against ~10:1 "
            "geometric)"))
    initial_state_sigma: InitialStateDispersion = Field(InitialStateDispersion(), description=(
        "per satellite, Gaussian initial position errors: radial_m, along_track_m, cross_track_m"))

    @field_validator("drag_coefficient_scale_range")
    @classmethod
    def _cd_range(cls, v: list[float]) -> list[float]:
        return _scale_range(v, 0.1, 10.0)

    @field_validator("high_drag_area_scale_range")
    @classmethod
    def _area_range(cls, v: list[float]) -> list[float]:
        return _scale_range(v, 0.0, 2.0)


class Execution(_Strict):
    threads: int = Field(2, ge=1, le=64, description="propagation threads in the one JVM")


class Scenario(_Strict):
    name: str = Field(..., pattern=r"^[A-Za-z0-9_.-]+$", max_length=100, description=(
        "run name (default run folder runs/<name>): letters, digits, ._-, at most 100"))
    description: str = Field("", description="free text")
    tags: list[str] = Field([], description="labels; `dragval nightly --tag` selects by them")
    epoch: str = Field(..., description="UTC ISO-8601 with a trailing 'Z', e.g. 2014-02-11T00:00:00Z; "
                                        "the run must lie within " + _SPAN_TEXT +
                                        " (the packaged Sun and Moon ephemerides)")
    duration_days: float = Field(..., gt=0, le=3650, description="replay span, at most 3650 days")
    sample_step_s: float = Field(60.0, ge=MIN_SAMPLE_STEP_S, le=86400,
                                 description="output cadence, 0.1 ... 86400 s")
    spacecraft: Spacecraft = Field(Spacecraft(), description="one spacecraft model for the fleet")
    fleet: Fleet = Field(description="the satellites and their initial orbit")
    schedule: Schedule = Field(NominalSchedule(kind="nominal"),
                               description="drag-area schedule: nominal, intervals, csv or planner")
    truth: Truth = Field(Truth(), description="the Orekit truth model and its density cases")
    execution: Execution = Field(Execution(), description="how the replay runs")
    planner: Planner | None = Field(None, description="a planner from the literature (with "
                                    "schedule: {kind: planner})")
    utility: Utility | None = Field(None, description="Li & Mason utility function")
    lifetime: Lifetime | None = Field(None, description="Li & Mason lifetime model L(v)")
    comparison: Comparison = Field(Comparison(), description="how planned and achieved are scored")
    monte_carlo: MonteCarlo | None = Field(None, description=(
        "an ensemble of dispersed replays of the schedule (`dragval run` then writes "
        "ensemble.parquet, ensemble.md and fan charts)"))
    operations: Operations | None = Field(None, description=(
        "closed-loop operations: replanning cadence, navigation errors, command latency, the "
        "planner's density (flown by `dragval run`, with monte_carlo as an ensemble of closed "
        "loops, and by validation.operations.loop.run_closed_loop)"))

    @model_validator(mode="after")
    def _closed_loop(self):
        ops = self.operations
        if ops is None:
            return self
        if self.planner is None:
            raise _FieldError("operations", "needs a planner to replan with",
                              "add a planner block, or drop operations")
        for field in ("replan_every_days", "margin_replan_every_days", "truth_after_horizon_days"):
            days = getattr(ops, field)
            steps = (days or 0.0) * 86400.0 / self.sample_step_s
            if abs(steps - round(steps)) > 1e-9:
                raise _FieldError(f"operations.{field}", f"is {days:g} d, not a whole number of "
                                  f"sample_step_s ({self.sample_step_s:g} s)",
                                  f"make operations.{field} a multiple of sample_step_s")
        return self

    @model_validator(mode="after")
    def _span(self):
        # duration_days <= 3650 and an epoch before 2150 cannot overflow a datetime
        if self.end_utc > RUN_END_LAST:
            raise _FieldError("duration_days", f"ends the run after {iso_utc(RUN_END_LAST)}, the "
                              "end of the packaged Sun and Moon ephemerides",
                              f"keep epoch ... epoch + duration_days within {_SPAN_TEXT}")
        samples = self.duration_days * 86400.0 / self.sample_step_s + 1
        if samples > MAX_SAMPLES_PER_SATELLITE:
            raise _FieldError("sample_step_s", f"gives {samples:.3g} samples per satellite, more "
                              f"than {MAX_SAMPLES_PER_SATELLITE}",
                              "raise sample_step_s or shorten duration_days")
        return self

    @model_validator(mode="after")
    def _initial_states(self):
        for k, sat in enumerate(self.fleet.members()):
            state, field = sat.initial_state, f"fleet.satellites[{k}].initial_state"
            if state is not None and self.planner is not None:
                raise _FieldError(field, "is given in a planner scenario: the planners model the "
                                  "fleet's circular fleet.orbit", "drop initial_state, or replay "
                                  "the planned schedule as intervals or csv")
            if isinstance(state, TleState):
                age = abs((self.epoch_utc - tle_epoch(state.line1)).total_seconds()) / 86400
                if age > MAX_TLE_AGE_DAYS:
                    raise _FieldError(f"{field}.line1", f"has its epoch {age:.1f} days from the "
                                      f"scenario epoch, more than {MAX_TLE_AGE_DAYS:g}",
                                      "use a TLE issued near the epoch")
        return self

    @model_validator(mode="after")
    def _own_spacecraft(self):
        for k, sat in enumerate(self.fleet.satellites or []):
            field = f"fleet.satellites[{k}].spacecraft"
            given = sat.spacecraft.given()
            areas = [a for a in ("area_nominal_m2", "area_max_m2") if a in given]
            if areas and self.planner is not None:
                raise _FieldError(f"{field}.{areas[0]}", "is given in a planner scenario: the "
                                  "planner models the fleet's spacecraft areas",
                                  "set the areas in spacecraft, for the whole fleet")
            merged = {**self.spacecraft.model_dump(), **given}
            if merged["area_max_m2"] < merged["area_nominal_m2"]:
                raise _FieldError(field, "gives an area_max_m2 below its area_nominal_m2",
                                  "make the satellite's maximum drag area at least its nominal one")
        return self

    def spacecraft_of(self, sat_index: int) -> Spacecraft:
        """Fleet member `sat_index`'s spacecraft: its own parameters over the fleet's."""
        given = self.fleet.members()[sat_index].spacecraft.given()
        return self.spacecraft.model_copy(update=given) if given else self.spacecraft

    @model_validator(mode="after")
    def _planner_schedule(self):
        if isinstance(self.schedule, PlannerSchedule) and self.planner is None:
            raise ValueError("schedule.kind is 'planner' but there is no planner block")
        if self.planner is not None and not isinstance(self.schedule, PlannerSchedule):
            raise ValueError("a planner block needs schedule: {kind: planner}")
        return self

    @field_validator("epoch")
    @classmethod
    def _epoch(cls, v: str) -> str:
        value = parse_utc(v)
        if not EPOCH_FIRST <= value < RUN_END_LAST:
            raise _FieldError("", f"is outside {_SPAN_TEXT}, the span of the packaged Sun and "
                              "Moon ephemerides", f"move the run within {_SPAN_TEXT}")
        return iso_utc(value)

    @property
    def epoch_utc(self) -> datetime:
        return parse_utc(self.epoch)

    @property
    def end_utc(self) -> datetime:
        return self.epoch_utc + timedelta(days=self.duration_days)

    def resolved_dict(self) -> dict:
        """Every field with defaults filled: what `dragval run` stores beside its results."""
        return self.model_dump(mode="json")

    def digest(self) -> str:
        import hashlib

        text = json.dumps(self.resolved_dict(), sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(text.encode()).hexdigest()

    def input_files(self) -> dict[str, str]:
        """Every file the scenario names, by field path (relative to the scenario's folder): the
        CSV schedule, each case's space weather, each satellite's OEM. Their contents change a
        run's bits as much as the YAML does, so the run key digests them (runs.replay.run_key)."""
        files = {"schedule.file": self.schedule.file} if isinstance(self.schedule, CsvSchedule) else {}
        for k, case in enumerate(self.truth.density):
            files.update({f"truth.density[{k}].{f}": v
                          for f, v in getattr(case, "weather_files", {}).items()})
        for k, sat in enumerate(self.fleet.satellites or []):
            if isinstance(sat.initial_state, OemState):
                files[f"fleet.satellites[{k}].initial_state.file"] = sat.initial_state.file
        return files


_TAGS = {"nominal", "intervals", "csv", "planner", "constant", "variable", "exponential",
         "harris-priester-min", "cartesian", "tle", "oem"}
_UNION_MEMBERS = {"int", "str", "float", "bool"}


def _field_path(loc: tuple) -> str:
    """pydantic's error location as the user's dotted field path. Discriminated unions put the
    tag in the location (schedule → 'intervals' → intervals …) and plain unions the member
    type tried (satellite → 'int'); neither is a field the user wrote."""
    parts: list[str] = []
    items = list(loc)
    while items and items[-1] in _UNION_MEMBERS:
        items.pop()
    for k, item in enumerate(items):
        prev = items[k - 1] if k else None
        is_tag = item in _TAGS and (prev in ("schedule", "initial_state") or (
            isinstance(prev, int) and k >= 2 and items[k - 2] == "density"))
        if is_tag:
            continue
        if isinstance(item, int):
            parts.append(f"[{item}]")
        else:
            parts.append(("." if parts else "") + str(item))
    return "".join(parts) or "scenario"


_FIXES = {
    "extra_forbidden": "remove it or check its spelling against `dragval schema`",
    "missing": "add it (see `dragval schema`)",
    "union_tag_invalid": "use one of the allowed values",
    "union_tag_not_found": "add the discriminating key",
}


def _from_validation_error(exc: ValidationError) -> InputError:
    err = exc.errors()[0]
    field = _field_path(err["loc"])
    cause = err.get("ctx", {}).get("error")
    if isinstance(cause, _FieldError):
        if cause.field:
            field = cause.field if field == "scenario" else f"{field}.{cause.field}"
        return InputError(field, cause.problem, cause.fix)
    message = err["msg"].removeprefix("Value error, ")
    if err["type"] == "union_tag_not_found":
        message = f"needs a '{err['ctx']['discriminator'].strip(chr(39))}' key"
    fix = _FIXES.get(err["type"], "correct the value (see `dragval schema`)")
    return InputError(field, message, fix)


def parse_scenario(document: object) -> Scenario:
    if not isinstance(document, dict):
        raise InputError("scenario", "the file must hold a YAML mapping of fields",
                         "start from a file in scenarios/")
    try:
        return Scenario.model_validate(document)
    except ValidationError as exc:
        raise _from_validation_error(exc) from None


_KEY = re.compile(r"^[A-Za-z0-9_.-]{1,40}$")
_MERGE_TAG = "tag:yaml.org,2002:merge"


def _repeated_key(root: yaml.Node) -> tuple[str, int, int] | None:
    """The first key given twice in one mapping, as (dotted path, first line, second line).

    YAML keeps the last of two equal keys without a word, so a second `mass_kg` would silently
    win. Breadth first without recursion, and each node once, so neither deep nesting nor an
    alias bomb makes this walk the expensive part."""
    seen: set[int] = set()
    queue = deque([(root, "")])
    while queue:
        node, where = queue.popleft()
        if id(node) in seen:
            continue
        seen.add(id(node))
        if isinstance(node, yaml.SequenceNode):
            queue.extend((item, f"{where}[{k}]") for k, item in enumerate(node.value))
        elif isinstance(node, yaml.MappingNode):
            first_line: dict[tuple[str, str], int] = {}
            for key, value in node.value:
                if not isinstance(key, yaml.ScalarNode) or key.tag == _MERGE_TAG:
                    queue.append((value, where))  # merged keys may override: that is their use
                    continue
                name = key.value if _KEY.match(key.value) else _excerpt(key.value)
                path = f"{where}.{name}" if where else name
                line = key.start_mark.line + 1
                if (key.tag, key.value) in first_line:
                    return path, first_line[(key.tag, key.value)], line
                first_line[(key.tag, key.value)] = line
                queue.append((value, path))
    return None


def read_yaml(path: Path, what: str, prefix: str = "",
              syntax_fix: str = "fix the YAML syntax") -> object:
    """The document in a YAML file we are given (scenario, baseline), or one `InputError` naming
    the file (`prefix` goes before the key path of a repeated key)."""
    path = Path(path)
    if not path.is_file():  # a folder, a missing file or a FIFO that would block the read
        raise InputError(str(path), "is not a file", f"give the path of a {what}")
    with path.open("rb") as fh:
        data = fh.read(MAX_FILE_BYTES + 1)
    if len(data) > MAX_FILE_BYTES:
        raise InputError(str(path), f"is larger than {MAX_FILE_BYTES // 2**20} MB, the limit for a "
                         f"{what}", "split it up or trim it")
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError:
        raise InputError(str(path), "is not UTF-8 text", f"save it as a UTF-8 {what}") from None
    loader = None
    try:
        loader = yaml.SafeLoader(text)  # already reads: refuses control characters
        node = loader.get_single_node()
        repeated = _repeated_key(node) if node is not None else None
        if repeated:
            key, first, second = repeated
            raise InputError(f"{prefix}{key}", f"is given twice (lines {first} and {second}); YAML "
                             "would silently keep the last", "keep only one of them")
        return loader.construct_document(node) if node is not None else None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        raise InputError(str(path), f"is not valid YAML{where}", syntax_fix) from None
    except RecursionError:
        raise InputError(str(path), "nests too deeply for the YAML reader",
                         f"write the {what} with far fewer levels of nesting") from None
    finally:
        if loader is not None:
            loader.dispose()


def load_scenario(path: str | Path) -> tuple[Scenario, Path]:
    """Read and validate a scenario YAML; returns it with the folder relative paths start from."""
    path = Path(path)
    if not path.is_file():
        raise InputError("SCENARIO", f"'{path}' is not a file", "give the path of a scenario YAML")
    scenario = parse_scenario(read_yaml(path, "scenario YAML"))
    return scenario, path.parent.resolve()


class _DescribedSchema(GenerateJsonSchema):
    """The schema without pydantic's per-field titles ("Rho Kg M3"): editors then show the key
    itself beside its description, which carries the units and bounds."""

    def field_title_should_be_set(self, schema) -> bool:
        return False


def json_schema() -> dict:
    return Scenario.model_json_schema(schema_generator=_DescribedSchema)


_CSV_HEADER = ["satellite", "start_utc", "end_utc", "area_m2"]


def _csv_interval(row: list[str], line: int) -> Interval:
    field, fix = f"schedule.file line {line}", ("write an index or name, two UTC ISO-8601 times "
                                                "with a 'Z' and an area in m²")
    try:
        if len(row) != len(_CSV_HEADER):
            raise ValueError
        sat = row[0].strip()
        return Interval(satellite=int(sat) if sat.isascii() and sat.isdigit() else sat,
                        start_utc=row[1], end_utc=row[2], area_m2=float(row[3]))
    except ValidationError as exc:  # pydantic's messages name the column, never quote the value
        err = _from_validation_error(exc)
        raise InputError(field, f"{err.field} {err.problem}", fix) from None
    except ValueError:
        raise InputError(field, "is not satellite,start_utc,end_utc,area_m2", fix) from None


def input_file(file: str, base: Path, field: str, what: str) -> Path:
    """The resolved path of an input file the scenario names (`file`, relative to the scenario
    folder `base`), or one InputError naming `field`.

    Only files inside `base` are accepted, whatever symlinks say, and errors never quote the
    file: a scenario pointing at a secret must not put the secret in a log."""
    folder = Path(base).resolve()
    shown = _excerpt(file)
    try:
        path = (folder / file).resolve()
    except (OSError, RuntimeError, ValueError):  # symlink loop, name too long, NUL
        raise InputError(field, f"{shown} cannot be resolved to a file",
                         f"give a {what} path relative to the scenario file") from None
    if not path.is_relative_to(folder):
        raise InputError(field, f"{shown} leads outside the scenario's folder",
                         _INSIDE.format(what=what))
    if not path.is_file():
        raise InputError(field, f"{shown} does not exist or is not a regular file",
                         f"give a {what} path relative to the scenario file")
    if path.stat().st_size > MAX_FILE_BYTES:
        raise InputError(field, f"{shown} is larger than {MAX_FILE_BYTES // 2**20} MB",
                         f"keep a {what} within {MAX_FILE_BYTES // 2**20} MB")
    return path


def read_schedule_csv(file: str, base: Path) -> list[Interval]:
    """Intervals from the schedule CSV `file` (relative to the scenario folder `base`, read as
    `input_file` allows). Errors name the line and say what was expected but never quote the
    file. Rows are checked as they are read, so an oversized file stops at the limit instead of
    first becoming a huge table."""
    path = input_file(file, base, "schedule.file", "CSV")
    shown = _excerpt(file)
    rows: list[Interval] = []
    with path.open(newline="", encoding="utf-8-sig") as fh:
        reader = csv.reader(fh)
        try:
            header = next(reader, None)
            if header is None or [f.strip() for f in header] != _CSV_HEADER:
                raise InputError("schedule.file", f"{shown} does not start with the header line "
                                 "satellite,start_utc,end_utc,area_m2",
                                 "make that header the first line")
            for row in reader:
                if not any(cell.strip() for cell in row):
                    continue
                if len(rows) == MAX_INTERVALS:
                    raise InputError("schedule.file", f"{shown} has more than {MAX_INTERVALS} "
                                     "intervals", "split the schedule into several runs")
                rows.append(_csv_interval(row, reader.line_num))
        except UnicodeDecodeError:
            raise InputError("schedule.file", f"{shown} is not UTF-8 text",
                             "save the schedule as a UTF-8 CSV") from None
        except csv.Error:
            raise InputError(f"schedule.file line {reader.line_num}", "is not valid CSV",
                             "write comma-separated satellite,start_utc,end_utc,area_m2") from None
    return rows
