// Orekit's NumericalPropagator, whose equations of motion take from the orbit's Jacobian only
// the columns they use.
//
// With orbital elements as the state, NumericalPropagator's equations ask the orbit at every
// evaluation for the whole 6 x 6 Jacobian of the elements with respect to position and velocity
// (EquinoctialOrbit.computeJacobianMeanWrtCartesian, then the row of the eccentric longitude),
// and turn each force's acceleration into element rates through its velocity columns only: the
// position columns, half the Jacobian's work, are never read. They were 11 % of a fleet replay's
// samples (JFR, reports/benchmarks.md). For equinoctial elements with the eccentric longitude
// (propagation.py's choice) the equations here compute the velocity columns alone, with the very
// expressions and Hipparchus operations of Orekit 13's EquinoctialOrbit (each column is computed
// independently of the others there, so these are its numbers, bit for bit:
// tests/test_jvm_helpers.py), and the Keplerian rate of the eccentric longitude from the same
// a / r factor instead of a second sine and cosine. Anything else (another orbit type or angle,
// additional equations such as a state transition matrix, a single force) is Orekit's own.

import java.util.Arrays;
import java.util.List;

import org.hipparchus.geometry.euclidean.threed.Vector3D;
import org.hipparchus.ode.ODEIntegrator;
import org.hipparchus.util.FastMath;
import org.hipparchus.util.MathArrays;
import org.hipparchus.util.SinCos;
import org.orekit.attitudes.AttitudeProvider;
import org.orekit.errors.OrekitIllegalArgumentException;
import org.orekit.errors.OrekitMessages;
import org.orekit.forces.ForceModel;
import org.orekit.orbits.Orbit;
import org.orekit.orbits.OrbitType;
import org.orekit.orbits.PositionAngleType;
import org.orekit.propagation.SpacecraftState;
import org.orekit.propagation.numerical.NumericalPropagator;
import org.orekit.propagation.numerical.TimeDerivativesEquations;
import org.orekit.time.AbsoluteDate;
import org.orekit.utils.PVCoordinates;

public class DragvalNumericalPropagator extends NumericalPropagator {

    /** Whether any force needs the attitude's rate (Orekit's flag, private to its equations;
     *  read only with the equations here, which set it in their init). */
    private boolean attitudeRate = true;

    /** Whether the last integration used the equations here (for tests). */
    private boolean ownEquations;

    public DragvalNumericalPropagator(ODEIntegrator integrator) {
        super(integrator);
    }

    /** True when the last propagation ran on the velocity-column equations. */
    public boolean usedOwnEquations() {
        return ownEquations;
    }

    @Override
    protected MainStateEquations getMainStateEquations(ODEIntegrator integrator) {
        final List<ForceModel> forces = getAllForceModels();
        ownEquations = getOrbitType() == OrbitType.EQUINOCTIAL
                       && getPositionAngleType() == PositionAngleType.ECCENTRIC
                       && getAdditionalDerivativesProviders().isEmpty()
                       && forces.size() > 1;
        if (!ownEquations) {
            return super.getMainStateEquations(integrator);
        }
        return new Equinoctial(integrator, forces);
    }

    @Override
    protected AttitudeProvider initializeAttitudeProviderForDerivatives() {
        if (!ownEquations) {
            return super.initializeAttitudeProviderForDerivatives();
        }
        return attitudeRate ? getAttitudeProvider() : getFrozenAttitudeProvider();
    }

