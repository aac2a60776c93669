// Orekit's Eckstein-Hechler mean theory (EcksteinHechlerTheory) for the fixed-point
// osculating-to-mean conversion, with its mean-to-osculating step evaluated in plain doubles.
//
// The conversion (FixedPointConverter, ~5 iterations a sample) asks the theory for the
// osculating orbit of a trial mean orbit at the mean orbit's own date. Orekit answers by building
// an EcksteinHechlerPropagator (attitude, spacecraft state, model table) and evaluating its model
// there with second-order derivatives (UnivariateDerivative2), of which only the values are
// read: 5 % of a fleet replay's samples (JFR, reports/benchmarks.md). Here the same model is
// evaluated once, at that date, in doubles: each UnivariateDerivative2 operation's value is the
// double operation itself (multiply, add, subtract; sine and cosine through FastMath.sinCos), so
// with the expressions of Orekit 13's EcksteinHechlerPropagator.EHModel in the same order the
// osculating orbit is Orekit's bit for bit (tests/test_jvm_helpers.py). The field version is
// Orekit's.

import org.hipparchus.CalculusFieldElement;
import org.hipparchus.util.FastMath;
import org.hipparchus.util.MathUtils;
import org.hipparchus.util.SinCos;
import org.orekit.errors.OrekitException;
import org.orekit.errors.OrekitMessages;
import org.orekit.forces.gravity.potential.UnnormalizedSphericalHarmonicsProvider;
import org.orekit.forces.gravity.potential.UnnormalizedSphericalHarmonicsProvider.UnnormalizedSphericalHarmonics;
import org.orekit.orbits.CircularOrbit;
import org.orekit.orbits.FieldOrbit;
import org.orekit.orbits.Orbit;
import org.orekit.orbits.OrbitType;
import org.orekit.orbits.PositionAngleType;
import org.orekit.propagation.conversion.osc2mean.EcksteinHechlerTheory;
import org.orekit.propagation.conversion.osc2mean.MeanTheory;

public final class DragvalEcksteinHechlerTheory implements MeanTheory {

    private final UnnormalizedSphericalHarmonicsProvider provider;
    private final EcksteinHechlerTheory orekit;

    public DragvalEcksteinHechlerTheory(UnnormalizedSphericalHarmonicsProvider provider) {
        this.provider = provider;
        this.orekit = new EcksteinHechlerTheory(provider);
    }

    @Override
    public String getTheoryName() {
        return orekit.getTheoryName();
    }

    @Override
    public double getReferenceRadius() {
        return orekit.getReferenceRadius();
    }

    @Override
    public Orbit postprocessing(Orbit osculating, Orbit mean) {
        return orekit.postprocessing(osculating, mean);
    }

    @Override
    public <T extends CalculusFieldElement<T>> FieldOrbit<T> postprocessing(FieldOrbit<T> osculating,
                                                                            FieldOrbit<T> mean) {
        return orekit.postprocessing(osculating, mean);
    }

    @Override
    public <T extends CalculusFieldElement<T>> FieldOrbit<T> meanToOsculating(FieldOrbit<T> mean) {
        return orekit.meanToOsculating(mean);
    }

