// NRLMSISE-00 total mass density for drag (Orekit's gtd7d, all 23 switches at 1), evaluated
// about five times faster than Orekit's NRLMSISE00 and equal to it within 1e-13 relative
// (tests/test_jvm_helpers.py, over altitudes 125-1000 km, all latitudes, local times, seasons and
// solar activity).
//
// Why it is faster, by what the JFR profile showed Orekit's version spending its time on:
// * ~140 cosines per call, almost all of differences of an angle and a coefficient
//   (cos(DAY (doy - p31)), cos(SEC (sec - p71)), cos(DEG (lon - p63)), ...). The day-of-year ones
//   are tabulated once for every day (with Orekit's own FastMath.cos, so those are the same bits);
//   the others come from the sines and cosines of local time, UT and longitude, computed once per
//   call, through the angle-difference identities.
// * three exp/pow per species in the Bates profile (densu): all species at one altitude share
//   the temperature profile, so its logarithm is taken once and each species needs one exp.
// * Hipparchus FastMath exp/pow/log where java.lang.Math's are JIT intrinsics, 1.5-5x faster.
// * the 5-node temperature spline below 123 km (needed at the turbopause heights whatever the
//   satellite's altitude), solved once per call instead of once per species.
//
// Around the model: UT1 seconds of day from UT1 - TAI tabulated every 60 s (linear, 2e-11 s)
// instead of Orekit's EOP interpolation at every call, and one inertial-to-body transform per
// date shared with getVelocity, which DragForce calls next.
//
// The coefficients are read from Orekit's NRLMSISE00 class itself, so both models use one table.
// Below 123.435 km (the spline's top node, re-entry) and for field arguments the call goes to
// Orekit's NRLMSISE00 built on the same inputs.

import java.lang.reflect.Field;

import org.hipparchus.CalculusFieldElement;
import org.hipparchus.geometry.euclidean.threed.FieldVector3D;
import org.hipparchus.geometry.euclidean.threed.Rotation;
import org.hipparchus.geometry.euclidean.threed.Vector3D;
import org.hipparchus.util.FastMath;
import org.orekit.bodies.GeodeticPoint;
import org.orekit.bodies.BodyShape;
import org.orekit.errors.OrekitException;
import org.orekit.errors.OrekitMessages;
import org.orekit.frames.Frame;
import org.orekit.frames.KinematicTransform;
import org.orekit.frames.StaticTransform;
import org.orekit.models.earth.atmosphere.Atmosphere;
import org.orekit.models.earth.atmosphere.NRLMSISE00;
import org.orekit.models.earth.atmosphere.NRLMSISE00InputParameters;
import org.orekit.time.AbsoluteDate;
import org.orekit.time.DateComponents;
import org.orekit.time.FieldAbsoluteDate;
import org.orekit.time.TimeComponents;
import org.orekit.time.TimeScale;
import org.orekit.utils.ExtendedPositionProvider;
import org.orekit.utils.PVCoordinates;

public final class DragvalNRLMSISE00 implements Atmosphere {

    private static final long serialVersionUID = 1L;

    // The model's own rounded conversion constants (not Math.PI / 180): they are part of its fit.
    private static final double DEG = 1.74533e-2;
    private static final double DAY = 1.72142e-2;
    private static final double HOUR = 0.2618;
    private static final double SEC = 7.2722e-5;
    private static final double G_REF = 980.616;
    private static final double AMU = 1.66e-27;
    private static final double R_GAS = 831.4;
    private static final double FLUX_REF = 150.;
    private static final double MIN_TEMP = 50.;
    private static final double LN_MIN_TEMP = Math.log(MIN_TEMP);

    private static final double[] ZN1 = read("ZN1");
    private static final double ZA = ZN1[0];
    private static final double[] PT = read("PT");
    private static final double[] PS = read("PS");
    private static final double[] PTM = read("PTM");
    private static final double[][] PD = read2("PD");
    private static final double[][] PDL = read2("PDL");
    private static final double[][] PDM = read2("PDM");
    private static final double[][] PTL = read2("PTL");
    private static final double[][] PMA = read2("PMA");
    private static final double ZLB = PTM[5];
    private static final double XMM = PDM[2][4];

    // Upper-thermosphere expansions (globe7): exospheric temperature, 120 km gradient, then the
    // lower-boundary temperature and the species in the order gts7 evaluates them.
    private static final Terms T_TINF = new Terms(PT);
    private static final Terms T_GRAD = new Terms(PS);
    private static final Terms T_TLB = new Terms(PD[3]);
    private static final Terms T_N2 = new Terms(PD[2]);
    private static final Terms T_HE = new Terms(PD[0]);
    private static final Terms T_O = new Terms(PD[1]);
    private static final Terms T_O2 = new Terms(PD[4]);
    private static final Terms T_AR = new Terms(PD[5]);
    private static final Terms T_H = new Terms(PD[6]);
    private static final Terms T_N = new Terms(PD[7]);
    private static final Terms T_OANOM = new Terms(PD[8]);
    // Lower-thermosphere expansions (glob7s), used below 300 km.
    private static final Terms[] T_TN1 = {new Terms(PTL[0]), new Terms(PTL[1]), new Terms(PTL[2]), new Terms(PTL[3])};
    private static final Terms T_TGN1 = new Terms(PMA[8]);