    /** The velocity columns of d(a, ex, ey, hx, hy, lE) / d(x, y, z, vx, vy, vz) of `orbit`, row
     *  by row in `out` (18 values), and the factor a / r = 1 / (1 - ex cos lE - ey sin lE), as
     *  EquinoctialOrbit.computeJacobianEccentricWrtCartesian computes them. */
    public static double velocityColumns(Orbit orbit, double[] out) {
        final PVCoordinates pv = orbit.getPVCoordinates();
        final Vector3D position = pv.getPosition();
        final Vector3D velocity = pv.getVelocity();
        final double a = orbit.getA();
        final double ex = orbit.getEquinoctialEx();
        final double ey = orbit.getEquinoctialEy();
        final double hx = orbit.getHx();
        final double hy = orbit.getHy();

        final double mu = orbit.getMu();
        final double sqrtMuA = FastMath.sqrt(a * mu);
        final double a2 = a * a;

        final double e2 = ex * ex + ey * ey;
        final double oMe2 = 1 - e2;
        final double epsilon = FastMath.sqrt(oMe2);
        final double beta = 1 / (1 + epsilon);

        final double hx2 = hx * hx;
        final double hy2 = hy * hy;
        final double hxhy = hx * hy;

        // the equinoctial frame (f, g, w) and the coordinates in it
        final Vector3D f = new Vector3D(1 - hy2 + hx2, 2 * hxhy, -2 * hy).normalize();
        final Vector3D g = new Vector3D(2 * hxhy, 1 + hy2 - hx2, 2 * hx).normalize();
        final Vector3D w = Vector3D.crossProduct(position, velocity).normalize();
        final double x = Vector3D.dotProduct(position, f);
        final double y = Vector3D.dotProduct(position, g);
        final double xDot = Vector3D.dotProduct(velocity, f);
        final double yDot = Vector3D.dotProduct(velocity, g);

        // a
        final Vector3D vectorARDot = new Vector3D(2 * a2 / mu, velocity);
        put(1, vectorARDot, out, 0);

        // ex, ey
        final double d3 = (hx * y - hy * x) / sqrtMuA;
        final Vector3D vectorExRDot =
            new Vector3D((2 * x * yDot - xDot * y) / mu, g, -y * yDot / mu, f, -ey * d3 / epsilon, w);
        put(1, vectorExRDot, out, 3);
        final Vector3D vectorEyRDot =
            new Vector3D((2 * xDot * y - x * yDot) / mu, f, -x * xDot / mu, g, ex * d3 / epsilon, w);
        put(1, vectorEyRDot, out, 6);

        // hx, hy
        final double h = (1 + hx2 + hy2) / (2 * sqrtMuA * epsilon);
        put(h * x, w, out, 9);
        put(h * y, w, out, 12);

        // the mean longitude, as Orbit.fillHalfRow's four-term form
        final double a1 = -2 / sqrtMuA;
        final double a2b = ex * beta;
        final double a3 = -ey * beta;
        out[15] = MathArrays.linearCombination(a1, position.getX(), a2b, vectorEyRDot.getX(),
                                               a3, vectorExRDot.getX(), d3, w.getX());
        out[16] = MathArrays.linearCombination(a1, position.getY(), a2b, vectorEyRDot.getY(),
                                               a3, vectorExRDot.getY(), d3, w.getY());
        out[17] = MathArrays.linearCombination(a1, position.getZ(), a2b, vectorEyRDot.getZ(),
                                               a3, vectorExRDot.getZ(), d3, w.getZ());

        // mean to eccentric longitude: dlE = a/r (dlM + sin lE dex - cos lE dey)
        final SinCos scLe = FastMath.sinCos(orbit.getLE());
        final double cosLe = scLe.cos();
        final double sinLe = scLe.sin();
        final double aOr = 1 / (1 - ex * cosLe - ey * sinLe);
        for (int j = 0; j < 3; ++j) {
            out[15 + j] = aOr * (out[15 + j] + sinLe * out[3 + j] - cosLe * out[6 + j]);
        }
        return aOr;
    }

    private static void put(double k, Vector3D v, double[] out, int at) {
        out[at] = k * v.getX();
        out[at + 1] = k * v.getY();
        out[at + 2] = k * v.getZ();
    }

    /** NumericalPropagator's equations for equinoctial elements and the eccentric longitude. */
    private final class Equinoctial implements MainStateEquations, TimeDerivativesEquations {

        private final List<ForceModel> forces;
        private final double[] yDot = new double[7];
        private final double[] columns = new double[18];
        private Orbit orbit;
        private double aOverR;

        Equinoctial(ODEIntegrator integrator, List<ForceModel> forces) {
            this.forces = forces;
            // the forces' and the attitude's own detectors, as Orekit's equations register them
            // (without a state transition matrix, which sends Orekit's path here)
            for (ForceModel force : forces) {
                force.getEventDetectors().forEach(d -> setUpEventDetector(integrator, d));
            }
            getAttitudeProvider().getEventDetectors().forEach(d -> setUpEventDetector(integrator, d));
        }

        @Override
        public void init(SpacecraftState initialState, AbsoluteDate target) {
            attitudeRate = forces.stream().anyMatch(ForceModel::dependsOnAttitudeRate);
            forces.forEach(fm -> fm.init(initialState, target));
        }

        @Override
        public double[] computeDerivatives(SpacecraftState state) {
            orbit = state.getOrbit();
            aOverR = velocityColumns(orbit, columns);
            Arrays.fill(yDot, 0.0);
            for (ForceModel force : forces) {
                force.addContribution(state, this);
            }
            return yDot.clone();
        }

        @Override
        public void addKeplerContribution(double mu) {
            // EquinoctialOrbit.addKeplerContribution for the eccentric longitude: n a / r, with
            // a / r as velocityColumns computed it (the same expression, so the same bits)
            final double a = orbit.getA();
            final double n = FastMath.sqrt(mu / a) / a;
            yDot[5] += n * aOverR;
        }

        @Override
        public void addNonKeplerianAcceleration(Vector3D gamma) {
            final double gx = gamma.getX();
            final double gy = gamma.getY();
            final double gz = gamma.getZ();
            for (int i = 0; i < 6; ++i) {
                yDot[i] += columns[3 * i] * gx + columns[3 * i + 1] * gy + columns[3 * i + 2] * gz;
            }
        }

        @Override
        public void addMassDerivative(double q) {
            if (q > 0) {
                throw new OrekitIllegalArgumentException(OrekitMessages.POSITIVE_FLOW_RATE, q);
            }
            yDot[6] += q;
        }
    }
}
