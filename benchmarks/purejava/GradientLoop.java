// Timing loop for benchmarks/bench_gravity.py: a Holmes-Featherstone model's gradient over the
// same positions and dates, ns per call. The model is Orekit's or dragval's subclass.

import org.hipparchus.geometry.euclidean.threed.Vector3D;
import org.orekit.forces.gravity.HolmesFeatherstoneAttractionModel;
import org.orekit.time.AbsoluteDate;

public final class GradientLoop {

    private GradientLoop() {
    }

    public static double nsPerCall(HolmesFeatherstoneAttractionModel model, AbsoluteDate[] dates,
                                   Vector3D[] positions, double mu, int repeats) {
        double sink = 0;
        final long t0 = System.nanoTime();
        for (int r = 0; r < repeats; r++) {
            for (int i = 0; i < positions.length; i++) {
                sink += model.gradient(dates[i], positions[i], mu)[0];
            }
        }
        final long t1 = System.nanoTime();
        if (sink == 42.0) {
            System.out.println(sink);  // keeps the loop from being optimised away
        }
        return (t1 - t0) / (double) ((long) repeats * positions.length);
    }
}