    private final NRLMSISE00InputParameters weather;
    private final ExtendedPositionProvider sun;
    private final BodyShape earth;
    private final TimeScale ut;
    private final NRLMSISE00 exact;
    private final DragvalNodes<Double> ut1Nodes;
    private final transient ThreadLocal<UtDay> lastDay = new ThreadLocal<>();
    private final transient ThreadLocal<LastTransform> lastTransform = ThreadLocal.withInitial(LastTransform::new);

    public DragvalNRLMSISE00(NRLMSISE00InputParameters weather, ExtendedPositionProvider sun,
                             BodyShape earth, TimeScale ut) {
        this.weather = weather;
        this.sun = sun;
        this.earth = earth;
        this.ut = ut;
        this.exact = new NRLMSISE00(weather, sun, earth, ut);
        this.ut1Nodes = new DragvalNodes<>(60.0, d -> ut.offsetFromTAI(d).toDouble());
    }

    /** Orekit's model on the same inputs (the fallback, and the reference in tests). */
    public NRLMSISE00 getExact() {
        return exact;
    }

    @Override
    public Frame getFrame() {
        return earth.getBodyFrame();
    }

    @Override
    public double getDensity(AbsoluteDate date, Vector3D position, Frame frame) {
        if (!date.isBetweenOrEqualTo(weather.getMinDate(), weather.getMaxDate())) {
            throw new OrekitException(OrekitMessages.NO_SOLAR_ACTIVITY_AT_DATE,
                                      date, weather.getMinDate(), weather.getMaxDate());
        }
        final Frame body = earth.getBodyFrame();
        final LastTransform scratch = transforms(date, frame);
        final StaticTransform frameToBody = scratch.frameToBody;
        final Vector3D p = frameToBody.transformPosition(position);
        final GeodeticPoint gp = earth.transform(p, body, date);
        final double alt = gp.getAltitude() / 1000.;
        if (!(alt > ZA)) {
            return exact.getDensity(date, position, frame);
        }
        final UtDay day = utDay(date);
        final double sec = date.durationFrom(day.start) + (ut1MinusTai(date) - day.startOffset);
        // Apparent local solar time, as Orekit's default mode: the Sun's hour angle in the body frame.
        final Vector3D s = frameToBody.transformPosition(sun.getPosition(date, frame));
        final double hl = (FastMath.PI + FastMath.atan2(s.getX() * p.getY() - s.getY() * p.getX(),
                                                        s.getX() * p.getX() + s.getY() * p.getY())) * 12. / FastMath.PI;
        final double[] in = scratch.daily;
        DragvalWeather.daily(weather, date, in);
        return scratch.point.set(day.doy, sec, FastMath.toDegrees(gp.getLatitude()), FastMath.toDegrees(gp.getLongitude()),
                                 hl, in[0], in[1], in[2]).density(alt);
    }

    /** The co-rotating air's velocity, as Atmosphere's default, from the transform getDensity
     *  just used for the same date and frame (DragForce asks for both in turn). */
    @Override
    public Vector3D getVelocity(AbsoluteDate date, Vector3D position, Frame frame) {
        final LastTransform t = transforms(date, frame);
        final Vector3D inBody = t.frameToBody.transformPosition(position);
        if (t.rotationToBody == null) {
            return t.bodyToFrame.transformOnlyPV(new PVCoordinates(inBody, Vector3D.ZERO)).getVelocity();
        }
        // frameToBody.getInverse().transformOnlyPV(new PVCoordinates(inBody, ZERO)).getVelocity(),
        // Orekit's arithmetic without building the inverse (~4 % of a replay's allocated bytes):
        // the inverse's rotation is the revert, whose applyTo is applyInverseTo bit for bit; its
        // rate is -revert.applyTo(rate); its translation and velocity are zero (those of a
        // provider's transform with zero translation), so the velocity is 0 - rate x position.
        final Rotation r = t.rotationToBody.getRotation();
        final Vector3D rate = r.applyInverseTo(t.rotationToBody.getRotationRate()).negate();
        return Vector3D.ZERO.subtract(Vector3D.crossProduct(rate, r.applyInverseTo(inBody)));
    }

    /** getVelocity as Orekit computes it from the tabulated Earth frame's transform (the
     *  reference in tests/test_jvm_helpers.py). */
    public Vector3D velocityByOrekit(AbsoluteDate date, Vector3D position, Frame frame) {
        final KinematicTransform toBody = earth.getBodyFrame().getTransformProvider().getKinematicTransform(date);
        final Vector3D inBody = toBody.transformPosition(position);
        return toBody.getInverse().transformOnlyPV(new PVCoordinates(inBody, Vector3D.ZERO)).getVelocity();
    }

    /** Body-to-`frame` at `date` and its static inverse, computed once per date and thread;
     *  for a rotation-only provider's transform only frame-to-body (getVelocity inverts it in
     *  place). */
    private LastTransform transforms(AbsoluteDate date, Frame frame) {
        final LastTransform last = lastTransform.get();
        if (last.date != date || last.frame != frame) {
            final Frame body = earth.getBodyFrame();
            if (body.getParent() == frame) {
                // the tabulated Earth frame under the propagation frame: its provider's transform,
                // computed once per date, as it is (the tree would invert it twice)
                final KinematicTransform toBody = body.getTransformProvider().getKinematicTransform(date);
                final boolean rotationOnly = toBody.getTranslation().getNormSq() == 0
                                             && toBody.getVelocity().getNormSq() == 0;
                last.frameToBody = toBody;
                last.rotationToBody = rotationOnly ? toBody : null;
                last.bodyToFrame = rotationOnly ? null : toBody.getInverse();
            } else {
                last.rotationToBody = null;
                last.bodyToFrame = body.getKinematicTransformTo(frame, date);
                last.frameToBody = last.bodyToFrame.getStaticInverse();
            }
            last.date = date;
            last.frame = frame;
        }
        return last;
    }

