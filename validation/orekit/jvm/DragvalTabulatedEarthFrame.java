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

    private static Rotation nlerp(Rotation a, Rotation b, double s) {
        final double sign = a.getQ0() * b.getQ0() + a.getQ1() * b.getQ1() + a.getQ2() * b.getQ2()
                          + a.getQ3() * b.getQ3() < 0 ? -1 : 1;
        return new Rotation(a.getQ0() + s * (sign * b.getQ0() - a.getQ0()),
                            a.getQ1() + s * (sign * b.getQ1() - a.getQ1()),
                            a.getQ2() + s * (sign * b.getQ2() - a.getQ2()),
                            a.getQ3() + s * (sign * b.getQ3() - a.getQ3()), true);
    }

    private static Vector3D lerp(Vector3D a, Vector3D b, double s) {
        return new Vector3D(1 - s, a, s, b);
    }

    private KinematicTransform interpolate(AbsoluteDate date) {
        final DragvalNodes.Bracket<Node> around = nodes.around(date);
        final Node a = around.start;
        final Node b = around.end;
        final double s = around.fraction;
        // The angle grows by 0.044 rad in 600 s: unwrap, then linearly. Its curvature is that of
        // UT1-UTC, ~1e-14 rad over a step; a cubic with the node rates as slopes is worse, since
        // Orekit's rate comes from the interpolated LOD, which is not the derivative of the
        // interpolated UT1-UTC (2e-11 rad, measured).
        double delta = b.angle - a.angle;
        delta -= 2 * Math.PI * Math.rint(delta / (2 * Math.PI));
        final double angle = a.angle + s * delta;
        final Rotation e = new Rotation(Math.cos(0.5 * angle), 0, 0, Math.sin(0.5 * angle), false);
        final KinematicTransform q = KinematicTransform.of(date, PVCoordinates.ZERO, nlerp(a.q, b.q, s),
                                                           lerp(a.qRate, b.qRate, s));
        final KinematicTransform er = KinematicTransform.of(date, PVCoordinates.ZERO, e,
                                                            lerp(a.angleRate, b.angleRate, s));
        final KinematicTransform w = KinematicTransform.of(date, PVCoordinates.ZERO, nlerp(a.w, b.w, s),
                                                           lerp(a.wRate, b.wRate, s));
        return KinematicTransform.compose(date, KinematicTransform.compose(date, q, er), w);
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
