// The Earth-fixed frame as a child of the inertial one, interpolated between exact Orekit
// transforms on a grid `stepSeconds` apart anchored at J2000, and remembered per thread for the
// last date asked.
//
// Gravity, the geodetic altitude of drag and the co-rotating atmosphere all need the
// inertial-to-ITRF transform at every force evaluation, and Orekit builds it from
// precession-nutation, EOP interpolation (Hermite, per call) and the Earth rotation angle (~15 %
// of a replay after the other helpers, JFR profile, reports/benchmarks.md). The transform is the
// product of three rotations: precession-nutation Q (inertial -> CIRF), the Earth rotation angle
// about the pole (CIRF -> TIRF) and polar motion W (TIRF -> ITRF). Q and W move by ~1e-8 rad an
// hour and are interpolated linearly (normalised quaternions), the angle and the rotation rates
// linearly too. Against Orekit's own ITRF the orientation differs by 7e-12 rad at most (0.05 mm
// at 6700 km), and as much with nodes 60 s apart: it is the rounding jitter of Orekit's rotation
// angle (computed from UT1 days since J2000 in a double), which the straight line smooths out.
// Nodes are pure functions of their date on a fixed grid, so the bits do not depend on the
// order of requests; each thread keeps its own last nodes (DragvalNodes) and transform.

import org.hipparchus.CalculusFieldElement;
import org.hipparchus.geometry.euclidean.threed.Rotation;
import org.hipparchus.geometry.euclidean.threed.Vector3D;
import org.hipparchus.util.FastMath;
import org.hipparchus.util.MathArrays;
import org.orekit.frames.FieldTransform;
import org.orekit.frames.Frame;
import org.orekit.frames.KinematicTransform;
import org.orekit.frames.StaticTransform;
import org.orekit.frames.Transform;
import org.orekit.frames.TransformProvider;
import org.orekit.time.AbsoluteDate;
import org.orekit.time.FieldAbsoluteDate;
import org.orekit.utils.PVCoordinates;

public final class DragvalTabulatedEarthFrame implements TransformProvider {

    private static final long serialVersionUID = 1L;

    /** One exact node: the three rotations and their rates. */
    private static final class Node {
        final Rotation q;
        final Vector3D qRate;
        final double angle;
        final Vector3D angleRate;
        final Rotation w;
        final Vector3D wRate;

        Node(KinematicTransform toCirf, KinematicTransform toTirf, KinematicTransform toItrf) {
            q = toCirf.getRotation();
            qRate = toCirf.getRotationRate();
            final Rotation e = toTirf.getRotation();  // about the pole: (cos a/2, 0, 0, sin a/2)
            angle = 2 * Math.atan2(e.getQ3(), e.getQ0());
            angleRate = toTirf.getRotationRate();
            w = toItrf.getRotation();
            wRate = toItrf.getRotationRate();
        }
    }

    /** Per thread: the last transform. */
    private static final class Last {
        AbsoluteDate date;
        KinematicTransform transform;
    }

    private final Frame inertial;
    private final Frame cirf;
    private final Frame tirf;
    private final Frame itrf;
    private final transient DragvalNodes<Node> nodes;
    private final transient ThreadLocal<Last> last = ThreadLocal.withInitial(Last::new);

    private DragvalTabulatedEarthFrame(Frame inertial, Frame cirf, Frame tirf, Frame itrf, double step) {
        this.inertial = inertial;
        this.cirf = cirf;
        this.tirf = tirf;
        this.itrf = itrf;
        this.nodes = new DragvalNodes<>(step, this::node);
    }

    /** A frame with the orientation of `itrf` (whose parents are `tirf`, `cirf`), under `inertial`. */
    public static Frame create(Frame inertial, Frame cirf, Frame tirf, Frame itrf, double stepSeconds) {
        return new Frame(inertial, new DragvalTabulatedEarthFrame(inertial, cirf, tirf, itrf, stepSeconds),
                         itrf.getName() + "/tabulated", false);
    }

