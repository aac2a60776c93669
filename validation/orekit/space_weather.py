"""Space weather for the density models: its providers (Orekit's data loaders), the cadence of
its jumps, and whether the data cover a run (checked before propagating)."""

from __future__ import annotations

import threading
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


def weather_step_s(density: DensitySpec) -> float | None:
    """Cadence at which a model's space-weather inputs jump (None: they do not).

    CSSI Ap is 3-hourly (F10.7 daily, on the same grid); JB2008's DTC is hourly. A jump inside an
    integration step costs accuracy the error control cannot see: ending steps on the grid
    halved the 10-day position error at the default tolerance (measured, reports/benchmarks.md).
    """
    return {"nrlmsise00": 10800.0, "dtm2000": 10800.0, "jb2008": 3600.0}.get(density.model)


def weather_grid_detector(step_s: float, start, end, utc):
    """A date detector on every multiple of `step_s` after UTC midnight, inside [start, end]."""
    from org.orekit.propagation.events import DateDetector
    from org.orekit.propagation.events.handlers import ResetDerivativesOnEvent
    from org.orekit.time import AbsoluteDate

    c = start.getComponents(utc)
    midnight = AbsoluteDate(c.getDate(), utc)
    first = int(start.durationFrom(midnight) // step_s) + 1
    count = int(end.durationFrom(midnight) // step_s) - first + 1
    if count <= 0:
        return None
    detector = DateDetector(midnight.shiftedBy(first * step_s)).withHandler(ResetDerivativesOnEvent())
    for k in range(first + 1, first + count):
        detector.addEventDate(midnight.shiftedBy(k * step_s))
    return detector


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