    /** UT1 - TAI (s), linear between exact values 60 s apart (within 2.3e-11 s over 1200 random dates; with
     *  600 s nodes 5e-9 s, which the UT terms turn into 7e-13 of density). */
    private double ut1MinusTai(AbsoluteDate date) {
        final DragvalNodes.Bracket<Double> b = ut1Nodes.around(date);
        return b.start + (b.end - b.start) * b.fraction;
    }

    /** The UT1 day holding `date` (Orekit's own components, once per day and thread). */
    private UtDay utDay(AbsoluteDate date) {
        UtDay day = lastDay.get();
        if (day == null || date.compareTo(day.start) < 0 || date.compareTo(day.end) >= 0) {
            final DateComponents d = date.getComponents(ut).getDate();
            final AbsoluteDate start = new AbsoluteDate(d, TimeComponents.H00, ut);
            day = new UtDay(d.getDayOfYear(), start, new AbsoluteDate(new DateComponents(d, 1), TimeComponents.H00, ut),
                            ut1MinusTai(start));
            lastDay.set(day);
        }
        return day;
    }

    private static final class UtDay {
        final int doy;
        final AbsoluteDate start;
        final AbsoluteDate end;
        final double startOffset;

        UtDay(int doy, AbsoluteDate start, AbsoluteDate end, double startOffset) {
            this.doy = doy;
            this.start = start;
            this.end = end;
            this.startOffset = startOffset;
        }
    }

    private static final class LastTransform {
        AbsoluteDate date;
        Frame frame;
        KinematicTransform bodyToFrame;  // null when rotationToBody is set
        StaticTransform frameToBody;
        KinematicTransform rotationToBody;  // frameToBody when it is a rotation only, else null
        // The thread's evaluation point and daily weather, set anew by every getDensity: a Point
        // a call was ~13 % of a replay's allocated bytes (JFR), which the young generation and
        // the two cores' shared cache pay for.
        final Point point = new Point();
        final double[] daily = new double[3];
    }

    @Override
    public <T extends CalculusFieldElement<T>> T getDensity(FieldAbsoluteDate<T> date, FieldVector3D<T> position,
                                                            Frame frame) {
        return exact.getDensity(date, position, frame);
    }

    // ----------------------------------------------------------------------------------------

    /** A fitted phase b, for cos(x - b) from the point's cos x and sin x without a cosine. */
    private static final class Phase {
        final double cos;
        final double sin;

        Phase(double angle) {
            cos = Math.cos(angle);
            sin = Math.sin(angle);
        }

        double cosOfDifference(double cosX, double sinX) {
            return cosX * cos + sinX * sin;
        }
    }

    /** One coefficient set with what does not depend on the point: day-of-year cosines for
     *  every day, and the sines and cosines of its phase coefficients. */
    private static final class Terms {
        final double[] p;
        final double[] day = new double[8 * 367];
        final Phase hour124, sec71, sec79, sec75, lon63, lon118;
        final double apdfP44, apdfP45;

        Terms(double[] coefficients) {
            // The lower-atmosphere sets have 100 coefficients; the phases read below are then zeros.
            final double[] p = java.util.Arrays.copyOf(coefficients, Math.max(coefficients.length, 150));
            this.p = p;
            for (int doy = 0; doy <= 366; doy++) {
                // Orekit's expressions and FastMath: these factors are the same bits as its model's.
                day[8 * doy] = FastMath.cos(DAY * (doy - p[31]));
                day[8 * doy + 1] = FastMath.cos(2.0 * DAY * (doy - p[17]));
                day[8 * doy + 2] = FastMath.cos(DAY * (doy - p[13]));
                day[8 * doy + 3] = FastMath.cos(2.0 * DAY * (doy - p[38]));
                day[8 * doy + 4] = FastMath.cos(DAY * (doy - p[81]));
                day[8 * doy + 5] = FastMath.cos(2.0 * DAY * (doy - p[86]));
                day[8 * doy + 6] = FastMath.cos(DAY * (doy - p[84]));
                day[8 * doy + 7] = FastMath.cos(2.0 * DAY * (doy - p[88]));
            }
            hour124 = new Phase(HOUR * p[124]);
            sec71 = new Phase(SEC * p[71]);
            sec79 = new Phase(SEC * p[79]);
            sec75 = new Phase(SEC * p[75]);
            lon63 = new Phase(DEG * p[63]);
            lon118 = new Phase(DEG * p[118]);
            apdfP44 = p[43] < 0. ? 1.0E-5 : p[43];
            apdfP45 = p[44];
        }
    }

