"""Plain values the truth model is built from: no schema objects below this line.

`runs.specs` converts a scenario into these, in one place; the Orekit layer reads only them (as
hapsira's kernels take floats under its object layer). SI units and radians throughout.
"""

from __future__ import annotations

from dataclasses import dataclass

VARIABLE_MODELS = ("nrlmsise00", "jb2008", "dtm2000", "harris-priester")
# the planners' own laws, of altitude alone above a sphere (`sphere_radius_m`)
PLANNER_MODELS = ("exponential", "harris-priester-min")


@dataclass(frozen=True)
class DensitySpec:
    """One density case: `model` "constant" (`rho_kg_m3` everywhere), one of PLANNER_MODELS
    or one of VARIABLE_MODELS driven by space weather: the data's, or the files named
    (absolute paths: `cssi_file` for NRLMSISE-00 and DTM2000, `solfsmy_file` and `dtc_file`
    for JB2008). The drag force sees `scale` times the model's density.

    "exponential": `rho_kg_m3` exp(-(h - `altitude_ref_m`) / `scale_height_m`);
    "harris-priester-min": ln rho linear in h between the rows (`table_altitude_m`,
    `table_rho_kg_m3`); h = |r| - `sphere_radius_m` for both. The constant and planner models
    co-rotate with the Earth unless `co_rotating` is False (the air then rests in GCRF); the
    variable models always co-rotate."""

    model: str
    rho_kg_m3: float | None = None
    name: str | None = None  # the case's label; default the model
    scale: float = 1.0
    cssi_file: str | None = None
    solfsmy_file: str | None = None
    dtc_file: str | None = None
    co_rotating: bool = True
    altitude_ref_m: float | None = None
    scale_height_m: float | None = None
    sphere_radius_m: float | None = None
    table_altitude_m: tuple[float, ...] = ()
    table_rho_kg_m3: tuple[float, ...] = ()

    @property
    def label(self) -> str:
        return self.name or self.model

    @property
    def weather_files(self) -> tuple[str, ...]:
        return tuple(f for f in (self.cssi_file, self.solfsmy_file, self.dtc_file) if f)

    @property
    def constant(self) -> bool:
        return self.model == "constant"


@dataclass(frozen=True)
class SpacecraftSpec:
    mass_kg: float
    drag_coefficient: float
    reflectivity_coefficient: float
    srp_area_m2: float


@dataclass(frozen=True)
class IntegratorSpec:
    type: str  # config.scenario.Integrator.type: dormand_prince_853 | dormand_prince_54 | ...
    orbit_type: str  # equinoctial | cartesian
    position_tolerance_m: float
    min_step_s: float
    max_step_s: float
    adams_steps: int = 5


@dataclass(frozen=True)
class ForceModelSpec:
    """Which forces act (besides drag, which comes with an atmosphere) and how to integrate."""

    gravity_degree: int  # < 2: point mass
    gravity_order: int
    sun: bool
    moon: bool
    srp: bool
    integrator: IntegratorSpec


@dataclass(frozen=True)
class OrbitSpec:
    """Osculating Keplerian elements in GCRF at the epoch (true argument of latitude)."""

    sma_m: float
    eccentricity: float
    inclination_rad: float
    raan_rad: float
    arg_perigee_rad: float
    arg_latitude_rad: float


@dataclass(frozen=True)
class CartesianStateSpec:
    """A GCRF state at the epoch: position (m) and velocity (m/s), osculating."""

    position_m: tuple[float, float, float]
    velocity_m_s: tuple[float, float, float]
