"""One satellite through an Orekit NumericalPropagator with the truth model."""

from __future__ import annotations

from dataclasses import dataclass
from datetime import datetime

import numpy as np

from ..config.schedule import AreaProfile
from ..config.timeutil import to_absolute_date
from . import helpers as jvm_helpers
from .forces import Environment, force_models
from .space_weather import RESET_AFTER_JUMP_S, jump_detectors
from .spec import CartesianStateSpec, ForceModelSpec, IntegratorSpec, OrbitSpec, SpacecraftSpec


def initial_orbit(orbit: OrbitSpec | CartesianStateSpec, date, env: Environment):
    """The Orekit orbit of `orbit` (Keplerian elements: GCRF, true anomaly; or a GCRF state)
    at `date`."""
    from org.orekit.orbits import CartesianOrbit, KeplerianOrbit, PositionAngleType

    if isinstance(orbit, CartesianStateSpec):
        from org.hipparchus.geometry.euclidean.threed import Vector3D
        from org.orekit.utils import PVCoordinates

        pv = PVCoordinates(Vector3D(*orbit.position_m), Vector3D(*orbit.velocity_m_s))
        return CartesianOrbit(pv, env.inertial, date, env.mu_m3_s2)
    w = orbit.arg_perigee_rad
    return KeplerianOrbit(
        orbit.sma_m, orbit.eccentricity, orbit.inclination_rad, w, orbit.raan_rad,
        orbit.arg_latitude_rad - w, PositionAngleType.TRUE, env.inertial, date, env.mu_m3_s2)


def tle_state_at(line1: str, line2: str, epoch_utc: datetime) -> tuple[np.ndarray, np.ndarray]:
    """SGP4's state (Orekit's TLEPropagator) of a TLE at `epoch_utc`, in GCRF: position (m) and
    velocity (m/s). SGP4 works in TEME; Orekit's frames turn that into GCRF."""
    from org.orekit.frames import FramesFactory
    from org.orekit.propagation.analytical.tle import TLE, TLEPropagator

    pv = TLEPropagator.selectExtrapolator(TLE(line1, line2)).getPVCoordinates(
        to_absolute_date(epoch_utc), FramesFactory.getGCRF())
    p, v = pv.getPosition(), pv.getVelocity()
    return np.array([p.getX(), p.getY(), p.getZ()]), np.array([v.getX(), v.getY(), v.getZ()])


def _orbit_type(settings: IntegratorSpec):
    from org.orekit.orbits import OrbitType

    return {"cartesian": OrbitType.CARTESIAN, "equinoctial": OrbitType.EQUINOCTIAL}[settings.orbit_type]


# The angle the integrator carries in orbital elements: the eccentric one. Orekit computes an
# equinoctial or circular orbit's position from its eccentric longitude (argument), so a state
# carried in the true angle pays an atan-based conversion at every force evaluation and in
# every Jacobian (JFR, 6 satellites x 71 days of the N = 105 plan, NRLMSISE-00: trueToEccentric
# 8.6 % of the samples, FastMath.atan 10 % self). Eccentric: 5 % less CPU per replay (one
# satellite, 10 days, 10 interleaved pairs in one process, median 0.953, 0.86-1.01) at the same
# accuracy (reports/benchmarks.md, "Round 9: the integrator's angle"); the mean angle costs 5 %
# more than the eccentric (Kepler's equation for every position). Unused in Cartesian.
POSITION_ANGLE = "ECCENTRIC"


def position_angle():
    """POSITION_ANGLE as Orekit's PositionAngleType: the propagator's and its tolerances'."""
    from org.orekit.orbits import PositionAngleType

    return getattr(PositionAngleType, POSITION_ANGLE)


def integrator(settings: IntegratorSpec, orbit):
    """The Hipparchus integrator `settings` names, with Orekit's default tolerances for its
    position tolerance on `orbit` (the same vector for every type)."""
    from org.hipparchus.ode.nonstiff import (
        AdamsMoultonIntegrator,
        DormandPrince54Integrator,
        GraggBulirschStoerIntegrator,
        HighamHall54Integrator,
    )
    from org.orekit.propagation import ToleranceProvider

    tol = ToleranceProvider.getDefaultToleranceProvider(settings.position_tolerance_m).getTolerances(
        orbit, _orbit_type(settings), position_angle())
    steps = (settings.min_step_s, settings.max_step_s, tol[0], tol[1])
    if settings.type == "dormand_prince_853":
        return jvm_helpers.dormand_prince_853(*steps)
    if settings.type == "adams_moulton":
        return AdamsMoultonIntegrator(settings.adams_steps, *steps)
    # The 5(4) pairs need no helper: their interpolators use only the solution's own stages.
    cls = {"dormand_prince_54": DormandPrince54Integrator, "higham_hall_54": HighamHall54Integrator,
           "gragg_bulirsch_stoer": GraggBulirschStoerIntegrator}[settings.type]
    return cls(*steps)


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


def build_propagator(spec: ForceModelSpec, spacecraft: SpacecraftSpec, orbit, profile: AreaProfile,
                     atmosphere, env: Environment, to_date, end_s=None, extendable_drag: bool = False,
                     density_scale: float = 1.0, jumps=()):
    """The numerical propagator of `spec` from `orbit`. `jumps` (space_weather.weather_jumps)
    are dates where the density model's inputs jump: steps end there, and with the helpers'
    DP853 no step crosses one (jvm_helpers.stop_at)."""
    from org.orekit.attitudes import FrameAlignedProvider
    from org.orekit.propagation import SpacecraftState

    integ = integrator(spec.integrator, orbit)
    prop = jvm_helpers.numerical_propagator(integ)
    prop.setOrbitType(_orbit_type(spec.integrator))
    prop.setPositionAngleType(position_angle())
    # Every force here is attitude-independent (isotropic drag and SRP); aligning the attitude
    # with the propagation frame spares Orekit's default (EME2000) a frame transform per
    # evaluation (~3 % of a replay, JFR profile).
    prop.setAttitudeProvider(FrameAlignedProvider(env.inertial))
    prop.setInitialState(SpacecraftState(orbit).withMass(spacecraft.mass_kg))
    for force in force_models(spec, spacecraft, profile, atmosphere, env, to_date, end_s, extendable_drag,
                              density_scale, integrator=integ):
        prop.addForceModel(force)
    # Our DP853 ends a step just before each jump and the next just after it, where the
    # derivatives are then taken with the new inputs; any other integrator gets date detectors
    # resetting them there (evaluated at every step end: ~5 % of a replay, bench_helper_ab.py).
    offsets = [d.durationFrom(orbit.getDate()) for dates in jumps for d in dates]
    if not jvm_helpers.stop_at(integ, offsets, after_s=RESET_AFTER_JUMP_S):
        for detector in jump_detectors(jumps):
            prop.addEventDetector(detector)
    return prop
