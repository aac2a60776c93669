"""The Java speed-ups against the plain Orekit objects they stand in for: the same bits, or for
the tabulated ephemerides and field, differences far below anything a replay resolves."""

import dataclasses
import random
import threading
from pathlib import Path

import numpy as np
import pytest

from validation.config.scenario import parse_scenario
from validation.orekit.space_weather import WeatherGrid, weather_grid
from validation.orekit.spec import DensitySpec
from validation.runs.specs import density_spec

SPAN = ("2014-02-09T00:00:00Z", "2014-02-14T00:00:00Z")


@pytest.fixture(scope="module")
def helpers(orekit):
    if not orekit.compiled_helpers:
        pytest.skip("the Java helpers are off here (runtime.py: stale jar and no javac)")
    return orekit


def _xyz(v):
    return (v.getX(), v.getY(), v.getZ())


def _dates(n, seed=7, span=SPAN):
    """Random dates in `span`, every UTC 3-hour cell boundary, and points a hair either side of it."""
    from org.orekit.time import AbsoluteDate, DateComponents, TimeComponents, TimeScalesFactory

    from validation.config.timeutil import parse_utc, to_absolute_date

    utc = TimeScalesFactory.getUTC()
    start, end = (to_absolute_date(parse_utc(s)) for s in span)
    span_s = end.durationFrom(start)
    rng = random.Random(seed)
    dates = [start.shiftedBy(rng.uniform(0.0, span_s)) for _ in range(n)]
    first = start.getComponents(utc).getDate()
    for k in range(int(span_s // 10800)):
        day, cell = divmod(k, 8)
        edge = AbsoluteDate(DateComponents(first, day), TimeComponents(cell * 3, 0, 0.0), utc)
        dates += [edge, edge.shiftedBy(-1e-9), edge.shiftedBy(1e-9)]
    return start, end, dates


def _span_dates(days, n, seed):
    from org.orekit.time import AbsoluteDate, TimeScalesFactory

    start = AbsoluteDate(2014, 2, 11, 0, 0, 0.0, TimeScalesFactory.getUTC())
    rng = random.Random(seed)
    return sorted((start.shiftedBy(rng.uniform(0.0, days * 86400.0)) for _ in range(n)),
                  key=lambda d: d.durationFrom(start))


# The table covers 2015-06-29 and 06-30, whose last cell holds the leap second 23:59:60. It cannot
# cover 07-01: CSSI's 24-hour Ap means there are not constant over a UTC cell after the leap, so the
# table refuses that day (measured) and the source answers it.
LEAP_SPAN = ("2015-06-28T00:00:00Z", "2015-07-01T12:00:00Z")


@pytest.mark.parametrize("span", [SPAN, LEAP_SPAN], ids=["2014-02", "leap-second"])
def test_weather_table_reproduces_cssi_exactly(helpers, span):
    """Also across a leap second, where the table counts UTC clock time (the other days use
    elapsed time, the same numbers)."""
    from org.orekit.time import AbsoluteDate, TimeScalesFactory

    from validation.orekit.helpers import tabulated_weather
    from validation.orekit.space_weather import space_weather

    cssi = space_weather(DensitySpec("nrlmsise00"))
    start, end, dates = _dates(400, span=span)
    if span == LEAP_SPAN:
        utc = TimeScalesFactory.getUTC()
        leap = AbsoluteDate(2015, 6, 30, 23, 59, 60.5, utc)
        dates += [leap, AbsoluteDate(2015, 6, 30, 21, 0, 0.0, utc).shiftedBy(10800.0),  # = 23:59:60
                  AbsoluteDate(2015, 7, 1, 0, 0, 0.0, utc).shiftedBy(-1e-9)]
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

    from validation.orekit.helpers import tabulated_weather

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


def test_tabulated_earth_frame_follows_orekit_itrf(helpers):
    """Interpolated between exact transforms 600 s apart, over 71 days: the orientation within
    1e-10 rad of Orekit's ITRF (measured 7e-12, i.e. 0.05 mm at 6700 km: the rounding jitter of
    Orekit's Earth rotation angle, the same with nodes 60 s apart), the rotation rate
    within 1e-14 rad/s, and a GCRF velocity maps to the same Earth-fixed one within 1e-6 m/s."""
    from org.hipparchus.geometry.euclidean.threed import Rotation, Vector3D
    from org.orekit.frames import FramesFactory
    from org.orekit.utils import IERSConventions, PVCoordinates

    from validation.orekit.helpers import earth_frame

    c = IERSConventions.IERS_2010
    gcrf, itrf = FramesFactory.getGCRF(), FramesFactory.getITRF(c, True)
    table = earth_frame(gcrf, FramesFactory.getCIRF(c, True), FramesFactory.getTIRF(c, True), itrf)
    pv = PVCoordinates(Vector3D(6.7e6, -1.2e6, 3.3e5), Vector3D(120.0, 7500.0, -900.0))
    angle = rate = velocity = 0.0
    for date in _span_dates(71, 1500, seed=13):
        exact, tab = gcrf.getKinematicTransformTo(itrf, date), gcrf.getKinematicTransformTo(table, date)
        angle = max(angle, Rotation.distance(exact.getRotation(), tab.getRotation()))
        rate = max(rate, exact.getRotationRate().subtract(tab.getRotationRate()).getNorm())
        velocity = max(velocity, exact.transformOnlyPV(pv).getVelocity()
                       .subtract(tab.transformOnlyPV(pv).getVelocity()).getNorm())
        static = gcrf.getStaticTransformTo(table, date).transformPosition(pv.getPosition())
        assert _xyz(static) == _xyz(tab.transformPosition(pv.getPosition()))  # one transform a date
    assert 0.0 < angle < 1e-10
    assert rate < 1e-14
    assert velocity < 1e-6


def test_tabulated_earth_frame_composes_its_rotations_as_orekit_does_bit_for_bit(helpers):
    """The frame writes out in doubles what composing its three interpolated transforms with
    Orekit's KinematicTransform.compose computes (interpolateByOrekit): the same bits of the
    rotation, its rate, and the (zero) translation and velocity, over 71 days."""
    from java.lang import Double
    from org.orekit.frames import FramesFactory
    from org.orekit.utils import IERSConventions

    from validation.orekit.helpers import earth_frame

    c = IERSConventions.IERS_2010
    gcrf, itrf = FramesFactory.getGCRF(), FramesFactory.getITRF(c, True)
    provider = earth_frame(gcrf, FramesFactory.getCIRF(c, True), FramesFactory.getTIRF(c, True),
                           itrf).getTransformProvider()

    def bits(t):
        r = t.getRotation()
        values = [r.getQ0(), r.getQ1(), r.getQ2(), r.getQ3()]
        for v in (t.getRotationRate(), t.getTranslation(), t.getVelocity()):
            values += [v.getX(), v.getY(), v.getZ()]
        return [Double.doubleToRawLongBits(x) for x in values]

    dates = _span_dates(71, 1500, seed=17)
    assert all(bits(provider.getKinematicTransform(d)) == bits(provider.interpolateByOrekit(d))
               for d in dates)


@pytest.mark.parametrize("name, tolerance_m", [("Sun", 0.01), ("Moon", 1e-3)])
def test_tabulated_body_follows_the_ephemeris(helpers, name, tolerance_m):
    """Quintic Hermite between hourly JPL nodes, over 71 days in GCRF and in ITRF (where
    NRLMSISE-00 asks for the Sun): within 1 cm of the Sun's exact 1.5e11 m (measured 6 mm,
    the ephemeris' own segment joins) and 1 mm of the Moon's; exact on the nodes."""
    from org.orekit.bodies import CelestialBodyFactory
    from org.orekit.frames import FramesFactory
    from org.orekit.time import AbsoluteDate
    from org.orekit.utils import IERSConventions

    from validation.orekit.helpers import tabulated_body

    gcrf = FramesFactory.getGCRF()
    itrf = FramesFactory.getITRF(IERSConventions.IERS_2010, True)
    body = CelestialBodyFactory.getBody(name.upper() if name == "Sun" else name)
    table = tabulated_body(body, gcrf)
    worst = 0.0
    for date in _span_dates(71, 1500, seed=11):
        for frame in (gcrf, itrf):
            worst = max(worst, table.getPosition(date, frame).subtract(body.getPosition(date, frame)).getNorm())
    assert 0.0 < worst < tolerance_m
    node = AbsoluteDate.J2000_EPOCH.shiftedBy(3600.0 * 123456)
    assert _xyz(table.getPosition(node, gcrf)) == _xyz(body.getPosition(node, gcrf))


def test_tabulated_field_follows_eigen6s(helpers):
    """Linear interpolation between hourly snapshots of the time-variable 10 x 10 field: within
    1e-16 of every exact normalized coefficient, while C20 itself moves by 2.4e-11 in 71 days."""
    from org.orekit.forces.gravity.potential import GravityFieldFactory

    from validation.orekit.helpers import tabulated_field

    exact = GravityFieldFactory.getNormalizedProvider(10, 10)
    table = tabulated_field(exact)
    dates = _span_dates(71, 200, seed=5)
    worst = 0.0
    for date in dates:
        a, b = exact.onDate(date), table.onDate(date)
        for n in range(11):
            for m in range(n + 1):
                worst = max(worst, abs(a.getNormalizedCnm(n, m) - b.getNormalizedCnm(n, m)),
                            abs(a.getNormalizedSnm(n, m) - b.getNormalizedSnm(n, m)))
    assert worst < 1e-16
    drift = exact.onDate(dates[-1]).getNormalizedCnm(2, 0) - exact.onDate(dates[0]).getNormalizedCnm(2, 0)
    assert abs(drift) > 1e-12  # the field does vary: interpolating a constant would prove nothing


def test_gravity_field_takes_the_tabulated_frame_directly(helpers):
    """DragvalGravityField against Orekit's Holmes-Featherstone on the same tabulated frame and
    10 x 10 field: the same acceleration but for the rounding of the transform's inverse and of
    the gradient's sum (next test), in GCRF (the frame provider's transform) and in EME2000 (the
    tree)."""
    from org.orekit.forces.gravity import HolmesFeatherstoneAttractionModel
    from org.orekit.forces.gravity.potential import GravityFieldFactory
    from org.orekit.frames import FramesFactory
    from org.orekit.orbits import KeplerianOrbit, PositionAngleType
    from org.orekit.propagation import SpacecraftState

    from validation.orekit.forces import environment
    from validation.orekit.helpers import gravity_field, tabulated_field

    env = environment()
    field = tabulated_field(GravityFieldFactory.getNormalizedProvider(10, 10))
    body = env.earth.getBodyFrame()
    fast, plain = gravity_field(body, field), HolmesFeatherstoneAttractionModel(body, field)
    assert fast.getClass().getSimpleName() == "DragvalGravityField"
    mu = field.getMu()
    rng = random.Random(13)
    worst = {}
    for frame in (env.inertial, FramesFactory.getEME2000()):
        for date in _span_dates(5, 150, seed=13):
            orbit = KeplerianOrbit(rng.uniform(6.6e6, 7.4e6), rng.uniform(0.0, 0.05), rng.uniform(0.0, 3.1),
                                   rng.uniform(0.0, 6.2), rng.uniform(0.0, 6.2), rng.uniform(0.0, 6.2),
                                   PositionAngleType.TRUE, frame, date, mu)
            state = SpacecraftState(orbit)
            a, b = (np.array(_xyz(m.acceleration(state, m.getParameters(date)))) for m in (fast, plain))
            name = frame.getName()
            worst[name] = max(worst.get(name, 0.0), float(np.linalg.norm(a - b) / np.linalg.norm(b)))
    assert max(worst.values()) < 1e-14, worst


def test_gravity_gradient_in_cartesian_form_is_holmes_featherstones(helpers):
    """DragvalGravityField's gradient (the Holmes-Featherstone sum in Cartesian form, no angles)
    against Orekit's HolmesFeatherstoneAttractionModel.gradient on the same 10 x 10 time-variable
    field: within 1e-14 of it from 100 km up to beyond GEO, at every latitude and within 1e-9
    rad of both poles, on dates over the run span (measured: 1.9e-15)."""
    from org.hipparchus.geometry.euclidean.threed import Vector3D
    from org.orekit.forces.gravity import HolmesFeatherstoneAttractionModel
    from org.orekit.forces.gravity.potential import GravityFieldFactory

    from validation.orekit.forces import environment
    from validation.orekit.helpers import gravity_field, tabulated_field

    env = environment()
    field = tabulated_field(GravityFieldFactory.getNormalizedProvider(10, 10))
    body = env.earth.getBodyFrame()
    fast, plain = gravity_field(body, field), HolmesFeatherstoneAttractionModel(body, field)
    mu = field.getMu()
    rng = np.random.default_rng(5)
    worst, near_pole = 0.0, 0
    for k, date in enumerate(_span_dates(20, 150, seed=5) * 50):
        r = 6.478e6 + 10 ** rng.uniform(4.0, 7.6)
        u = rng.normal(size=3)
        if k % 10 == 0:
            u = np.array([1e-9 * rng.normal(), 1e-9 * rng.normal(), rng.choice([-1.0, 1.0])])
            near_pole += 1
        p = Vector3D(*(r * u / np.linalg.norm(u)))
        a, b = (np.array(m.gradient(date, p, mu)) for m in (fast, plain))
        worst = max(worst, float(np.linalg.norm(a - b) / np.linalg.norm(b)))
    assert near_pole >= 100
    assert worst < 1e-14, worst


def test_fast_nrlmsise_reads_the_weather_table_as_orekit_reads_cssi(helpers):
    """Our NRLMSISE-00 on the tabulated weather, which hands it both fluxes and the daily Ap from
    one lookup, against Orekit's NRLMSISE00 on CSSI itself: the same density to rounding, on
    every 3-hour cell edge of the table and a day beyond it either side (the source answers)."""
    from org.orekit.models.earth.atmosphere import NRLMSISE00
    from org.orekit.time import TimeScalesFactory

    from validation.orekit.forces import environment
    from validation.orekit.helpers import nrlmsise00, tabulated_weather
    from validation.orekit.space_weather import space_weather

    env = environment()
    cssi = space_weather(DensitySpec("nrlmsise00"))
    start, end, dates = _dates(200)
    table = tabulated_weather(cssi, start.shiftedBy(86400.0), end.shiftedBy(-86400.0), TimeScalesFactory.getUTC())
    assert table.getClass().getSimpleName() == "DragvalWeather"
    fast, exact = nrlmsise00(table, env.sun, env.earth), NRLMSISE00(cssi, env.sun, env.earth)
    rng = random.Random(17)
    worst, densities = 0.0, set()
    for date in dates:
        p = _inertial_point(env, date, rng.uniform(-80.0, 80.0), rng.uniform(-180.0, 180.0), 400e3)
        want = exact.getDensity(date, p, env.inertial)
        worst = max(worst, abs(fast.getDensity(date, p, env.inertial) - want) / want)
        densities.add(round(want, 15))
    assert worst < 1e-13
    assert len(densities) > 100


def _two_threads(n: int, value) -> list:
    """[value(i) for i in range(n)], the even i asked by one thread and the odd by another, at
    once."""
    got = {}

    def ask(k):
        for i in range(k, n, 2):
            got[i] = value(i)

    workers = [threading.Thread(target=ask, args=(k,)) for k in range(2)]
    for w in workers:
        w.start()
    for w in workers:
        w.join()
    return [got[i] for i in range(n)]


def test_tables_are_per_thread(helpers):
    """Two threads walking interleaved dates get what one thread gets: each has its own slots
    over the one shared table of nodes."""
    from org.orekit.bodies import CelestialBodyFactory
    from org.orekit.frames import FramesFactory

    from validation.orekit.helpers import tabulated_body

    gcrf = FramesFactory.getGCRF()
    moon = CelestialBodyFactory.getMoon()
    dates = _span_dates(10, 400, seed=3)
    alone = [_xyz(tabulated_body(moon, gcrf).getPosition(d, gcrf)) for d in dates]
    shared = tabulated_body(moon, gcrf)
    assert _two_threads(len(dates), lambda i: _xyz(shared.getPosition(dates[i], gcrf))) == alone


def test_constant_atmosphere_matches_flat_exponential(helpers):
    from org.hipparchus.geometry.euclidean.threed import Vector3D
    from org.orekit.models.earth.atmosphere import SimpleExponentialAtmosphere

    from validation.orekit.atmosphere import build_atmosphere
    from validation.orekit.forces import environment

    env = environment()
    fast = build_atmosphere(DensitySpec("constant", 3.1e-12), env.earth)
    plain = SimpleExponentialAtmosphere(env.earth, 3.1e-12, 400e3, 1e15)
    assert fast.getClass().getSimpleName() == "DragvalConstantAtmosphere"
    _, _, dates = _dates(20)
    for date in dates[:20]:
        for p in [Vector3D(6.778e6, 0.0, 0.0), Vector3D(1.0e6, -4.0e6, 5.2e6)]:
            assert fast.getDensity(date, p, env.inertial) == pytest.approx(plain.getDensity(date, p, env.inertial),
                                                                            rel=1e-9)
            assert _xyz(fast.getVelocity(date, p, env.inertial)) == \
                _xyz(plain.getVelocity(date, p, env.inertial))


def _nrlmsise_pair():
    from validation.orekit.atmosphere import build_atmosphere
    from validation.orekit.forces import environment

    env = environment()
    fast = build_atmosphere(DensitySpec("nrlmsise00"), env.earth, sun=env.sun)
    assert fast.getClass().getSimpleName() == "DragvalNRLMSISE00"
    return env, fast, fast.getExact()


def _inertial_point(env, date, lat_deg, lon_deg, alt_m):
    import math

    from org.orekit.bodies import GeodeticPoint

    body = env.earth.transform(GeodeticPoint(math.radians(lat_deg), math.radians(lon_deg), alt_m))
    return env.earth.getBodyFrame().getStaticTransformTo(env.inertial, date).transformPosition(body)


def test_fast_nrlmsise_follows_orekit_nrlmsise(helpers):
    """Our NRLMSISE-00 against Orekit's on the same inputs, over solar maximum (2001-2003) and
    minimum (2008-2009) and the Flock epoch, every season, latitude, local time and altitude from
    the spline's top node to 1000 km, and the branches at 160/200/240/250/300/320/450 km: the
    same density to rounding (the angle identities and java.lang.Math differ from Orekit's
    FastMath in the last bits, measured 4e-15); below 123.435 km it is Orekit's model itself."""
    from org.orekit.time import AbsoluteDate, TimeScalesFactory

    env, fast, exact = _nrlmsise_pair()
    utc = TimeScalesFactory.getUTC()
    rng = random.Random(11)
    starts = [AbsoluteDate(y, 1, 1, 0, 0, 0.0, utc) for y in (2001, 2003, 2008, 2014)]
    branches = [h + d for h in (160.0, 200.0, 240.0, 250.0, 300.0, 320.0, 450.0) for d in (-1e-6, 1e-6)]
    worst = 0.0
    for k in range(1500):
        date = rng.choice(starts).shiftedBy(rng.uniform(0.0, 366 * 86400.0))
        alt_km = branches[k] if k < len(branches) else rng.uniform(123.5, 1000.0)
        p = _inertial_point(env, date, rng.uniform(-90.0, 90.0), rng.uniform(-180.0, 180.0), alt_km * 1e3)
        want = exact.getDensity(date, p, env.inertial)
        worst = max(worst, abs(fast.getDensity(date, p, env.inertial) - want) / want)
    assert worst < 1e-13
    for alt_km in (90.0, 110.0, 123.0):  # below the fast path: Orekit's own numbers
        p = _inertial_point(env, starts[3], 30.0, 10.0, alt_km * 1e3)
        assert fast.getDensity(starts[3], p, env.inertial) == exact.getDensity(starts[3], p, env.inertial)


def test_fast_nrlmsise_air_velocity_is_orekits_bit_for_bit(helpers):
    """getVelocity inverts the Earth frame's transform in place (no inverse transform built):
    the same bits as Orekit's getInverse().transformOnlyPV, at dates across nodes, with and
    without a density call at the same date before it (the per-thread memo)."""
    from org.orekit.time import AbsoluteDate, TimeScalesFactory

    env, fast, _ = _nrlmsise_pair()
    rng = random.Random(17)
    start = AbsoluteDate(2014, 2, 11, 0, 0, 0.0, TimeScalesFactory.getUTC())
    for k in range(400):
        date = start.shiftedBy(rng.uniform(0.0, 30 * 86400.0))
        p = _inertial_point(env, date, rng.uniform(-90.0, 90.0), rng.uniform(-180.0, 180.0),
                            rng.uniform(124e3, 800e3))
        if k % 2:
            fast.getDensity(date, p, env.inertial)
        assert _xyz(fast.getVelocity(date, p, env.inertial)) == \
            _xyz(fast.velocityByOrekit(date, p, env.inertial))


def test_fast_nrlmsise_gives_the_same_bits_in_any_order_and_from_two_threads(helpers):
    """Each thread reuses one evaluation point (DragvalNRLMSISE00.LastTransform): nothing of an
    evaluation may leak into the next, across the branches that set up the lower thermosphere's
    spline (below 300 km) and those that do not, nor between threads."""
    from org.orekit.time import AbsoluteDate, TimeScalesFactory

    env, fast, _ = _nrlmsise_pair()
    rng = random.Random(5)
    start = AbsoluteDate(2014, 2, 11, 0, 0, 0.0, TimeScalesFactory.getUTC())
    points = []
    for _ in range(300):
        date = start.shiftedBy(rng.uniform(0.0, 20 * 86400.0))
        points.append((date, _inertial_point(env, date, rng.uniform(-90.0, 90.0),
                                             rng.uniform(-180.0, 180.0), rng.uniform(124e3, 500e3))))
    forward = [fast.getDensity(d, p, env.inertial) for d, p in points]
    backward = [fast.getDensity(d, p, env.inertial) for d, p in reversed(points)][::-1]
    assert forward == backward
    assert _two_threads(len(points), lambda i: fast.getDensity(*points[i], env.inertial)) == forward


def test_fast_nrlmsise_refuses_dates_outside_the_space_weather(helpers):
    import jpype
    from org.orekit.time import AbsoluteDate, TimeScalesFactory

    env, fast, _ = _nrlmsise_pair()
    date = AbsoluteDate(1900, 1, 1, 0, 0, 0.0, TimeScalesFactory.getUTC())
    with pytest.raises(jpype.JException, match="solar activity"):
        fast.getDensity(date, _inertial_point(env, date, 0.0, 0.0, 4e5), env.inertial)


def _with_orekits_flux(monkeypatch):
    """Orekit's light-flux model for the rest of the test: helpers.conical_flux is told of no
    integrator, so it does not resolve the penumbra (DragvalConicalFlux)."""
    from validation.orekit import helpers as jvm_helpers

    flux = jvm_helpers.conical_flux
    monkeypatch.setattr(jvm_helpers, "conical_flux", lambda *args: flux(*args[:-1], None))


def _without_stops(monkeypatch):
    """No stops before the weather's jumps for the rest of the test (only our DP853 stops: a
    step sequence of its own, the stops' own test)."""
    from validation.orekit import helpers as jvm_helpers

    monkeypatch.setattr(jvm_helpers, "stop_at", lambda *args, **kwargs: False)


def test_nrlmsise_replay_with_and_without_helpers(helpers, monkeypatch):
    """End to end, half a day of NRLMSISE-00: the tabulated frame, Sun, Moon and field change bits
    and with them the integrator's step sequence, so the replay moves at the level of the
    integrator's own 1e-4 m tolerance per step (measured 1.0e-6 m), not at the level of the
    tables' errors, which are far smaller. Both with Orekit's light-flux model (ours resolves
    the penumbra, worth 7 cm here) and without stops at the weather's jumps (6 mm here): their
    own tests."""
    from conftest import BASE_SCENARIO

    from validation.config.schedule import resolve_profiles
    from validation.config.timeutil import to_absolute_date
    from validation.orekit import runtime
    from validation.orekit.atmosphere import build_atmosphere
    from validation.orekit.forces import environment
    from validation.runs.replay import propagate_satellite

    # no drag switches either: ours latch the span, Orekit's choose it by date (their own test)
    doc = dict(BASE_SCENARIO, duration_days=0.5, truth={"density": {"mode": "variable", "model": "nrlmsise00"}},
               schedule={"kind": "nominal"})
    sc = parse_scenario(doc)
    profile = resolve_profiles(sc, Path("."))[0]
    start = to_absolute_date(sc.epoch_utc)
    end = start.shiftedBy(sc.duration_days * 86400.0)

    def run():
        env = environment()
        atm = build_atmosphere(density_spec(sc.truth.density[0]), env.earth, sun=env.sun, span=(start, end, env.utc))
        return env, propagate_satellite(sc, 0, profile, atm, env, weather=WeatherGrid(10800.0))

    _with_orekits_flux(monkeypatch)
    _without_stops(monkeypatch)
    fast_env, fast = run()
    runtime._runtime = dataclasses.replace(helpers, compiled_helpers=False)
    try:
        plain_env, plain = run()
    finally:
        runtime._runtime = helpers
    assert fast_env.sun.getClass().getSimpleName() == "DragvalTabulatedBody"
    assert plain_env.sun.getClass().getSimpleName() != "DragvalTabulatedBody"
    from validation.orekit.sampling import COLUMNS

    xyz = [list(COLUMNS).index(c) for c in ("x_m", "y_m", "z_m")]
    moved = np.linalg.norm(fast[:, xyz] - plain[:, xyz], axis=1)
    assert moved.max() < 1e-4


def _nrlmsise_day(tolerance_m: float, schedule: dict, plain=(), days: float = 1.0) -> np.ndarray:
    """Satellite 0's rows over `days` of NRLMSISE-00, the atmosphere built as a run builds it
    (tabulated Sun and weather); `plain` names helpers (attributes of validation.orekit.helpers)
    that give way to Orekit's own integration, e.g. "scheduled_drag"."""
    from conftest import BASE_SCENARIO

    from validation.config.schedule import resolve_profiles
    from validation.config.timeutil import to_absolute_date
    from validation.orekit import helpers as jvm_helpers
    from validation.orekit.atmosphere import build_atmosphere
    from validation.orekit.forces import environment
    from validation.runs.replay import propagate_satellite

    truth = {"density": {"mode": "variable", "model": "nrlmsise00"},
             "integrator": {"position_tolerance_m": tolerance_m, "min_step_s": 1e-6}}
    sc = parse_scenario(dict(BASE_SCENARIO, duration_days=days, truth=truth, schedule=schedule))
    profile = resolve_profiles(sc, Path("."))[0]
    env = environment()
    start = to_absolute_date(sc.epoch_utc)
    atm = build_atmosphere(density_spec(sc.truth.density[0]), env.earth, sun=env.sun,
                           span=(start, start.shiftedBy(days * 86400.0), env.utc))
    kept = {name: getattr(jvm_helpers, name) for name in plain}
    for name in plain:
        setattr(jvm_helpers, name, lambda *args: None)
    try:
        return propagate_satellite(sc, 0, profile, atm, env, weather=weather_grid(density_spec(sc.truth.density[0])))
    finally:
        for name, value in kept.items():
            setattr(jvm_helpers, name, value)


def _apart(a: np.ndarray, b: np.ndarray) -> float:
    from validation.orekit.sampling import COLUMNS

    xyz = [list(COLUMNS).index(c) for c in ("x_m", "y_m", "z_m")]
    return float(np.linalg.norm(a[:, xyz] - b[:, xyz], axis=1).max())


def test_scheduled_drag_latches_spans_closer_to_convergence_than_time_span_drag(helpers):
    """DragvalScheduledDrag against Orekit's TimeSpanDragForce on a schedule with 24 switches
    (one at the run's end, which both leave out), NRLMSISE-00, one day. Tight, both give one
    trajectory; at the default 1e-4 m ours is closer to it, because the step that straddles a
    switch is integrated with the drag in force at its start (TimeSpanDragForce evaluates the
    stages past the switch with the new drag, and the state interpolated at the switch carries
    the jump)."""
    from validation.orekit.sampling import COLUMNS

    intervals = [{"satellite": 0, "start_utc": f"2014-02-11T{h:02d}:00:00Z", "end_utc": f"2014-02-11T{h + 1:02d}:00:00Z"}
                 for h in range(0, 24, 2)]
    switching = {"kind": "intervals", "intervals": intervals}
    # measured: the two tight runs 1.2 mm apart; at 1e-4 m ours 0.064 m, Orekit's 4.7 m off
    # (0.030 / 10.6 m while the shadow's detectors also fired on the day side)
    truth = _nrlmsise_day(1e-8, switching)
    assert _apart(truth, _nrlmsise_day(1e-8, switching, plain=["scheduled_drag"])) < 5e-3
    fast = _nrlmsise_day(1e-4, switching)
    plain = _nrlmsise_day(1e-4, switching, plain=["scheduled_drag"])
    assert _apart(fast, truth) < 0.04 * _apart(plain, truth)
    # the schedule shows in the result: satellite 0 decays faster than with no switching at all
    quiet = _nrlmsise_day(1e-4, {"kind": "nominal"})
    sma = list(COLUMNS).index("sma_m")
    assert fast[-1, sma] < quiet[-1, sma] - 1.0


def _nrlmsise_case(days: float, **extra):
    """One satellite of BASE_SCENARIO (with `extra`) in NRLMSISE-00 for `days`: the scenario, its
    first profile, the environment and the atmosphere."""
    from conftest import BASE_SCENARIO

    from validation.config.schedule import resolve_profiles
    from validation.orekit.atmosphere import build_atmosphere
    from validation.orekit.forces import environment

    doc = dict(BASE_SCENARIO, duration_days=days, **extra,
               truth={"density": {"mode": "variable", "model": "nrlmsise00"}})
    sc = parse_scenario(doc)
    env = environment()
    atm = build_atmosphere(density_spec(sc.truth.density[0]), env.earth, sun=env.sun)
    return sc, resolve_profiles(sc, Path("."))[0], env, atm


def _record(monkeypatch, module, name: str) -> list:
    """`module.name` replaced by the same factory keeping what it builds: the list of those."""
    built, real = [], getattr(module, name)

    def keep(*args):
        built.append(real(*args))
        return built[-1]

    monkeypatch.setattr(module, name, keep)
    return built


def test_lazy_dense_output_gives_hipparchus_bits_with_fewer_evaluations(helpers, monkeypatch):
    """DragvalDormandPrince853 against Hipparchus's DormandPrince853Integrator over a day of
    NRLMSISE-00 with eclipses, a weather grid, drag switches and 300 s samples: the same bits,
    while the three dense-output stages are skipped on the steps nothing interpolates."""
    from org.hipparchus.ode.nonstiff import DormandPrince853Integrator

    from validation.orekit import helpers as jvm_helpers
    from validation.orekit import propagation
    from validation.runs.replay import propagate_satellite

    intervals = [{"satellite": 0, "start_utc": "2014-02-11T03:00:00Z", "end_utc": "2014-02-11T09:30:00Z"}]
    sc, profile, env, atm = _nrlmsise_case(1, sample_step_s=300.0,
                                           schedule={"kind": "intervals", "intervals": intervals})
    built = _record(monkeypatch, propagation, "integrator")
    # The same light-flux model in both runs (ours would resolve the penumbra with our DP853),
    # and the same steps at the weather's jumps.
    _with_orekits_flux(monkeypatch)
    _without_stops(monkeypatch)
    lazy = propagate_satellite(sc, 0, profile, atm, env, weather=WeatherGrid(10800.0))
    monkeypatch.setattr(jvm_helpers, "dormand_prince_853",
                        lambda *args: DormandPrince853Integrator(*map(float, args[:2]), *args[2:]))
    eager = propagate_satellite(sc, 0, profile, atm, env, weather=WeatherGrid(10800.0))
    assert [b.getClass().getSimpleName() for b in built] == ["DragvalDormandPrince853",
                                                              "DormandPrince853Integrator"]
    np.testing.assert_array_equal(lazy, eager)
    n_lazy, n_eager = (b.getEvaluations() for b in built)
    # three evaluations saved on each step nothing interpolates (measured 312 of 7,216)
    saved = n_eager - n_lazy
    assert saved > 0.03 * n_eager and saved % 3 == 0


def test_fixed_parameters_give_the_models_bits(helpers, monkeypatch):
    """Forces reading their drivers once (DragvalFixedParameters) against the plain models over
    half a day with SRP eclipses and NRLMSISE-00: the same bits; and a driver changed after
    wrapping is followed, not frozen."""
    from validation.orekit import helpers as jvm_helpers
    from validation.runs.replay import propagate_satellite

    sc, profile, env, atm = _nrlmsise_case(0.5)
    wrapped = _record(monkeypatch, jvm_helpers, "fixed_parameters")
    fixed = propagate_satellite(sc, 0, profile, atm, env, weather=WeatherGrid(10800.0))
    assert {f.getClass().getSimpleName() for f in wrapped} == {"DragvalFixedParameters"}
    assert len(wrapped) == 4  # 10 x 10 field, Sun, Moon, SRP
    monkeypatch.setattr(jvm_helpers, "fixed_parameters", lambda force: force)
    plain = propagate_satellite(sc, 0, profile, atm, env, weather=WeatherGrid(10800.0))
    np.testing.assert_array_equal(fixed, plain)

    import jpype
    from org.orekit.orbits import KeplerianOrbit, PositionAngleType
    from org.orekit.propagation import SpacecraftState
    from org.orekit.propagation.numerical import TimeDerivativesEquations
    from org.orekit.time import AbsoluteDate, TimeScalesFactory
    from org.orekit.utils import Constants

    @jpype.JImplements(TimeDerivativesEquations)
    class Adder:
        def __init__(self):
            self.acc = None

        @jpype.JOverride
        def addKeplerContribution(self, mu):
            pass

        @jpype.JOverride
        def addNonKeplerianAcceleration(self, gamma):
            self.acc = _xyz(gamma)

        @jpype.JOverride
        def addMassDerivative(self, q):
            pass

    date = AbsoluteDate(2014, 2, 11, 6, 0, 0.0, TimeScalesFactory.getUTC())
    state = SpacecraftState(KeplerianOrbit(6.778e6, 0.001, 0.9, 0.0, 0.0, 0.3, PositionAngleType.TRUE,
                                           env.inertial, date, Constants.EIGEN5C_EARTH_MU)).withMass(4.0)

    def contribution(force):
        adder = Adder()
        force.addContribution(state, adder)
        return adder.acc

    srp = wrapped[3]
    model = srp.getUnderlyingModel()
    before = contribution(srp)
    assert before == contribution(model)
    driver = srp.getParametersDrivers()[0]
    driver.setValue(driver.getValue() * 1.5)
    assert contribution(srp) == contribution(model) != before


def _shadow_replay(days, tolerance_m, resolved, monkeypatch):
    """One satellite, constant density, the full truth model (SRP with the conical shadow),
    DP853 equinoctial at `tolerance_m`: its samples, with the penumbra resolved
    (DragvalConicalFlux) or Orekit's light-flux model as it is."""
    from conftest import BASE_SCENARIO

    from validation.config.schedule import resolve_profiles
    from validation.orekit import helpers as jvm_helpers
    from validation.orekit.atmosphere import build_atmosphere
    from validation.orekit.forces import environment
    from validation.runs.replay import propagate_satellite

    real = jvm_helpers.conical_flux
    built = []

    def keep(*args):
        built.append(real(*args[:-1], args[-1] if resolved else None))
        return built[-1]

    doc = dict(BASE_SCENARIO, duration_days=days, sample_step_s=3600.0, fleet={"count": 1, "orbit": {
        "altitude_km": 400, "inclination_deg": 51.6}}, truth={"density": {"mode": "constant"}, "integrator": {
            "type": "dormand_prince_853", "orbit_type": "equinoctial", "position_tolerance_m": tolerance_m,
            "min_step_s": 1e-6}})
    sc = parse_scenario(doc)
    profile = resolve_profiles(sc, Path("."))[0]
    env = environment()
    with monkeypatch.context() as patch:
        patch.setattr(jvm_helpers, "conical_flux", keep)
        rows = propagate_satellite(sc, 0, profile, build_atmosphere(density_spec(sc.truth.density[0]), env.earth),
                                   env)
    assert [f.getClass().getSimpleName() for f in built] == (
        ["DragvalConicalFlux"] if resolved else ["ConicallyShadowedLightFluxModel"])
    return rows


def test_resolved_penumbra_converges_to_orekits_model(helpers, monkeypatch):
    """DragvalConicalFlux integrates Orekit's shadow, not another model: at 1e-9 m both land on
    the same trajectory; at 1e-5 m it is much nearer that trajectory than Orekit's model at the
    same tolerance, whose steps skip the ~9 s penumbra (jvm/DragvalConicalFlux.java)."""
    days = 4.0
    truth = _shadow_replay(days, 1e-9, False, monkeypatch)
    error = {}
    for resolved, tol in ((True, 1e-9), (True, 1e-5), (False, 1e-5)):
        rows = _shadow_replay(days, tol, resolved, monkeypatch)
        error[resolved, tol] = float(np.max(np.linalg.norm(rows[:, 2:5] - truth[:, 2:5], axis=1)))
    # Measured: 0.008 m; 0.17 m against Orekit's model's 1.04 m.
    assert error[True, 1e-9] < 0.05
    assert error[True, 1e-5] < 0.25 * error[False, 1e-5]


def test_steps_stop_before_the_weathers_jumps_and_converge(helpers, monkeypatch):
    """NRLMSISE-00's inputs jump at UTC midnight (the day's F10.7 and Ap) and at UT1 midnight
    (its day of year), 0.14 s apart here. Our DP853 ends a step just before each jump and the
    next 0.1 us after it (no date detector: the step after starts from a derivative taken with
    the new inputs), so no step straddles one. Over 10
    days that keeps 1e-5 m and 3e-6 m closer to a tight run than the same steps ending on the
    jump's event alone (no stops), which interpolate the state at the jump from a step whose
    stages saw both sides."""
    from conftest import BASE_SCENARIO, step_recorder

    import validation.runs.replay as replay
    from validation.config.timeutil import to_absolute_date
    from validation.orekit import helpers as jvm_helpers
    from validation.orekit.space_weather import weather_jumps

    days = 3.0
    quiet = {"kind": "nominal"}
    steps = step_recorder()
    real = replay.propagate_satellite
    monkeypatch.setattr(replay, "propagate_satellite",
                        lambda *a, **k: real(*a, step_handlers=[steps], **k))
    stopped = _nrlmsise_day(1e-5, quiet, days=days)
    monkeypatch.setattr(replay, "propagate_satellite", real)
    start = to_absolute_date(parse_scenario(dict(BASE_SCENARIO)).epoch_utc)
    jumps = [d for dates in weather_jumps(weather_grid(DensitySpec(model="nrlmsise00")), start,
                                          start.shiftedBy(days * 86400.0)) for d in dates]
    assert len(jumps) == 5  # 2 UTC midnights, 3 UT1 ones (the first 0.14 s after the start)
    for jump in jumps:
        # no step straddles it but the 1.1 us one from the stop to the reset
        assert not any(a.compareTo(jump) < 0 < b.compareTo(jump) and b.durationFrom(a) > 2e-6
                       for a, b in steps.spans)
        assert any(0 < jump.durationFrom(b) < 1e-5 for _, b in steps.spans)  # stopped before it
        assert any(0 < b.durationFrom(jump) < 1e-6 for _, b in steps.spans)  # a step end after it
    # Convergence over 10 days, where metres have grown (measured: 0.70 / 0.38 m stopped,
    # 4.5 / 3.4 m not, at 1e-5 / 3e-6 m; the error without stops hardly falls with the tolerance)
    days = 10.0
    truth = _nrlmsise_day(1e-8, quiet, days=days)
    stopped = [_apart(_nrlmsise_day(tol, quiet, days=days), truth) for tol in (1e-5, 3e-6)]
    monkeypatch.setattr(jvm_helpers, "stop_at", lambda *args, **kwargs: False)
    assert _apart(truth, _nrlmsise_day(1e-8, quiet, days=days)) < 0.05
    unstopped = [_apart(_nrlmsise_day(tol, quiet, days=days), truth) for tol in (1e-5, 3e-6)]
    assert max(stopped) < 0.3 * min(unstopped)


def test_day_side_lighting_shortcut_is_orekits_ratio_bit_for_bit(helpers):
    """DragvalConicalFlux answers 1.0 on the day side without Orekit's asin and angle where the
    geometry proves the satellite fully lit (surelyLit); everywhere its light flux equals
    Orekit's ConicallyShadowedLightFluxModel's bit for bit: random states from 100 km above the
    Earth to beyond the Moon, both sides, near the terminator and in the shadow's cones."""
    from org.hipparchus.geometry.euclidean.threed import Vector3D
    from org.orekit.forces.radiation import ConicallyShadowedLightFluxModel
    from org.orekit.orbits import CartesianOrbit
    from org.orekit.propagation import SpacecraftState
    from org.orekit.propagation.events import EventDetectionSettings
    from org.orekit.time import AbsoluteDate, TimeScalesFactory
    from org.orekit.utils import Constants, PVCoordinates

    from validation.orekit import helpers as jvm_helpers
    from validation.orekit.forces import environment

    env = environment()
    re_m, k_ref = Constants.WGS84_EARTH_EQUATORIAL_RADIUS, 4.56e-6
    args = (k_ref, Constants.SUN_RADIUS, env.sun, re_m,
            EventDetectionSettings.getDefaultEventDetectionSettings())
    ours, orekit = jvm_helpers._java("DragvalConicalFlux")(*args), ConicallyShadowedLightFluxModel(*args)
    date = AbsoluteDate(2014, 2, 11, 6, 0, 0.0, TimeScalesFactory.getUTC())
    sun = np.array(_xyz(env.sun.getPosition(date, env.inertial)))
    u_sun = sun / np.linalg.norm(sun)
    rng = np.random.default_rng(7)
    seen = {"lit": 0, "dark": 0, "partial": 0}
    for k in range(3000):
        r = re_m + (10 ** rng.uniform(5.0, 8.7) if k % 3 else rng.uniform(1e5, 2e6))
        d = rng.normal(size=3)
        if k % 4 == 0:  # near the terminator, or on the night side's axis (the cones)
            d = d - (np.dot(d, u_sun) + rng.choice([1e-3, -1e-3, -0.2, -3.0])) * u_sun
        p = r * d / np.linalg.norm(d)
        pv = PVCoordinates(Vector3D(*p), Vector3D(*np.cross(p, [0, 0, 1.0]) / r * 7.5e3))
        state = SpacecraftState(CartesianOrbit(pv, env.inertial, date, env.mu_m3_s2))
        a, b = _xyz(ours.getLightFluxVector(state)), _xyz(orekit.getLightFluxVector(state))
        assert a == b, (k, r, a, b)
        ratio = np.linalg.norm(b) * np.linalg.norm(sun - p) ** 2 / k_ref
        seen["dark" if ratio == 0 else "lit" if ratio > 1 - 1e-12 else "partial"] += 1
    assert seen["lit"] > 1000 and seen["dark"] > 50 and seen["partial"] > 0, seen


def test_shadow_boundaries_have_orekits_night_side_zeros_and_none_by_day(helpers):
    """The eclipse detectors of DragvalConicalFlux (attached to our DP853) are Orekit's cone
    functions on the night side, bit for bit, and negative on the day side, where Orekit's
    double cones turn positive again near the sub-solar point (located events and step ends in
    a smooth force); across the terminator plane they join Orekit's value continuously."""
    from jpype import JArray, JDouble
    from org.hipparchus.geometry.euclidean.threed import Vector3D
    from org.orekit.forces.radiation import ConicallyShadowedLightFluxModel
    from org.orekit.orbits import CartesianOrbit
    from org.orekit.propagation import SpacecraftState
    from org.orekit.propagation.events import EventDetectionSettings
    from org.orekit.time import AbsoluteDate, TimeScalesFactory
    from org.orekit.utils import Constants, PVCoordinates

    from validation.orekit import helpers as jvm_helpers
    from validation.orekit.forces import environment

    env = environment()
    re_m = Constants.WGS84_EARTH_EQUATORIAL_RADIUS
    args = (4.56e-6, Constants.SUN_RADIUS, env.sun, re_m, EventDetectionSettings.getDefaultEventDetectionSettings())
    ours, orekit = jvm_helpers._java("DragvalConicalFlux")(*args), ConicallyShadowedLightFluxModel(*args)
    ours.attach(jvm_helpers.dormand_prince_853(1e-3, 300.0, JArray(JDouble)([1e-6] * 7),
                                               JArray(JDouble)([1e-9] * 7)))
    date = AbsoluteDate(2014, 2, 11, 6, 0, 0.0, TimeScalesFactory.getUTC())
    u_sun = np.array(_xyz(env.sun.getPosition(date, env.inertial)))
    u_sun /= np.linalg.norm(u_sun)

    def state(p):
        pv = PVCoordinates(Vector3D(*p), Vector3D(*np.cross(p, [0, 0, 1.0]) / np.linalg.norm(p) * 7.5e3))
        return SpacecraftState(CartesianOrbit(pv, env.inertial, date, env.mu_m3_s2))

    start = state(-(re_m + 4e5) * u_sun)
    for flux in (ours, orekit):
        flux.init(start, date.shiftedBy(86400.0))
    detectors = [list(f.getEclipseConditionsDetector()) for f in (ours, orekit)]
    assert [d.getClass().getSimpleName() for d in detectors[0]] == ["Boundary", "Boundary"]
    rng = np.random.default_rng(11)
    orekit_positive_by_day = 0
    for k in range(2000):
        r = re_m + rng.uniform(2e5, 2e6)
        d = rng.normal(size=3)
        d /= np.linalg.norm(d)
        if k % 3 == 0:  # near the Sun line on either side, where the cones are
            d = d * 0.3 + rng.choice([1.0, -1.0]) * u_sun
        s = state(r * d / np.linalg.norm(d))
        for mine, theirs in zip(*detectors):
            g_ours, g_orekit = mine.g(s), theirs.g(s)
            if np.dot(d, u_sun) < 0:
                assert g_ours == g_orekit, (k, g_ours, g_orekit)
            else:
                assert g_ours < 0, (k, g_ours)
                orekit_positive_by_day += g_orekit > 0
    assert orekit_positive_by_day > 100
    # continuity across the terminator plane: both sides within 1e-9 of Orekit's night value
    side = np.cross(u_sun, [0, 0, 1.0])
    side /= np.linalg.norm(side)
    for eps in (1e-7, 1e-10):
        night, day = (state((re_m + 4e5) * (side + sign * eps * u_sun)) for sign in (-1, 1))
        for mine, theirs in zip(*detectors):
            assert abs(mine.g(day) - theirs.g(night)) < 1e-6
            assert mine.g(day) < 0 and theirs.g(night) < 0


def test_velocity_columns_are_orekits_jacobian_bit_for_bit(helpers):
    """DragvalNumericalPropagator.velocityColumns against the velocity columns of Orekit's
    d(equinoctial, eccentric longitude)/d(Cartesian), and a/r against Orekit's Keplerian rate of
    the eccentric longitude: the same bits, for orbits from LEO to beyond GEO, eccentricities to
    0.7, retrograde ones, with each cached angle and built from position and velocity."""
    from jpype import JArray, JDouble
    from org.orekit.orbits import EquinoctialOrbit, KeplerianOrbit, PositionAngleType
    from org.orekit.time import AbsoluteDate, TimeScalesFactory
    from org.orekit.utils import Constants

    from validation.orekit import helpers as jvm_helpers
    from validation.orekit.forces import environment

    cls = jvm_helpers._java("DragvalNumericalPropagator")
    env = environment()
    mu = Constants.EIGEN5C_EARTH_MU
    date = AbsoluteDate(2014, 2, 11, 6, 0, 0.0, TimeScalesFactory.getUTC())
    angles = [PositionAngleType.ECCENTRIC, PositionAngleType.TRUE, PositionAngleType.MEAN]
    rng = np.random.default_rng(11)
    for k in range(600):
        e = rng.choice([0.0, 1e-4, 0.01, 0.3, 0.7]) * rng.uniform(0.5, 1.0)
        a = rng.uniform(6.6e6, 4.5e7)
        a = max(a, 6.5e6 / (1 - e))
        i = np.radians(rng.choice([rng.uniform(0, 179.0), 51.6, 97.8, 0.0]))
        kep = KeplerianOrbit(float(a), float(e), float(i), *map(float, rng.uniform(0, 2 * np.pi, 3)),
                             PositionAngleType.MEAN, env.inertial, date, mu)
        if k % 4 == 3:
            orbit = EquinoctialOrbit(kep.getPVCoordinates(), env.inertial, date, mu)
        else:
            orbit = EquinoctialOrbit(kep).withCachedPositionAngleType(angles[k % 3])
        out = JArray(JDouble)(18)
        a_over_r = cls.velocityColumns(orbit, out)
        jac = JArray(JArray(JDouble))([JArray(JDouble)(6) for _ in range(6)])
        orbit.getJacobianWrtCartesian(PositionAngleType.ECCENTRIC, jac)
        assert list(out) == [jac[r][c] for r in range(6) for c in (3, 4, 5)], k
        p_dot = JArray(JDouble)(6)
        orbit.addKeplerContribution(PositionAngleType.ECCENTRIC, mu, p_dot)
        n = np.sqrt(mu / orbit.getA()) / orbit.getA()
        assert p_dot[5] == n * a_over_r, k


def test_numerical_propagator_equations_give_orekits_bits(helpers, monkeypatch):
    """DragvalNumericalPropagator against Orekit's NumericalPropagator over half a day of
    NRLMSISE-00 with eclipses and a drag switch: the same rows bit for bit, on its own equations;
    with Cartesian coordinates (not its case) it runs Orekit's and says so."""
    from org.orekit.orbits import OrbitType
    from org.orekit.propagation.numerical import NumericalPropagator

    from validation.orekit import helpers as jvm_helpers
    from validation.runs.replay import propagate_satellite

    intervals = [{"satellite": 0, "start_utc": "2014-02-11T03:00:00Z", "end_utc": "2014-02-11T07:30:00Z"}]
    sc, profile, env, atm = _nrlmsise_case(0.5, schedule={"kind": "intervals", "intervals": intervals})
    real = jvm_helpers.numerical_propagator
    built = _record(monkeypatch, jvm_helpers, "numerical_propagator")
    ours = propagate_satellite(sc, 0, profile, atm, env, weather=WeatherGrid(10800.0))
    assert built[0].getClass().getSimpleName() == "DragvalNumericalPropagator"
    assert built[0].usedOwnEquations()
    monkeypatch.setattr(jvm_helpers, "numerical_propagator", NumericalPropagator)
    plain = propagate_satellite(sc, 0, profile, atm, env, weather=WeatherGrid(10800.0))
    np.testing.assert_array_equal(ours, plain)

    # another orbit type: Orekit's own equations, the same numbers
    from org.hipparchus.ode.nonstiff import DormandPrince853Integrator
    from org.orekit.forces.gravity import HolmesFeatherstoneAttractionModel
    from org.orekit.forces.gravity.potential import GravityFieldFactory

    start = built[0].getInitialState()
    finals = []
    for make in (real, NumericalPropagator):
        prop = make(DormandPrince853Integrator(1e-3, 300.0, 1e-3, 1e-9))
        prop.setOrbitType(OrbitType.CARTESIAN)
        prop.setInitialState(start)
        prop.addForceModel(HolmesFeatherstoneAttractionModel(
            env.earth.getBodyFrame(), GravityFieldFactory.getNormalizedProvider(4, 4)))
        finals.append(_xyz(prop.propagate(start.getDate().shiftedBy(3000.0)).getPosition()))
        if make is real:
            assert not prop.usedOwnEquations()
    assert finals[0] == finals[1]


def test_eckstein_hechler_theory_in_doubles_is_orekits_bit_for_bit(helpers):
    """DragvalEcksteinHechlerTheory against Orekit's EcksteinHechlerTheory: the osculating orbit
    of random mean orbits (LEO to 2,000 km, e to 0.05, inclinations 5-175 degrees) and the
    fixed-point mean elements of random osculating ones, the same bits; and the same refusals
    (critical inclination, large eccentricity)."""
    from org.orekit.forces.gravity.potential import GravityFieldFactory
    from org.orekit.orbits import (
        CircularOrbit,
        EquinoctialOrbit,
        KeplerianOrbit,
        OrbitType,
        PositionAngleType,
    )
    from org.orekit.propagation.conversion.osc2mean import (
        EcksteinHechlerTheory,
        FixedPointConverter,
    )
    from org.orekit.time import AbsoluteDate, TimeScalesFactory

    from validation.orekit import helpers as jvm_helpers
    from validation.orekit.forces import environment

    env = environment()
    provider = GravityFieldFactory.getUnnormalizedProvider(6, 0)
    ours, orekit = jvm_helpers.eckstein_hechler_theory(provider), EcksteinHechlerTheory(provider)
    assert ours.getClass().getSimpleName() == "DragvalEcksteinHechlerTheory"
    convert = {k: FixedPointConverter(t) for k, t in (("ours", ours), ("orekit", orekit))}
    date = AbsoluteDate(2014, 2, 11, 6, 0, 0.0, TimeScalesFactory.getUTC())

    def elements(orbit):
        c = OrbitType.CIRCULAR.convertType(orbit)
        return (c.getA(), c.getCircularEx(), c.getCircularEy(), c.getI(),
                c.getRightAscensionOfAscendingNode(), c.getAlphaM())

    rng = np.random.default_rng(5)
    for k in range(400):
        inc = np.radians(rng.choice([rng.uniform(5, 175), 51.6, 97.8]))
        if abs(np.sin(inc) ** 2 - 0.8) < 2e-3:
            continue
        a, e = 6.378e6 + rng.uniform(2e5, 2e6), rng.uniform(0, 0.05) * rng.choice([1, 0.01])
        kep = KeplerianOrbit(float(a), float(e), float(inc), *map(float, rng.uniform(0, 2 * np.pi, 3)),
                             PositionAngleType.MEAN, env.inertial, date.shiftedBy(float(rng.uniform(0, 3e7))),
                             provider.getMu())
        orbit = EquinoctialOrbit(kep).withCachedPositionAngleType([PositionAngleType.ECCENTRIC,
                                                                   PositionAngleType.TRUE][k % 2])
        if k % 3 == 0:
            orbit = CircularOrbit(kep)
        assert elements(ours.meanToOsculating(orbit)) == elements(orekit.meanToOsculating(orbit)), k
        means = [elements(convert[name].convertToMean(orbit)) for name in ("ours", "orekit")]
        assert means[0] == means[1], k

    import jpype

    for e, inc in ((0.2, 51.6), (0.001, np.degrees(np.arcsin(np.sqrt(0.8))))):
        bad = KeplerianOrbit(6.8e6, e, float(np.radians(inc)), 0.0, 0.0, 0.0, PositionAngleType.MEAN,
                             env.inertial, date, provider.getMu())
        messages = []
        for theory in (ours, orekit):
            with pytest.raises(jpype.JException) as err:
                theory.meanToOsculating(bad)
            messages.append(str(err.value))
        assert messages[0] == messages[1]


def test_shadow_checks_never_step_over_a_boundary_pair(helpers):
    """DragvalConicalFlux's check interval for its eclipse detectors (the time to come within
    reach of a cone, or the shortest stay inside it) never steps over a pair of sign changes:
    along Eckstein-Hechler orbits (J2..J6 short-period terms) at beta angles from 0 to past the
    eclipse-free 70.2 deg, every entry and exit that a 5 s sampling of the boundary functions
    finds lies between two checks of opposite sign, checks made at the interval alone (no step
    end between them), including shadows shorter than 300 s near beta = 70 deg, which a fixed
    300 s (the setting before, with steps of ~300 s) can step over: with the latch, a missed
    shadow would be flown lit. Only grazing passes shorter than the shortest interval (60 s) may
    go unseen. Away from the shadow, and in long ones, the interval exceeds a step (no
    interpolated check); near the eclipse-free angle the checks are about as many as before."""
    from jpype import JArray, JDouble
    from org.hipparchus.geometry.euclidean.threed import Vector3D
    from org.orekit.forces.gravity.potential import GravityFieldFactory
    from org.orekit.orbits import CartesianOrbit
    from org.orekit.propagation.analytical import EcksteinHechlerPropagator
    from org.orekit.propagation.events import EventDetectionSettings
    from org.orekit.time import AbsoluteDate, TimeScalesFactory
    from org.orekit.utils import Constants, PVCoordinates

    from validation.orekit import helpers as jvm_helpers
    from validation.orekit.forces import environment

    env = environment()
    re_m = Constants.WGS84_EARTH_EQUATORIAL_RADIUS
    flux = jvm_helpers._java("DragvalConicalFlux")(4.56e-6, Constants.SUN_RADIUS, env.sun, re_m,
                                                     EventDetectionSettings(300.0, 1e-3, 100))
    flux.attach(jvm_helpers.dormand_prince_853(1e-3, 300.0, JArray(JDouble)([1e-6] * 7),
                                               JArray(JDouble)([1e-9] * 7)))
    date = AbsoluteDate(2014, 2, 11, 6, 0, 0.0, TimeScalesFactory.getUTC())
    s_hat = np.array(_xyz(env.sun.getPosition(date, env.inertial)))
    s_hat /= np.linalg.norm(s_hat)
    e_hat = np.array([0.0, 0.0, 1.0]) - s_hat[2] * s_hat
    e_hat /= np.linalg.norm(e_hat)
    zonal = GravityFieldFactory.getUnnormalizedProvider(6, 0)
    short_shadows, long_intervals, n_checks = [], [], {}
    for beta_deg in (0.0, 30.0, 60.0, 68.0, 69.5, 69.8, 70.0, 70.1, 70.4, 72.0, 80.0):
        beta = np.radians(beta_deg)
        n_hat = np.sin(beta) * s_hat + np.cos(beta) * e_hat
        r = re_m + 4e5
        p0 = r * np.cross(n_hat, s_hat) / np.linalg.norm(np.cross(n_hat, s_hat))
        v0 = np.sqrt(env.mu_m3_s2 / r) * np.cross(n_hat, p0 / r)
        orbit = CartesianOrbit(PVCoordinates(Vector3D(*p0), Vector3D(*v0)), env.inertial, date, env.mu_m3_s2)
        prop = EcksteinHechlerPropagator(orbit, zonal)
        states = [prop.propagate(date.shiftedBy(float(t))) for t in range(0, 2 * 5560, 5)]
        flux.init(states[0], states[-1].getDate())
        boundaries = list(flux.getEclipseConditionsDetector())
        signs = np.array([[b.g(s) > 0 for b in boundaries] for s in states])
        end = 5 * (len(states) - 1)
        for j, boundary in enumerate(boundaries):
            interval = boundary.getMaxCheckInterval()
            checks, t = [0], 0
            while t < end:
                dt = interval.currentInterval(states[t // 5], True)
                long_intervals.append(dt)
                t = min(t + 5 * max(1, int(dt // 5)), end)  # on the 5 s grid, never later
                checks.append(t // 5)
            n_checks[(beta_deg, j)] = len(checks)
            changes = [k for k in range(1, len(states)) if signs[k, j] != signs[k - 1, j]]
            # a pair shorter than the shortest interval (60 s: a grazing pass) may be missed
            grazing = {k for a, b in zip(changes, changes[1:]) if 5 * (b - a) < 60 for k in (a, b)}
            for k in changes:
                before = max(c for c in checks if c < k)
                after = min(c for c in checks if c >= k)
                assert k in grazing or signs[before, j] != signs[after, j], (beta_deg, j, 5 * k)
        # the shadows (penumbra in to out) shorter than 300 s, which checks 300 s apart can
        # straddle: the ones above caught them
        ins = [k for k in range(1, len(states)) if signs[k, 1] and not signs[k - 1, 1]]
        outs = [k for k in range(1, len(states)) if not signs[k, 1] and signs[k - 1, 1]]
        for k_in in ins:
            k_out = min((k for k in outs if k > k_in), default=None)
            if k_out is not None and 5 * (k_out - k_in) < 300:
                short_shadows.append((beta_deg, 5 * (k_out - k_in)))
    assert len(short_shadows) >= 2, short_shadows
    # few checks where nothing can happen: two orbits, beyond the eclipse-free angle and at
    # low beta (long shadows)
    assert n_checks[(80.0, 0)] <= 12 and n_checks[(80.0, 1)] <= 12, n_checks
    assert n_checks[(0.0, 1)] <= 20, n_checks
    assert max(n_checks.values()) <= 60, n_checks  # the fixed 300 s: 39
    assert max(long_intervals) >= 1000.0
