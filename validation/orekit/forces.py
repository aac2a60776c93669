"""The truth model's forces, built from plain values (orekit.spec)."""

from __future__ import annotations

from dataclasses import dataclass

from ..config.schedule import AreaProfile
from . import helpers as jvm_helpers
from .spec import ForceModelSpec, SpacecraftSpec


@dataclass(frozen=True)
class Environment:
    """Orekit objects shared by every satellite of a run (all are thread-safe to read)."""

    inertial: object  # GCRF: the propagation and output frame
    earth: object  # WGS84 ellipsoid rotating with ITRF
    sun: object
    moon: object
    utc: object
    mu_m3_s2: float


def environment(simple_eop: bool = True) -> Environment:
    """Frames and bodies. ITRF uses IERS 2010 with simple EOP interpolation: the tidal EOP
    corrections it skips are below a milliarcsecond, far under anything drag can resolve
    (`simple_eop=False` keeps them; reports/benchmarks.md measures the difference).
    With the Java helpers the Earth frame is interpolated between exact transforms 600 s apart
    and computed once per force evaluation instead of 3-4 times (jvm_helpers.earth_frame), and
    the Sun and Moon between hourly ephemeris nodes (jvm_helpers.tabulated_body).

    Each call builds its own frame tree. Orekit interpolates the celestial-pole transform on a
    grid that its cache anchors at the first date anyone asked for, so the shared
    `FramesFactory` tree gives bits that depend on what the process computed before (measured:
    ~2e-6 m in an ITRF position after one earlier query at another date). A tree of one's own,
    first asked at the run's epoch, gives the same bits in a fresh process, after other runs,
    in local threads and on Dask workers."""
    from org.orekit.bodies import CelestialBodyFactory, OneAxisEllipsoid
    from org.orekit.data import DataContext
    from org.orekit.forces.gravity.potential import GravityFieldFactory
    from org.orekit.frames import Frames
    from org.orekit.time import TimeScalesFactory
    from org.orekit.utils import Constants, IERSConventions

    context = DataContext.getDefault()
    frames = Frames.of(context.getTimeScales(), context.getCelestialBodies())
    conventions = IERSConventions.IERS_2010
    gcrf = frames.getGCRF()  # the root frame, the same object in every tree
    earth_frame = jvm_helpers.earth_frame(gcrf, frames.getCIRF(conventions, simple_eop),
                                          frames.getTIRF(conventions, simple_eop),
                                          frames.getITRF(conventions, simple_eop))
    earth = OneAxisEllipsoid(Constants.WGS84_EARTH_EQUATORIAL_RADIUS, Constants.WGS84_EARTH_FLATTENING,
                             earth_frame)
    return Environment(
        inertial=gcrf,
        earth=earth,
        sun=jvm_helpers.tabulated_body(CelestialBodyFactory.getSun(), gcrf),
        moon=jvm_helpers.tabulated_body(CelestialBodyFactory.getMoon(), gcrf),
        utc=TimeScalesFactory.getUTC(),
        mu_m3_s2=float(GravityFieldFactory.getNormalizedProvider(2, 0).getMu()),
    )


def gravity_force(forces: ForceModelSpec, env: Environment):
    """Holmes-Featherstone field beyond the central term (jvm_helpers.gravity_field), or None
    for point-mass gravity."""
    from org.orekit.forces.gravity.potential import GravityFieldFactory

    if forces.gravity_degree < 2:
        return None
    provider = GravityFieldFactory.getNormalizedProvider(forces.gravity_degree, forces.gravity_order)
    return jvm_helpers.gravity_field(env.earth.getBodyFrame(), jvm_helpers.tabulated_field(provider))


def drag_force(atmosphere, spacecraft: SpacecraftSpec, profile: AreaProfile, to_date, end_s=None,
               extendable: bool = False, density_scale: float = 1.0):
    """Drag whose area follows the schedule, with a date detector on every switch, so integrator
    steps end exactly there instead of smearing the change over a step. Switches at or after
    `end_s` (seconds from the epoch) are left out: they change nothing, and an event on the
    final date makes Adams-Moulton restart on an empty interval and fail.

    With the Java helpers this is `DragvalScheduledDrag` (jvm/), whose cost does not grow
    with the number of switches; Orekit's TimeSpanDragForce, the fallback, walks every span's
    driver at every evaluation (~10x slower per day with 80 switches:
    `benchmarks/bench_replay.py --part switches`). `extendable`
    forces a TimeSpanDragForce, to which spans can still be added while propagating (the MPC
    closed on Orekit learns its schedule one day at a time).

    `density_scale` multiplies the density the drag sees. It is applied to C_D, with which the
    density enters the acceleration only as the product rho C_D: exact for drag (and nothing else
    here reads the density), and it keeps the Java helpers' atmospheres, which a wrapper around
    them would slow down. A scale of 1 leaves C_D's bits, so the replay's, unchanged."""
    from org.orekit.forces.drag import IsotropicDrag, TimeSpanDragForce

    cd = spacecraft.drag_coefficient * density_scale
    spans = [(t_s, area) for t_s, area in zip(profile.switch_s, profile.areas_m2)
             if end_s is None or t_s < end_s]
    fast = None if extendable else jvm_helpers.scheduled_drag(
        atmosphere, [IsotropicDrag(profile.nominal_m2, cd)] + [IsotropicDrag(area, cd) for _, area in spans],
        [to_date(t_s) for t_s, _ in spans])
    if fast is not None:
        return fast
    force = TimeSpanDragForce(atmosphere, IsotropicDrag(profile.nominal_m2, cd))
    for t_s, area in spans:
        # A fresh IsotropicDrag per span: TimeSpanDragForce renames the drivers it is given.
        force.addDragSensitiveValidAfter(IsotropicDrag(area, cd), to_date(t_s))
    return force


