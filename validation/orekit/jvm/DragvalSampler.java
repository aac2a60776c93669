// Samples a propagation at a fixed step, entirely in Java.
//
// One row per sample, WIDTH doubles (order fixed by validation/sampling.py COLUMNS):
// elapsed_s, utc_minus_tai_s, x, y, z, vx, vy, vz (m, m/s, output frame), geodetic altitude (m),
// osculating a (m), e, i, raan, alpha_v (rad), Eckstein-Hechler mean alpha_m (rad), mean a (m),
// density (kg/m^3). A null converter (point-mass truth: no zonal short-period terms to remove)
// gives the osculating alpha_m and a as the mean ones.
// Keeping this loop in Java avoids one Python round trip per sample; the Python fallback in
// sampling.py makes the same Orekit calls in the same order, so both give identical numbers.

import java.util.Arrays;

import org.hipparchus.geometry.euclidean.threed.Vector3D;
import org.orekit.bodies.OneAxisEllipsoid;
import org.orekit.frames.Frame;
import org.orekit.models.earth.atmosphere.Atmosphere;
import org.orekit.orbits.CircularOrbit;
import org.orekit.orbits.KeplerianOrbit;
import org.orekit.orbits.Orbit;
import org.orekit.orbits.OrbitType;
import org.orekit.propagation.SpacecraftState;
import org.orekit.propagation.conversion.osc2mean.OsculatingToMeanConverter;
import org.orekit.propagation.sampling.OrekitFixedStepHandler;
import org.orekit.time.AbsoluteDate;
import org.orekit.time.TimeScale;
import org.orekit.utils.PVCoordinates;

public class DragvalSampler implements OrekitFixedStepHandler {

    public static final int WIDTH = 17;

    private final AbsoluteDate epoch;
    private final Frame frame;
    private final OneAxisEllipsoid earth;
    private final Atmosphere atmosphere;
    private final OsculatingToMeanConverter converter;
    private final TimeScale utc;
    private double[] data;
    private volatile int rows;

    public DragvalSampler(AbsoluteDate epoch, Frame frame, OneAxisEllipsoid earth, Atmosphere atmosphere,
                          OsculatingToMeanConverter converter, TimeScale utc, int expectedRows) {
        this.epoch = epoch;
        this.frame = frame;
        this.earth = earth;
        this.atmosphere = atmosphere;
        this.converter = converter;
        this.utc = utc;
        this.data = new double[Math.max(1, expectedRows) * WIDTH];
        this.rows = 0;
    }

    @Override
    public void init(SpacecraftState s0, AbsoluteDate t, double step) {
    }

    @Override
    public void handleStep(SpacecraftState state) {
        if ((rows + 1) * WIDTH > data.length) {
            data = Arrays.copyOf(data, data.length * 2);
        }
        final int o = rows * WIDTH;
        final AbsoluteDate date = state.getDate();
        final PVCoordinates pv = state.getPVCoordinates(frame);
        final Vector3D p = pv.getPosition();
        final Vector3D v = pv.getVelocity();
        final Orbit orbit = state.getOrbit();
        final KeplerianOrbit kep = (KeplerianOrbit) OrbitType.KEPLERIAN.convertType(orbit);
        final CircularOrbit circ = (CircularOrbit) OrbitType.CIRCULAR.convertType(orbit);
        data[o] = date.durationFrom(epoch);
        data[o + 1] = utc.offsetFromTAI(date).toDouble();
        data[o + 2] = p.getX();
        data[o + 3] = p.getY();
        data[o + 4] = p.getZ();
        data[o + 5] = v.getX();
        data[o + 6] = v.getY();
        data[o + 7] = v.getZ();
        data[o + 8] = earth.transform(p, frame, date).getAltitude();
        data[o + 9] = kep.getA();
        data[o + 10] = kep.getE();
        data[o + 11] = kep.getI();
        data[o + 12] = kep.getRightAscensionOfAscendingNode();
        data[o + 13] = circ.getAlphaV();
        double alphaM = Double.NaN;
        double meanA = Double.NaN;
        try {
            final CircularOrbit mean = converter == null ? circ
                : (CircularOrbit) OrbitType.CIRCULAR.convertType(converter.convertToMean(orbit));
            alphaM = mean.getAlphaM();
            meanA = mean.getA();
        } catch (RuntimeException e) {
            // a non-converged mean conversion is reported as NaN, never as a wrong number
        }
        data[o + 14] = alphaM;
        data[o + 15] = meanA;
        data[o + 16] = atmosphere == null ? Double.NaN : atmosphere.getDensity(date, p, frame);
        rows = rows + 1;
    }

    @Override
    public void finish(SpacecraftState finalState) {
    }

    public int size() {
        return rows;
    }

    public double[] values() {
        return Arrays.copyOf(data, rows * WIDTH);
    }
}
