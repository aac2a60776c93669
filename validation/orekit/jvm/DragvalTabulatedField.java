// A time-variable gravity field whose coefficients are interpolated linearly between exact
// snapshots, one every `stepSeconds` on a grid anchored at J2000.
//
// EIGEN-6S gives every coefficient a piecewise trend plus annual and semi-annual terms, and
// Orekit re-evaluates all of them (two sines and cosines each) at every force evaluation (~5 %
// of a replay, JFR profile, reports/benchmarks.md). Over an hour those terms are straight lines
// to within (w h)^2 / 8 = 2e-7 of their amplitudes (w = 4e-7 rad/s for the semi-annual one),
// i.e. ~1e-17 in a normalized coefficient whose time-variable part is ~1e-10. Snapshots are pure
// functions of their date on a fixed grid, so the bits do not depend on the order of the
// requests; each thread keeps its own last snapshots (DragvalNodes).

import org.orekit.forces.gravity.potential.NormalizedSphericalHarmonicsProvider;
import org.orekit.forces.gravity.potential.TideSystem;
import org.orekit.time.AbsoluteDate;

public final class DragvalTabulatedField implements NormalizedSphericalHarmonicsProvider {

    /** The coefficients at one date, between two snapshots. */
    private static final class Harmonics implements NormalizedSphericalHarmonics {
        private final AbsoluteDate date;
        private final double[][] c0;
        private final double[][] s0;
        private final double[][] c1;
        private final double[][] s1;
        private final double w;

        Harmonics(AbsoluteDate date, DragvalNodes.Bracket<double[][][]> around) {
            this.date = date;
            this.c0 = around.start[0];
            this.s0 = around.start[1];
            this.c1 = around.end[0];
            this.s1 = around.end[1];
            this.w = around.fraction;
        }

        @Override
        public AbsoluteDate getDate() {
            return date;
        }

        @Override
        public double getNormalizedCnm(int n, int m) {
            return c0[n][m] + w * (c1[n][m] - c0[n][m]);
        }

        @Override
        public double getNormalizedSnm(int n, int m) {
            return s0[n][m] + w * (s1[n][m] - s0[n][m]);
        }
    }

    private final NormalizedSphericalHarmonicsProvider exact;
    private final transient DragvalNodes<double[][][]> snapshots;

    public DragvalTabulatedField(NormalizedSphericalHarmonicsProvider exact, double stepSeconds) {
        this.exact = exact;
        this.snapshots = new DragvalNodes<>(stepSeconds, this::snapshot);
    }

    private double[][][] snapshot(AbsoluteDate node) {
        final NormalizedSphericalHarmonics h = exact.onDate(node);
        final int degree = exact.getMaxDegree();
        final double[][] c = new double[degree + 1][];
        final double[][] s = new double[degree + 1][];
        for (int n = 0; n <= degree; n++) {
            final int orders = Math.min(n, exact.getMaxOrder());
            c[n] = new double[orders + 1];
            s[n] = new double[orders + 1];
            for (int m = 0; m <= orders; m++) {
                c[n][m] = h.getNormalizedCnm(n, m);
                s[n][m] = h.getNormalizedSnm(n, m);
            }
        }
        return new double[][][] {c, s};
    }

    @Override
    public NormalizedSphericalHarmonics onDate(AbsoluteDate date) {
        return new Harmonics(date, snapshots.around(date));
    }

    @Override
    public int getMaxDegree() {
        return exact.getMaxDegree();
    }

    @Override
    public int getMaxOrder() {
        return exact.getMaxOrder();
    }

    @Override
    public double getMu() {
        return exact.getMu();
    }

    @Override
    public double getAe() {
        return exact.getAe();
    }

    @Override
    public AbsoluteDate getReferenceDate() {
        return exact.getReferenceDate();
    }

    @Override
    public TideSystem getTideSystem() {
        return exact.getTideSystem();
    }
}
