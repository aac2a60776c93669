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

    /** Whether the boundaries are checked at checkInterval's pace (default) or at the fixed
     *  interval of the settings (for comparison in benchmarks). */
    private boolean adaptiveChecks = true;

    public void setAdaptiveChecks(boolean adaptive) {
        this.adaptiveChecks = adaptive;
    }

    /** Latch the shadow's region and cap `integ`'s steps in the penumbra (one satellite's). */
    public void attach(DragvalDormandPrince853 integ) {
        this.integrator = integ;
    }

    @Override
    public void init(SpacecraftState initialState, AbsoluteDate target) {
        super.init(initialState, target);
        intervalDate = null;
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

    /** The shortest and the longest interval between checks of the boundary functions (s). */
    private static final double MIN_CHECK = 60.0;
    private static final double MAX_CHECK = 1200.0;
    /** Margin on the osculating perigee and apogee (m): over an interval the radius leaves the
     *  osculating ellipse of its start by J2's short-period terms, ~10 km in low orbit. */
    private static final double RADIAL_MARGIN = 50e3;
    /** Bounds on how fast the Sun direction turns (rad/s; the year's 2e-7) and the orbit's plane
     *  (J2's node precession: below 2.1e-6 for any orbit above 200 km). */
    private static final double SUN_RATE = 1e-6;
    private static final double PLANE_RATE = 3e-6;
    /** The most beta can move in MAX_CHECK, its sine and cosine. */
    private static final double SIN_DRIFT = Math.sin((PLANE_RATE + SUN_RATE) * MAX_CHECK);
    private static final double COS_DRIFT = Math.cos((PLANE_RATE + SUN_RATE) * MAX_CHECK);
    /** The factor on the angular rates. */
    private static final double SAFETY = 1.2;
    /** Below this eccentricity the orbit's phase bounds when it can reach a cone. */
    private static final double NEAR_CIRCULAR = 0.05;

    /**
     * How long a boundary detector may go between checks without stepping over a pair of its
     * sign changes (s), in place of the fixed interval of the settings (kept for orbits with
     * e >= 0.05 and perigees below the margin). With the latch a missed penumbra pair is a shadow
     * flown lit (a missed umbra pair only costs two step ends: inside the penumbra latch the ratio
     * is Orekit's, 0 in the umbra), and checks 300 s apart stepped over the short shadows near the
     * eclipse-free beta angle (tested); with steps of ~300-390 s they were also mid-step checks,
     * each an interpolation with the dense-output stages. A cone's surface lies where the
     * satellite's distance from the shadow axis equals the cone's radius there, between rhoMin
     * and rhoMax over the orbit's radii (osculating perigee and apogee with a margin). On a
     * near-circular orbit at beta to the Sun the satellite's angle psi from the anti-Sun direction
     * has cos(psi) = cos(beta) cos(u), u its phase from the orbit's point nearest that direction:
     * it comes within rhoMax of the axis only for |u| < uReach, and not at all beyond the cone's
     * eclipse-free beta (MAX_CHECK); u moves no faster than the angular rate at perigee (with a
     * safety factor, the Sun's and the plane's turning). The interval is the longer of the time
     * to come within reach and 0.9 of the shortest stay inside the cone once there (the arc inside
     * the narrowest radius on the largest orbit radius, at the largest beta the interval allows),
     * within [MIN_CHECK, MAX_CHECK]: MIN_CHECK where that arc may vanish (beta within the margins
     * of the cone's eclipse-free angle), so that only grazing passes shorter than 60 s can go
     * unseen. As many checks as before near beta 70 deg, a quarter of them at low beta
     * (tests/test_jvm_helpers.py); 2.6 % fewer evaluations over 71 days at the default tolerance,
     * the same errors, the CPU within this VM's resolution (bench_helper_ab.py --helper
     * shadow-checks: 1.00; reports/benchmarks.md, Round 11).
     */
    double checkInterval(SpacecraftState s, boolean umbra, boolean forward) {
        // both detectors ask at the same check points: one computation for the two
        if (!s.getDate().equals(intervalDate) || forward != intervalForward) {
            intervalDate = s.getDate();
            intervalForward = forward;
            intervals(s, forward);
        }
        return umbra ? umbraInterval : penumbraInterval;
    }

    private AbsoluteDate intervalDate;
    private boolean intervalForward;
    private double umbraInterval;
    private double penumbraInterval;

    /** checkInterval's bounds for both cones (s), into umbraInterval and penumbraInterval. */
    private void intervals(SpacecraftState s, boolean forward) {
        final double e = s.getOrbit().getE();
        final double a = s.getOrbit().getA();
        final double rLo = a * (1 - e) - RADIAL_MARGIN;
        final double rHi = a * (1 + e) + RADIAL_MARGIN;
        if (!(e < NEAR_CIRCULAR) || !(rLo > earthRadius)) {
            umbraInterval = penumbraInterval = fixedInterval(s, forward);
            return;
        }
        final Vector3D p = s.getPosition();
        final Vector3D h = Vector3D.crossProduct(p, s.getPVCoordinates().getVelocity());
        final double hNorm = h.getNorm();
        final double uDot = SAFETY * hNorm / (rLo * rLo) + SUN_RATE + PLANE_RATE;
        final Vector3D sun = getOccultedBody().getPosition(s.getDate(), s.getFrame());
        final double d = sun.getNorm();
        final double sinBeta = h.dotProduct(sun) / (hNorm * d);
        final double sinB = Math.min(1, Math.abs(sinBeta));
        final double cosB = Math.sqrt(1 - sinB * sinB);
        // cos(beta -+ drift), beta - drift at least 0 (the drift's sine and cosine are constants)
        final double cosBetaLo = sinB < SIN_DRIFT ? 1 : cosB * COS_DRIFT + sinB * SIN_DRIFT;
        final double cosBetaHi = Math.max(0, cosB * COS_DRIFT - sinB * SIN_DRIFT);
        // Orekit's cones: the penumbra's half-angle f1 widens it behind the Earth, the umbra's f2
        // narrows it
        final double sinF1 = (sunRadius + earthRadius) / d;
        final double sinF2 = (sunRadius - earthRadius) / d;
        final double cosF1 = Math.sqrt(1 - sinF1 * sinF1);
        final double cosF2 = Math.sqrt(1 - sinF2 * sinF2);
        Vector3D hHat = null;
        double u = Double.NaN;
        for (int cone = 0; cone < 2; cone++) {
            final boolean umbra = cone == 0;
            final double rhoMin = umbra ? (earthRadius - rHi * sinF2) / cosF2 : earthRadius / cosF1;
            final double rhoMax = umbra ? earthRadius / cosF2 : (earthRadius + rHi * sinF1) / cosF1;
            double bound;
            if (!(rLo > rhoMax)) {
                bound = fixedInterval(s, forward);
            } else {
                final double cReach = Math.sqrt(1 - (rhoMax / rLo) * (rhoMax / rLo));
                if (!(cReach < cosBetaLo)) {
                    bound = MAX_CHECK;  // beyond the cone's eclipse-free beta
                } else {
                    // the shortest stay inside the cone: cos^2 u > (1 - (rho / r)^2) / cos^2 beta
                    final double k = Math.sqrt(1 - (rhoMin / rHi) * (rhoMin / rHi)) / cosBetaHi;
                    final double stay = k < 1 ? 0.9 * 2 * Math.acos(k) / uDot : 0;
                    bound = stay;
                    if (stay < MAX_CHECK) {
                        // the time to come within reach: the phase u from the orbit's point
                        // nearest the anti-Sun direction, in the motion's sense
                        if (hHat == null) {
                            hHat = h.scalarMultiply(1 / hNorm);
                            final Vector3D near = new Vector3D(-1 / d, sun, sinBeta, hHat);
                            u = Math.atan2(Vector3D.crossProduct(near, p).dotProduct(hHat), near.dotProduct(p));
                        }
                        final double uReach = Math.acos(cReach / cosBetaLo);
                        final double approach = u < -uReach ? (-uReach - u) / uDot
                                              : u > uReach ? (2 * Math.PI - uReach - u) / uDot : 0;
                        bound = Math.max(stay, approach);
                    }
                }
            }
            bound = Math.min(MAX_CHECK, Math.max(MIN_CHECK, bound));
            if (umbra) {
                umbraInterval = bound;
            } else {
                penumbraInterval = bound;
            }
        }
    }

    private double fixedInterval(SpacecraftState s, boolean forward) {
        return getEventDetectionSettings().getMaxCheckInterval().currentInterval(s, forward);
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
        private final EventDetectionSettings settings;

        Boundary(EventDetector orekit, boolean umbra) {
            this.orekit = orekit;
            this.umbra = umbra;
            this.settings = orekit.getDetectionSettings().withMaxCheckInterval(
                (s, forward) -> adaptiveChecks ? checkInterval(s, umbra, forward) : fixedInterval(s, forward));
        }

        @Override public void init(SpacecraftState s, AbsoluteDate t) { orekit.init(s, t); }
        @Override public void reset(SpacecraftState s, AbsoluteDate t) { orekit.reset(s, t); }
        @Override public boolean dependsOnTimeOnly() { return orekit.dependsOnTimeOnly(); }
        @Override public double g(SpacecraftState s) { return nightCone(orekit, s); }
        @Override public EventDetectionSettings getDetectionSettings() { return settings; }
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
