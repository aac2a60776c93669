"""The one place a scenario becomes the plain values of the Orekit layer (orekit.spec)."""

from __future__ import annotations

import math
from pathlib import Path

from ..config.scenario import (
    Density,
    InitialOrbit,
    OrbitOffsets,
    Scenario,
    Spacecraft,
    Truth,
    input_file,
)
from ..orekit.spec import DensitySpec, ForceModelSpec, IntegratorSpec, OrbitSpec, SpacecraftSpec


def density_spec(density: Density, base: Path | None = None, field: str = "truth.density") -> DensitySpec:
    """The case as plain values; its own space-weather files are resolved inside the scenario
    folder `base` (input_file's rules; errors name `field`.<file field>)."""
    if density.mode == "constant":
        return DensitySpec("constant", density.rho_kg_m3, density.label, density.density_scale)
    files = density.weather_files
    if files and base is None:
        raise ValueError(f"{field} names space-weather files: the scenario folder is needed")
    paths = {k: str(input_file(v, base, f"{field}.{k}", "space-weather file"))
             for k, v in files.items()}
    return DensitySpec(density.model, None, density.label, density.density_scale, **paths)


def density_specs(scenario: Scenario, base: Path | None = None) -> list[DensitySpec]:
    return [density_spec(d, base, f"truth.density[{k}]") for k, d in enumerate(scenario.truth.density)]


def spacecraft_spec(spacecraft: Spacecraft) -> SpacecraftSpec:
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


def member_orbit(scenario: Scenario, sat_index: int) -> OrbitSpec:
    return orbit_spec(scenario.fleet.orbit, scenario.fleet.members()[sat_index].offsets)
