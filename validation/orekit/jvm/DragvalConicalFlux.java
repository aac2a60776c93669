// Orekit's conical shadow of a spherical Earth (ConicallyShadowedLightFluxModel, the same
// lighting ratio and eclipse detectors), integrated so that the penumbra is resolved.
//
// Why. The penumbra lasts ~9 s at 400 km (the Sun's apparent diameter over the orbital rate)
// and the integrator's steps there are ~250 s, their error far below any tolerance because SRP
// is ~5e-8 m/s^2. Two things then go wrong, with the same sign every orbit, so that they add up
// over weeks (measured: DP853 1e-4 m ends 2.1 km off after 71 days where the same model without
// the shadow ends 48 m off; reports/benchmarks.md "The shadow's and the switches' numerics"):
//  1. The step that begins at an eclipse event (a step end) is as long as the one before it, so
//     none of its stages falls inside the ~9 s ramp of the lighting ratio: the ramp's impulse
//     is missed or doubled. While the satellite is in the penumbra the integrator's steps are
//     capped here at the ramp's shortest duration, 2 asin(R_sun / d_sun) r^2 / |r x v| (the
//     Sun's apparent diameter over the angular rate).
//  2. The step in which a boundary is crossed, before its event is located, evaluates stages
//     beyond it in the other region; the state at the event is then interpolated from a step
//     whose forces jumped inside it. Here the region (lit / penumbra / umbra) is latched: it
//     changes only when the integrator has located the boundary, so every step sees one smooth
//     force and the boundary is a step end.
// Both change how the same model is integrated, not the model: with the same detectors the
// latched ratio is Orekit's wherever the integrator is not inside a step that crosses an
// undetected boundary, and tight tolerances converge to the same trajectory (0.8 m after 71 days,
// tested over 4 days in tests/test_jvm_helpers.py). Active only once attached to a
// DragvalDormandPrince853; unattached it is Orekit's model exactly.

import java.util.ArrayList;
import java.util.List;

import org.hipparchus.geometry.euclidean.threed.Vector3D;
import org.hipparchus.ode.events.Action;
import org.orekit.forces.radiation.ConicallyShadowedLightFluxModel;
import org.orekit.propagation.SpacecraftState;
import org.orekit.propagation.events.EventDetectionSettings;
import org.orekit.propagation.events.EventDetector;
import org.orekit.propagation.events.handlers.EventHandler;
import org.orekit.time.AbsoluteDate;
import org.orekit.utils.ExtendedPositionProvider;

public class DragvalConicalFlux extends ConicallyShadowedLightFluxModel {

    /** The cap over the ramp's shortest duration: one step covers a ramp at low beta. */
    private static final double CAP_FACTOR = 1.1;

    private final double sunRadius;
    private final double earthRadius;
    private DragvalDormandPrince853 integrator;
    private boolean inUmbraCone;
    private boolean inPenumbraCone;

    public DragvalConicalFlux(double kRef, double sunRadius, ExtendedPositionProvider sun,
                              double earthRadius, EventDetectionSettings settings) {
        super(kRef, sunRadius, sun, earthRadius, settings);
        this.sunRadius = sunRadius;
        this.earthRadius = earthRadius;
    }

    /** Latch the shadow's region and cap `integ`'s steps in the penumbra (one satellite's). */
    public void attach(DragvalDormandPrince853 integ) {
        this.integrator = integ;
    }

    @Override
    public void init(SpacecraftState initialState, AbsoluteDate target) {
        super.init(initialState, target);
        if (integrator != null) {
            final List<EventDetector> d = super.getEclipseConditionsDetector();
            inUmbraCone = nightCone(d.get(0), initialState) > 0;
            inPenumbraCone = nightCone(d.get(1), initialState) > 0;
            if (inPenumbraCone && !inUmbraCone && nightSide(initialState)) {
                integrator.capSteps(cap(initialState));
            }
        }
    }

    @Override
    protected double getLightingRatio(Vector3D position, Vector3D sun) {
        final double dot = position.dotProduct(sun);
        if (dot >= 0 && surelyLit(position, sun)) {
            return 1.0;
        }
        // The cones' functions are also positive near the sub-solar point, where the
        // satellite is lit: the latch applies on the night side only, as Orekit's ratio does.
        if (integrator != null && dot < 0) {
            if (inUmbraCone) {
                return 0.0;
            }
            if (!inPenumbraCone) {
                return 1.0;
            }
        }
        return super.getLightingRatio(position, sun);
    }