    private Node node(AbsoluteDate date) {
        return new Node(inertial.getKinematicTransformTo(cirf, date), cirf.getKinematicTransformTo(tirf, date),
                        tirf.getKinematicTransformTo(itrf, date));
    }

    /** The normalised linear interpolation of two quaternions, normalised as the Rotation
     *  constructor does. */
    private static double[] nlerp(Rotation a, Rotation b, double s) {
        final double sign = a.getQ0() * b.getQ0() + a.getQ1() * b.getQ1() + a.getQ2() * b.getQ2()
                          + a.getQ3() * b.getQ3() < 0 ? -1 : 1;
        final double q0 = a.getQ0() + s * (sign * b.getQ0() - a.getQ0());
        final double q1 = a.getQ1() + s * (sign * b.getQ1() - a.getQ1());
        final double q2 = a.getQ2() + s * (sign * b.getQ2() - a.getQ2());
        final double q3 = a.getQ3() + s * (sign * b.getQ3() - a.getQ3());
        final double inv = 1.0 / FastMath.sqrt(q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3);
        return new double[] {q0 * inv, q1 * inv, q2 * inv, q3 * inv};
    }

    /** new Vector3D(1 - s, a, s, b), as an array. */
    private static double[] lerp(Vector3D a, Vector3D b, double s) {
        return new double[] {MathArrays.linearCombination(1 - s, a.getX(), s, b.getX()),
                             MathArrays.linearCombination(1 - s, a.getY(), s, b.getY()),
                             MathArrays.linearCombination(1 - s, a.getZ(), s, b.getZ())};
    }

    /** The transform at `date` between its two nodes. The arithmetic is Orekit's and
     *  Hipparchus's own, operation for operation (interpolateByOrekit, which the tests compare bit
     *  for bit), written out in doubles: composing three KinematicTransforms made ~30 objects an
     *  evaluation, ~12 % of the bytes a replay allocated (JFR), where this makes three. The
     *  translations are zero, and so, exactly, are those of the composition. */
    private KinematicTransform interpolate(AbsoluteDate date) {
        final DragvalNodes.Bracket<Node> around = nodes.around(date);
        final Node a = around.start;
        final Node b = around.end;
        final double s = around.fraction;
        final double[] q = nlerp(a.q, b.q, s);
        final double[] w = nlerp(a.w, b.w, s);
        final double angle = angle(a, b, s);
        // e = new Rotation(cos(angle / 2), 0, 0, sin(angle / 2), false)
        final double e0 = Math.cos(0.5 * angle);
        final double e1 = 0;
        final double e2 = 0;
        final double e3 = Math.sin(0.5 * angle);
        // KinematicTransform.compose(q, e): the rotation e.composeInternal(q), the rate
        // eRate + e.applyTo(qRate)
        final double c0 = q[0] * e0 - (q[1] * e1 + q[2] * e2 + q[3] * e3);
        final double c1 = q[1] * e0 + q[0] * e1 + (q[2] * e3 - q[3] * e2);
        final double c2 = q[2] * e0 + q[0] * e2 + (q[3] * e1 - q[1] * e3);
        final double c3 = q[3] * e0 + q[0] * e3 + (q[1] * e2 - q[2] * e1);
        final double[] rate = applyTo(e0, e1, e2, e3, lerp(a.qRate, b.qRate, s));
        final double[] eRate = lerp(a.angleRate, b.angleRate, s);
        for (int i = 0; i < 3; i++) {
            rate[i] = eRate[i] + rate[i];
        }
        // then with w: the rotation w.composeInternal(c), the rate wRate + w.applyTo(rate)
        final Rotation r = new Rotation(c0 * w[0] - (c1 * w[1] + c2 * w[2] + c3 * w[3]),
                                        c1 * w[0] + c0 * w[1] + (c2 * w[3] - c3 * w[2]),
                                        c2 * w[0] + c0 * w[2] + (c3 * w[1] - c1 * w[3]),
                                        c3 * w[0] + c0 * w[3] + (c1 * w[2] - c2 * w[1]), false);
        final double[] wr = applyTo(w[0], w[1], w[2], w[3], rate);
        final double[] wRate = lerp(a.wRate, b.wRate, s);
        return KinematicTransform.of(date, PVCoordinates.ZERO, r,
                                     new Vector3D(wRate[0] + wr[0], wRate[1] + wr[1], wRate[2] + wr[2]));
    }