    /** Everything about one evaluation point. */
    private static final class Point {
        int d8;
        double f107a, dfa, df;
        double apd;
        double glat, rlat;
        // Associated Legendre functions of sin(latitude), P[m][n] as Pmn.
        double p01, p02, p03, p04, p05, p06;
        double p11, p12, p13, p14, p15, p16;
        double p22, p23, p24, p25, p27;
        double p33, p34, p36;
        double ctloc, stloc, c2tloc, s2tloc, c3tloc, s3tloc;
        double cLon, sLon, cSec, sSec, cUt2Lon, sUt2Lon;
        double apdf;
        double mixedAtTurbopause;

        // Profile shared by all species: exospheric and lower-boundary temperatures, slope.
        double tinf, tlb, s, glbZlb;
        // Bates temperature at the satellite: geopotential height above ZLB, T, ln(tlb / T).
        double zgAlt, ttAlt, lnAlt;
        // Lower-thermosphere node temperatures and spline (set up on first use).
        final double[] tn1 = new double[5];
        double tgn1Top, tgn1Bottom;
        final double[] xs = new double[ZN1.length], ys = new double[ZN1.length], y2 = new double[ZN1.length];
        final double[] u = new double[ZN1.length];
        boolean splined;
        double zgdif, zgA, glbZa;

        /** `ap`: the daily Ap, the only one with Orekit's switches (all on: daily Ap mode). */
        Point set(int doy, double sec, double lat, double lon, double hl, double f107a, double f107, double ap) {
            this.splined = false;
            this.d8 = 8 * doy;
            this.f107a = f107a;
            this.df = f107 - f107a;
            this.dfa = f107a - FLUX_REF;
            this.apd = ap - 4.0;
            final double c2 = Math.cos(2 * DEG * lat);
            glat = G_REF * (1. - .0026373 * c2);
            rlat = 2. * glat / (3.085462e-6 + 2.27e-9 * c2) * 1.e-5;
            final double latr = DEG * lat;
            final double c = Math.sin(latr);
            final double sn = Math.cos(latr);
            p01 = c;
            p02 = (3.0 * c * p01 - 1.0) / 2.0;
            p03 = (5.0 * c * p02 - 2.0 * p01) / 3.0;
            p04 = (7.0 * c * p03 - 3.0 * p02) / 4.0;
            p05 = (9.0 * c * p04 - 4.0 * p03) / 5.0;
            p06 = (11.0 * c * p05 - 5.0 * p04) / 6.0;
            p11 = sn;
            p12 = 3.0 * c * p11;
            p13 = (5.0 * c * p12 - 3.0 * p11) / 2.0;
            p14 = (7.0 * c * p13 - 4.0 * p12) / 3.0;
            p15 = (9.0 * c * p14 - 5.0 * p13) / 4.0;
            p16 = (11.0 * c * p15 - 6.0 * p14) / 5.0;
            p22 = 3.0 * sn * p11;
            p23 = 5.0 * c * p22;
            p24 = (7.0 * c * p23 - 5.0 * p22) / 2.0;
            p25 = (9.0 * c * p24 - 6.0 * p23) / 3.0;
            final double p26 = (11.0 * c * p25 - 7.0 * p24) / 4.0;
            p27 = (13.0 * c * p26 - 8.0 * p25) / 5.0;
            p33 = 5.0 * sn * p22;
            p34 = 7.0 * c * p33;
            final double p35 = (9.0 * c * p34 - 7.0 * p33) / 2.0;
            p36 = (11.0 * c * p35 - 8.0 * p34) / 3.0;
            final double tloc = HOUR * hl;
            stloc = Math.sin(tloc);
            ctloc = Math.cos(tloc);
            s2tloc = stloc * ctloc + ctloc * stloc;
            c2tloc = ctloc * ctloc - stloc * stloc;
            s3tloc = stloc * c2tloc + ctloc * s2tloc;
            c3tloc = ctloc * c2tloc - stloc * s2tloc;
            final double lonr = DEG * lon;
            sLon = Math.sin(lonr);
            cLon = Math.cos(lonr);
            final double s2Lon = 2.0 * sLon * cLon;
            final double c2Lon = cLon * cLon - sLon * sLon;
            final double ut = SEC * sec;
            sSec = Math.sin(ut);
            cSec = Math.cos(ut);
            cUt2Lon = cSec * c2Lon - sSec * s2Lon;
            sUt2Lon = sSec * c2Lon + cSec * s2Lon;
            return this;
        }

