"""The scenario schema: what a dragval YAML file may say, with units in the field names.

`load_scenario(path)` returns a validated `Scenario` or raises one `InputError` naming the
field and the fix. Everything is checked here that can be checked without the JVM; checks that
need Orekit data (space-weather coverage) live in `checks.py`.
"""

from __future__ import annotations

import csv
import json
from datetime import datetime, timedelta
from pathlib import Path
from typing import Annotated, Literal, Union

import yaml
from pydantic import (BaseModel, ConfigDict, Field, ValidationError, field_validator,
                      model_validator)

from .errors import InputError
from .timeutil import iso_utc, parse_utc


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)


class Spacecraft(_Strict):
    """Defaults are Planet's Flock 1 Dove (Li & Mason 2014, appendix)."""

    mass_kg: float = Field(4.9, gt=0)
    drag_coefficient: float = Field(2.2, gt=0, description="C_D")
    reflectivity_coefficient: float = Field(1.3, ge=0, le=2, description="C_R")
    area_nominal_m2: float = Field(0.0371, gt=0, description="minimum (low-drag) drag area")
    area_max_m2: float = Field(0.225, gt=0, description="maximum (high-drag) drag area")
    srp_area_m2: float = Field(0.0371, ge=0)

    @model_validator(mode="after")
    def _areas(self):
        if self.area_max_m2 < self.area_nominal_m2:
            raise ValueError("area_max_m2 is below area_nominal_m2; the maximum drag area must be "
                             "at least the nominal one")
        return self


class OrbitOffsets(_Strict):
    """Per-satellite offsets added to the fleet orbit."""

    altitude_km: float = 0.0
    arg_latitude_deg: float = 0.0
    raan_deg: float = 0.0
    inclination_deg: float = 0.0


class InitialOrbit(_Strict):
    """Initial osculating orbit in GCRF. Give exactly one of altitude_km and semi_major_axis_km;
    altitude is above the WGS84 equatorial radius (a = R_E + h)."""

    altitude_km: float | None = Field(None, gt=100, lt=3000)
    semi_major_axis_km: float | None = Field(None, gt=6478, lt=10000)
    eccentricity: float = Field(0.0, ge=0, lt=0.1)
    inclination_deg: float = Field(51.6, ge=0, le=180)
    raan_deg: float = 0.0
    arg_perigee_deg: float = 0.0
    arg_latitude_deg: float = 0.0

    @model_validator(mode="after")
    def _one_size(self):
        if (self.altitude_km is None) == (self.semi_major_axis_km is None):
            raise ValueError("give exactly one of altitude_km and semi_major_axis_km")
        return self


class Satellite(_Strict):
    name: str = Field(..., min_length=1, pattern=r"^[A-Za-z0-9_.-]+$")
    offsets: OrbitOffsets = OrbitOffsets()


class Fleet(_Strict):
    """Either `count` identical, co-located satellites (as when deployed together) or an explicit
    `satellites` list with optional per-satellite offsets."""

    count: int | None = Field(None, ge=1, le=1000)
    satellites: list[Satellite] | None = None
    orbit: InitialOrbit = InitialOrbit(altitude_km=400.0)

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

    def members(self) -> list[Satellite]:
        if self.satellites is not None:
            return list(self.satellites)
        width = len(str(self.count - 1))
        return [Satellite(name=f"sat{k:0{width}d}") for k in range(self.count)]


class Interval(_Strict):
    """One interval of non-nominal area. `satellite` is a 0-based index or a satellite name."""

    satellite: int | str
    start_utc: str
    end_utc: str
    area_m2: float | None = Field(None, gt=0, description="default: the spacecraft's area_max_m2")

    @field_validator("start_utc", "end_utc")
    @classmethod
    def _iso(cls, v: str) -> str:
        return iso_utc(parse_utc(v))


class NominalSchedule(_Strict):
    kind: Literal["nominal"]


class IntervalSchedule(_Strict):
    kind: Literal["intervals"]
    intervals: list[Interval]


class CsvSchedule(_Strict):
    """A CSV file with header `satellite,start_utc,end_utc,area_m2`, path relative to the YAML."""

    kind: Literal["csv"]
    file: str


