// Orekit's Holmes-Featherstone field, reaching its body frame without the frame tree, and its
// gradient without trigonometry or per-call recursion arrays.
//
// Frame. HolmesFeatherstoneAttractionModel.acceleration asks the frame tree for body-to-inertial
// at every evaluation and inverts it: for the tabulated Earth frame, a child of the propagation
// frame whose transform is computed once per date (DragvalTabulatedEarthFrame), that walk and the
// two compositions and inverse around it cost about a fifth of the field's evaluation (measured:
// 1.00 -> 0.79 us a call, 10 x 10, after warm-up). Here, when the state's frame is the body
// frame's parent, the provider's inertial-to-body transform is used as it is. Any other frame
// takes the tree.
//
// Gradient. Orekit's gradient works in spherical coordinates and converts at the end through
// Hipparchus's SphericalCoordinates, whose constructor takes an atan2 and an acos per call (3 %
// of a NRLMSISE-00 replay, JFR), and allocates its recursion columns per call. The same sum is
// taken here in Cartesian form: with X, Y, t = x/r, y/r, z/r and
//     U = sum_n mu a^n / r^(n+1) sum_m Q_nm(t) (C_nm c_m + S_nm s_m),
// where c_m + i s_m = (X + i Y)^m and Q_nm = Pbar_nm / cos(lat)^m (Holmes & Featherstone 2002:
// the fully normalised Legendre functions over cos^m, with their standard recursions in n, which
// the common factor does not change), every term is a polynomial in X, Y, t over a power of r.
// With A_r = dU/dr at fixed X, Y, t and A_X, A_Y, A_t the partials in X, Y, t, the chain rule
// gives grad U = rhat (A_r - (X A_X + Y A_Y + t A_t) / r) + (A_X, A_Y, A_t) / r: no angle, and
// no singularity at the poles. Against Orekit's gradient: within 2e-15 of the non-central
// acceleration (tests/test_jvm_helpers.py). The recursion's scratch arrays are the instance's,
// for the thread that first used it (forces.py builds one instance per satellite, propagated on
// one thread); any other thread allocates its own.
//
// (Tried and not kept: Cunningham's Cartesian recursion, Montenbruck & Gill 3.2.5: 1.9e-15 of
// Orekit's acceleration but no faster than Orekit's gradient at degree 10.)

import org.hipparchus.geometry.euclidean.threed.Vector3D;
import org.orekit.forces.gravity.HolmesFeatherstoneAttractionModel;
import org.orekit.forces.gravity.potential.NormalizedSphericalHarmonicsProvider;
import org.orekit.forces.gravity.potential.NormalizedSphericalHarmonicsProvider.NormalizedSphericalHarmonics;
import org.orekit.frames.Frame;
import org.orekit.frames.StaticTransform;
import org.orekit.propagation.SpacecraftState;
import org.orekit.time.AbsoluteDate;

public class DragvalGravityField extends HolmesFeatherstoneAttractionModel {

    private final Frame bodyFrame;
    private final NormalizedSphericalHarmonicsProvider provider;
    private final int degree;
    private final int order;
    private final double ae;
    /** Recursion factors: Q_nm = alpha[n][m] t Q_(n-1)m - beta[n][m] Q_(n-2)m (n >= m + 2),
     *  Q_(m+1)m = sqrt(2m + 3) t Q_mm, Q_mm = sectorial[m] Q_(m-1)(m-1). */
    private final double[][] alpha;
    private final double[][] beta;
    private final double[] sectorial;
    private final double[] nextSectorial;
    /** The recursion's scratch: Q and dQ/dt of the current order m over n, c_m, s_m, (a/r)^n. */
    private static final class Scratch {
        final Thread owner = Thread.currentThread();
        final double[] q;
        final double[] dq;
        final double[] c;
        final double[] s;
        final double[] aOverR;

        Scratch(int degree, int order) {
            q = new double[degree + 1];
            dq = new double[degree + 1];
            c = new double[order + 1];
            s = new double[order + 1];
            aOverR = new double[degree + 1];
        }
    }

    /** The first thread's scratch; another thread (not how forces.py uses an instance) gets its
     *  own per call. */
    private Scratch scratch;

    public DragvalGravityField(Frame centralBodyFrame, NormalizedSphericalHarmonicsProvider provider) {
        super(centralBodyFrame, provider);
        this.bodyFrame = centralBodyFrame;
        this.provider = provider;
        this.degree = provider.getMaxDegree();
        this.order = provider.getMaxOrder();
        this.ae = provider.getAe();
        alpha = new double[degree + 1][order + 1];
        beta = new double[degree + 1][order + 1];
        sectorial = new double[order + 1];
        nextSectorial = new double[order + 1];
        for (int m = 0; m <= order; m++) {
            sectorial[m] = m == 0 ? 1.0 : m == 1 ? Math.sqrt(3.0) : Math.sqrt((2.0 * m + 1) / (2.0 * m));
            nextSectorial[m] = Math.sqrt(2.0 * m + 3);
            for (int n = m + 2; n <= degree; n++) {
                final double nm = (double) (n - m) * (n + m);
                alpha[n][m] = Math.sqrt((2.0 * n - 1) * (2.0 * n + 1) / nm);
                beta[n][m] = Math.sqrt((2.0 * n + 1) * (n + m - 1) * (n - m - 1) / (nm * (2.0 * n - 3)));
            }
        }
    }

