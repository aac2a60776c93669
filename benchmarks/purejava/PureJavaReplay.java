// The replay's default truth model as a plain Java program, for the dragval / pure-Java ratio.
// Same Orekit jars, data, forces, integrator (DragvalDormandPrince853) and 60 s sampling (DragvalSampler) as dragval's
// defaults, and the same helpers (tabulated Earth frame, Sun, Moon and gravity field, constant
// atmosphere, dragval's NRLMSISE-00, tabulated space weather, scheduled drag, fixed force parameters,
// inertial attitude); one satellite per task, tasks on a
// fixed thread pool.
//
// usage: PureJavaReplay DATA_DIR DAYS SATS THREADS constant|nrlmsise00 [REPEATS]
// prints the best of REPEATS timed passes (default 1), after a 2-day JIT warm-up pass.
// For experiments: -Ddragval.exactBodies=true uses Orekit's exact ITRF, JPL Sun and Moon and
// time-variable gravity field instead of the tabulated ones; -Ddragval.eagerDenseOutput=true
// Hipparchus's DormandPrince853Integrator instead of dragval's lazy one; -Ddragval.sampleStep=S
// samples every S seconds (default 60); -Ddragval.exactNrlmsise=true Orekit's NRLMSISE00 class;
// -Ddragval.plainParameters=true the force models without DragvalFixedParameters.
import java.io.File;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;

import org.hipparchus.ode.nonstiff.DormandPrince853Integrator;
import org.orekit.attitudes.FrameAlignedProvider;
import org.orekit.bodies.CelestialBody;
import org.orekit.bodies.CelestialBodyFactory;
import org.orekit.bodies.OneAxisEllipsoid;
import org.orekit.data.DataContext;
import org.orekit.data.DirectoryCrawler;
import org.orekit.forces.drag.IsotropicDrag;
import org.orekit.forces.drag.DragSensitive;
import org.orekit.forces.ForceModel;
import org.orekit.forces.gravity.HolmesFeatherstoneAttractionModel;
import org.orekit.forces.gravity.ThirdBodyAttraction;
import org.orekit.forces.gravity.potential.GravityFieldFactory;
import org.orekit.forces.radiation.ConicallyShadowedLightFluxModel;
import org.orekit.forces.radiation.IsotropicRadiationSingleCoefficient;
import org.orekit.forces.radiation.RadiationPressureModel;
import org.orekit.frames.Frame;
import org.orekit.frames.FramesFactory;
import org.orekit.models.earth.atmosphere.Atmosphere;
import org.orekit.models.earth.atmosphere.NRLMSISE00;
import org.orekit.models.earth.atmosphere.data.CssiSpaceWeatherData;
import org.orekit.orbits.KeplerianOrbit;
import org.orekit.orbits.OrbitType;
import org.orekit.orbits.PositionAngleType;
import org.orekit.propagation.SpacecraftState;
import org.orekit.propagation.ToleranceProvider;
import org.orekit.propagation.conversion.osc2mean.EcksteinHechlerTheory;
import org.orekit.propagation.conversion.osc2mean.FixedPointConverter;
import org.orekit.propagation.events.DateDetector;
import org.orekit.propagation.events.EventDetectionSettings;
import org.orekit.propagation.events.handlers.ResetDerivativesOnEvent;
import org.orekit.propagation.numerical.NumericalPropagator;
import org.orekit.time.AbsoluteDate;
import org.orekit.time.TimeScale;
import org.orekit.time.TimeScalesFactory;
import org.orekit.utils.Constants;
import org.orekit.utils.IERSConventions;

public class PureJavaReplay {

    static Atmosphere msisModel(DragvalWeather weather, CelestialBody sun, OneAxisEllipsoid earth) {
        return Boolean.getBoolean("dragval.exactNrlmsise")
                ? new NRLMSISE00(weather, sun, earth)
                : new DragvalNRLMSISE00(weather, sun, earth, TimeScalesFactory.getUT1(IERSConventions.IERS_2010, true));
    }

    static ForceModel fixed(ForceModel force) {
        return Boolean.getBoolean("dragval.plainParameters") ? force : DragvalFixedParameters.wrap(force);
    }

