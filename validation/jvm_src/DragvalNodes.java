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
    private final ConcurrentHashMap<Long, T> shared = new ConcurrentHashMap<>();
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
            T value = shared.get(index);
            if (value == null) {
                // computed outside any lock (Orekit takes its own inside); two threads may both
                // compute a node, and keep the first: the same value
                value = exact.apply(index);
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
