// The Earth-fixed frame as a child of the inertial one that remembers, per thread, its last
// transform.
//
// Gravity (static), the geodetic altitude of drag (static) and the co-rotating atmosphere
// (kinematic) each ask for the inertial-to-ITRF transform at the same date in every force
// evaluation, and Orekit rebuilds it each time from precession-nutation and EOP interpolation
// (~20 % of a constant-density replay, JFR profile, reports/benchmarks.md). Here the kinematic
// transform is computed once per date and serves the static requests too (it is one: a
// KinematicTransform is a StaticTransform). Full transforms (with acceleration) are rare and
// passed through.

import org.hipparchus.CalculusFieldElement;
import org.orekit.frames.FieldTransform;
import org.orekit.frames.Frame;
import org.orekit.frames.KinematicTransform;
import org.orekit.frames.StaticTransform;
import org.orekit.frames.Transform;
import org.orekit.frames.TransformProvider;
import org.orekit.time.AbsoluteDate;
import org.orekit.time.FieldAbsoluteDate;

public final class DragvalMemoEarthFrame implements TransformProvider {

    private static final long serialVersionUID = 1L;

    private static final class Last {
        AbsoluteDate date;
        KinematicTransform transform;
    }

    private final Frame inertial;
    private final Frame earth;
    private final transient ThreadLocal<Last> last = ThreadLocal.withInitial(Last::new);

    private DragvalMemoEarthFrame(Frame inertial, Frame earth) {
        this.inertial = inertial;
        this.earth = earth;
    }

    /** A frame with the orientation of `earth`, parented to `inertial`. */
    public static Frame create(Frame inertial, Frame earth) {
        return new Frame(inertial, new DragvalMemoEarthFrame(inertial, earth), earth.getName() + "/memo", false);
    }

    @Override
    public KinematicTransform getKinematicTransform(AbsoluteDate date) {
        final Last memo = last.get();
        if (memo.date == date || date.equals(memo.date)) {
            return memo.transform;
        }
        final KinematicTransform t = inertial.getKinematicTransformTo(earth, date);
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
        return inertial.getTransformTo(earth, date);
    }

    @Override
    public <T extends CalculusFieldElement<T>> FieldTransform<T> getTransform(FieldAbsoluteDate<T> date) {
        return inertial.getTransformTo(earth, date);
    }
}
