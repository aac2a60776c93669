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
// its own current interval (the fleet's threads do not share dates).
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

    /** The two nodes around the last date asked for. */
    private static final class Interval {
        long index = Long.MIN_VALUE;
        final double[] p0 = new double[3];
        final double[] v0 = new double[3];
        final double[] a0 = new double[3];
        final double[] p1 = new double[3];
        final double[] v1 = new double[3];
        final double[] a1 = new double[3];
    }

    private final CelestialBody body;
    private final Frame frame;
    private final double step;
    private final transient ThreadLocal<Interval> current = ThreadLocal.withInitial(Interval::new);

    public DragvalTabulatedBody(CelestialBody body, Frame frame, double stepSeconds) {
        this.body = body;
        this.frame = frame;
        this.step = stepSeconds;
    }

    private void node(long index, double[] p, double[] v, double[] a) {
        final PVCoordinates pv = body.getPVCoordinates(AbsoluteDate.J2000_EPOCH.shiftedBy(index * step), frame);
        final Vector3D pp = pv.getPosition();
        final Vector3D vv = pv.getVelocity();
        final Vector3D aa = pv.getAcceleration();
        p[0] = pp.getX(); p[1] = pp.getY(); p[2] = pp.getZ();
        v[0] = vv.getX(); v[1] = vv.getY(); v[2] = vv.getZ();
        a[0] = aa.getX(); a[1] = aa.getY(); a[2] = aa.getZ();
    }

    private Interval interval(long index) {
        final Interval in = current.get();
        if (in.index != index) {
            if (in.index == index - 1) {  // moving forward: the old end is the new start
                System.arraycopy(in.p1, 0, in.p0, 0, 3);
                System.arraycopy(in.v1, 0, in.v0, 0, 3);
                System.arraycopy(in.a1, 0, in.a0, 0, 3);
            } else {
                node(index, in.p0, in.v0, in.a0);
            }
            node(index + 1, in.p1, in.v1, in.a1);
            in.index = index;
        }
        return in;
    }

    @Override
    public Vector3D getPosition(AbsoluteDate date, Frame asked) {
        final Vector3D inFrame = interpolate(date);
        return asked == frame ? inFrame : frame.getStaticTransformTo(asked, date).transformPosition(inFrame);
    }

    private Vector3D interpolate(AbsoluteDate date) {
        final double t = date.durationFrom(AbsoluteDate.J2000_EPOCH) / step;
        final long index = (long) Math.floor(t);
        final Interval in = interval(index);
        final double s = t - index;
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
            r[i] = hp0 * in.p0[i] + hp1 * in.p1[i] + hv0 * in.v0[i] + hv1 * in.v1[i]
                 + ha0 * in.a0[i] + ha1 * in.a1[i];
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
