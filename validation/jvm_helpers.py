"""Java helpers from `jvm_src/` that make a replay cheaper, each with its plain-Orekit fallback.

They are compiled at JVM start when a `javac` is on the PATH (runtime.compiled_helpers). The
memo frame, memo body, weather table and scheduled drag give the same numbers as the plain Orekit
objects they stand in for (tested); the constant atmosphere differs from its exponential stand-in by 2e-10
in density. Which set was used is recorded in every run manifest ("sampler").
"""

from __future__ import annotations


def _java(name: str):
    from . import runtime

    if not runtime.start().compiled_helpers:
        return None
    import jpype

    return jpype.JClass(name)


def earth_frame(inertial, itrf):
    """ITRF as a child of `inertial` that builds each date's transform once per thread."""
    cls = _java("DragvalMemoEarthFrame")
    return itrf if cls is None else cls.create(inertial, itrf)


def memo_body(body):
    """`body`, remembering per thread its last position (the Sun is asked three times a step)."""
    cls = _java("DragvalMemoBody")
    return body if cls is None else cls(body)


def constant_atmosphere(body_frame, rho_kg_m3: float):
    """A density that is the same everywhere, co-rotating with `body_frame`; None without javac."""
    cls = _java("DragvalConstantAtmosphere")
    return None if cls is None else cls(body_frame, float(rho_kg_m3))


def tabulated_weather(weather, start, end, utc):
    """NRLMSISE-00 inputs tabulated per UTC 3-hour cell over [start, end], or `weather` itself
    without javac or where the data are interpolated (monthly predictions) and so not cellwise
    constant."""
    cls = _java("DragvalWeather")
    if cls is None:
        return weather
    import jpype

    try:
        return cls(weather, start, end, utc)
    except jpype.JException as exc:
        if "varies inside the cell" not in str(exc):
            raise
        return weather


def scheduled_drag(atmosphere, spacecraft: list, starts: list):
    """Drag following `spacecraft[0]` before `starts[0]` and `spacecraft[k + 1]` from
    `starts[k]`, at a cost that does not grow with the number of switches; None without javac."""
    cls = _java("DragvalScheduledDrag")
    if cls is None:
        return None
    import jpype
    from org.orekit.forces.drag import DragSensitive
    from org.orekit.time import AbsoluteDate

    return cls(atmosphere, jpype.JArray(DragSensitive)(spacecraft), jpype.JArray(AbsoluteDate)(starts))
