"""Fixed-step sampling of a propagation into a numpy table.

The compiled `DragvalSampler` (jvm_src/) does the per-sample work in Java. `PythonSampler` is the
fallback when no `javac` was found: the same Orekit calls in the same order, so the same bits.
"""

from __future__ import annotations

import numpy as np

COLUMNS = ("elapsed_s", "utc_minus_tai_s", "x_m", "y_m", "z_m", "vx_m_s", "vy_m_s", "vz_m_s",
           "altitude_m", "sma_m", "ecc", "inc_rad", "raan_rad", "arglat_osc_rad",
           "arglat_mean_rad", "sma_mean_m", "density_kg_m3")


def mean_converter():
    """Eckstein-Hechler osculating-to-mean converter (J2…J6 zonals).

    Brouwer-Lyddane failed to converge on ~20 % of near-circular samples in our measurements;
    Eckstein-Hechler converges in ~5 iterations and removes the J2 short-period terms that make
    the osculating argument of latitude swing by ~0.1°.
    """
    from org.orekit.forces.gravity.potential import GravityFieldFactory
    from org.orekit.propagation.conversion.osc2mean import EcksteinHechlerTheory, FixedPointConverter

    return FixedPointConverter(EcksteinHechlerTheory(GravityFieldFactory.getUnnormalizedProvider(6, 0)))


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
            date = state.getDate()
            pv = state.getPVCoordinates(self.frame)
            p, v = pv.getPosition(), pv.getVelocity()
            orbit = state.getOrbit()
            kep = OrbitType.KEPLERIAN.convertType(orbit)
            circ = OrbitType.CIRCULAR.convertType(orbit)
            try:
                mean = OrbitType.CIRCULAR.convertType(self.converter.convertToMean(orbit))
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


def make_sampler(compiled: bool, epoch, frame, earth, atmosphere, utc, expected_rows: int):
    converter = mean_converter()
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
