// The Orekit data every run needs, read on a Java thread of its own as soon as the JVM is up.
//
// A fresh `dragval run` parses ~0.5-1 s of Orekit data on an interpreter and C1 (the EOP from
// 1973, the 10 x 10 field from a 2.6 MB file, DE-440's headers, UTC-TAI, and the CSSI space
// weather from 1957 for NRLMSISE-00 and DTM2000), while its Python side has as much to do that
// needs no Orekit (importing pandas and the run layer, the run-folder and planner checks,
// orekit_jpype's converters). runtime.boot starts this thread after the JVM and before that
// Python work, so the two overlap on two cores, and runtime.start waits for it (waitFor) before
// it touches Orekit: Orekit's data loaders share a DataProvidersManager whose bookkeeping is
// not thread-safe, so nothing else feeds data meanwhile. Each load is a call to Orekit's own
// lazy loader, which keeps what it loads: the checks that follow get the same objects. A load
// that fails here is not kept, and fails again, with its message, in the Python check that
// reports it. Daemon: a process that exits before start (bad input) does not wait for it.

import org.orekit.bodies.CelestialBodyFactory;
import org.orekit.forces.gravity.potential.GravityFieldFactory;
import org.orekit.models.earth.atmosphere.data.CssiSpaceWeatherData;
import org.orekit.time.TimeScalesFactory;
import org.orekit.utils.IERSConventions;

public final class DragvalPreload {

    private static Thread thread;
    private static CssiSpaceWeatherData weather;

    private DragvalPreload() {
    }

    /** Starts the loads, in the order the checks make them; with `cssi`, the data's default
     *  CSSI space weather last (runtime.preloaded_weather hands it over). */
    public static synchronized void start(final int degree, final int order, final boolean cssi) {
        if (thread != null) {
            return;
        }
        thread = new Thread(() -> {
            load(() -> TimeScalesFactory.getUTC());
            load(() -> CelestialBodyFactory.getSun());
            load(() -> CelestialBodyFactory.getMoon());
            load(() -> GravityFieldFactory.getUnnormalizedProvider(degree, order));
            load(() -> TimeScalesFactory.getUT1(IERSConventions.IERS_2010, true).getEOPHistory());
            if (cssi) {
                load(() -> weather = new CssiSpaceWeatherData(CssiSpaceWeatherData.DEFAULT_SUPPORTED_NAMES));
            }
        }, "dragval-preload");
        thread.setDaemon(true);
        thread.start();
    }

    /** Waits for the loads started by start (none: returns at once). */
    public static void waitFor() throws InterruptedException {
        final Thread t;
        synchronized (DragvalPreload.class) {
            t = thread;
        }
        if (t != null) {
            t.join();
        }
    }

    /** The CSSI space weather the loads read, once (null: not asked for, failed, or taken). */
    public static synchronized CssiSpaceWeatherData takeWeather() throws InterruptedException {
        waitFor();
        final CssiSpaceWeatherData taken = weather;
        weather = null;
        return taken;
    }

    private static void load(final Runnable loader) {
        try {
            loader.run();
        } catch (RuntimeException e) {
            // the Python check makes the same call and reports what is missing (class comment)
        }
    }
}
