// Exact values on a grid of node indices: computed once per process and shared by every thread
// and satellite, with each thread remembering its last few in slots of its own.
//
// The tabulated helpers interpolate between node `k` and `k + 1`. Every satellite of a fleet
// crosses the same nodes (for the Earth frame 3 Orekit transforms every 600 s), so they are
// computed once per process instead of once per satellite; a node is a pure function of its
// index, so one shared table gives the same values whoever computes it first.
// An integrator's stages are not in time order (Dormand-Prince 8(5,3) goes back from c = 0.47 to
// 0.16, event searches step back within a step), so a step across a node boundary asks for both
// sides in turn: four slots per thread, by index modulo 4, answer that without touching the
// shared map.

import java.util.Arrays;
import java.util.concurrent.ConcurrentHashMap;
import java.util.function.Function;

import org.orekit.time.AbsoluteDate;

final class DragvalNodes<T> {

    private static final int SLOTS = 4;

    /** One thread's slots, its bracket, and the consumer's own last date and value (see
     *  {@link #local}). */
    static final class Slots<T> {
        final long[] keys = new long[SLOTS];
        final Object[] values = new Object[SLOTS];
        final Bracket<T> bracket = new Bracket<>();
        AbsoluteDate lastDate;
        Object lastValue;

        Slots() {
            Arrays.fill(keys, Long.MIN_VALUE);
        }
    }

    /** The nodes on either side of a date, and how far the date is from the first to the second.
     *  One per thread, set anew by every {@link #around} call: read it before the next call. A
     *  new one per call was ~4 % of the bytes a replay allocated (JFR), which the young
     *  generation and the two cores' shared cache pay for. */
    static final class Bracket<T> {
        T start;
        T end;
        double fraction;
    }

    private final double step;
    private final Function<AbsoluteDate, T> exact;
    private final ConcurrentHashMap<Long, T> shared = new ConcurrentHashMap<>();
    private final ThreadLocal<Slots<T>> slots = ThreadLocal.withInitial(Slots::new);

    /** Nodes every `stepSeconds` from J2000, `exact` computing the value at a node's date. */
    DragvalNodes(double stepSeconds, Function<AbsoluteDate, T> exact) {
        this.step = stepSeconds;
        this.exact = exact;
    }

    double step() {
        return step;
    }

    Bracket<T> around(AbsoluteDate date) {
        return around(slots.get(), date);
    }

    /** This thread's slots: {@link #around(Slots, AbsoluteDate)} with them, and a place for the
     *  consumer's last result (its date and value), so that one per-thread lookup serves both. */
    Slots<T> local() {
        return slots.get();
    }

    Bracket<T> around(Slots<T> s, AbsoluteDate date) {
        final double t = date.durationFrom(AbsoluteDate.J2000_EPOCH) / step;
        final long index = (long) Math.floor(t);
        final T start = get(s, index);
        final T end = get(s, index + 1);
        final Bracket<T> b = s.bracket;
        b.start = start;
        b.end = end;
        b.fraction = t - index;
        return b;
    }

    @SuppressWarnings("unchecked")
    private T get(Slots<T> s, long index) {
        final int slot = (int) Math.floorMod(index, (long) SLOTS);
        if (s.keys[slot] != index) {
            T value = shared.get(index);
            if (value == null) {
                // computed outside any lock (Orekit takes its own inside); two threads may both
                // compute a node, and keep the first: the same value
                value = exact.apply(AbsoluteDate.J2000_EPOCH.shiftedBy(index * step));
                final T first = shared.putIfAbsent(index, value);
                if (first != null) {
                    value = first;
                }
            }
            s.values[slot] = value;
            s.keys[slot] = index;
        }
        return (T) s.values[slot];
    }
}
