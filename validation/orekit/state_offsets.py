"""An initial state moved in its own local orbital frame (an initial-state error of an ensemble).

Orekit's QSW frame is the radial / along-track / cross-track frame: Q = r/|r|,
W = r x v/|r x v|, S = W x Q (in-plane, towards the velocity for a circular orbit).
"""

from __future__ import annotations

from . import runtime
from .forces import Environment
from .propagation import initial_orbit
from .spec import CartesianStateSpec, OrbitSpec


def offset_state(orbit: OrbitSpec | CartesianStateSpec, date, env: Environment,
                 offset_rtn_m: tuple[float, float, float]) -> CartesianStateSpec:
    """The GCRF state of `orbit` at `date` with its position moved by `offset_rtn_m` (radial,
    along-track, cross-track, m); the velocity is the orbit's own."""
    from org.hipparchus.geometry.euclidean.threed import Vector3D
    from org.orekit.frames import LOFType

    with runtime.jpype_lock:
        pv = initial_orbit(orbit, date, env).getPVCoordinates()
        moved = pv.getPosition().add(
            LOFType.QSW.rotationFromInertial(pv).applyInverseTo(Vector3D(*map(float, offset_rtn_m))))
        v = pv.getVelocity()
        return CartesianStateSpec((moved.getX(), moved.getY(), moved.getZ()),
                                  (v.getX(), v.getY(), v.getZ()))