    private Scratch scratch() {
        Scratch mine = scratch;
        if (mine == null) {
            mine = new Scratch(degree, order);
            scratch = mine;
        }
        return mine.owner == Thread.currentThread() ? mine : new Scratch(degree, order);
    }

    @Override
    public Vector3D acceleration(SpacecraftState state, double[] parameters) {
        final AbsoluteDate date = state.getDate();
        final Frame frame = state.getFrame();
        final StaticTransform toBody = bodyFrame.getParent() == frame
                ? bodyFrame.getTransformProvider().getStaticTransform(date)
                : frame.getStaticTransformTo(bodyFrame, date);
        final double[] g = gradient(date, toBody.transformPosition(state.getPosition()), parameters[0]);
        return toBody.getRotation().applyInverseTo(new Vector3D(g[0], g[1], g[2]));
    }

    /** The non-central part's gradient (m/s^2, body frame), as Orekit's (see the header). */
    @Override
    public double[] gradient(AbsoluteDate date, Vector3D position, double mu) {
        final double x = position.getX();
        final double y = position.getY();
        final double z = position.getZ();
        final double r = Math.sqrt(x * x + y * y + z * z);
        if (degree < 2 || !(r > 0)) {
            return super.gradient(date, position, mu);
        }
        final NormalizedSphericalHarmonics h = provider.onDate(date);
        final Scratch w0 = scratch();
        final double[] q = w0.q;
        final double[] dq = w0.dq;
        final double[] c = w0.c;
        final double[] s = w0.s;
        final double[] aOverR = w0.aOverR;
        final double X = x / r;
        final double Y = y / r;
        final double t = z / r;
        final double rho = ae / r;
        aOverR[0] = 1.0;
        for (int n = 1; n <= degree; n++) {
            aOverR[n] = aOverR[n - 1] * rho;
        }
        c[0] = 1.0;
        s[0] = 0.0;
        for (int m = 1; m <= order; m++) {
            c[m] = c[m - 1] * X - s[m - 1] * Y;
            s[m] = s[m - 1] * X + c[m - 1] * Y;
        }
        // sums over the terms, each already times (a/r)^n; dU/dr at fixed X, Y, t needs (n + 1)
        double sumR = 0;
        double sumX = 0;
        double sumY = 0;
        double sumT = 0;
        double qmm = 1.0;  // Q_mm (sectorial[0] is 1)
        for (int m = 0; m <= order; m++) {
            qmm *= sectorial[m];
            // Q_nm and dQ_nm/dt for n = m .. degree
            q[m] = qmm;
            dq[m] = 0.0;
            if (m + 1 <= degree) {
                q[m + 1] = nextSectorial[m] * t * qmm;
                dq[m + 1] = nextSectorial[m] * qmm;
            }
            for (int n = m + 2; n <= degree; n++) {
                q[n] = alpha[n][m] * t * q[n - 1] - beta[n][m] * q[n - 2];
                dq[n] = alpha[n][m] * (q[n - 1] + t * dq[n - 1]) - beta[n][m] * dq[n - 2];
            }
            final double cm = c[m];
            final double sm = s[m];
            final double cm1 = m > 0 ? c[m - 1] : 0.0;
            final double sm1 = m > 0 ? s[m - 1] : 0.0;
            for (int n = Math.max(2, m); n <= degree; n++) {
                final double cnm = h.getNormalizedCnm(n, m);
                final double snm = h.getNormalizedSnm(n, m);
                final double w = aOverR[n];
                final double gm = cnm * cm + snm * sm;
                final double wq = w * q[n];
                sumR += (n + 1) * wq * gm;
                sumT += w * dq[n] * gm;
                if (m > 0) {
                    // d(c_m)/dX = m c_(m-1), d(c_m)/dY = -m s_(m-1); d(s_m)/dX = m s_(m-1), d(s_m)/dY = m c_(m-1)
                    sumX += wq * m * (cnm * cm1 + snm * sm1);
                    sumY += wq * m * (snm * cm1 - cnm * sm1);
                }
            }
        }
        final double k = mu / r;  // U's common factor; each partial over r once more below
        final double radial = -k / r * sumR - k / r * (X * sumX + Y * sumY + t * sumT);
        return new double[] {
            radial * X + k / r * sumX,
            radial * Y + k / r * sumY,
            radial * t + k / r * sumT
        };
    }
}
