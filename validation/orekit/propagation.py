"""One satellite through an Orekit NumericalPropagator with the truth model."""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..config.constants import WGS84_EQUATORIAL_RADIUS_M
from ..config.scenario import InitialOrbit, Integrator, OrbitOffsets, Spacecraft, Truth
from ..config.schedule import AreaProfile
from . import helpers as jvm_helpers
from .forces import Environment, force_models


def semi_major_axis_m(orbit: InitialOrbit, offsets: OrbitOffsets) -> float:
    if orbit.semi_major_axis_km is not None:
        return (orbit.semi_major_axis_km + offsets.altitude_km) * 1e3
    return WGS84_EQUATORIAL_RADIUS_M + (orbit.altitude_km + offsets.altitude_km) * 1e3


def initial_orbit(orbit: InitialOrbit, offsets: OrbitOffsets, date, env: Environment):
    """Osculating Keplerian elements in GCRF at the epoch."""
    from org.orekit.orbits import KeplerianOrbit, PositionAngleType

    u = math.radians(orbit.arg_latitude_deg + offsets.arg_latitude_deg)
    w = math.radians(orbit.arg_perigee_deg)
    return KeplerianOrbit(
        semi_major_axis_m(orbit, offsets), orbit.eccentricity,
        math.radians(orbit.inclination_deg + offsets.inclination_deg), w,
        math.radians(orbit.raan_deg + offsets.raan_deg), u - w,
        PositionAngleType.TRUE, env.inertial, date, env.mu_m3_s2)


def _orbit_type(settings: Integrator):
    from org.orekit.orbits import OrbitType

    return {"cartesian": OrbitType.CARTESIAN, "equinoctial": OrbitType.EQUINOCTIAL}[settings.orbit_type]


def integrator(settings: Integrator, orbit):
    from org.hipparchus.ode.nonstiff import AdamsMoultonIntegrator, GraggBulirschStoerIntegrator
    from org.orekit.orbits import PositionAngleType
    from org.orekit.propagation import ToleranceProvider

    tol = ToleranceProvider.getDefaultToleranceProvider(settings.position_tolerance_m).getTolerances(
        orbit, _orbit_type(settings), PositionAngleType.TRUE)
    steps = (settings.min_step_s, settings.max_step_s, tol[0], tol[1])
    if settings.type == "adams_moulton":
        return AdamsMoultonIntegrator(settings.adams_steps, *steps)
    if settings.type == "gragg_bulirsch_stoer":
        return GraggBulirschStoerIntegrator(*steps)
    return jvm_helpers.dormand_prince_853(*steps)


@dataclass
class SatelliteJob:
    """Everything needed to propagate one satellite; built in the calling thread."""

    name: str
    propagator: object
    sampler: object
    end_date: object
    expected_rows: int

    def run(self):
        self.propagator.propagate(self.end_date)
        return self.sampler


def build_propagator(truth: Truth, spacecraft: Spacecraft, orbit, profile: AreaProfile,
                     atmosphere, env: Environment, to_date, end_s=None, extendable_drag: bool = False):
    from org.orekit.attitudes import FrameAlignedProvider
    from org.orekit.orbits import PositionAngleType
    from org.orekit.propagation import SpacecraftState
    from org.orekit.propagation.numerical import NumericalPropagator

    prop = NumericalPropagator(integrator(truth.integrator, orbit))
    prop.setOrbitType(_orbit_type(truth.integrator))
    prop.setPositionAngleType(PositionAngleType.TRUE)
    # Every force here is attitude-independent (isotropic drag and SRP); aligning the attitude
    # with the propagation frame spares Orekit's default (EME2000) a frame transform per
    # evaluation (~3 % of a replay, JFR profile).
    prop.setAttitudeProvider(FrameAlignedProvider(env.inertial))
    prop.setInitialState(SpacecraftState(orbit).withMass(spacecraft.mass_kg))
    for force in force_models(truth, spacecraft, profile, atmosphere, env, to_date, end_s, extendable_drag):
        prop.addForceModel(force)
    return prop