    /**
     * Whether Orekit's ratio is certainly its fully-lit 1.0 at a day-side `position` (one whose
     * projection on the Sun's direction is not negative), decided without its asin and angle
     * (3.8 % of a NRLMSISE-00 replay's samples, JFR, nearly all on the day side). Orekit returns
     * 1.0 when the Sun-satellite-Earth angle exceeds the Earth's and the Sun's apparent radii.
     * On the day side that angle's cosine is at most |p| / |sun - p| <= |p| / (|sun| - |p|);
     * with that at most 0.01 (the angle >= 89.4 deg), the Earth's apparent radius at most
     * asin(0.99) = 81.9 deg and the Sun's at most asin(0.01) = 0.57 deg, the angle exceeds
     * their sum by 6.9 deg. Elsewhere (near the Earth's surface, far from it) Orekit decides.
     */
    private boolean surelyLit(Vector3D position, Vector3D sun) {
        final double r = position.getNorm();
        final double away = sun.getNorm() - r;
        return earthRadius <= 0.99 * r && r <= 0.01 * away && sunRadius <= 0.01 * away;
    }

    @Override
    public List<EventDetector> getEclipseConditionsDetector() {
        final List<EventDetector> orekit = super.getEclipseConditionsDetector();
        if (integrator == null) {
            return orekit;
        }
        final List<EventDetector> out = new ArrayList<>(2);
        out.add(new Boundary(orekit.get(0), true));
        out.add(new Boundary(orekit.get(1), false));
        return out;
    }

    /**
     * Orekit's cone function `g` where it can be a shadow's: on the night side (the satellite's
     * direction more than 90 deg from the Sun's) its value; on the day side at most minus the
     * cosine of that angle, which is 0 on the terminator plane, where Orekit's is already
     * negative (R / r - 1 within 4e-5). The same zeros on the night side, none on the day side:
     * Orekit's cones are double cones, positive again near the sub-solar point (the satellite
     * less than the Earth's radius from the Sun line: within 70 deg of the Sun at 400 km), and
     * each of those crossings is a located event and a step end in a smooth force (4 of the 8
     * events an orbit, measured; 11.5 % of a 2-day replay's force evaluations).
     */
    private double nightCone(EventDetector orekit, SpacecraftState s) {
        final double g = orekit.g(s);
        final Vector3D p = s.getPosition();
        final Vector3D sun = getOccultedBody().getPosition(s.getDate(), s.getFrame());
        final double towardsSun = p.dotProduct(sun) / (sun.getNorm() * p.getNorm());
        return towardsSun > 0 ? Math.min(g, -towardsSun) : g;
    }

    private boolean nightSide(SpacecraftState s) {
        return s.getPosition().dotProduct(getOccultedBody().getPosition(s.getDate(), s.getFrame())) < 0;
    }

    /** The shortest the penumbra's ramp can last here (circular motion across the cone). */
    private double cap(SpacecraftState s) {
        final Vector3D p = s.getPosition();
        final Vector3D v = s.getPVCoordinates().getVelocity();
        final Vector3D sun = getOccultedBody().getPosition(s.getDate(), s.getFrame());
        final double sunAngularRadius = Math.asin(sunRadius / sun.subtract(p).getNorm());
        return CAP_FACTOR * 2 * sunAngularRadius * p.getNormSq() / Vector3D.crossProduct(p, v).getNorm();
    }

    /** Orekit's umbra or penumbra detector, moving the latch and the cap at its events. */
    private final class Boundary implements EventDetector, EventHandler {
        private final EventDetector orekit;
        private final boolean umbra;

        Boundary(EventDetector orekit, boolean umbra) {
            this.orekit = orekit;
            this.umbra = umbra;
        }

        @Override public void init(SpacecraftState s, AbsoluteDate t) { orekit.init(s, t); }
        @Override public void reset(SpacecraftState s, AbsoluteDate t) { orekit.reset(s, t); }
        @Override public boolean dependsOnTimeOnly() { return orekit.dependsOnTimeOnly(); }
        @Override public double g(SpacecraftState s) { return nightCone(orekit, s); }
        @Override public EventDetectionSettings getDetectionSettings() { return orekit.getDetectionSettings(); }
        @Override public void finish(SpacecraftState s) { orekit.finish(s); }
        @Override public EventHandler getHandler() { return this; }

        @Override
        public Action eventOccurred(SpacecraftState s, EventDetector detector, boolean increasing) {
            if (umbra) {
                inUmbraCone = increasing;
            } else {
                inPenumbraCone = increasing;
            }
            if (inPenumbraCone && !inUmbraCone && nightSide(s)) {
                integrator.capSteps(cap(s));
            } else {
                integrator.releaseSteps();
            }
            return Action.RESET_DERIVATIVES;  // as Orekit's detectors
        }
    }
}