class PlannerSchedule(_Strict):
    """The schedule comes from the scenario's `planner` block."""

    kind: Literal["planner"]


Schedule = Annotated[Union[NominalSchedule, IntervalSchedule, CsvSchedule, PlannerSchedule],
                     Field(discriminator="kind")]

PLANNER_METHODS = ("li-mason-optimal", "li-mason-sbb", "sin2017-lp", "sin2017-mpc", "sin2017-nlp")


class Planner(_Strict):
    """A planner from the literature; its simplified model plans, Orekit replays.

    `options` holds the method's own constants (e.g. `n_intervals` for optimal control,
    `epsilon_theta_deg` for the LP); unknown options are errors naming the option."""

    method: Literal[PLANNER_METHODS]  # type: ignore[valid-type]
    theta_target_deg: float | None = Field(None, gt=0, lt=360, description="default: 360/N (Sin) or 20 (Li & Mason)")
    horizon_days: float | None = Field(None, gt=0, le=3650, description="default: duration_days")
    density_kg_m3: float | None = Field(None, gt=0, lt=1e-6, description="planner's constant density (Li & Mason)")
    options: dict[str, Union[float, int, str, bool]] = {}


class Utility(_Strict):
    """Li & Mason utility f(θ) (Eqs 9, 12, 13); `params` are the shape constants."""

    kind: Literal["hbt", "linear", "inverse-parabolic"] = "hbt"
    params: dict[str, float] = {}


class Lifetime(_Strict):
    """L(v) = c1 exp(c2 v) (Li & Mason Figure 1), v in m/s, L in s."""

    c1_s: float = Field(..., gt=0)
    c2_s_per_m: float = Field(..., lt=0)


class Gravity(_Strict):
    """Holmes-Featherstone field from EIGEN-6S (degree 0: point mass only)."""

    degree: int = Field(10, ge=0, le=120)
    order: int = Field(10, ge=0, le=120)

    @model_validator(mode="after")
    def _order(self):
        if self.order > self.degree:
            raise ValueError("order must not exceed degree")
        return self


class Srp(_Strict):
    """Cannonball SRP with Earth's conical shadow (Orekit's eclipse model), when enabled."""

    enabled: bool = True


class ThirdBodies(_Strict):
    sun: bool = True
    moon: bool = True


class ConstantDensity(_Strict):
    """The papers' assumption: one density everywhere, co-rotating with the Earth."""

    mode: Literal["constant"]
    rho_kg_m3: float = Field(2.5e-12, gt=0, lt=1e-6)

    @property
    def label(self) -> str:
        return "constant"


class VariableDensity(_Strict):
    """A thermosphere model driven by the packaged historic space weather (CSSI for NRLMSISE-00
    and DTM2000, SOLFSMY/DTC for JB2008; Harris-Priester needs none)."""

    mode: Literal["variable"]
    model: Literal["nrlmsise00", "jb2008", "dtm2000", "harris-priester"] = "nrlmsise00"

    @property
    def label(self) -> str:
        return self.model


Density = Annotated[Union[ConstantDensity, VariableDensity], Field(discriminator="mode")]


class Integrator(_Strict):
    """Defaults were chosen on the speed/accuracy frontier (see reports/benchmarks.md)."""

    type: Literal["dormand_prince_853", "adams_moulton", "gragg_bulirsch_stoer"] = Field(
        "dormand_prince_853",
        description="Hipparchus integrator: adaptive Runge-Kutta 8(5,3), adaptive Adams-Moulton "
                    "multistep (restarts with a DormandPrince853 starter after every event), or "
                    "Gragg-Bulirsch-Stoer extrapolation")
    adams_steps: int = Field(5, ge=2, le=7, description="adams_moulton: steps kept (order = steps + 1); "
                                                        "8 or more reach the minimum step even in two-body motion")
    orbit_type: Literal["cartesian", "equinoctial"] = Field(
        "equinoctial", description="state integrated: equinoctial elements make Kepler motion "
                                 "nearly linear, so the same accuracy needs fewer steps")
    position_tolerance_m: float = Field(1e-4, gt=0, le=100)
    min_step_s: float = Field(1e-3, gt=0)
    max_step_s: float = Field(3000.0, gt=0, le=3000)

    @model_validator(mode="after")
    def _steps(self):
        if self.min_step_s >= self.max_step_s:
            raise ValueError("min_step_s must be below max_step_s")
        return self


