// A celestial body that remembers, per thread, the last position it was asked for.
//
// In one force evaluation the Sun's position at the same date in the same frame is asked for by
// third-body attraction, radiation pressure and the atmosphere (NRLMSISE-00's local solar time):
// each call is a JPL ephemeris evaluation plus a frame transform (~5 % of a replay apiece, JFR
// profile, reports/benchmarks.md). Returning the remembered vector gives the same bits, since
// the computation it skips is a pure function of (date, frame). Per-thread memory keeps the
// fleet's threads from seeing each other's dates.

import org.hipparchus.CalculusFieldElement;
import org.hipparchus.geometry.euclidean.threed.FieldVector3D;
import org.hipparchus.geometry.euclidean.threed.Vector3D;
import org.orekit.bodies.CelestialBody;
import org.orekit.frames.Frame;
import org.orekit.time.AbsoluteDate;
import org.orekit.time.FieldAbsoluteDate;
import org.orekit.utils.TimeStampedFieldPVCoordinates;
import org.orekit.utils.TimeStampedPVCoordinates;

public final class DragvalMemoBody implements CelestialBody {

    private static final long serialVersionUID = 1L;

    private static final class Last {
        AbsoluteDate date;
        Frame frame;
        Vector3D position;
    }

    private final CelestialBody body;
    private final transient ThreadLocal<Last> last = ThreadLocal.withInitial(Last::new);

    public DragvalMemoBody(CelestialBody body) {
        this.body = body;
    }

    @Override
    public Vector3D getPosition(AbsoluteDate date, Frame frame) {
        final Last memo = last.get();
        if (memo.frame == frame && (memo.date == date || date.equals(memo.date))) {
            return memo.position;
        }
        final Vector3D position = body.getPosition(date, frame);
        memo.date = date;
        memo.frame = frame;
        memo.position = position;
        return position;
    }

    @Override
    public <T extends CalculusFieldElement<T>> FieldVector3D<T> getPosition(FieldAbsoluteDate<T> date, Frame frame) {
        return body.getPosition(date, frame);
    }

    @Override
    public Vector3D getVelocity(AbsoluteDate date, Frame frame) {
        return body.getVelocity(date, frame);
    }

    @Override
    public TimeStampedPVCoordinates getPVCoordinates(AbsoluteDate date, Frame frame) {
        return body.getPVCoordinates(date, frame);
    }

    @Override
    public <T extends CalculusFieldElement<T>> TimeStampedFieldPVCoordinates<T> getPVCoordinates(
            FieldAbsoluteDate<T> date, Frame frame) {
        return body.getPVCoordinates(date, frame);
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
