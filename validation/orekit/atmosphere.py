"""Density models for drag: an Orekit Atmosphere for each density case.

Where their space weather comes from, and what span it covers, is `space_weather`'s concern.
"""

from __future__ import annotations

from . import helpers as jvm_helpers
from .space_weather import space_weather
from .spec import DensitySpec

# SimpleExponentialAtmosphere with this scale height varies by 2e-10 relative over 200 km:
# constant for every purpose, and it keeps Orekit's co-rotating atmosphere velocity.
_FLAT_SCALE_HEIGHT_M = 1e15
_REFERENCE_ALTITUDE_M = 400e3


def build_atmosphere(density: DensitySpec, earth, weather=None, sun=None, span=None):
    """An Orekit Atmosphere for one density case. `earth` is the body whose frame the
    atmosphere rotates with (ITRF for the truth model; an inertial frame gives a still one).
    `sun` defaults to Orekit's; `span` (start, end, utc) lets NRLMSISE-00 read its space weather
    from a table of that span (jvm_helpers.tabulated_weather: same numbers, ~20 % faster)."""
    from org.orekit.bodies import CelestialBodyFactory
    from org.orekit.models.earth.atmosphere import (
        DTM2000,
        JB2008,
        HarrisPriester,
        SimpleExponentialAtmosphere,
    )

    if density.constant:
        fast = jvm_helpers.constant_atmosphere(earth.getBodyFrame(), density.rho_kg_m3)
        if fast is not None:
            return fast
        return SimpleExponentialAtmosphere(earth, density.rho_kg_m3, _REFERENCE_ALTITUDE_M,
                                           _FLAT_SCALE_HEIGHT_M)
    sun = sun if sun is not None else CelestialBodyFactory.getSun()
    if density.model == "harris-priester":
        return HarrisPriester(sun, earth)
    weather = weather if weather is not None else space_weather(density)
    if span is not None and density.model == "nrlmsise00":
        weather = jvm_helpers.tabulated_weather(weather, *span)
    if density.model == "nrlmsise00":
        return jvm_helpers.nrlmsise00(weather, sun, earth)
    cls = {"dtm2000": DTM2000, "jb2008": JB2008}[density.model]
    return cls(weather, sun, earth)
