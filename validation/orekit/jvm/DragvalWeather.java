// NRLMSISE-00 space-weather inputs tabulated once per run.
//
// CssiSpaceWeatherData.getAp builds 21 cache lookups per call (the 3-hourly Ap now, 3, 6 and 9 h
// ago, and two 24-hour means), and NRLMSISE-00 calls it once per force evaluation: with the
// fluxes, ~18 % of a variable-density replay (JFR profile, reports/benchmarks.md). Within observed
// and daily-predicted data every input is constant on a UTC 3-hour cell (Ap) or UTC day (F10.7,
// 81-day mean), so one value per cell read from the source reproduces it exactly. The table
// checks that constancy at both ends of every cell and refuses to build where it does not hold
// (monthly predictions are interpolated); dates outside the table, and the 3-hour cell that holds
// a leap second (where CSSI's Ap history changes at 23:59:60 although both ends agree), go to the
// source.

import java.util.Arrays;

import org.orekit.models.earth.atmosphere.NRLMSISE00InputParameters;
import org.orekit.time.AbsoluteDate;
import org.orekit.time.DateComponents;
import org.orekit.time.TimeComponents;
import org.orekit.time.TimeScale;

public final class DragvalWeather implements NRLMSISE00InputParameters {

    private static final long serialVersionUID = 1L;
    private static final double CELL_S = 10800.0;
    private static final int CELLS_PER_DAY = 8;

    private final NRLMSISE00InputParameters source;
    private final TimeScale utc;
    private final AbsoluteDate[] dayStart;
    private final boolean[] leapDay;
    private final int days;
    private final double[][] ap;
    private final double[] dailyFlux;
    private final double[] averageFlux;

    /** Tabulate `source` on whole UTC days covering [start, end]. */
    public DragvalWeather(NRLMSISE00InputParameters source, AbsoluteDate start, AbsoluteDate end, TimeScale utc) {
        this.source = source;
        this.utc = utc;
        final DateComponents first = start.getComponents(utc).getDate();
        this.days = end.getComponents(utc).getDate().getMJD() - first.getMJD() + 1;
        this.dayStart = new AbsoluteDate[days + 1];
        for (int d = 0; d <= days; d++) {
            dayStart[d] = new AbsoluteDate(new DateComponents(first, d), TimeComponents.H00, utc);
        }
        this.leapDay = new boolean[days];
        for (int d = 0; d < days; d++) {
            leapDay[d] = dayStart[d + 1].durationFrom(dayStart[d]) != 86400.0;
        }
        this.ap = new double[days * CELLS_PER_DAY][];
        this.dailyFlux = new double[days];
        this.averageFlux = new double[days];
        for (int d = 0; d < days; d++) {
            final DateComponents day = new DateComponents(first, d);
            for (int c = 0; c < CELLS_PER_DAY; c++) {
                final AbsoluteDate lo = new AbsoluteDate(day, new TimeComponents(c * CELL_S), utc);
                final AbsoluteDate hi = lo.shiftedBy(CELL_S - 1e-3);
                final double[] a = source.getAp(lo);
                requireEqual(a, source.getAp(hi), "Ap", lo);
                ap[d * CELLS_PER_DAY + c] = a;
                requireEqual(source.getDailyFlux(lo), source.getDailyFlux(hi), "F10.7", lo);
                requireEqual(source.getAverageFlux(lo), source.getAverageFlux(hi), "81-day F10.7", lo);
                if (c == 0) {
                    dailyFlux[d] = source.getDailyFlux(lo);
                    averageFlux[d] = source.getAverageFlux(lo);
                } else {
                    requireEqual(dailyFlux[d], source.getDailyFlux(lo), "F10.7", lo);
                    requireEqual(averageFlux[d], source.getAverageFlux(lo), "81-day F10.7", lo);
                }
            }
        }
    }

    private static void requireEqual(double a, double b, String what, AbsoluteDate date) {
        if (Double.doubleToLongBits(a) != Double.doubleToLongBits(b)) {
            throw new IllegalStateException(what + " varies inside the cell starting " + date);
        }
    }

    private static void requireEqual(double[] a, double[] b, String what, AbsoluteDate date) {
        if (!Arrays.equals(a, b)) {
            throw new IllegalStateException(what + " varies inside the cell starting " + date);
        }
    }

    /** Index of the 3-hour cell holding `date`, or -1 outside the table. The day is found by
     * exact date comparison and the cell by Orekit's own arithmetic (UTC clock hours from the
     * day's start, 24:00 counted in the last cell), so boundaries fall where CSSI puts them. */
    private int cell(AbsoluteDate date) {
        if (date.compareTo(dayStart[0]) < 0 || date.compareTo(dayStart[days]) >= 0) {
            return -1;
        }
        int d = Math.min(days - 1, Math.max(0, (int) (date.durationFrom(dayStart[0]) / 86400.0)));
        while (date.compareTo(dayStart[d]) < 0) {
            d--;
        }
        while (date.compareTo(dayStart[d + 1]) >= 0) {
            d++;
        }
        // UTC clock time since the day's start: elapsed time unless the day holds a leap second
        // (UTCScale's offset lookup is most of this method's cost otherwise)
        final double hourOfDay = (leapDay[d] ? date.offsetFrom(dayStart[d], utc) : date.durationFrom(dayStart[d])) / 3600;
        final int c = Math.min(CELLS_PER_DAY - 1, (int) (hourOfDay / 3));
        if (leapDay[d] && c == CELLS_PER_DAY - 1) {
            // the cell holding a leap second: CSSI's Ap history changes inside it (at 23:59:60,
            // its 3-hour look-backs move to the next cell; tested), so the source answers
            return -1;
        }
        return d * CELLS_PER_DAY + c;
    }

    /** What DragvalNRLMSISE00 reads from `weather` at `date`, into `out`: the 81-day mean and the
     *  daily F10.7 and the daily Ap (the Ap array's first element); from one lookup instead of
     *  three when `weather` is this table and `date` in it. */
    static void daily(NRLMSISE00InputParameters weather, AbsoluteDate date, double[] out) {
        final int c = weather instanceof DragvalWeather ? ((DragvalWeather) weather).cell(date) : -1;
        if (c < 0) {
            final NRLMSISE00InputParameters exact =
                    weather instanceof DragvalWeather ? ((DragvalWeather) weather).source : weather;
            out[0] = exact.getAverageFlux(date);
            out[1] = exact.getDailyFlux(date);
            out[2] = exact.getAp(date)[0];
        } else {
            final DragvalWeather table = (DragvalWeather) weather;
            out[0] = table.averageFlux[c / CELLS_PER_DAY];
            out[1] = table.dailyFlux[c / CELLS_PER_DAY];
            out[2] = table.ap[c][0];
        }
    }

    @Override
    public AbsoluteDate getMinDate() {
        return source.getMinDate();
    }

    @Override
    public AbsoluteDate getMaxDate() {
        return source.getMaxDate();
    }

    @Override
    public double getDailyFlux(AbsoluteDate date) {
        final int c = cell(date);
        return c < 0 ? source.getDailyFlux(date) : dailyFlux[c / CELLS_PER_DAY];
    }

    @Override
    public double getAverageFlux(AbsoluteDate date) {
        final int c = cell(date);
        return c < 0 ? source.getAverageFlux(date) : averageFlux[c / CELLS_PER_DAY];
    }

    @Override
    public double[] getAp(AbsoluteDate date) {
        final int c = cell(date);
        return c < 0 ? source.getAp(date) : ap[c].clone();
    }
}
