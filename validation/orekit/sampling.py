"""Fixed-step sampling of a propagation into a numpy table.

The compiled `DragvalSampler` (jvm/) does the per-sample work in Java. `PythonSampler` is the
fallback when no `javac` was found: the same Orekit calls in the same order, so the same bits.
"""

from __future__ import annotations

import numpy as np

from . import runtime

COLUMNS = ("elapsed_s", "utc_minus_tai_s", "x_m", "y_m", "z_m", "vx_m_s", "vy_m_s", "vz_m_s",
           "altitude_m", "sma_m", "ecc", "inc_rad", "raan_rad", "arglat_osc_rad",
           "arglat_mean_rad", "sma_mean_m", "density_kg_m3")


# Eckstein-Hechler's theory has the zonals J2 ... J6; a truth with more terms keeps only these.
EH_MAX_DEGREE = 6


def mean_converter(gravity_degree: int = EH_MAX_DEGREE, date=None):
    """Eckstein-Hechler osculating-to-mean converter removing the short-period terms of the
    zonals the truth's gravity field has (J2 ... J_min(degree, 6)); None when it has none
    (degree < 2), where the osculating elements are the mean ones.

    Brouwer-Lyddane failed to converge on ~20 % of near-circular samples in our measurements;
    Eckstein-Hechler converges in ~5 iterations and removes the J2 short-period terms that make
    the osculating argument of latitude swing by ~0.1°. Removing zonals the truth lacks is not
    neutral: with point-mass gravity the J2 "correction" alone turned a 0.345 km drag decay
    into a reported -4.98 km (issue #13).

    Below degree 6 the zonals are EIGEN-6S's at `date` (the run epoch), frozen: its time-variable
    terms move C20 by 5e-8 relative in a year (measured), ~1 mm in the 10 km short-period term.
    """
    from org.orekit.forces.gravity.potential import GravityFieldFactory
    from org.orekit.propagation.conversion.osc2mean import FixedPointConverter

    from .helpers import eckstein_hechler_theory

    if gravity_degree < 2:
        return None
    if gravity_degree >= EH_MAX_DEGREE:
        provider = GravityFieldFactory.getUnnormalizedProvider(EH_MAX_DEGREE, 0)
    else:
        if date is None:
            raise ValueError("a gravity degree below 6 needs the date of its zonal coefficients")
        truth = GravityFieldFactory.getUnnormalizedProvider(int(gravity_degree), 0)
        harmonics = truth.onDate(date)
        c = [[harmonics.getUnnormalizedCnm(n, 0) if 2 <= n <= gravity_degree else 0.0]
             for n in range(EH_MAX_DEGREE + 1)]
        provider = GravityFieldFactory.getUnnormalizedProvider(
            truth.getAe(), truth.getMu(), truth.getTideSystem(), c, [[0.0]] * (EH_MAX_DEGREE + 1))
    return FixedPointConverter(eckstein_hechler_theory(provider))


def mean_circular_orbit(converter, orbit):
    """`orbit`'s mean elements as a CircularOrbit, from a `mean_converter` (None: osculating)."""
    from org.orekit.orbits import OrbitType

    return OrbitType.CIRCULAR.convertType(orbit if converter is None else converter.convertToMean(orbit))


def _python_sampler_class():
    from jpype import JImplements, JOverride
    from org.orekit.orbits import OrbitType
    from org.orekit.propagation.sampling import OrekitFixedStepHandler

    @JImplements(OrekitFixedStepHandler)
    class PythonSampler:
        def __init__(self, epoch, frame, earth, atmosphere, converter, utc, expected_rows):
            self.epoch, self.frame, self.earth = epoch, frame, earth
            self.atmosphere, self.converter, self.utc = atmosphere, converter, utc
            self.rows: list[tuple] = []

        @JOverride
        def init(self, s0, t, step):
            pass

        @JOverride
        def handleStep(self, state):
            with runtime.jpype_lock:  # called back from every propagation thread
                date = state.getDate()
                pv = state.getPVCoordinates(self.frame)
                p, v = pv.getPosition(), pv.getVelocity()
                orbit = state.getOrbit()
                kep = OrbitType.KEPLERIAN.convertType(orbit)
                circ = OrbitType.CIRCULAR.convertType(orbit)
                try:
                    mean = mean_circular_orbit(self.converter, orbit)
                    alpha_m, mean_a = mean.getAlphaM(), mean.getA()
                except Exception:
                    alpha_m = mean_a = float("nan")
                rho = float("nan") if self.atmosphere is None else self.atmosphere.getDensity(date, p, self.frame)
                self.rows.append((
                    date.durationFrom(self.epoch), self.utc.offsetFromTAI(date).toDouble(),
                    p.getX(), p.getY(), p.getZ(), v.getX(), v.getY(), v.getZ(),
                    self.earth.transform(p, self.frame, date).getAltitude(),
                    kep.getA(), kep.getE(), kep.getI(), kep.getRightAscensionOfAscendingNode(),
                    circ.getAlphaV(), alpha_m, mean_a, rho))

        @JOverride
        def finish(self, state):
            pass

        def size(self) -> int:
            return len(self.rows)

        def values(self) -> np.ndarray:
            return np.asarray(self.rows, dtype=float).reshape(-1, len(COLUMNS))

    return PythonSampler


def make_sampler(compiled: bool, epoch, frame, earth, atmosphere, utc, expected_rows: int,
                 gravity_degree: int = EH_MAX_DEGREE):
    """A fixed-step handler filling `COLUMNS`; `gravity_degree` is the truth's, so that the mean
    elements remove only the zonal terms the propagation has (mean_converter)."""
    converter = mean_converter(gravity_degree, epoch)
    if compiled:
        import jpype

        return jpype.JClass("DragvalSampler")(epoch, frame, earth, atmosphere, converter, utc,
                                              int(expected_rows))
    return _python_sampler_class()(epoch, frame, earth, atmosphere, converter, utc, expected_rows)


def sampler_values(sampler) -> np.ndarray:
    """The sampled rows as an (n, len(COLUMNS)) float64 array."""
    values = sampler.values()
    if isinstance(values, np.ndarray):
        return values
    return np.asarray(memoryview(values), dtype=float).reshape(-1, len(COLUMNS))
