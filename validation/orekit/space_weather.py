"""Space weather for the density models: its providers (Orekit's data loaders), the cadence of
its jumps, and whether the data cover a run (checked before propagating)."""

from __future__ import annotations

import math
import threading
from dataclasses import dataclass
from datetime import datetime
from pathlib import Path

from ..config.errors import InputError
from ..config.timeutil import iso_utc, to_absolute_date
from . import runtime
from .spec import DensitySpec

# What Orekit's default file names for each model's space weather stand for (orekit-data folders).
_WEATHER_FILES = {
    "nrlmsise00": "CSSI space weather (CSSI-Space-Weather-Data/SpaceWeather-All-v1.2.txt)",
    "dtm2000": "CSSI space weather (CSSI-Space-Weather-Data/SpaceWeather-All-v1.2.txt)",
    "jb2008": "JB2008 solar and geomagnetic indices (Space-Environment-Data/SOLFSMY.TXT and DTCFILE.TXT)",
}


def _source(path: str):
    """A file as an Orekit DataSource (read directly, not through the data providers)."""
    from java.io import File
    from org.orekit.data import DataSource

    return DataSource(File(path))


# Parsed providers, one per file set and process. Parsing the CSSI file (3.5 MB, from 1957) costs
# ~0.3 s warm and more cold, and its loops keep the JIT's C2 compiler busy for ~0.8 s more
# (JFR, reports/benchmarks/cold_start_cpu.md); a run asked for it twice (the coverage check and
# the atmosphere) and every later run in the process again. The providers are read-only after
# parsing (the atmospheres of a run's threads share one already), and what they return depends
# only on the file: a key holds each file's size and modification time, so an edited file is
# parsed anew.
_providers: dict = {}
_providers_lock = threading.Lock()


def _file_key(file: str | None):
    if file is None:
        return None
    try:
        st = Path(file).stat()
    except OSError:  # the reader says what is wrong with it
        return (file,)
    return (file, st.st_size, st.st_mtime_ns)


def _cached(key, make):
    with _providers_lock:
        if key not in _providers:
            _providers[key] = make()
        return _providers[key]


def _cssi(file: str | None):
    from org.orekit.models.earth.atmosphere.data import CssiSpaceWeatherData

    def make():
        if file is not None:
            return CssiSpaceWeatherData(_source(file))
        preloaded = runtime.preloaded_weather()  # read on boot's Java thread
        if preloaded is not None:
            return preloaded
        return CssiSpaceWeatherData(CssiSpaceWeatherData.DEFAULT_SUPPORTED_NAMES)

    return _cached(("cssi", _file_key(file)), make)


def _jb2008_data(solfsmy: str | None, dtc: str | None):
    from org.orekit.models.earth.atmosphere.data import JB2008SpaceEnvironmentData as J

    def make():
        if solfsmy is not None:
            return J(_source(solfsmy), _source(dtc))
        return J(J.DEFAULT_SUPPORTED_NAMES_SOLFSMY, J.DEFAULT_SUPPORTED_NAMES_DTC)

    return _cached(("jb2008", _file_key(solfsmy), _file_key(dtc)), make)


def space_weather(density: DensitySpec):
    """The space-weather provider a variable model reads (the case's own files, else the
    data's), or None when it needs none."""
    if density.model in ("nrlmsise00", "dtm2000"):
        return _cssi(density.cssi_file)
    if density.model == "jb2008":
        return _jb2008_data(density.solfsmy_file, density.dtc_file)
    return None


@dataclass(frozen=True)
class WeatherGrid:
    """Where a density model's inputs jump: every `step_s` from UTC midnight (its space
    weather), and with `ut1_days` at every UT1 midnight too (the model's integer day of year)."""

    step_s: float
    ut1_days: bool = False


def weather_grid(density: DensitySpec) -> WeatherGrid | None:
    """The grid of a model's jumps (None: its inputs do not jump).

    NRLMSISE-00 reads the daily Ap (switch 9 at 1), F10.7 and its 81-day mean, all constant over
    a UTC day, and its day of year is UT1's (Orekit's model): 10 % and 0.3 % jumps in density
    on 2014-02-12. DTM2000 reads CSSI's 3-hourly Kp: 1-70 % at every 3-hour boundary. JB2008's
    inputs are interpolated: no jump above 1e-7 at any hour (the same probe). A jump inside an
    integration step costs accuracy the error control cannot see: steps end on the grid
    (jump_detectors) and, with the helpers' DP853, just before each date
    (propagation.build_propagator): at 1e-5 m that took the 10-day position error in
    NRLMSISE-00 from 5.4 m to 0.7 m (reports/benchmarks.md, "Steps across the weather's jumps").
    """
    return {"nrlmsise00": WeatherGrid(86400.0, ut1_days=True),
            "dtm2000": WeatherGrid(10800.0)}.get(density.model)


