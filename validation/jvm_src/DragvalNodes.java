// Exact values on a grid of node indices, remembered per thread for the last few indices.
//
// The tabulated helpers interpolate between node `k` and `k + 1`. An integrator's stages are not
// in time order (Dormand-Prince 8(5,3) goes back from c = 0.47 to 0.16, and event searches step
// back within a step), so a step across a node boundary asks for both sides in turn; with only
// the current interval remembered, each such step recomputed two nodes several times (7.7 % of
// a replay in a JFR profile). Four slots, by index modulo 4, hold both sides and the next one.

import java.util.Arrays;
import java.util.function.LongFunction;

final class DragvalNodes<T> {

    private static final int SLOTS = 4;

    private static final class Slots {
        final long[] keys = new long[SLOTS];
        final Object[] values = new Object[SLOTS];

        Slots() {
            Arrays.fill(keys, Long.MIN_VALUE);
        }
    }

    private final LongFunction<T> exact;
    private final ThreadLocal<Slots> slots = ThreadLocal.withInitial(Slots::new);

    DragvalNodes(LongFunction<T> exact) {
        this.exact = exact;
    }

    /** This thread's slots, to ask for several nodes with one thread-local lookup. */
    Object slots() {
        return slots.get();
    }

    @SuppressWarnings("unchecked")
    T get(Object threadSlots, long index) {
        final Slots s = (Slots) threadSlots;
        final int slot = (int) Math.floorMod(index, (long) SLOTS);
        if (s.keys[slot] != index) {
            s.values[slot] = exact.apply(index);
            s.keys[slot] = index;
        }
        return (T) s.values[slot];
    }
}
