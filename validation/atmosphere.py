"""Density models for drag, and the span of space-weather data each one can use."""

from __future__ import annotations

from datetime import datetime

from .errors import InputError
from .scenario import ConstantDensity, Density, VariableDensity
from .timeutil import iso_utc, to_absolute_date

# SimpleExponentialAtmosphere with this scale height varies by 2e-10 relative over 200 km:
# constant for every purpose, and it keeps Orekit's co-rotating atmosphere velocity.
_FLAT_SCALE_HEIGHT_M = 1e15
_REFERENCE_ALTITUDE_M = 400e3


def _cssi():
    from org.orekit.models.earth.atmosphere.data import CssiSpaceWeatherData

    return CssiSpaceWeatherData(CssiSpaceWeatherData.DEFAULT_SUPPORTED_NAMES)


def _jb2008_data():
    from org.orekit.models.earth.atmosphere.data import JB2008SpaceEnvironmentData as J

    return J(J.DEFAULT_SUPPORTED_NAMES_SOLFSMY, J.DEFAULT_SUPPORTED_NAMES_DTC)


def space_weather(density: Density):
    """The space-weather provider a variable model reads, or None when it needs none."""
    if isinstance(density, VariableDensity):
        if density.model in ("nrlmsise00", "dtm2000"):
            return _cssi()
        if density.model == "jb2008":
            return _jb2008_data()
    return None


def build_atmosphere(density: Density, earth, weather=None):
    """An Orekit Atmosphere for one density case. `earth` is the body whose frame the
    atmosphere rotates with (ITRF for the truth model; an inertial frame gives a still one)."""
    from org.orekit.bodies import CelestialBodyFactory
    from org.orekit.models.earth.atmosphere import (DTM2000, JB2008, NRLMSISE00, HarrisPriester,
                                                    SimpleExponentialAtmosphere)

    if isinstance(density, ConstantDensity):
        return SimpleExponentialAtmosphere(earth, density.rho_kg_m3, _REFERENCE_ALTITUDE_M,
                                           _FLAT_SCALE_HEIGHT_M)
    sun = CelestialBodyFactory.getSun()
    if density.model == "harris-priester":
        return HarrisPriester(sun, earth)
    weather = weather if weather is not None else space_weather(density)
    cls = {"nrlmsise00": NRLMSISE00, "dtm2000": DTM2000, "jb2008": JB2008}[density.model]
    return cls(weather, sun, earth)


def check_coverage(density: Density, start: datetime, end: datetime, field: str) -> None:
    """Fail before propagating when the run leaves the space-weather data the model needs."""
    weather = space_weather(density)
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
        raise InputError(field, f"{density.model} space weather covers {span}, the run spans "
                         f"{iso_utc(start)} … {iso_utc(end)}",
                         "move epoch/duration_days inside the data (with 3 days margin) or use "
                         "another model or OREKIT_DATA with newer data")