def weather_jumps(grid: WeatherGrid, start, end) -> list[list]:
    """The grid's dates strictly between `start` and `end` (AbsoluteDates), one ascending list per
    time scale: UTC's cells, then UT1's midnights (DUT1 < 0.9 s from UTC's, and an Orekit date
    detector wants its dates 1 s apart)."""
    from org.orekit.time import AbsoluteDate, DateComponents, TimeComponents, TimeScalesFactory
    from org.orekit.utils import IERSConventions

    utc = TimeScalesFactory.getUTC()
    midnight = AbsoluteDate(start.getComponents(utc).getDate(), utc)
    first = int(start.durationFrom(midnight) // grid.step_s) + 1
    last = math.ceil(end.durationFrom(midnight) / grid.step_s) - 1
    out = [[midnight.shiftedBy(k * grid.step_s) for k in range(first, last + 1)]]
    if grid.ut1_days:
        ut1 = TimeScalesFactory.getUT1(IERSConventions.IERS_2010, True)  # the model's
        day, days = start.getComponents(ut1).getDate(), []
        while True:
            day = DateComponents(day, 1)
            date = AbsoluteDate(day, TimeComponents.H00, ut1)
            if date.compareTo(end) >= 0:
                break
            days.append(date)
        out.append(days)
    return [dates for dates in out if dates]


# A date detector locates its event within its threshold and the ODE time's rounding of the
# date (1e-11 s at one day, 4e-9 s at a year), on either side: an event just before the jump
# would restart the derivatives with the model's old inputs (measured: 7e-11 s early at a UT1
# midnight). Placed this much after the jump, the reset is past it.
RESET_AFTER_JUMP_S = 1e-7


def jump_detectors(jumps: list[list]) -> list:
    """One date detector per list of `weather_jumps`, resetting the derivatives just after
    each date (RESET_AFTER_JUMP_S)."""
    from org.orekit.propagation.events import DateDetector
    from org.orekit.propagation.events.handlers import ResetDerivativesOnEvent

    detectors = []
    for dates in jumps:
        detector = DateDetector(dates[0].shiftedBy(RESET_AFTER_JUMP_S)).withHandler(
            ResetDerivativesOnEvent())
        for date in dates[1:]:
            detector.addEventDate(date.shiftedBy(RESET_AFTER_JUMP_S))
        detectors.append(detector)
    return detectors


def check_coverage(density: DensitySpec, start: datetime, end: datetime, field: str) -> None:
    """Fail before propagating when the data lack the space weather the model needs, or the
    run leaves it."""
    from jpype import JException

    def unreadable(what: str = "data Orekit can read"):
        if density.weather_files:  # the scenario's own: its content is not quoted
            names = " and ".join(f"'{Path(f).name}'" for f in density.weather_files)
            kind = "CSSI space-weather" if density.cssi_file else "SOLFSMY/DTC"
            key = "cssi_file" if density.cssi_file else "solfsmy_file/dtc_file"
            return InputError(f"{field}.{key}", f"{names} is not {kind} {what}",
                              f"give the {kind} file(s) in their published format, with the "
                              "predictions that follow the observations")
        item = _WEATHER_FILES[density.model]
        return runtime.data_error(f"{item}, which {field} ({density.model}) needs",
                                  fix=f"add it, or use another density model in {field}")

    try:
        weather = space_weather(density)
    except JException:  # no file of that name, or none Orekit could parse: its message says neither
        raise unreadable() from None
    if weather is None:
        return
    first, last = weather.getMinDate(), weather.getMaxDate()
    # NRLMSISE-00 reads the 81-day mean and 3-hourly Ap history; JB2008 needs 5 days of lag.
    margin_s = 3 * 86400.0
    if to_absolute_date(start).durationFrom(first) < margin_s or \
            last.durationFrom(to_absolute_date(end)) < margin_s:
        from org.orekit.time import TimeScalesFactory

        utc = TimeScalesFactory.getUTC()
        span = f"{first.toString(utc)[:10]} … {last.toString(utc)[:10]}"
        source = " and ".join(f"'{Path(f).name}'" for f in density.weather_files)
        raise InputError(field, f"{density.model} space weather{' from ' + source if source else ''} "
                         f"covers {span}, the run spans {iso_utc(start)} … {iso_utc(end)}",
                         "move epoch/duration_days inside the data (with 3 days margin) or use "
                         "another model, newer files or OREKIT_DATA with newer data")
    try:  # a reader may parse a file and still fail on its first question (CSSI without predictions)
        date = to_absolute_date(start)
        weather.getAp(date) if density.model in ("nrlmsise00", "dtm2000") else weather.getF10(date)
    except JException:
        raise unreadable("data Orekit can read at the run's dates") from None
