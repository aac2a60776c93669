// Hipparchus's DormandPrince853Integrator, with the three dense-output stages computed only for
// the steps that are interpolated.
//
// Hipparchus evaluates 16 stages per step attempt: 12 for the 8th-order solution and its error
// estimate, the first-same-as-last derivative at the step end, and 3 (c = 0.1, 0.2, 7/9) used
// only by the 7th-order continuous output. Rejected attempts and accepted steps in which no
// sample falls and no event is located never interpolate, so those 3 of every 15 new
// evaluations are wasted there. Here the integrator runs the first 13 stages; the interpolator
// computes the other 3 the first time it is asked for a state, with the same arithmetic in the
// same order as Hipparchus's `applyInternalButcherWeights`, from the step's own start, size and
// stages: the same bits (tested), fewer evaluations. The Butcher arrays are Hipparchus's own.
// A state asked for at the step's end or start (event detectors evaluate g at every step end)
// does not need them: their weights are exact zeros there.
//
// It also takes a step cap from DragvalConicalFlux while the satellite is in the penumbra (see
// there why), and stops: dates where a force's input jumps (the space weather's day, the
// atmosphere model's day of year). A step that would cross a stop ends just before it, so that
// every stage of it sees the force as it was; the next step ends just after the jump (a
// microsecond later), and the one after it starts there from a derivative taken with the force
// as it is after the jump (or a reset event the caller puts there: a date detector). Without
// stops the step across a jump is accepted on an error estimate that mixes both sides, and the
// state at the jump is interpolated from it: at 1e-4 m that is metres in 10 days of NRLMSISE-00
// (reports/benchmarks.md, "Steps across the weather's jumps"). The step after a stop resumes the
// length proposed before the stop shortened it. With no cap and no stops it is Hipparchus's
// step-size control unchanged.

import java.util.Arrays;

import org.hipparchus.ode.EquationsMapper;
import org.hipparchus.ode.ExpandableODE;
import org.hipparchus.ode.ODEState;
import org.hipparchus.ode.ODEStateAndDerivative;
import org.hipparchus.ode.nonstiff.DormandPrince853Integrator;
import org.hipparchus.ode.nonstiff.StepsizeHelper;
import org.hipparchus.ode.nonstiff.interpolators.DormandPrince853StateInterpolator;

public class DragvalDormandPrince853 extends DormandPrince853Integrator {

    /** Stages of the solution and of the first-same-as-last derivative. */
    private static final int SOLUTION_STAGES = 13;

    /** Hipparchus's full arrays, for the dense-output stages. */
    private static final DormandPrince853Integrator FULL = new DormandPrince853Integrator(1, 1, 1, 1);
    private static final double[][] A_FULL = FULL.getA();
    private static final double[] C_FULL = FULL.getC();

    /** Hipparchus's step-size control plus the cap; replaces the base class's (private) one. */
    private CappedSteps steps;

    /** Offsets (s) from the initial date where a force jumps, sorted (here, not in `steps`, which
     *  a new step-size control replaces). */
    private double[] stops = new double[0];

    public DragvalDormandPrince853(double minStep, double maxStep, double[] absTol, double[] relTol) {
        super(minStep, maxStep, absTol, relTol);
        steps = new CappedSteps(minStep, maxStep, absTol, relTol);
    }

    @Override
    public void setStepSizeControl(double minStep, double maxStep, double absTol, double relTol) {
        super.setStepSizeControl(minStep, maxStep, absTol, relTol);
        steps = new CappedSteps(minStep, maxStep, new double[] {absTol}, new double[] {relTol}, true);
    }

    @Override
    public void setStepSizeControl(double minStep, double maxStep, double[] absTol, double[] relTol) {
        super.setStepSizeControl(minStep, maxStep, absTol, relTol);
        steps = new CappedSteps(minStep, maxStep, absTol, relTol);
    }

    @Override
    protected StepsizeHelper getStepSizeHelper() {
        return steps == null ? super.getStepSizeHelper() : steps;  // null only inside super()
    }

    @Override
    protected void sanityChecks(ODEState initialState, double t) {
        super.sanityChecks(initialState, t);
        steps.mainSetDimension(initialState.getPrimaryStateDimension());
        steps.start(this, initialState.getTime());
    }

    @Override
    public double initializeStep(boolean forward, int order, double[] scale, ODEStateAndDerivative state0) {
        final double h = super.initializeStep(forward, order, scale, state0);
        return forward && stops.length > 0 ? steps.toStop(h) : h;  // a stop in the first step
    }

    /** Stops at these offsets (s) from the initial date of every later integration (forward
     *  ones; a backward integration has none). An empty array removes them. */
    public void setStops(double[] offsets) {
        final double[] sorted = offsets.clone();
        Arrays.sort(sorted);
        stops = sorted;
    }

