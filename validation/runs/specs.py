"""The one place a scenario becomes the plain values of the Orekit layer (orekit.spec)."""

from __future__ import annotations

import math
from pathlib import Path

from ..config.errors import InputError
from ..config.scenario import (
    CartesianState,
    Density,
    InitialOrbit,
    OemState,
    OrbitOffsets,
    Scenario,
    Spacecraft,
    TleState,
    Truth,
    check_flyable_state,
    input_file,
)
from ..orekit.oem import oem_state_at
from ..orekit.propagation import tle_state_at
from ..orekit.spec import (
    CartesianStateSpec,
    DensitySpec,
    ForceModelSpec,
    IntegratorSpec,
    OrbitSpec,
    SpacecraftSpec,
)
from ..planners.li_mason.taylor import EARTH_RADIUS_M as LI_MASON_RADIUS_M
from ..planners.sin2017 import density as sin2017_density
from ..planners.sin2017.model import Sin2017Params


def density_spec(density: Density, base: Path | None = None, field: str = "truth.density") -> DensitySpec:
    """The case as plain values; its own space-weather files are resolved inside the scenario
    folder `base` (input_file's rules; errors name `field`.<file field>)."""
    if density.mode == "constant":
        return DensitySpec("constant", density.rho_kg_m3, density.label, density.density_scale,
                           co_rotating=density.co_rotating)
    if density.mode == "exponential":  # Li & Mason's law, above their sphere (taylor.py)
        return DensitySpec("exponential", density.rho0_kg_m3, density.label, density.density_scale,
                           co_rotating=density.co_rotating,
                           altitude_ref_m=density.altitude_ref_km * 1e3,
                           scale_height_m=density.scale_height_km * 1e3,
                           sphere_radius_m=LI_MASON_RADIUS_M)
    if density.mode == "harris-priester-min":  # the recreation's table, radius and rule
        altitude_m, rho_kg_m3 = sin2017_density.table()
        return DensitySpec("harris-priester-min", None, density.label, density.density_scale,
                           co_rotating=density.co_rotating,
                           sphere_radius_m=Sin2017Params().r_earth_m,
                           table_altitude_m=tuple(map(float, altitude_m)),
                           table_rho_kg_m3=tuple(map(float, rho_kg_m3)))
    files = density.weather_files
    if files and base is None:
        raise ValueError(f"{field} names space-weather files: the scenario folder is needed")
    paths = {k: str(input_file(v, base, f"{field}.{k}", "space-weather file"))
             for k, v in files.items()}
    return DensitySpec(density.model, None, density.label, density.density_scale, **paths)


def density_specs(scenario: Scenario, base: Path | None = None) -> list[DensitySpec]:
    return [density_spec(d, base, f"truth.density[{k}]") for k, d in enumerate(scenario.truth.density)]


def spacecraft_spec(spacecraft: Spacecraft) -> SpacecraftSpec:
    """The drag and SRP parameters (the areas go into the area profile: config.schedule);
    a fleet member's own spacecraft is `Scenario.spacecraft_of(k)`."""
    return SpacecraftSpec(spacecraft.mass_kg, spacecraft.drag_coefficient,
                          spacecraft.reflectivity_coefficient, spacecraft.srp_area_m2)


def force_model_spec(truth: Truth) -> ForceModelSpec:
    i = truth.integrator
    return ForceModelSpec(
        gravity_degree=truth.gravity.degree, gravity_order=truth.gravity.order,
        sun=truth.third_bodies.sun, moon=truth.third_bodies.moon, srp=truth.srp.enabled,
        integrator=IntegratorSpec(i.type, i.orbit_type, i.position_tolerance_m, i.min_step_s,
                                  i.max_step_s, i.adams_steps))


def orbit_spec(orbit: InitialOrbit, offsets: OrbitOffsets) -> OrbitSpec:
    # the sums in degrees, then radians: the arithmetic (and so the bits) replays always had
    return OrbitSpec(
        sma_m=orbit.semi_major_axis_m_with(offsets), eccentricity=orbit.eccentricity,
        inclination_rad=math.radians(orbit.inclination_deg + offsets.inclination_deg),
        raan_rad=math.radians(orbit.raan_deg + offsets.raan_deg),
        arg_perigee_rad=math.radians(orbit.arg_perigee_deg),
        arg_latitude_rad=math.radians(orbit.arg_latitude_deg + offsets.arg_latitude_deg))


def member_orbit(scenario: Scenario, sat_index: int,
                 base: Path | None = None) -> OrbitSpec | CartesianStateSpec:
    """A fleet member's initial state: the fleet orbit with its offsets, or its own
    initial_state as a GCRF state at the epoch (a TLE through SGP4, an OEM interpolated; an OEM
    file is read inside the scenario folder `base`)."""
    sat = scenario.fleet.members()[sat_index]
    state, field = sat.initial_state, f"fleet.satellites[{sat_index}].initial_state"
    if state is None:
        return orbit_spec(scenario.fleet.orbit, sat.offsets)
    if isinstance(state, CartesianState):
        return CartesianStateSpec(tuple(state.position_m), tuple(state.velocity_m_s))
    from jpype import JException

    if isinstance(state, TleState):
        try:
            p, v = tle_state_at(state.line1, state.line2, scenario.epoch_utc)
        except JException:
            raise InputError(field, "is a TLE Orekit cannot read or SGP4 cannot propagate to the "
                             "epoch", "give a valid TLE issued near the epoch") from None
    else:
        if base is None:
            raise ValueError(f"{field} names an OEM file: the scenario folder is needed")
        path = input_file(state.file, base, f"{field}.file", "OEM")
        try:
            p, v = oem_state_at(path.read_text(encoding="utf-8-sig", errors="replace"),
                                scenario.epoch_utc, path.name)
        except ValueError as exc:
            raise InputError(f"{field}.file", f"'{path.name}' {exc}", "give a one-object OEM "
                             "whose span holds the epoch") from None
        except JException:
            raise InputError(f"{field}.file", f"'{path.name}' is not an OEM Orekit can read",
                             "give a CCSDS OEM (KVN or XML)") from None
    return CartesianStateSpec(tuple(float(x) for x in p), tuple(float(x) for x in v))


def check_initial_states(scenario: Scenario, base: Path) -> None:
    """The checks an initial state needs Orekit for (a TLE's or an OEM's state at the epoch),
    the perigee and apogee bounds on it; the others are the schema's."""
    for k, sat in enumerate(scenario.fleet.members()):
        if isinstance(sat.initial_state, (TleState, OemState)):
            state = member_orbit(scenario, k, base)
            check_flyable_state(state.position_m, state.velocity_m_s,
                                f"fleet.satellites[{k}].initial_state", f"satellite '{sat.name}'")
