"""The Java speed-ups against the plain Orekit objects they stand in for: the same bits."""

import dataclasses
import random
import threading
from pathlib import Path

import numpy as np
import pytest

from validation.scenario import ConstantDensity, VariableDensity, parse_scenario

SPAN = ("2014-02-09T00:00:00Z", "2014-02-14T00:00:00Z")


@pytest.fixture(scope="module")
def helpers(orekit):
    if not orekit.compiled_helpers:
        pytest.skip("no javac: the Java helpers are not compiled here")
    return orekit


def _xyz(v):
    return (v.getX(), v.getY(), v.getZ())


def _dates(n, seed=7):
    """Random dates in SPAN, every 3-hour cell boundary, and points a hair either side of it."""
    from validation.timeutil import parse_utc, to_absolute_date

    start, end = (to_absolute_date(parse_utc(s)) for s in SPAN)
    span_s = end.durationFrom(start)
    rng = random.Random(seed)
    dates = [start.shiftedBy(rng.uniform(0.0, span_s)) for _ in range(n)]
    for k in range(int(span_s // 10800)):
        edge = start.shiftedBy(k * 10800.0)
        dates += [edge, edge.shiftedBy(-1e-9), edge.shiftedBy(1e-9)]
    return start, end, dates


def test_weather_table_reproduces_cssi_exactly(helpers):
    from org.orekit.time import TimeScalesFactory
    from validation.atmosphere import space_weather
    from validation.jvm_helpers import tabulated_weather

    cssi = space_weather(VariableDensity(mode="variable", model="nrlmsise00"))
    start, end, dates = _dates(400)
    table = tabulated_weather(cssi, start.shiftedBy(86400.0), end.shiftedBy(-86400.0),
                              TimeScalesFactory.getUTC())
    assert table is not cssi
    ap_values = set()
    for date in dates:  # includes a day either side of the table: those go to the source
        assert list(table.getAp(date)) == list(cssi.getAp(date))
        assert table.getDailyFlux(date) == cssi.getDailyFlux(date)
        assert table.getAverageFlux(date) == cssi.getAverageFlux(date)
        ap_values.add(tuple(cssi.getAp(date)))
    assert len(ap_values) > 10  # the inputs do change across the span: the check has teeth


def test_weather_table_refuses_inputs_that_vary_inside_a_cell(helpers):
    """Interpolated inputs (CSSI's monthly predictions are read that way) must not be
    tabulated: a source whose flux drifts within the day falls back to itself."""
    from jpype import JImplements, JOverride
    from org.orekit.time import TimeScalesFactory
    from validation.jvm_helpers import tabulated_weather

    start, end, _ = _dates(0)

    @JImplements("org.orekit.models.earth.atmosphere.NRLMSISE00InputParameters")
    class Drifting:
        @JOverride
        def getMinDate(self):
            return start.shiftedBy(-86400.0 * 100)

        @JOverride
        def getMaxDate(self):
            return end.shiftedBy(86400.0 * 100)

        @JOverride
        def getDailyFlux(self, date):
            return 150.0 + date.durationFrom(start) / 86400.0

        @JOverride
        def getAverageFlux(self, date):
            return 150.0

        @JOverride
        def getAp(self, date):
            return [4.0] * 7

    source = Drifting()
    assert tabulated_weather(source, start, end, TimeScalesFactory.getUTC()) is source


def test_memo_sun_and_earth_frame_give_orekit_bits(helpers):
    from org.orekit.bodies import CelestialBodyFactory
    from org.orekit.frames import FramesFactory
    from org.orekit.utils import IERSConventions
    from org.hipparchus.geometry.euclidean.threed import Vector3D
    from validation.jvm_helpers import earth_frame, memo_body

    gcrf = FramesFactory.getGCRF()
    itrf = FramesFactory.getITRF(IERSConventions.IERS_2010, True)
    memo_itrf = earth_frame(gcrf, itrf)
    sun = CelestialBodyFactory.getSun()
    memo_sun = memo_body(sun)
    probe = Vector3D(6.7e6, -1.2e6, 3.3e5)
    _, _, dates = _dates(60)
    for date in dates:
        for frame in [gcrf, itrf, gcrf, gcrf]:  # the repeats are answered from the memo
            assert _xyz(memo_sun.getPosition(date, frame)) == _xyz(sun.getPosition(date, frame))
        for _ in range(2):
            static = gcrf.getStaticTransformTo(memo_itrf, date).transformPosition(probe)
            assert _xyz(static) == _xyz(gcrf.getStaticTransformTo(itrf, date).transformPosition(probe))
            rate = memo_itrf.getKinematicTransformTo(gcrf, date).getRotationRate()
            assert _xyz(rate) == _xyz(itrf.getKinematicTransformTo(gcrf, date).getRotationRate())
        # From another inertial frame the path composes differently: equal to rounding only.
        via = memo_sun.getPosition(date, memo_itrf)
        assert np.allclose(_xyz(via), _xyz(sun.getPosition(date, itrf)), rtol=1e-14, atol=0.0)


def test_memos_are_per_thread(helpers):
    from org.orekit.bodies import CelestialBodyFactory
    from org.orekit.frames import FramesFactory
    from validation.jvm_helpers import memo_body

    gcrf = FramesFactory.getGCRF()
    sun = CelestialBodyFactory.getSun()
    memo_sun = memo_body(sun)
    _, _, dates = _dates(200, seed=3)
    errors = []

    def ask(sub):
        for date in sub:
            if _xyz(memo_sun.getPosition(date, gcrf)) != _xyz(sun.getPosition(date, gcrf)):
                errors.append(date)

    workers = [threading.Thread(target=ask, args=(dates[k::2],)) for k in range(2)]
    for w in workers:
        w.start()
    for w in workers:
        w.join()
    assert not errors


def test_constant_atmosphere_matches_flat_exponential(helpers):
    from org.hipparchus.geometry.euclidean.threed import Vector3D
    from org.orekit.models.earth.atmosphere import SimpleExponentialAtmosphere
    from validation.atmosphere import build_atmosphere
    from validation.forces import environment

    env = environment()
    fast = build_atmosphere(ConstantDensity(mode="constant", rho_kg_m3=3.1e-12), env.earth)
    plain = SimpleExponentialAtmosphere(env.earth, 3.1e-12, 400e3, 1e15)
    assert fast.getClass().getSimpleName() == "DragvalConstantAtmosphere"
    _, _, dates = _dates(20)
    for date in dates[:20]:
        for p in [Vector3D(6.778e6, 0.0, 0.0), Vector3D(1.0e6, -4.0e6, 5.2e6)]:
            assert fast.getDensity(date, p, env.inertial) == pytest.approx(plain.getDensity(date, p, env.inertial),
                                                                            rel=1e-9)
            assert _xyz(fast.getVelocity(date, p, env.inertial)) == \
                _xyz(plain.getVelocity(date, p, env.inertial))


def test_nrlmsise_replay_is_bit_identical_with_and_without_helpers(helpers):
    """End to end: the fast Earth frame, Sun and weather table change no bit of a replay."""
    from validation import runtime
    from validation.atmosphere import build_atmosphere
    from validation.forces import environment
    from validation.replay import propagate_satellite
    from validation.schedule import resolve_profiles
    from validation.timeutil import to_absolute_date
    from conftest import BASE_SCENARIO

    doc = dict(BASE_SCENARIO, duration_days=0.5, truth={"density": {"mode": "variable", "model": "nrlmsise00"}})
    sc = parse_scenario(doc)
    profile = resolve_profiles(sc, Path("."))[0]
    start = to_absolute_date(sc.epoch_utc)
    end = start.shiftedBy(sc.duration_days * 86400.0)

    def run():
        env = environment()
        atm = build_atmosphere(sc.truth.density[0], env.earth, sun=env.sun, span=(start, end, env.utc))
        return env, propagate_satellite(sc, 0, profile, atm, env, weather_step_s=10800.0)

    fast_env, fast = run()
    runtime._runtime = dataclasses.replace(helpers, compiled_helpers=False)
    try:
        plain_env, plain = run()
    finally:
        runtime._runtime = helpers
    assert fast_env.sun.getClass().getSimpleName() == "DragvalMemoBody"
    assert plain_env.sun.getClass().getSimpleName() != "DragvalMemoBody"
    np.testing.assert_array_equal(fast, plain)


def test_scheduled_drag_gives_time_span_drag_bits(helpers):
    """DragvalScheduledDrag against Orekit's TimeSpanDragForce on a schedule with 24 switches
    (one at the run's end, which both leave out): the same bits, NRLMSISE-00 included."""
    from validation import jvm_helpers
    from validation.atmosphere import build_atmosphere
    from validation.forces import environment
    from validation.replay import propagate_satellite
    from validation.schedule import resolve_profiles
    from conftest import BASE_SCENARIO

    intervals = [{"satellite": 0, "start_utc": f"2014-02-11T{h:02d}:00:00Z", "end_utc": f"2014-02-11T{h + 1:02d}:00:00Z"}
                 for h in range(0, 24, 2)]
    doc = dict(BASE_SCENARIO, duration_days=1, truth={"density": {"mode": "variable", "model": "nrlmsise00"}},
               schedule={"kind": "intervals", "intervals": intervals})
    sc = parse_scenario(doc)
    profile = resolve_profiles(sc, Path("."))[0]
    assert len(profile.switch_s) == 24
    env = environment()
    atm = build_atmosphere(sc.truth.density[0], env.earth, sun=env.sun)
    fast = propagate_satellite(sc, 0, profile, atm, env, weather_step_s=10800.0)
    real = jvm_helpers.scheduled_drag
    jvm_helpers.scheduled_drag = lambda *args: None
    try:
        plain = propagate_satellite(sc, 0, profile, atm, env, weather_step_s=10800.0)
    finally:
        jvm_helpers.scheduled_drag = real
    np.testing.assert_array_equal(fast, plain)
    # the schedule shows in the result: satellite 0 decays faster than with no switching at all
    nominal = resolve_profiles(parse_scenario(dict(doc, schedule={"kind": "nominal"})), Path("."))[0]
    quiet = propagate_satellite(sc, 0, nominal, atm, env, weather_step_s=10800.0)
    from validation.sampling import COLUMNS

    sma = list(COLUMNS).index("sma_m")
    assert fast[-1, sma] < quiet[-1, sma] - 1.0