class Truth(_Strict):
    gravity: Gravity = Gravity()
    srp: Srp = Srp()
    third_bodies: ThirdBodies = ThirdBodies()
    density: list[Density] = Field(
        default_factory=lambda: [ConstantDensity(mode="constant")],
        description="one density case or a list; each case is replayed separately")
    integrator: Integrator = Integrator()

    @field_validator("density", mode="before")
    @classmethod
    def _one_or_many(cls, v):
        return [v] if isinstance(v, dict) else v

    @model_validator(mode="after")
    def _unique_cases(self):
        labels = [d.label for d in self.density]
        if not labels:
            raise ValueError("density must name at least one case")
        if len(set(labels)) != len(labels):
            raise ValueError("density cases must differ")
        return self


class Execution(_Strict):
    threads: int = Field(2, ge=1, le=64, description="propagation threads in the one JVM")


class Scenario(_Strict):
    name: str = Field(..., pattern=r"^[A-Za-z0-9_.-]+$", max_length=100)
    description: str = ""
    tags: list[str] = []
    epoch: str = Field(..., description="UTC ISO-8601, e.g. 2014-02-11T00:00:00Z")
    duration_days: float = Field(..., gt=0, le=3650)
    sample_step_s: float = Field(60.0, gt=0, le=86400)
    spacecraft: Spacecraft = Spacecraft()
    fleet: Fleet
    schedule: Schedule = NominalSchedule(kind="nominal")
    truth: Truth = Truth()
    execution: Execution = Execution()
    planner: Planner | None = None
    utility: Utility | None = None
    lifetime: Lifetime | None = None

    @model_validator(mode="after")
    def _span(self):
        try:
            self.end_utc
        except OverflowError:
            raise ValueError("epoch + duration_days is past the year 9999") from None
        return self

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
        return iso_utc(parse_utc(v))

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


_TAGS = {"nominal", "intervals", "csv", "planner", "constant", "variable"}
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
        is_tag = item in _TAGS and (prev == "schedule" or (isinstance(prev, int) and k >= 2
                                                           and items[k - 2] == "density"))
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


def load_scenario(path: str | Path) -> tuple[Scenario, Path]:
    """Read and validate a scenario YAML; returns it with the folder relative paths start from."""
    path = Path(path)
    if not path.is_file():
        raise InputError("SCENARIO", f"'{path}' is not a file", "give the path of a scenario YAML")
    try:
        document = yaml.safe_load(path.read_text())
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        raise InputError(str(path), f"is not valid YAML{where}", "fix the YAML syntax") from None
    except UnicodeDecodeError:
        raise InputError(str(path), "is not UTF-8 text", "save it as UTF-8 YAML") from None
    scenario = parse_scenario(document)
    return scenario, path.parent.resolve()


def json_schema() -> dict:
    return Scenario.model_json_schema()


def read_schedule_csv(path: Path) -> list[Interval]:
    """Intervals from a schedule CSV; errors name the file, line and column."""
    if not path.is_file():
        raise InputError("schedule.file", f"'{path}' does not exist",
                         "give a CSV path relative to the scenario file")
    rows: list[Interval] = []
    with path.open(newline="") as fh:
        reader = csv.DictReader(fh)
        expected = ["satellite", "start_utc", "end_utc", "area_m2"]
        if reader.fieldnames is None or [f.strip() for f in reader.fieldnames] != expected:
            raise InputError("schedule.file", f"'{path.name}' header is {reader.fieldnames}",
                             "use the header satellite,start_utc,end_utc,area_m2")
        for line, row in enumerate(reader, start=2):
            try:
                sat = row["satellite"].strip()
                rows.append(Interval(satellite=int(sat) if sat.isdigit() else sat,
                                     start_utc=row["start_utc"], end_utc=row["end_utc"],
                                     area_m2=float(row["area_m2"])))
            except (ValidationError, ValueError, TypeError, AttributeError):
                raise InputError(f"schedule.file {path.name} line {line}",
                                 "is not satellite,start_utc,end_utc,area_m2",
                                 "write an index or name, two UTC ISO-8601 times and an area in m²") from None
    return rows