        /** G(L), the upper-thermosphere spherical-harmonic expansion (globe7). */
        double globe7(Terms c) {
            final double[] p = c.p;
            final double cd32 = c.day[d8], cd18 = c.day[d8 + 1], cd14 = c.day[d8 + 2], cd39 = c.day[d8 + 3];
            final double t0 = p[19] * df * (1.0 + p[59] * dfa) + p[20] * df * df + p[21] * dfa + p[29] * dfa * dfa;
            final double f1 = 1.0 + (p[47] * dfa + p[19] * df + p[20] * df * df);
            final double f2 = 1.0 + (p[49] * dfa + p[19] * df + p[20] * df * df);
            final double t1 = (p[1] * p02 + p[2] * p04 + p[22] * p06) + (p[14] * p02) * dfa + p[26] * p01;
            final double t2 = p[18] * cd32;
            final double t3 = (p[15] + p[16] * p02) * cd18;
            final double t4 = f1 * (p[9] * p01 + p[10] * p03) * cd14;
            final double t5 = p[37] * p01 * cd39;
            final double t6 = f2 * ((p[3] * p11 + p[4] * p13 + p[27] * p15 + (p[11] * p12) * cd14) * ctloc +
                                    (p[6] * p11 + p[7] * p13 + p[28] * p15 + (p[12] * p12) * cd14) * stloc);
            final double t7 = f2 * ((p[5] * p22 + p[41] * p24 + (p[23] * p23 + p[35] * p25) * cd14) * c2tloc +
                                    (p[8] * p22 + p[42] * p24 + (p[33] * p23 + p[36] * p25) * cd14) * s2tloc);
            final double t13 = f2 * ((p[39] * p33 + (p[93] * p34 + p[46] * p36) * cd14) * s3tloc +
                                     (p[40] * p33 + (p[94] * p34 + p[48] * p36) * cd14) * c3tloc);
            // Daily Ap (switch 9 at 1); glob7s reuses the last value, as Orekit's model does.
            apdf = apd + (c.apdfP45 - 1.0) * (apd + (Math.exp(-c.apdfP44 * apd) - 1.0) / c.apdfP44);
            final double cHour = c.hour124.cosOfDifference(ctloc, stloc);
            final double t8 = apdf * (p[32] + p[45] * p02 + p[34] * p04 +
                                      (p[100] * p01 + p[101] * p03 + p[102] * p05) * cd14 +
                                      (p[121] * p11 + p[122] * p13 + p[123] * p15) * cHour);
            final double t10 = (1.0 + p[80] * dfa) *
                    ((p[64] * p12 + p[65] * p14 + p[66] * p16 + p[103] * p11 + p[104] * p13 + p[105] * p15 +
                      (p[109] * p11 + p[110] * p13 + p[111] * p15) * cd14) * cLon +
                     (p[90] * p12 + p[91] * p14 + p[92] * p16 + p[106] * p11 + p[107] * p13 + p[108] * p15 +
                      (p[112] * p11 + p[113] * p13 + p[114] * p15) * cd14) * sLon);
            final double cSec71 = c.sec71.cosOfDifference(cSec, sSec);
            final double cUt79 = c.sec79.cosOfDifference(cUt2Lon, sUt2Lon);
            final double t11 = (1.0 + p[95] * p01) * (1.0 + p[81] * dfa) * (1.0 + p[119] * p01 * cd14) *
                               (p[68] * p01 + p[69] * p03 + p[70] * p05) * cSec71 +
                               (1.0 + p[137] * dfa) * (p[76] * p23 + p[77] * p25 + p[78] * p27) * cUt79;
            final double cLon63 = c.lon63.cosOfDifference(cLon, sLon);
            final double cLon118 = c.lon118.cosOfDifference(cLon, sLon);
            final double cSec75 = c.sec75.cosOfDifference(cSec, sSec);
            final double t12 = apdf * (1.0 + p[120] * p01) * ((p[60] * p12 + p[61] * p14 + p[62] * p16) * cLon63) +
                               apdf * cd14 * (p[115] * p11 + p[116] * p13 + p[117] * p15) * cLon118 +
                               apdf * (p[83] * p01 + p[84] * p03 + p[85] * p05) * cSec75;
            return p[30] + t0 + t1 + t2 + t3 + t4 + t5 + t6 + t7 + t8 + t10 + t11 + t12 + t13;
        }

        /** G(L) with the lower-atmosphere coefficients (glob7s). */
        double glob7s(Terms c) {
            final double[] p = c.p;
            final double cd32 = c.day[d8], cd18 = c.day[d8 + 1], cd14 = c.day[d8 + 2], cd39 = c.day[d8 + 3];
            final double t0 = p[21] * dfa;
            final double t1 = p[1] * p02 + p[2] * p04 + p[22] * p06 + p[26] * p01 + p[14] * p03 + p[59] * p05;
            final double t2 = (p[18] + p[47] * p02 + p[29] * p04) * cd32;
            final double t3 = (p[15] + p[16] * p02 + p[30] * p04) * cd18;
            final double t4 = (p[9] * p01 + p[10] * p03 + p[20] * p05) * cd14;
            final double t5 = (p[37] * p01) * cd39;
            final double t6 = (p[3] * p11 + p[4] * p13 + p[11] * p12 * cd14) * ctloc +
                              (p[6] * p11 + p[7] * p13 + p[12] * p12 * cd14) * stloc;
            final double t7 = (p[5] * p22 + p[41] * p24 + (p[23] * p23 + p[35] * p25) * cd14) * c2tloc +
                              (p[8] * p22 + p[42] * p24 + (p[33] * p23 + p[36] * p25) * cd14) * s2tloc;
            final double t13 = p[39] * p33 * s3tloc + p[40] * p33 * c3tloc;
            final double t8 = apdf * (p[32] + p[45] * p02);
            final double t10 = (1.0 + p01 * (p[80] * c.day[d8 + 4] + p[85] * c.day[d8 + 5]) +
                                p[83] * c.day[d8 + 6] + p[87] * c.day[d8 + 7]) *
                    ((p[64] * p12 + p[65] * p14 + p[66] * p16 + p[74] * p11 + p[75] * p13 + p[76] * p15) * cLon +
                     (p[90] * p12 + p[91] * p14 + p[92] * p16 + p[77] * p11 + p[78] * p13 + p[79] * p15) * sLon);
            return t0 + t1 + t2 + t3 + t4 + t5 + t6 + t7 + t8 + t10 + t13;
        }

        double zeta(double zz, double zl) {
            return (zz - zl) * (rlat + zl) / (rlat + zz);
        }