    /** Stops at these offsets, and a step end `after` (s, > 0) past each: the step from just
     *  before the jump ends there, so the next one starts past it from a first-same-as-last
     *  derivative taken with the force as it is after the jump, as a reset event there would
     *  give, without a detector evaluated at every step. */
    public void setStops(double[] offsets, double after) {
        if (!(after > 0)) {
            throw new IllegalArgumentException("a step end after a stop needs after > 0, not " + after);
        }
        final double[] both = Arrays.copyOf(offsets, 2 * offsets.length);
        for (int i = 0; i < offsets.length; i++) {
            // toStop ends a step STOP_MARGIN before a stop
            both[offsets.length + i] = offsets[i] + after + STOP_MARGIN;
        }
        setStops(both);
    }

    /** From the next step on, no step longer than `maxStep` (s) until {@link #releaseSteps}. */
    public void capSteps(double maxStep) {
        steps.cap(maxStep);
    }

    /** Ends the cap; the next step is at least as long as the one proposed when it began. */
    public void releaseSteps() {
        steps.release();
    }

    /** A step that crosses a stop ends this long (s) before it: more than the ODE time's rounding
     *  over a year (5e-9 s at 3e7 s) and than a date detector's default threshold (1e-9 s),
     *  so that the stop's event falls strictly inside the next step. */
    private static final double STOP_MARGIN = 1e-6;

    /** Hipparchus's StepsizeHelper with an optional cap on the steps it lets through, and the
     *  stops. */
    private static final class CappedSteps extends StepsizeHelper {
        private double cap;       // 0: none
        private double proposed;  // the first step proposed under the cap (its magnitude)
        private double restore;   // > 0: the next step is at least this long
        private boolean first;
        private DragvalDormandPrince853 integrator;
        private double t0;          // the initial time of the running integration
        private int next;           // the first stop not yet passed
        private double stoppedAt = Double.NaN;  // the stop the last step was shortened for
        private double unclipped;   // the step proposed before that

        void start(DragvalDormandPrince853 integ, double initialTime) {
            integrator = integ;
            t0 = initialTime;
            next = 0;
            stoppedAt = Double.NaN;
        }

        CappedSteps(double minStep, double maxStep, double[] absTol, double[] relTol) {
            super(minStep, maxStep, absTol, relTol);
        }

        CappedSteps(double minStep, double maxStep, double[] absTol, double[] relTol, boolean scalar) {
            super(minStep, maxStep, absTol[0], relTol[0]);
        }

        void mainSetDimension(int n) {
            setMainSetDimension(n);
        }

        void cap(double maxStep) {
            cap = maxStep;
            first = true;
            restore = 0;
        }

        void release() {
            if (cap > 0) {
                restore = proposed;
            }
            cap = 0;
        }

        @Override
        public double filterStep(double h, boolean forward, boolean acceptSmall) {
            if (restore > 0) {
                // After the penumbra, resume the step the smooth arc before it had earned
                // rather than growing back from the capped one (each growth is a step).
                if (Math.abs(h) < restore) {
                    h = forward ? restore : -restore;
                }
                restore = 0;
            }
            if (cap > 0) {
                if (first) {
                    proposed = Math.abs(h);
                    first = false;
                }
                if (Math.abs(h) > cap) {
                    h = forward ? cap : -cap;
                }
            }
            final boolean stopping = forward && integrator != null && integrator.stops.length > 0;
            // resumed before the minimum step applies: a step after a stop may follow a tiny one
            final double filtered = super.filterStep(stopping ? resumed(h) : h, forward, acceptSmall);
            return stopping ? toStop(filtered) : filtered;
        }

        /** `h`, or in the step after a stop the length the smooth arc had earned before it. */
        private double resumed(double h) {
            final double t = integrator.getStepStart().getTime() - t0;
            if (!Double.isNaN(stoppedAt) && t >= stoppedAt - 2 * STOP_MARGIN) {
                stoppedAt = Double.NaN;
                return Math.max(h, unclipped);
            }
            return h;
        }

        /** `h` (> 0) from the current step start, or shorter so as to end just before the next
         *  stop; resumed after one. */
        private double toStop(double h) {
            final double[] stops = integrator.stops;
            final double t = integrator.getStepStart().getTime() - t0;
            // stops behind the start, or at most two margins ahead (the one just stopped before,
            // whose event the next step holds), are passed
            while (next < stops.length && stops[next] <= t + 2 * STOP_MARGIN) {
                next++;
            }
            h = resumed(h);
            if (next == stops.length || t + h < stops[next] - STOP_MARGIN) {
                return h;
            }
            if (Double.isNaN(stoppedAt)) {
                unclipped = h;
            }
            stoppedAt = stops[next];
            return stops[next] - STOP_MARGIN - t;
        }
    }

    @Override
    public double[] getC() {
        return Arrays.copyOf(super.getC(), SOLUTION_STAGES - 1);
    }

    @Override
    public double[][] getA() {
        return Arrays.copyOf(super.getA(), SOLUTION_STAGES - 1);
    }

