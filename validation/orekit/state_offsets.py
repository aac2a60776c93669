"""An initial state moved in its own local orbital frame (an initial-state error of an ensemble).

Orekit's QSW frame is the radial / along-track / cross-track frame: Q = r/|r|,
W = r x v/|r x v|, S = W x Q (in-plane, towards the velocity for a circular orbit).

An along-track error is a timing error on the right orbit: the satellite is moved along its own
osculating ellipse (a, e, i, RAAN and argument of perigee kept, the true anomaly advanced so that
the arc is d). Moving the position alone would tilt the velocity against the new radial
direction by d/|r|: an eccentricity of about d/a, a radial swing of about d, and a mean
argument of latitude that moves by -d/a, the opposite way. Radial and cross-track errors move
the position at an unchanged velocity: an energy error (about twice itself in semi-major axis)
and a plane error.
"""

from __future__ import annotations

import math

from . import runtime
from .forces import Environment
from .propagation import initial_orbit
from .spec import CartesianStateSpec, OrbitSpec


def offset_state(orbit: OrbitSpec | CartesianStateSpec, date, env: Environment,
                 offset_rtn_m: tuple[float, float, float]) -> CartesianStateSpec:
    """The GCRF state of `orbit` at `date` moved by `offset_rtn_m` (radial, along-track,
    cross-track, m): along its own orbit first, then radially and cross-track by moving the
    position alone, in the moved state's local orbital frame."""
    from org.hipparchus.geometry.euclidean.threed import Vector3D
    from org.orekit.frames import LOFType
    from org.orekit.orbits import KeplerianOrbit, PositionAngleType

    radial, along, cross = map(float, offset_rtn_m)
    with runtime.jpype_lock:
        start = initial_orbit(orbit, date, env)
        pv = start.getPVCoordinates()
        if along != 0.0:
            k = KeplerianOrbit(start)
            e, nu = k.getE(), k.getTrueAnomaly()
            # the arc per unit true anomaly, ds/dnu = r sqrt(1 + (dr/dnu / r)^2): to d^2/r
            slope = e * math.sin(nu) / (1.0 + e * math.cos(nu))
            dnu = along / (pv.getPosition().getNorm() * math.sqrt(1.0 + slope * slope))
            pv = KeplerianOrbit(k.getA(), e, k.getI(), k.getPerigeeArgument(),
                                k.getRightAscensionOfAscendingNode(), nu + dnu,
                                PositionAngleType.TRUE, start.getFrame(), date,
                                start.getMu()).getPVCoordinates()
        p, v = pv.getPosition(), pv.getVelocity()
        if radial != 0.0 or cross != 0.0:
            to_lof = LOFType.QSW.rotationFromInertial(pv)
            p = p.add(to_lof.applyInverseTo(Vector3D(radial, 0.0, cross)))
        return CartesianStateSpec((p.getX(), p.getY(), p.getZ()), (v.getX(), v.getY(), v.getZ()))
