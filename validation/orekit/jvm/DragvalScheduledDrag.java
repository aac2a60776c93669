// Drag whose area follows a schedule, at a cost per evaluation that does not grow with the
// number of switches.
//
// Orekit's TimeSpanDragForce keeps one drag-coefficient driver per span, and every evaluation
// walks them: one satellite, 10 days, constant density, 1 thread, CPU ms per day with 2 / 20 / 80
// switches: 162 / 182 / 1189, against 142 / 105 / 122 here (benchmarks/bench_replay.py --part
// switches; a planner's schedule has 20-50). Here each span is an
// ordinary DragForce, the span for a date is found by binary search, and the switch dates end
// integrator steps through the same date detector Orekit builds for its own force models.
// A span holds from its start date (inclusive) to the next one, as in TimeSpanDragForce.

import java.util.Collections;
import java.util.List;
import java.util.stream.Stream;

import org.hipparchus.CalculusFieldElement;
import org.hipparchus.Field;
import org.hipparchus.geometry.euclidean.threed.FieldVector3D;
import org.hipparchus.geometry.euclidean.threed.Vector3D;
import org.hipparchus.util.MathArrays;
import org.orekit.forces.ForceModel;
import org.orekit.forces.drag.DragForce;
import org.orekit.forces.drag.DragSensitive;
import org.orekit.models.earth.atmosphere.Atmosphere;
import org.orekit.propagation.FieldSpacecraftState;
import org.orekit.propagation.SpacecraftState;
import org.orekit.propagation.events.EventDetector;
import org.orekit.propagation.events.FieldEventDetector;
import org.orekit.time.AbsoluteDate;
import org.orekit.utils.ParameterDriver;

public final class DragvalScheduledDrag implements ForceModel {

    private final AbsoluteDate[] starts;
    private final DragForce[] spans;
    private final double[][] parameters;

    /** `spacecraft[0]` holds before `starts[0]`, `spacecraft[k + 1]` from `starts[k]` on. */
    public DragvalScheduledDrag(Atmosphere atmosphere, DragSensitive[] spacecraft, AbsoluteDate[] starts) {
        if (spacecraft.length != starts.length + 1) {
            throw new IllegalArgumentException("need one spacecraft model per span: " + (starts.length + 1));
        }
        for (int k = 1; k < starts.length; ++k) {
            if (starts[k].compareTo(starts[k - 1]) <= 0) {
                throw new IllegalArgumentException("span starts must increase");
            }
        }
        this.starts = starts.clone();
        this.spans = new DragForce[spacecraft.length];
        this.parameters = new double[spacecraft.length][];
        for (int k = 0; k < spacecraft.length; ++k) {
            spans[k] = new DragForce(atmosphere, spacecraft[k]);
            parameters[k] = spans[k].getParameters(AbsoluteDate.ARBITRARY_EPOCH);
        }
    }

    /** Index of the span holding at `date`: the number of starts at or before it. */
    private int span(AbsoluteDate date) {
        int lo = 0;
        int hi = starts.length;
        while (lo < hi) {
            final int mid = (lo + hi) >>> 1;
            if (starts[mid].compareTo(date) <= 0) {
                lo = mid + 1;
            } else {
                hi = mid;
            }
        }
        return lo;
    }

    @Override
    public Vector3D acceleration(SpacecraftState s, double[] ignored) {
        final int k = span(s.getDate());
        return spans[k].acceleration(s, parameters[k]);
    }

    @Override
    public <T extends CalculusFieldElement<T>> FieldVector3D<T> acceleration(FieldSpacecraftState<T> s, T[] ignored) {
        final int k = span(s.getDate().toAbsoluteDate());
        final Field<T> field = s.getDate().getField();
        final T[] values = MathArrays.buildArray(field, parameters[k].length);
        for (int i = 0; i < values.length; ++i) {
            values[i] = field.getZero().newInstance(parameters[k][i]);
        }
        return spans[k].acceleration(s, values);
    }

    @Override
    public boolean dependsOnPositionOnly() {
        return false;
    }

    @Override
    public boolean dependsOnAttitudeRate() {
        return spans[0].dependsOnAttitudeRate();
    }

    @Override
    public Stream<EventDetector> getEventDetectors() {
        final Stream<EventDetector> own = spans[0].getEventDetectors();
        return starts.length == 0 ? own : Stream.concat(own, Stream.of(getDateDetector(starts)));
    }

    @Override
    public <T extends CalculusFieldElement<T>> Stream<FieldEventDetector<T>> getFieldEventDetectors(Field<T> field) {
        final Stream<FieldEventDetector<T>> own = spans[0].getFieldEventDetectors(field);
        return starts.length == 0 ? own : Stream.concat(own, Stream.of(getFieldDateDetector(field, starts)));
    }

    @Override
    public List<ParameterDriver> getParametersDrivers() {
        // the drag coefficients are fixed per span here; nothing is estimated
        return Collections.emptyList();
    }
}
