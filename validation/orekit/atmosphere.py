"""Density models for drag: an Orekit Atmosphere for each density case.

Where their space weather comes from, and what span it covers, is `space_weather`'s concern.
"""

from __future__ import annotations

from . import helpers as jvm_helpers
from .space_weather import space_weather
from .spec import PLANNER_MODELS, DensitySpec

# SimpleExponentialAtmosphere with this scale height varies by 2e-10 relative over 200 km:
# constant for every purpose, and it keeps Orekit's co-rotating atmosphere velocity.
_FLAT_SCALE_HEIGHT_M = 1e15
_REFERENCE_ALTITUDE_M = 400e3


def _air_frame(density: DensitySpec, earth):
    """The frame the air rests in: the Earth's body frame, or for a case that does not
    co-rotate the inertial root of the frame tree (GCRF), so that drag sees the inertial v."""
    frame = earth.getBodyFrame()
    return frame if density.co_rotating else frame.getRoot()


def build_atmosphere(density: DensitySpec, earth, weather=None, sun=None, span=None):
    """An Orekit Atmosphere for one density case. `earth` is the body whose frame the
    atmosphere rotates with (ITRF for the truth model; an inertial frame gives a still one;
    `density.co_rotating` False gives a still one too). `sun` defaults to Orekit's; `span`
    (start, end, utc) lets NRLMSISE-00 read its space weather from a table of that span
    (jvm_helpers.tabulated_weather: same numbers, ~20 % faster).

    The planners' laws are Orekit's own classes on a sphere of the planner's radius (JPype
    proxies of a Python law would hold the GIL at every force evaluation): "exponential" is
    SimpleExponentialAtmosphere, "harris-priester-min" HarrisPriester with the minimum column
    as both columns, where its bulge term rho_min + (rho_max - rho_min) cos^n is rho_min to the
    bit and its interpolation rho_i (rho_i+1 / rho_i)^dH the planner's rho_i exp(-(h - h_i) /
    H_i) to rounding (tests/test_density_modes.py)."""
    from org.orekit.bodies import CelestialBodyFactory, OneAxisEllipsoid
    from org.orekit.models.earth.atmosphere import (
        DTM2000,
        JB2008,
        HarrisPriester,
        SimpleExponentialAtmosphere,
    )

    if density.constant:
        fast = jvm_helpers.constant_atmosphere(_air_frame(density, earth), density.rho_kg_m3)
        if fast is not None:
            return fast
        shape = earth if density.co_rotating else OneAxisEllipsoid(
            earth.getEquatorialRadius(), earth.getFlattening(), _air_frame(density, earth))
        return SimpleExponentialAtmosphere(shape, density.rho_kg_m3, _REFERENCE_ALTITUDE_M,
                                           _FLAT_SCALE_HEIGHT_M)
    sun = sun if sun is not None else CelestialBodyFactory.getSun()
    if density.model in PLANNER_MODELS:
        sphere = OneAxisEllipsoid(density.sphere_radius_m, 0.0, _air_frame(density, earth))
        if density.model == "exponential":
            return SimpleExponentialAtmosphere(sphere, density.rho_kg_m3, density.altitude_ref_m,
                                               density.scale_height_m)
        import jpype

        rows = [[h, rho, rho] for h, rho in zip(density.table_altitude_m, density.table_rho_kg_m3)]
        return HarrisPriester(sun, sphere, jpype.JArray(jpype.JDouble, 2)(rows))
    if density.model == "harris-priester":
        return HarrisPriester(sun, earth)
    weather = weather if weather is not None else space_weather(density)
    if span is not None and density.model == "nrlmsise00":
        weather = jvm_helpers.tabulated_weather(weather, *span)
    if density.model == "nrlmsise00":
        return jvm_helpers.nrlmsise00(weather, sun, earth)
    cls = {"dtm2000": DTM2000, "jb2008": JB2008}[density.model]
    return cls(weather, sun, earth)
