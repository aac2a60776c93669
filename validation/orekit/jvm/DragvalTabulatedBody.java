// A celestial body whose position in one inertial frame is interpolated between exact JPL
// ephemeris nodes, one every `stepSeconds` on a grid anchored at J2000.
//
// Every force evaluation asks for the Sun (third body, radiation pressure, NRLMSISE-00's local
// solar time) and the Moon; each exact answer is a Chebyshev evaluation of several bodies, TDB
// conversions and frame transforms (~15 % of a replay, JFR profile, reports/benchmarks.md).
// Between two nodes the position is the quintic Hermite polynomial matching position, velocity
// and acceleration at both ends. Its error is of order r (w h)^6 / 46080: for the Moon (w = 2.7e-6
// rad/s) at h = 3600 s about 1e-8 m, under the rounding of a double at 3.8e8 m; the Sun's
// geocentric motion is slower. Nodes are pure functions of their date and the grid is fixed, so
// the bits do not depend on which dates were asked before (determinism), and each thread keeps
// its own last nodes and last position (DragvalNodes; the fleet's threads do not share dates).
// A position in another frame (NRLMSISE-00 asks in the Earth-fixed one) is the interpolated one
// transformed there; velocities and Field versions are passed to the exact body.

import org.hipparchus.CalculusFieldElement;
import org.hipparchus.geometry.euclidean.threed.FieldVector3D;
import org.hipparchus.geometry.euclidean.threed.Vector3D;
import org.orekit.bodies.CelestialBody;
import org.orekit.frames.Frame;
import org.orekit.time.AbsoluteDate;
import org.orekit.time.FieldAbsoluteDate;
import org.orekit.utils.PVCoordinates;
import org.orekit.utils.TimeStampedFieldPVCoordinates;
import org.orekit.utils.TimeStampedPVCoordinates;

public final class DragvalTabulatedBody implements CelestialBody {

    private static final long serialVersionUID = 1L;

    /** Position, velocity and acceleration at one node. */
    private static final class Node {
        final double[] p;
        final double[] v;
        final double[] a;

        Node(PVCoordinates pv) {
            p = pv.getPosition().toArray();
            v = pv.getVelocity().toArray();
            a = pv.getAcceleration().toArray();
        }
    }

    private final CelestialBody body;
    private final Frame frame;
    private final transient DragvalNodes<Node> nodes;

    public DragvalTabulatedBody(CelestialBody body, Frame frame, double stepSeconds) {
        this.body = body;
        this.frame = frame;
        this.nodes = new DragvalNodes<>(stepSeconds, date -> new Node(body.getPVCoordinates(date, frame)));
    }

    @Override
    public Vector3D getPosition(AbsoluteDate date, Frame asked) {
        final Vector3D inFrame = interpolate(date);
        return asked == frame ? inFrame : frame.getStaticTransformTo(asked, date).transformPosition(inFrame);
    }

    /** The position in the table's frame, remembered per thread for the last date: a force
     *  evaluation asks for the Sun three times at one date (third body, radiation pressure,
     *  NRLMSISE-00). A pure function of the date, so the memo gives the same bits. */
    private Vector3D interpolate(AbsoluteDate date) {
        final DragvalNodes.Slots<Node> local = nodes.local();
        if (local.lastDate == date || date.equals(local.lastDate)) {
            return (Vector3D) local.lastValue;
        }
        final Vector3D r = hermite(nodes.around(local, date));
        local.lastDate = date;
        local.lastValue = r;
        return r;
    }

    private Vector3D hermite(DragvalNodes.Bracket<Node> around) {
        final Node n0 = around.start;
        final Node n1 = around.end;
        final double s = around.fraction;
        final double step = nodes.step();
        final double s2 = s * s;
        final double s3 = s2 * s;
        final double s4 = s3 * s;
        final double s5 = s4 * s;
        final double hp0 = 1 - 10 * s3 + 15 * s4 - 6 * s5;
        final double hp1 = 10 * s3 - 15 * s4 + 6 * s5;
        final double hv0 = step * (s - 6 * s3 + 8 * s4 - 3 * s5);
        final double hv1 = step * (-4 * s3 + 7 * s4 - 3 * s5);
        final double hh = step * step;
        final double ha0 = hh * 0.5 * (s2 - 3 * s3 + 3 * s4 - s5);
        final double ha1 = hh * 0.5 * (s3 - 2 * s4 + s5);
        final double[] r = new double[3];
        for (int i = 0; i < 3; i++) {
            r[i] = hp0 * n0.p[i] + hp1 * n1.p[i] + hv0 * n0.v[i] + hv1 * n1.v[i]
                 + ha0 * n0.a[i] + ha1 * n1.a[i];
        }
        return new Vector3D(r[0], r[1], r[2]);
    }

    @Override
    public <T extends CalculusFieldElement<T>> FieldVector3D<T> getPosition(FieldAbsoluteDate<T> date, Frame asked) {
        return body.getPosition(date, asked);
    }

    @Override
    public Vector3D getVelocity(AbsoluteDate date, Frame asked) {
        return body.getVelocity(date, asked);
    }

    @Override
    public TimeStampedPVCoordinates getPVCoordinates(AbsoluteDate date, Frame asked) {
        return body.getPVCoordinates(date, asked);
    }

    @Override
    public <T extends CalculusFieldElement<T>> TimeStampedFieldPVCoordinates<T> getPVCoordinates(
            FieldAbsoluteDate<T> date, Frame asked) {
        return body.getPVCoordinates(date, asked);
    }

    @Override
    public Frame getInertiallyOrientedFrame() {
        return body.getInertiallyOrientedFrame();
    }

    @Override
    public Frame getBodyOrientedFrame() {
        return body.getBodyOrientedFrame();
    }

    @Override
    public String getName() {
        return body.getName();
    }

    @Override
    public double getGM() {
        return body.getGM();
    }
}
