"""Java helpers from `jvm/` that make a replay cheaper, each with its plain-Orekit fallback.

They load at JVM start from the shipped jar, or are compiled by a `javac` when the jar does not
match the sources (runtime.compiled_helpers; runtime.py says which wins). The weather table,
scheduled drag, fixed force parameters, lazy DP853, the propagator's equations and the
Eckstein-Hechler theory give the same numbers as the plain Orekit objects they stand in for
(tested), our NRLMSISE-00 Orekit's to 1e-13 relative; the tabulated Earth frame, Sun, Moon
and gravity field differ from the exact ones by 1e-11 rad, 6 mm at the Sun's distance, 0.2 mm
at the Moon's and 1e-17 in a coefficient: a replay moves by the integrator's own noise
(0.15 mm in half a day, tested) and the 71-day accuracy benchmark is unchanged; the constant
atmosphere differs from its exponential stand-in by 2e-10 in density. Which set was
used is recorded in every run manifest ("sampler", runtime "helpers"). "Without javac" below
means without the helpers: neither the jar nor a compile.
"""

from __future__ import annotations


def _java(name: str):
    from . import runtime

    if not runtime.start().compiled_helpers:
        return None
    import jpype

    return jpype.JClass(name)


def earth_frame(inertial, cirf, tirf, itrf, step_s: float = 600.0):
    """ITRF as a child of `inertial`, interpolated between exact transforms `step_s` apart
    (within 1e-11 rad of Orekit's, tests/test_jvm_helpers.py) and computed once per date and
    thread; `itrf` itself without javac."""
    cls = _java("DragvalTabulatedEarthFrame")
    return itrf if cls is None else cls.create(inertial, cirf, tirf, itrf, float(step_s))


def tabulated_body(body, frame, step_s: float = 3600.0):
    """`body` whose position in `frame` is interpolated (quintic Hermite) between exact
    ephemeris nodes `step_s` apart; within 6 mm of the exact Sun and 0.2 mm of the Moon at
    3600 s over 71 days (tests/test_jvm_helpers.py)."""
    cls = _java("DragvalTabulatedBody")
    return body if cls is None else cls(body, frame, float(step_s))


def tabulated_field(provider, step_s: float = 3600.0):
    """A time-variable gravity field interpolated linearly between exact coefficient snapshots
    `step_s` apart (the annual and semi-annual terms of EIGEN-6S are straight lines to ~1e-17
    over an hour); `provider` itself without javac."""
    cls = _java("DragvalTabulatedField")
    return provider if cls is None else cls(provider, float(step_s))


def gravity_field(body_frame, provider):
    """Orekit's Holmes-Featherstone field of `provider` in `body_frame`; with javac, the same
    field reaching the tabulated Earth frame's transform directly instead of through the frame
    tree, and its gradient summed in Cartesian form without angles or per-call arrays (the
    gradient 1.2x Orekit's, a whole replay ~5 % cheaper: benchmarks/bench_gravity.py; within
    2e-15 of Orekit's gradient: jvm/DragvalGravityField.java, tests/test_jvm_helpers.py). One
    instance per propagation, as forces.py builds it (another thread gets its own scratch)."""
    from org.orekit.forces.gravity import HolmesFeatherstoneAttractionModel

    cls = _java("DragvalGravityField") or HolmesFeatherstoneAttractionModel
    return cls(body_frame, provider)


def dormand_prince_853(min_step_s: float, max_step_s: float, abs_tol, rel_tol):
    """Hipparchus's DormandPrince853Integrator; with javac, the same integrator computing its
    three dense-output stages only for steps that are interpolated (same bits; 7 % fewer force
    evaluations at 600 s sampling, 9 % at daily sampling: jvm/DragvalDormandPrince853.java,
    tests/test_jvm_helpers.py, reports/benchmarks.md)."""
    from org.hipparchus.ode.nonstiff import DormandPrince853Integrator

    cls = _java("DragvalDormandPrince853") or DormandPrince853Integrator
    return cls(float(min_step_s), float(max_step_s), abs_tol, rel_tol)