    /** The same transform composed by Orekit from three KinematicTransforms (the reference in
     *  tests/test_jvm_helpers.py). */
    public KinematicTransform interpolateByOrekit(AbsoluteDate date) {
        final DragvalNodes.Bracket<Node> around = nodes.around(date);
        final Node a = around.start;
        final Node b = around.end;
        final double s = around.fraction;
        final double angle = angle(a, b, s);
        final Rotation e = new Rotation(Math.cos(0.5 * angle), 0, 0, Math.sin(0.5 * angle), false);
        final double[] q = nlerp(a.q, b.q, s);
        final double[] w = nlerp(a.w, b.w, s);
        final KinematicTransform tq = KinematicTransform.of(date, PVCoordinates.ZERO,
                new Rotation(q[0], q[1], q[2], q[3], false), new Vector3D(1 - s, a.qRate, s, b.qRate));
        final KinematicTransform te = KinematicTransform.of(date, PVCoordinates.ZERO, e,
                new Vector3D(1 - s, a.angleRate, s, b.angleRate));
        final KinematicTransform tw = KinematicTransform.of(date, PVCoordinates.ZERO,
                new Rotation(w[0], w[1], w[2], w[3], false), new Vector3D(1 - s, a.wRate, s, b.wRate));
        return KinematicTransform.compose(date, KinematicTransform.compose(date, tq, te), tw);
    }

    /** The Earth rotation angle between the nodes. It grows by 0.044 rad in 600 s: unwrap, then
     *  linearly. Its curvature is that of UT1-UTC, ~1e-14 rad over a step; a cubic with the node
     *  rates as slopes is worse, since Orekit's rate comes from the interpolated LOD, which is not
     *  the derivative of the interpolated UT1-UTC (2e-11 rad, measured). */
    private static double angle(Node a, Node b, double s) {
        double delta = b.angle - a.angle;
        delta -= 2 * Math.PI * Math.rint(delta / (2 * Math.PI));
        return a.angle + s * delta;
    }

    /** Rotation.applyTo(u) of the rotation (q0, q1, q2, q3), into u. */
    private static double[] applyTo(double q0, double q1, double q2, double q3, double[] u) {
        final double x = u[0];
        final double y = u[1];
        final double z = u[2];
        final double s = q1 * x + q2 * y + q3 * z;
        u[0] = 2 * (q0 * (x * q0 - (q2 * z - q3 * y)) + s * q1) - x;
        u[1] = 2 * (q0 * (y * q0 - (q3 * x - q1 * z)) + s * q2) - y;
        u[2] = 2 * (q0 * (z * q0 - (q1 * y - q2 * x)) + s * q3) - z;
        return u;
    }

    @Override
    public KinematicTransform getKinematicTransform(AbsoluteDate date) {
        final Last memo = last.get();
        if (memo.date == date || date.equals(memo.date)) {
            return memo.transform;
        }
        final KinematicTransform t = interpolate(date);
        memo.date = date;
        memo.transform = t;
        return t;
    }

    @Override
    public StaticTransform getStaticTransform(AbsoluteDate date) {
        return getKinematicTransform(date);
    }

    @Override
    public Transform getTransform(AbsoluteDate date) {
        return inertial.getTransformTo(itrf, date);
    }

    @Override
    public <T extends CalculusFieldElement<T>> FieldTransform<T> getTransform(FieldAbsoluteDate<T> date) {
        return inertial.getTransformTo(itrf, date);
    }
}