    /** EcksteinHechlerPropagator(mean, provider, MEAN).getOsculatingCircularOrbit(mean's date). */
    @Override
    public Orbit meanToOsculating(Orbit meanOrbit) {
        final UnnormalizedSphericalHarmonics harmonics = provider.onDate(meanOrbit.getDate());
        final double referenceRadius = provider.getAe();
        final double mu = provider.getMu();
        final double[] ck0 = {0.0, 0.0, harmonics.getUnnormalizedCnm(2, 0), harmonics.getUnnormalizedCnm(3, 0),
                              harmonics.getUnnormalizedCnm(4, 0), harmonics.getUnnormalizedCnm(5, 0),
                              harmonics.getUnnormalizedCnm(6, 0)};
        final CircularOrbit mean = (CircularOrbit) OrbitType.CIRCULAR.convertType(meanOrbit);

        // EHModel's preliminary processing
        double q = referenceRadius / mean.getA();
        double ql = q * q;
        final double g2 = ck0[2] * ql;
        ql *= q;
        final double g3 = ck0[3] * ql;
        ql *= q;
        final double g4 = ck0[4] * ql;
        ql *= q;
        final double g5 = ck0[5] * ql;
        ql *= q;
        final double g6 = ck0[6] * ql;

        final SinCos sc = FastMath.sinCos(mean.getI());
        final double cosI1 = sc.cos();
        final double sinI1 = sc.sin();
        final double sinI2 = sinI1 * sinI1;
        final double sinI4 = sinI2 * sinI2;
        final double sinI6 = sinI2 * sinI4;

        if (sinI2 < 1.0e-10) {
            throw new OrekitException(OrekitMessages.ALMOST_EQUATORIAL_ORBIT, FastMath.toDegrees(mean.getI()));
        }
        if (FastMath.abs(sinI2 - 4.0 / 5.0) < 1.0e-3) {
            throw new OrekitException(OrekitMessages.ALMOST_CRITICALLY_INCLINED_ORBIT, FastMath.toDegrees(mean.getI()));
        }
        if (mean.getE() > 0.1) {
            throw new OrekitException(OrekitMessages.TOO_LARGE_ECCENTRICITY_FOR_PROPAGATION_MODEL, mean.getE());
        }

        final double xnotDot = FastMath.sqrt(mu / mean.getA()) / mean.getA();

        final double rdpom = -0.75 * g2 * (4.0 - 5.0 * sinI2);
        final double rdpomp = 7.5 * g4 * (1.0 - 31.0 / 8.0 * sinI2 + 49.0 / 16.0 * sinI4) -
                13.125 * g6 * (1.0 - 8.0 * sinI2 + 129.0 / 8.0 * sinI4 - 297.0 / 32.0 * sinI6);

        q = 3.0 / (32.0 * rdpom);
        final double eps1 = q * g4 * sinI2 * (30.0 - 35.0 * sinI2) -
                175.0 * q * g6 * sinI2 * (1.0 - 3.0 * sinI2 + 2.0625 * sinI4);
        q = 3.0 * sinI1 / (8.0 * rdpom);
        final double eps2 = q * g3 * (4.0 - 5.0 * sinI2) - q * g5 * (10.0 - 35.0 * sinI2 + 26.25 * sinI4);

        final double xim = mean.getI();
        final double ommD = cosI1 * (1.50    * g2 - 2.25 * g2 * g2 * (2.5 - 19.0 / 6.0 * sinI2) +
                                     0.9375  * g4 * (7.0 * sinI2 - 4.0) +
                                     3.28125 * g6 * (2.0 - 9.0 * sinI2 + 8.25 * sinI4));

        final double rdl = 1.0 - 1.50 * g2 * (3.0 - 4.0 * sinI2);
        final double aMD = rdl +
                2.25 * g2 * g2 * (9.0 - 263.0 / 12.0 * sinI2 + 341.0 / 24.0 * sinI4) +
                15.0 / 16.0 * g4 * (8.0 - 31.0 * sinI2 + 24.5 * sinI4) +
                105.0 / 32.0 * g6 * (-10.0 / 3.0 + 25.0 * sinI2 - 48.75 * sinI4 + 27.5 * sinI6);

        final double qq = -1.5 * g2 / rdl;
        final double qA = 0.75 * g2 * g2 * sinI2;
        final double qB = 0.25 * g4 * sinI2;
        final double qC = 105.0 / 16.0 * g6 * sinI2;
        final double qD = -0.75 * g3 * sinI1;
        final double qE = 3.75 * g5 * sinI1;
        final double kh = 0.375 / rdpom;
        final double kl = kh / sinI1;

        final double ax1 = qq * (2.0 - 3.5 * sinI2);
        final double ay1 = qq * (2.0 - 2.5 * sinI2);
        final double as1 = qD * (4.0 - 5.0 * sinI2) +
                           qE * (2.625 * sinI4 - 3.5 * sinI2 + 1.0);
        final double ac2 = qq * sinI2 +
                           qA * 7.0 * (2.0 - 3.0 * sinI2) +
                           qB * (15.0 - 17.5 * sinI2) +
                           qC * (3.0 * sinI2 - 1.0 - 33.0 / 16.0 * sinI4);
        final double axy3 = qq * 3.5 * sinI2;
        final double as3 = qD * 5.0 / 3.0 * sinI2 +
                           qE * 7.0 / 6.0 * sinI2 * (1.0 - 1.125 * sinI2);
        final double ac4 = qA * sinI2 +
                           qB * 4.375 * sinI2 +
                           qC * 0.75 * (1.1 * sinI4 - sinI2);
        final double as5 = qE * 21.0 / 80.0 * sinI4;
        final double ac6 = qC * -11.0 / 80.0 * sinI4;

        final double ex1 = qq * (1.0 - 1.25 * sinI2);
        final double exx2 = qq * 0.5 * (3.0 - 5.0 * sinI2);
        final double exy2 = qq * (2.0 - 1.5 * sinI2);
        final double ex3 = qq * 7.0 / 12.0 * sinI2;
        final double ex4 = qq * 17.0 / 8.0 * sinI2;

        final double ey1 = qq * (1.0 - 1.75 * sinI2);
        final double eyx2 = qq * (1.0 - 3.0 * sinI2);
        final double eyy2 = qq * (2.0 * sinI2 - 1.5);
        final double ey3 = qq * 7.0 / 12.0 * sinI2;
        final double ey4 = qq * 17.0 / 8.0 * sinI2;

        q = -qq * cosI1;
        final double rx1 = 3.5 * q;
        final double ry1 = -2.5 * q;
        final double r2 = -0.5 * q;
        final double r3 = 7.0 / 6.0 * q;
        final double rl = g3 * cosI1 * (4.0 - 15.0 * sinI2) -
                          2.5 * g5 * cosI1 * (4.0 - 42.0 * sinI2 + 52.5 * sinI4);

        q = 0.5 * qq * sinI1 * cosI1;
        final double iy1 = q;
        final double ix1 = -q;
        final double i2 = q;
        final double i3 = q * 7.0 / 3.0;
        final double ih = -g3 * cosI1 * (4.0 - 5.0 * sinI2) +
                          2.5 * g5 * cosI1 * (4.0 - 14.0 * sinI2 + 10.5 * sinI4);

        final double lx1 = qq * (7.0 - 77.0 / 8.0 * sinI2);
        final double ly1 = qq * (55.0 / 8.0 * sinI2 - 7.50);
        final double l2 = qq * (1.25 * sinI2 - 0.5);
        final double l3 = qq * (77.0 / 24.0 * sinI2 - 7.0 / 6.0);
        final double ll = g3 * (53.0 * sinI2 - 4.0 - 57.5 * sinI4) +
                          2.5 * g5 * (4.0 - 96.0 * sinI2 + 269.5 * sinI4 - 183.75 * sinI6);

        // EHModel.propagateParameters at the mean orbit's date (dt = 0), values only
        final double dt = meanOrbit.getDate().durationFrom(mean.getDate());
        final double xnot = dt * xnotDot;

        final double x = xnot * (rdpom + rdpomp);
        final SinCos scx = FastMath.sinCos(x);
        final double cx = scx.cos();
        final double sx = scx.sin();
        final double exm = cx * mean.getCircularEx() + sx * (eps2 - (1.0 - eps1) * mean.getCircularEy());
        final double eym = sx * ((1.0 + eps1) * mean.getCircularEx()) + cx * (mean.getCircularEy() - eps2) + eps2;

        final double omm = MathUtils.normalizeAngle(mean.getRightAscensionOfAscendingNode() + ommD * xnot, FastMath.PI);
        final double xlm = MathUtils.normalizeAngle(mean.getAlphaM() + aMD * xnot, FastMath.PI);

        final SinCos scl = FastMath.sinCos(xlm);
        final double cl1 = scl.cos();
        final double sl1 = scl.sin();
        final double cl2 = cl1 * cl1 - sl1 * sl1;
        final double sl2 = cl1 * sl1 + sl1 * cl1;
        final double cl3 = cl2 * cl1 - sl2 * sl1;
        final double sl3 = cl2 * sl1 + sl2 * cl1;
        final double cl4 = cl3 * cl1 - sl3 * sl1;
        final double sl4 = cl3 * sl1 + sl3 * cl1;
        final double cl5 = cl4 * cl1 - sl4 * sl1;
        final double sl5 = cl4 * sl1 + sl4 * cl1;
        final double cl6 = cl5 * cl1 - sl5 * sl1;

        final double qh = (eym - eps2) * kh;
        final double qlk = exm * kl;

        final double exmCl1 = exm * cl1;
        final double exmSl1 = exm * sl1;
        final double eymCl1 = eym * cl1;
        final double eymSl1 = eym * sl1;
        final double exmCl2 = exm * cl2;
        final double exmSl2 = exm * sl2;
        final double eymCl2 = eym * cl2;
        final double eymSl2 = eym * sl2;
        final double exmCl3 = exm * cl3;
        final double exmSl3 = exm * sl3;
        final double eymCl3 = eym * cl3;
        final double eymSl3 = eym * sl3;
        final double exmCl4 = exm * cl4;
        final double exmSl4 = exm * sl4;
        final double eymCl4 = eym * cl4;
        final double eymSl4 = eym * sl4;

        // left to right, as the chained add calls
        final double rda = exmCl1 * ax1 + eymSl1 * ay1 + sl1 * as1 + cl2 * ac2 + (exmCl3 + eymSl3) * axy3 +
                           sl3 * as3 + cl4 * ac4 + sl5 * as5 + cl6 * ac6;
        final double rdex = cl1 * ex1 + exmCl2 * exx2 + eymSl2 * exy2 + cl3 * ex3 + (exmCl4 + eymSl4) * ex4;
        final double rdey = sl1 * ey1 + exmSl2 * eyx2 + eymCl2 * eyy2 + sl3 * ey3 + (exmSl4 - eymCl4) * ey4;
        final double rdom = exmSl1 * rx1 + eymCl1 * ry1 + sl2 * r2 + (eymCl3 - exmSl3) * r3 + qlk * rl;
        final double rdxi = eymSl1 * iy1 + exmCl1 * ix1 + cl2 * i2 + (exmCl3 + eymSl3) * i3 + qh * ih;
        final double rdxl = exmSl1 * lx1 + eymCl1 * ly1 + sl2 * l2 + (exmSl3 - eymCl3) * l3 + qlk * ll;

        return new CircularOrbit((rda + 1.0) * mean.getA(), rdex + exm, rdey + eym, rdxi + xim, rdom + omm, rdxl + xlm,
                                 PositionAngleType.MEAN, mean.getFrame(), meanOrbit.getDate(), mu);
    }
}