def numerical_propagator(integrator):
    """Orekit's NumericalPropagator on `integrator`; with javac, the same propagator whose
    equations for equinoctial elements and the eccentric longitude compute only the velocity
    columns of the orbit's Jacobian, the only ones they use (same bits, ~13 % of a replay:
    jvm/DragvalNumericalPropagator.java, tests/test_jvm_helpers.py)."""
    from org.orekit.propagation.numerical import NumericalPropagator

    cls = _java("DragvalNumericalPropagator") or NumericalPropagator
    return cls(integrator)


def eckstein_hechler_theory(provider):
    """Orekit's Eckstein-Hechler mean theory on the zonals of `provider`, for the fixed-point
    osculating-to-mean conversion; with javac, the same theory whose mean-to-osculating step is
    evaluated in doubles instead of through a propagator with derivatives (same bits:
    jvm/DragvalEcksteinHechlerTheory.java, tests/test_jvm_helpers.py)."""
    from org.orekit.propagation.conversion.osc2mean import EcksteinHechlerTheory

    cls = _java("DragvalEcksteinHechlerTheory") or EcksteinHechlerTheory
    return cls(provider)


def stop_at(integrator, offsets_s, after_s: float | None = None) -> bool:
    """Stops `integrator` (our DP853) just before these offsets (s) from each integration's
    start, where a force jumps, and, with `after_s`, ends a step that long past each, from
    where the next starts with the force after the jump (jvm/DragvalDormandPrince853.java says
    why); False, and nothing done, for any other integrator."""
    dp853 = _java("DragvalDormandPrince853")
    if dp853 is None or not isinstance(integrator, dp853) or not len(offsets_s):
        return False
    from jpype import JArray, JDouble

    offsets = JArray(JDouble)([float(t) for t in offsets_s])
    if after_s is None:
        integrator.setStops(offsets)
    else:
        integrator.setStops(offsets, float(after_s))
    return True


def conical_flux(k_ref: float, sun_radius_m: float, sun, earth_radius_m: float, settings, integrator):
    """Orekit's conical shadow (ConicallyShadowedLightFluxModel); with javac and when
    `integrator` is our DP853, the same model integrated so that the penumbra is resolved: its
    region latched between located boundaries, the steps capped inside it, no boundary events
    on the day side (jvm/DragvalConicalFlux.java says why; 71 days at 1e-4 m: 1.1 km off a
    converged trajectory instead of 2.1 km, at 1e-5 m 31 m instead of 603 m; without the day-side
    events 11 % fewer evaluations, reports/benchmarks.md)."""
    from org.orekit.forces.radiation import ConicallyShadowedLightFluxModel

    cls, dp853 = _java("DragvalConicalFlux"), _java("DragvalDormandPrince853")
    args = (float(k_ref), float(sun_radius_m), sun, float(earth_radius_m), settings)
    if cls is None or not isinstance(integrator, dp853):
        return ConicallyShadowedLightFluxModel(*args)
    flux = cls(*args)
    flux.attach(integrator)
    return flux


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


def fixed_parameters(force):
    """`force` reading its parameter drivers once instead of twice per evaluation (same bits,
    ~3 % of a replay; re-read if a driver changes); `force` itself without javac or when a driver
    varies in time."""
    cls = _java("DragvalFixedParameters")
    return force if cls is None else cls.wrap(force)


def nrlmsise00(weather, sun, earth):
    """NRLMSISE-00 (Orekit's model, all switches on, apparent local solar time, UT1) evaluated
    ~5x faster and within 1e-13 relative of Orekit's NRLMSISE00 above 123 km, that model
    itself below (jvm/DragvalNRLMSISE00.java, tests/test_jvm_helpers.py); Orekit's
    NRLMSISE00 without javac."""
    from org.orekit.models.earth.atmosphere import NRLMSISE00

    cls = _java("DragvalNRLMSISE00")
    if cls is None:
        return NRLMSISE00(weather, sun, earth)
    from org.orekit.time import TimeScalesFactory
    from org.orekit.utils import IERSConventions

    # Orekit's three-argument constructor reads UT1 (IERS 2010, simple EOP) the same way.
    return cls(weather, sun, earth, TimeScalesFactory.getUT1(IERSConventions.IERS_2010, True))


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