    @Override
    public double[] getB() {
        return Arrays.copyOf(super.getB(), SOLUTION_STAGES);
    }

    @Override
    protected DormandPrince853StateInterpolator createInterpolator(boolean forward, double[][] yDotK,
            ODEStateAndDerivative globalPreviousState, ODEStateAndDerivative globalCurrentState,
            EquationsMapper mapper) {
        final double[][] all = Arrays.copyOf(yDotK, C_FULL.length + 1);
        for (int k = SOLUTION_STAGES; k < all.length; k++) {
            all[k] = new double[yDotK[0].length];  // filled on the first interpolation
        }
        final DenseStages dense = new DenseStages(this, getEquations(), globalPreviousState, getStepSize(), yDotK);
        return new Lazy(forward, all, globalPreviousState, globalCurrentState, globalPreviousState,
                        globalCurrentState, mapper, dense);
    }

    void countEvaluations(int n) {
        incrementEvaluations(n);
    }

    /** The dense-output stages of one step, computed once for it and its restricted copies. */
    private static final class DenseStages {
        private final DragvalDormandPrince853 integrator;
        private final ExpandableODE equations;
        private final ODEStateAndDerivative start;
        private final double h;
        private final double[][] yDotK;
        private boolean done;

        DenseStages(DragvalDormandPrince853 integrator, ExpandableODE equations, ODEStateAndDerivative start,
                    double h, double[][] solutionStages) {
            this.integrator = integrator;
            this.equations = equations;
            this.start = start;  // its state is copied out only if the step is interpolated
            this.h = h;
            this.yDotK = Arrays.copyOf(solutionStages, C_FULL.length + 1);
        }

        /** Stages 13..15 into `target`, computed on the first call. */
        void fill(double[][] target) {
            if (!done) {
                final double t0 = start.getTime();
                final double[] y0 = start.getCompleteState();
                final double[] yTmp = y0.clone();
                for (int k = SOLUTION_STAGES; k < yDotK.length; k++) {
                    final double[] a = A_FULL[k - 1];
                    for (int j = 0; j < y0.length; j++) {
                        double sum = yDotK[0][j] * a[0];
                        for (int l = 1; l < k; l++) {
                            sum += yDotK[l][j] * a[l];
                        }
                        yTmp[j] = y0[j] + h * sum;
                    }
                    yDotK[k] = equations.computeDerivatives(t0 + h * C_FULL[k - 1], yTmp);
                }
                integrator.countEvaluations(yDotK.length - SOLUTION_STAGES);
                done = true;
            }
            for (int k = SOLUTION_STAGES; k < yDotK.length; k++) {
                System.arraycopy(yDotK[k], 0, target[k], 0, yDotK[k].length);
            }
        }
    }

    /** Hipparchus's interpolator, completing its stages before the first state it gives. */
    private static final class Lazy extends DormandPrince853StateInterpolator {
        private static final long serialVersionUID = 1L;
        private final transient DenseStages dense;
        private boolean filled;

        Lazy(boolean forward, double[][] yDotK, ODEStateAndDerivative globalPreviousState,
             ODEStateAndDerivative globalCurrentState, ODEStateAndDerivative softPreviousState,
             ODEStateAndDerivative softCurrentState, EquationsMapper mapper, DenseStages dense) {
            super(forward, yDotK, globalPreviousState, globalCurrentState, softPreviousState, softCurrentState,
                  mapper);
            this.dense = dense;
        }

        @Override
        protected DormandPrince853StateInterpolator create(boolean newForward, double[][] newYDotK,
                ODEStateAndDerivative newGlobalPreviousState, ODEStateAndDerivative newGlobalCurrentState,
                ODEStateAndDerivative newSoftPreviousState, ODEStateAndDerivative newSoftCurrentState,
                EquationsMapper newMapper) {
            return new Lazy(newForward, newYDotK, newGlobalPreviousState, newGlobalCurrentState,
                            newSoftPreviousState, newSoftCurrentState, newMapper, dense);
        }

        @Override
        protected ODEStateAndDerivative computeInterpolatedStateAndDerivatives(EquationsMapper mapper, double time,
                double theta, double thetaH, double oneMinusThetaH) {
            // At the step's own ends (an event's g at the step end, a reset at its start) every
            // weight of the dense stages is an exact zero in Hipparchus's formula (theta = 1 with
            // 1 - theta = 0: the f and dot3..dot6 factors; theta = 0: the same, and D[0..2] has
            // zeros there), so their values cannot change a bit: they are left unfilled (zeros).
            final boolean end = theta == 1.0 && oneMinusThetaH == 0.0;
            final boolean start = theta == 0.0 && thetaH == 0.0;
            if (!filled && !end && !start) {
                dense.fill(yDotK);
                filled = true;
            }
            return super.computeInterpolatedStateAndDerivatives(mapper, time, theta, thetaH, oneMinusThetaH);
        }
    }
}