# Solar flux constant as Orekit's default light-flux models have it: 4.56e-6 N/m² at 1.4959787e11 m.
_SOLAR_K_REF = 4.56e-6 * 149597870000.0 ** 2
# Eclipse detection: entry/exit are searched every 300 s and located to 1 ms. Orekit's default
# (60 s, 1e-7 s) cost ~45 % of a full-model propagation and moved the position by 0.1 mm over
# 5 days (measured). A shadow shorter than 300 s happens only near the eclipse-free beta angle;
# with Orekit's flux, missing its step ends loses local accuracy there, not the shadow (the flux
# is shadowed anyway). The helpers' flux latches the region between located boundaries, where a
# shadow both of whose boundaries fall between two checks would be flown lit: its detectors
# check at an interval from the orbit's geometry instead (DragvalConicalFlux.checkInterval: up
# to 1200 s away from the shadow, down to 60 s near the eclipse-free angle), this one only for
# eccentric orbits (reports/benchmarks.md, Round 11).
_ECLIPSE_MAX_CHECK_S = 300.0
_ECLIPSE_THRESHOLD_S = 1e-3


def srp_force(spacecraft: SpacecraftSpec, env: Environment,
              occulting_radius_m: float | None = None, integrator=None):
    """Cannonball SRP with a conical (umbra + penumbra) shadow of a spherical Earth (of
    `occulting_radius_m`, default the WGS84 equatorial radius; benchmarks shrink it to switch
    the shadow off and keep the rest).

    Not `SolarRadiationPressure(sun, ellipsoid, ...)`: with the oblate Earth it set an accuracy
    floor of ~0.4-1 km over 10 days at any tolerance (measured against a tight reference), where
    this light-flux model, whose eclipse detectors end steps on the same shadow its flux uses,
    is back at the no-eclipse error level. See reports/benchmarks.md, "SRP accuracy floor".
    One instance per satellite: the flux model caches the last Sun position it computed.
    `integrator`, the satellite's, lets the helper flux resolve the penumbra
    (helpers.conical_flux).
    """
    from org.orekit.forces.radiation import (
        IsotropicRadiationSingleCoefficient,
        RadiationPressureModel,
    )
    from org.orekit.propagation.events import EventDetectionSettings
    from org.orekit.utils import Constants

    sensitive = IsotropicRadiationSingleCoefficient(spacecraft.srp_area_m2, spacecraft.reflectivity_coefficient)
    settings = EventDetectionSettings(_ECLIPSE_MAX_CHECK_S, _ECLIPSE_THRESHOLD_S, 100)
    radius = (Constants.WGS84_EARTH_EQUATORIAL_RADIUS if occulting_radius_m is None
              else occulting_radius_m)
    flux = jvm_helpers.conical_flux(_SOLAR_K_REF, Constants.SUN_RADIUS, env.sun, radius, settings,
                                    integrator)
    return RadiationPressureModel(flux, sensitive)


def force_models(spec: ForceModelSpec, spacecraft: SpacecraftSpec, profile: AreaProfile, atmosphere,
                 env: Environment, to_date, end_s=None, extendable_drag: bool = False,
                 density_scale: float = 1.0, integrator=None) -> list:
    """All forces for one satellite, in a fixed order (the order changes summation, so bits);
    `integrator` is the satellite's (srp_force)."""
    from org.orekit.forces.gravity import ThirdBodyAttraction

    forces = []
    gravity = gravity_force(spec, env)
    if gravity is not None:
        forces.append(gravity)
    if spec.sun:
        forces.append(ThirdBodyAttraction(env.sun))
    if spec.moon:
        forces.append(ThirdBodyAttraction(env.moon))
    if spec.srp and spacecraft.srp_area_m2 > 0:
        forces.append(srp_force(spacecraft, env, integrator=integrator))
    forces = [jvm_helpers.fixed_parameters(f) for f in forces]
    if atmosphere is not None:
        forces.append(drag_force(atmosphere, spacecraft, profile, to_date, end_s, extendable_drag,
                                 density_scale))
    return forces


__all__ = ["Environment", "environment", "force_models"]