    public static void main(String[] args) throws Exception {
        DataContext.getDefault().getDataProvidersManager().addProvider(new DirectoryCrawler(new File(args[0])));
        final double days = Double.parseDouble(args[1]);
        final int sats = Integer.parseInt(args[2]);
        final int threads = Integer.parseInt(args[3]);
        final boolean msis = args[4].equals("nrlmsise00");
        final int repeats = args.length > 5 ? Integer.parseInt(args[5]) : 1;
        final TimeScale utc = TimeScalesFactory.getUTC();
        final Frame gcrf = FramesFactory.getGCRF();
        final boolean exactBodies = Boolean.getBoolean("dragval.exactBodies");
        final boolean eagerDenseOutput = Boolean.getBoolean("dragval.eagerDenseOutput");
        final OneAxisEllipsoid earth = new OneAxisEllipsoid(Constants.WGS84_EARTH_EQUATORIAL_RADIUS,
                Constants.WGS84_EARTH_FLATTENING,
                exactBodies ? FramesFactory.getITRF(IERSConventions.IERS_2010, true)
                        : DragvalTabulatedEarthFrame.create(gcrf, FramesFactory.getCIRF(IERSConventions.IERS_2010, true),
                                FramesFactory.getTIRF(IERSConventions.IERS_2010, true),
                                FramesFactory.getITRF(IERSConventions.IERS_2010, true), 600.0));
        final double sampleStep = Double.parseDouble(System.getProperty("dragval.sampleStep", "60"));
        final CelestialBody sun = exactBodies ? CelestialBodyFactory.getSun()
                : new DragvalTabulatedBody(CelestialBodyFactory.getSun(), gcrf, 3600.0);
        final CelestialBody moon = exactBodies ? CelestialBodyFactory.getMoon()
                : new DragvalTabulatedBody(CelestialBodyFactory.getMoon(), gcrf, 3600.0);
        final AbsoluteDate epoch = new AbsoluteDate(2014, 2, 11, 0, 0, 0.0, utc);
        final double mu = GravityFieldFactory.getNormalizedProvider(2, 0).getMu();
        final Atmosphere atm = msis
                ? msisModel(new DragvalWeather(new CssiSpaceWeatherData(CssiSpaceWeatherData.DEFAULT_SUPPORTED_NAMES),
                                               epoch, epoch.shiftedBy(days * 86400.0), utc), sun, earth)
                : new DragvalConstantAtmosphere(earth.getBodyFrame(), 2.5e-12);
        double best = Double.POSITIVE_INFINITY;
        for (int pass = 0; pass <= repeats; pass++) {  // pass 0 warms the JIT up
            final double d = pass == 0 ? 2.0 : days;
            final long t0 = System.nanoTime();
            final ExecutorService pool = Executors.newFixedThreadPool(threads);
            final List<Future<Integer>> results = new ArrayList<>();
            for (int k = 0; k < sats; k++) {
                results.add(pool.submit(() -> {
                    final KeplerianOrbit orbit = new KeplerianOrbit(6378137.0 + 400e3, 0.0, Math.toRadians(51.6), 0.0, 0.0, 0.0,
                            PositionAngleType.TRUE, gcrf, epoch, mu);
                    final double[][] tol = ToleranceProvider.getDefaultToleranceProvider(1e-4)
                            .getTolerances(orbit, OrbitType.EQUINOCTIAL, PositionAngleType.TRUE);
                    final NumericalPropagator prop = new NumericalPropagator(eagerDenseOutput
                            ? new DormandPrince853Integrator(1e-3, 3000.0, tol[0], tol[1])
                            : new DragvalDormandPrince853(1e-3, 3000.0, tol[0], tol[1]));
                    prop.setOrbitType(OrbitType.EQUINOCTIAL);
                    prop.setPositionAngleType(PositionAngleType.TRUE);
                    prop.setAttitudeProvider(new FrameAlignedProvider(gcrf));
                    prop.setInitialState(new SpacecraftState(orbit).withMass(4.9));
                    prop.addForceModel(fixed(new HolmesFeatherstoneAttractionModel(earth.getBodyFrame(), exactBodies
                            ? GravityFieldFactory.getNormalizedProvider(10, 10)
                            : new DragvalTabulatedField(GravityFieldFactory.getNormalizedProvider(10, 10), 3600.0))));
                    prop.addForceModel(fixed(new ThirdBodyAttraction(sun)));
                    prop.addForceModel(fixed(new ThirdBodyAttraction(moon)));
                    prop.addForceModel(fixed(new RadiationPressureModel(
                            new ConicallyShadowedLightFluxModel(4.56e-6 * 149597870000.0 * 149597870000.0,
                                    Constants.SUN_RADIUS, sun, Constants.WGS84_EARTH_EQUATORIAL_RADIUS,
                                    new EventDetectionSettings(300.0, 1e-3, 100)),
                            new IsotropicRadiationSingleCoefficient(0.0371, 1.3))));
                    prop.addForceModel(new DragvalScheduledDrag(atm,
                            new DragSensitive[] {new IsotropicDrag(0.0371, 2.2), new IsotropicDrag(0.225, 2.2),
                                                 new IsotropicDrag(0.0371, 2.2)},
                            new AbsoluteDate[] {epoch.shiftedBy(86400.0), epoch.shiftedBy(2 * 86400.0)}));
                    if (msis) {
                        final DateDetector grid = new DateDetector(epoch.shiftedBy(10800.0)).withHandler(new ResetDerivativesOnEvent());
                        for (int j = 2; j * 10800.0 <= d * 86400.0; j++) {
                            grid.addEventDate(epoch.shiftedBy(j * 10800.0));
                        }
                        prop.addEventDetector(grid);
                    }
                    final DragvalSampler sampler = new DragvalSampler(epoch, gcrf, earth, atm,
                            new FixedPointConverter(new EcksteinHechlerTheory(GravityFieldFactory.getUnnormalizedProvider(6, 0))),
                            utc, (int) (d * 86400.0 / sampleStep) + 1);
                    prop.getMultiplexer().add(sampleStep, sampler);
                    prop.propagate(epoch.shiftedBy(d * 86400.0));
                    return sampler.size();
                }));
            }
            for (Future<Integer> f : results) {
                f.get();
            }
            pool.shutdown();
            final double wall = (System.nanoTime() - t0) * 1e-9;
            if (pass > 0) {
                best = Math.min(best, wall);
            }
            if (pass == repeats) {
                System.out.printf("ms_per_sat_day %.3f wall_s %.3f sats %d days %.1f threads %d repeats %d%n",
                        1e3 * best / (sats * d), best, sats, d, threads, repeats);
            }
        }
    }
}