        double galt(double z) {
            final double r = 1.0 + z / rlat;
            return glat / (r * r);
        }

        /** Total mass density (kg/m³) at altKm > ZA: gts7 then gtd7d's anomalous oxygen. */
        double density(double alt) {
            tinf = PTM[0] * PT[0] * (1.0 + globe7(T_TINF));
            final double g0 = PTM[3] * PS[0] * (1.0 + globe7(T_GRAD));
            tlb = PTM[1] * PD[3][0] * (1.0 + globe7(T_TLB));
            s = g0 / (tinf - tlb);
            glbZlb = galt(ZLB);
            tn1[1] = PTM[6] * PTL[0][0];
            tn1[2] = PTM[2] * PTL[1][0];
            tn1[3] = PTM[7] * PTL[2][0];
            tn1[4] = PTM[4] * PTL[3][0];
            tgn1Bottom = PTM[8] * PMA[8][0];
            if (alt < 300.0) {
                final double r = PTM[4] * PTL[3][0];
                for (int k = 0; k < 4; k++) {
                    tn1[k + 1] /= 1.0 - glob7s(T_TN1[k]);
                }
                tgn1Bottom *= 1.0 + glob7s(T_TGN1);
                tgn1Bottom *= tn1[4] * tn1[4] / (r * r);
            }
            zgAlt = zeta(alt, ZLB);
            ttAlt = bates(zgAlt);
            lnAlt = Math.log(tlb / ttAlt);

            // N2, whose mixed profile sets the others' mixing-ratio corrections.
            final double db28 = PDM[2][0] * Math.exp(globe7(T_N2)) * PD[2][0];
            double dN2 = atAlt(db28, 28., 0.0);
            final double zhf = PDL[1][24] * (1.0 + PDL[0][24] * p01 * T_TINF.day[d8 + 2]);
            final double zh28 = PDM[2][2] * zhf;
            final double zhm = PDM[2][3] * PDL[1][5];
            final double b28 = at(zh28, db28, 28. - XMM, 0.0 - 1.0);
            if (alt <= 160.0) {
                dN2 = dnet(dN2, atAlt(b28, XMM, 0.0), zhm, 28.);
            }

            final double db04 = PDM[0][0] * Math.exp(globe7(T_HE)) * PD[0][0];
            double dHe = atAlt(db04, 4., -0.38);
            if (alt < 200.0) {
                dHe = turbopause(dHe, db04, PDM[0][2], 4., -0.38, zhm);
                dHe *= ccor(alt, Math.log(b28 * PDM[0][1] / mixedAtTurbopause), PDM[0][5] * PDL[1][1], PDM[0][4] * PDL[1][0]);
            }

            final double db16 = PDM[1][0] * Math.exp(globe7(T_O)) * PD[1][0];
            double dO = atAlt(db16, 16., 0.0);
            if (alt < 300.0) {
                dO = turbopause(dO, db16, PDM[1][2], 16., 0.0, zhm);
                final double rl = PDM[1][1] * PDL[1][16] * (1.0 + PDL[0][23] * (f107a - FLUX_REF));
                dO *= ccor2(alt, rl, PDM[1][5] * PDL[1][3], PDM[1][4] * PDL[1][2], PDM[1][5] * PDL[1][4]);
                dO *= ccor(alt, PDM[1][3] * PDL[1][14], PDM[1][7] * PDL[1][13], PDM[1][6] * PDL[1][12]);
            }

            final double db32 = PDM[3][0] * Math.exp(globe7(T_O2)) * PD[4][0];
            double dO2 = atAlt(db32, 32., 0.0);
            if (alt <= 250.0) {
                dO2 = turbopause(dO2, db32, PDM[3][2], 32., 0.0, zhm);
                dO2 *= ccor(alt, Math.log(b28 * PDM[3][1] / mixedAtTurbopause), PDM[3][5] * PDL[1][7], PDM[3][4] * PDL[1][6]);
            }
            final double rc32 = PDM[3][3] * PDL[1][23] * (1. + PDL[0][23] * (f107a - FLUX_REF));
            dO2 *= ccor2(alt, rc32, PDM[3][7] * PDL[1][22], PDM[3][6] * PDL[1][21], PDM[3][7] * PDL[0][22]);

            final double db40 = PDM[4][0] * Math.exp(globe7(T_AR)) * PD[5][0];
            double dAr = atAlt(db40, 40., 0.17);
            if (alt <= 240.0) {
                dAr = turbopause(dAr, db40, PDM[4][2], 40., 0.17, zhm);
                dAr *= ccor(alt, Math.log(b28 * PDM[4][1] / mixedAtTurbopause), PDM[4][5] * PDL[1][9], PDM[4][4] * PDL[1][8]);
            }

            final double db01 = PDM[5][0] * Math.exp(globe7(T_H)) * PD[6][0];
            double dH = atAlt(db01, 1., -0.38);
            if (alt <= 320.0) {
                dH = turbopause(dH, db01, PDM[5][2], 1., -0.38, zhm);
                final double rl = Math.log(b28 * PDM[5][1] * Math.sqrt(PDL[1][17] * PDL[1][17]) / mixedAtTurbopause);
                dH *= ccor(alt, rl, PDM[5][5] * PDL[1][11], PDM[5][4] * PDL[1][10]);
                dH *= ccor(alt, PDM[5][3] * PDL[1][20], PDM[5][7] * PDL[1][19], PDM[5][6] * PDL[1][18]);
            }

            final double db14 = PDM[6][0] * Math.exp(globe7(T_N)) * PD[7][0];
            double dN = atAlt(db14, 14., 0.0);
            if (alt <= 450.0) {
                dN = turbopause(dN, db14, PDM[6][2], 14., 0.0, zhm);
                dN *= ccor(alt, Math.log(b28 * PDM[6][1] * PDL[0][2] / mixedAtTurbopause), PDM[6][5] * PDL[0][1], PDM[6][4] * PDL[0][0]);
                dN *= ccor(alt, PDM[6][3] * PDL[0][5], PDM[6][7] * PDL[0][4], PDM[6][6] * PDL[0][3]);
            }

            // Anomalous oxygen: isothermal at tho, so its Bates factor is exp(-s gamma zeta) alone.
            final double db16h = PDM[7][0] * Math.exp(globe7(T_OANOM)) * PD[8][0];
            final double tho = PDM[7][9] * PDL[0][6];
            final double gammaO = 16. * glbZlb / (R_GAS * s * tho);
            double dAO = db16h * Math.min(MIN_TEMP, Math.exp(-s * gammaO * zgAlt));
            final double zsht = PDM[7][5];
            final double zmho = PDM[7][4];
            final double zsho = R_GAS * tho / (galt(zmho) * 16.);
            dAO *= Math.exp(-zsht / zsho * (Math.exp((zmho - alt) / zsht) - 1.));

            final double tmd = AMU * (4. * (dHe * 1.0e6) + 16. * (dO * 1.0e6) + 28. * (dN2 * 1.0e6) +
                                      32. * (dO2 * 1.0e6) + 40. * (dAr * 1.0e6) + 1. * (dH * 1.0e6) +
                                      14. * (dN * 1.0e6));
            return tmd + AMU * 16. * (dAO * 1.0e6);
        }

