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
//
// The span is latched: the one in force at the propagation's start, changed only by the switch
// detector's handler. A step that straddles a switch is integrated with the old drag throughout
// and the detector then ends it at the switch, so the state there is interpolated from a smooth
// solution. Choosing the span by date instead (TimeSpanDragForce) evaluates the stages past
// the switch with the new drag, and the state the event interpolates carries the jump: at 1e-4 m
// after 71 days ~1 km of the error (reports/benchmarks.md, "The shadow's and the switches'
// numerics"). The field version (no events, no latch) keeps choosing by date.

import java.util.Collections;
import java.util.List;
import java.util.stream.Stream;

import org.hipparchus.CalculusFieldElement;
import org.hipparchus.Field;
import org.hipparchus.geometry.euclidean.threed.FieldVector3D;
import org.hipparchus.geometry.euclidean.threed.Vector3D;
import org.hipparchus.util.MathArrays;
import org.hipparchus.ode.events.Action;
import org.orekit.forces.ForceModel;
import org.orekit.forces.drag.DragForce;
import org.orekit.forces.drag.DragSensitive;
import org.orekit.models.earth.atmosphere.Atmosphere;
import org.orekit.propagation.FieldSpacecraftState;
import org.orekit.propagation.SpacecraftState;
import org.orekit.propagation.events.EventDetector;
import org.orekit.propagation.events.FieldEventDetector;
import org.orekit.propagation.events.handlers.EventHandler;
import org.orekit.time.AbsoluteDate;
import org.orekit.utils.ParameterDriver;

public final class DragvalScheduledDrag implements ForceModel {

    private final AbsoluteDate[] starts;
    private final DragForce[] spans;
    private final double[][] parameters;
    /** The span in force, -1 before the first evaluation of a propagation. */
    private int current = -1;
    private boolean forward = true;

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

    /** The span holding just after (forward) or just before (backward) the switch nearest to
     * `date`: the handler's date is within the detector's threshold of it, on either side. */
    private int after(AbsoluteDate date, boolean forward) {
        final int k = span(date);
        final int nearest = (k == 0 || (k < starts.length
                                        && starts[k].durationFrom(date) < date.durationFrom(starts[k - 1]))) ? k : k - 1;
        return forward ? nearest + 1 : nearest;
    }

    @Override
    public void init(SpacecraftState initialState, AbsoluteDate target) {
        ForceModel.super.init(initialState, target);
        final AbsoluteDate t0 = initialState.getDate();
        final int k = span(t0);
        forward = !target.isBefore(t0);
        // backward from a switch date, the span before it holds
        current = (!forward && k > 0 && starts[k - 1].isEqualTo(t0)) ? k - 1 : k;
    }

    @Override
    public Vector3D acceleration(SpacecraftState s, double[] ignored) {
        if (current < 0) {  // evaluated outside a propagation
            final int k = span(s.getDate());
            return spans[k].acceleration(s, parameters[k]);
        }
        return spans[current].acceleration(s, parameters[current]);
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
        if (starts.length == 0) {
            return own;
        }
        final EventHandler latch = new EventHandler() {
            @Override
            public Action eventOccurred(SpacecraftState state, EventDetector detector, boolean increasing) {
                current = after(state.getDate(), forward);
                return Action.RESET_DERIVATIVES;
            }

            @Override
            public void finish(SpacecraftState finalState, EventDetector detector) {
                current = -1;
            }
        };
        return Stream.concat(own, Stream.of(getDateDetector(starts).withHandler(latch)));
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