        /** A species below its mixing limit: the mixed density at turbopause height zh (kept in
         *  mixedAtTurbopause for the mixing-ratio corrections), and the diffusive density dd at
         *  the satellite joined to the mixed profile through it (dnet). */
        double turbopause(double dd, double db, double zh, double xm, double alpha, double zhm) {
            mixedAtTurbopause = at(zh, db, xm - XMM, alpha - 1.0);
            return dnet(dd, atAlt(mixedAtTurbopause, XMM, 0.), zhm, xm);
        }

        /** Diffusive density at the satellite (densu above ZA) from dlb at ZLB. */
        double atAlt(double dlb, double xm, double alpha) {
            final double gamma = xm * glbZlb / (R_GAS * s * tinf);
            final double x = -s * gamma * zgAlt;
            if (ttAlt <= 0 || x > LN_MIN_TEMP) {
                return literalBates(dlb, ttAlt, gamma, zgAlt, alpha);
            }
            return finite(dlb * Math.exp(x + (1.0 + alpha + gamma) * lnAlt));
        }

        /** densu at any height z (the turbopause heights are below ZA: Bates to ZA, then the spline). */
        double at(double z, double dlb, double xm, double alpha) {
            final double gamma = xm * glbZlb / (R_GAS * s * tinf);
            if (z >= ZA) {
                final double zg = zeta(z, ZLB);
                return literalBates(dlb, bates(zg), gamma, zg, alpha);
            }
            if (!splined) {
                spline();
            }
            final double ta = tn1[0];
            double d = literalBates(dlb, ta, gamma, zgA, alpha);
            final double x = zeta(Math.max(z, ZN1[4]), ZA) / zgdif;
            final double tz = 1.0 / splint(x);
            final double gamma2 = xm * glbZa * zgdif / R_GAS;
            final double expl = tz <= 0 ? MIN_TEMP : Math.min(MIN_TEMP, gamma2 * splini(x));
            d *= Math.exp((1.0 + alpha) * Math.log(ta / tz) - expl);
            return d;
        }

        /** Bates temperature (K) at geopotential height zg above ZLB. */
        double bates(double zg) {
            return tinf - (tinf - tlb) * Math.exp(-s * zg);
        }

        double literalBates(double dlb, double tt, double gamma, double zg, double alpha) {
            final double expl = tt <= 0 ? MIN_TEMP : Math.min(MIN_TEMP, Math.exp(-s * gamma * zg));
            double d = dlb * expl * Math.pow(tlb / tt, 1.0 + alpha + gamma);
            if (!Double.isFinite(d) && expl < MIN_TEMP) {
                d = dlb * Math.exp(Math.log(tlb / tt) * (1.0 + alpha + gamma) - s * gamma * zg);
            }
            return finite(d);
        }

        static double finite(double d) {
            if (!Double.isFinite(d)) {
                throw new OrekitException(OrekitMessages.INFINITE_NRLMSISE00_DENSITY);
            }
            return d;
        }

        /** The lower-thermosphere temperature profile: 1/T as a cubic spline in geopotential height
         *  through the ZN1 nodes, with the Bates profile's temperature and gradient at the top. */
        void spline() {
            zgA = zeta(ZA, ZLB);
            final double ta = bates(zgA);
            final double q0 = (rlat + ZLB) / (rlat + ZA);
            tn1[0] = ta;
            tgn1Top = (tinf - ta) * s * q0 * q0;
            final int n = ZN1.length;
            zgdif = zeta(ZN1[n - 1], ZA);
            glbZa = galt(ZA);
            for (int k = 0; k < n; k++) {
                xs[k] = zeta(ZN1[k], ZA) / zgdif;
                ys[k] = 1.0 / tn1[k];
            }
            final double q = (rlat + ZN1[n - 1]) / (rlat + ZA);
            final double yp1 = -tgn1Top / (tn1[0] * tn1[0]) * zgdif;
            final double ypn = -tgn1Bottom / (tn1[n - 1] * tn1[n - 1]) * zgdif * q * q;
            // Cubic spline with clamped ends: tridiagonal sweep for the second derivatives.
            y2[0] = -0.5;
            u[0] = (3.0 / (xs[1] - xs[0])) * ((ys[1] - ys[0]) / (xs[1] - xs[0]) - yp1);
            for (int i = 1; i < n - 1; i++) {
                final double sig = (xs[i] - xs[i - 1]) / (xs[i + 1] - xs[i - 1]);
                final double pp = sig * y2[i - 1] + 2.0;
                y2[i] = (sig - 1.0) / pp;
                u[i] = (6.0 * ((ys[i + 1] - ys[i]) / (xs[i + 1] - xs[i]) - (ys[i] - ys[i - 1]) / (xs[i] - xs[i - 1])) /
                        (xs[i + 1] - xs[i - 1]) - sig * u[i - 1]) / pp;
            }
            final double qn = 0.5;
            final double un = (3.0 / (xs[n - 1] - xs[n - 2])) * (ypn - (ys[n - 1] - ys[n - 2]) / (xs[n - 1] - xs[n - 2]));
            y2[n - 1] = (un - qn * u[n - 2]) / (qn * y2[n - 2] + 1.0);
            for (int k = n - 2; k >= 0; k--) {
                y2[k] = y2[k] * y2[k + 1] + u[k];
            }
            splined = true;
        }

        double splint(double x) {
            int lo = 0;
            int hi = xs.length - 1;
            while (hi - lo > 1) {
                final int k = (hi + lo) >>> 1;
                if (xs[k] > x) {
                    hi = k;
                } else {
                    lo = k;
                }
            }
            final double h = xs[hi] - xs[lo];
            final double a = (xs[hi] - x) / h;
            final double b = (x - xs[lo]) / h;
            return a * ys[lo] + b * ys[hi] + ((a * a * a - a) * y2[lo] + (b * b * b - b) * y2[hi]) * h * h / 6.0;
        }

        /** Integral of the spline from xs[0] to x. */
        double splini(double x) {
            final int n = xs.length;
            double sum = 0;
            for (int lo = 0, hi = 1; x > xs[lo] && hi < n; lo++, hi++) {
                final double xx = hi < n - 1 ? Math.min(x, xs[hi]) : x;
                final double h = xs[hi] - xs[lo];
                final double a = (xs[hi] - xx) / h;
                final double b = (xx - xs[lo]) / h;
                final double a2 = a * a;
                final double b2 = b * b;
                sum += ((1.0 - a2) * ys[lo] / 2.0 + b2 * ys[hi] / 2.0 +
                        ((-(1.0 + a2 * a2) / 4.0 + a2 / 2.0) * y2[lo] + (b2 * b2 / 4.0 - b2 / 2.0) * y2[hi]) * h * h / 6.0) * h;
            }
            return sum;
        }

        /** Diffusive and mixed densities joined across the turbopause (dnet). */
        static double dnet(double dd, double dm, double zhm, double xm) {
            if (!(dm > 0 && dd > 0)) {
                if (dm == 0) {
                    return dd == 0 ? 1 : dd;
                }
                if (dd == 0) {
                    return dm;
                }
            }
            final double a = zhm / (XMM - xm);
            final double ylog = a * Math.log(dm / dd);
            if (ylog < -10.) {
                return dd;
            } else if (ylog > 10.) {
                return dm;
            }
            return dd * Math.pow(1.0 + Math.exp(ylog), 1.0 / a);
        }

        /** Chemistry and dissociation correction (ccor). */
        static double ccor(double alt, double r, double h1, double zh) {
            final double e = (alt - zh) / h1;
            if (e > 70.) {
                return 1.;
            } else if (e < -70.) {
                return Math.exp(r);
            }
            return Math.exp(r / (1.0 + Math.exp(e)));
        }

        /** The O and O2 correction with two scale lengths (ccor2). */
        static double ccor2(double alt, double r, double h1, double zh, double h2) {
            final double e1 = (alt - zh) / h1;
            final double e2 = (alt - zh) / h2;
            if (e1 > 70. || e2 > 70.) {
                return 1.;
            } else if (e1 < -70. && e2 < -70.) {
                return Math.exp(r);
            }
            return Math.exp(r / (1.0 + 0.5 * (Math.exp(e1) + Math.exp(e2))));
        }
    }

    private static Object field(String name) {
        try {
            final Field f = NRLMSISE00.class.getDeclaredField(name);
            f.setAccessible(true);
            return f.get(null);
        } catch (ReflectiveOperationException e) {
            throw new IllegalStateException("NRLMSISE00." + name + " not readable in this Orekit version", e);
        }
    }

    private static double[] read(String name) {
        return (double[]) field(name);
    }

    private static double[][] read2(String name) {
        return (double[][]) field(name);
    }
}
