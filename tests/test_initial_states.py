"""Per-satellite initial states (fleet.satellites[k].initial_state): a GCRF Cartesian state, a
TLE through SGP4, a CCSDS OEM interpolated at the epoch; checked before any propagation."""

import copy
from datetime import timedelta

import numpy as np
import pytest
import yaml
from conftest import BASE_SCENARIO

from validation.cli import main
from validation.config.scenario import parse_scenario
from validation.config.schedule import AreaProfile
from validation.orekit.sampling import COLUMNS
from validation.runs.replay import propagate_satellite
from validation.runs.specs import member_orbit

# ISS-like elements at 2014-02-10T18:00Z (day 41.75), checksums valid
TLE1 = "1 25544U 98067A   14041.75000000  .00016717  00000-0  10270-3 0  9009"
TLE2 = "2 25544  51.6416 247.4627 0006703 130.5360 325.0288 15.50000000 10001"
# the same with 17.2 rev/day: a semi-major axis below the Earth's radius
TLE2_LOW = "2 25544  51.6416 247.4627 0006703 130.5360 325.0288 17.20000000 10000"
POSITION = [c for c in COLUMNS if c in ("x_m", "y_m", "z_m")]


def _doc(state=None, offsets=None, **changes):
    doc = copy.deepcopy(BASE_SCENARIO)
    sat = {"name": "a"}
    if state is not None:
        sat["initial_state"] = state
    if offsets is not None:
        sat["offsets"] = offsets
    doc.update(duration_days=0.25, sample_step_s=600, schedule={"kind": "nominal"},
               fleet={"satellites": [sat], "orbit": {"altitude_km": 400, "inclination_deg": 51.6,
                                                     "raan_deg": 30, "arg_latitude_deg": 10}})
    doc.update(changes)
    return doc


def _positions(doc, base="."):
    """Sample positions (m) of the one satellite, drag-free (atmosphere None), as runs do."""
    from pathlib import Path

    from validation.orekit.forces import environment

    scenario = parse_scenario(doc)
    profile = AreaProfile(scenario.spacecraft.area_nominal_m2, (), ())
    rows = propagate_satellite(scenario, 0, profile, None, environment(), base=Path(base))
    return rows[:, [COLUMNS.index(c) for c in ("x_m", "y_m", "z_m")]], rows


def _keplerian_state(doc):
    from validation.config.timeutil import to_absolute_date
    from validation.orekit.forces import environment
    from validation.orekit.propagation import initial_orbit
    from validation.orekit.runtime import start

    start()
    scenario = parse_scenario(doc)
    pv = initial_orbit(member_orbit(scenario, 0), to_absolute_date(scenario.epoch_utc),
                       environment()).getPVCoordinates()
    p, v = pv.getPosition(), pv.getVelocity()
    return [p.getX(), p.getY(), p.getZ()], [v.getX(), v.getY(), v.getZ()]


def test_cartesian_state_of_the_keplerian_orbit_flies_the_same_trajectory(orekit):
    keplerian = _doc()
    p, v = _keplerian_state(keplerian)
    cartesian = _doc({"kind": "cartesian", "position_m": p, "velocity_m_s": v})
    a, _ = _positions(keplerian)
    b, _ = _positions(cartesian)
    # the same state at the epoch (the propagator's equinoctial elements round differently from
    # either form, by nanometres) and after 6 h of the full force model
    assert np.linalg.norm(a[0] - b[0]) < 1e-6
    assert np.linalg.norm(a - b, axis=1).max() < 1e-3, np.linalg.norm(a - b, axis=1).max()


def test_tle_state_at_the_epoch_is_sgp4s(orekit):
    from org.orekit.frames import FramesFactory
    from org.orekit.propagation.analytical.tle import TLE, TLEPropagator
    from org.orekit.time import AbsoluteDate, TimeScalesFactory

    positions, _ = _positions(_doc({"kind": "tle", "line1": TLE1, "line2": TLE2}))
    epoch = AbsoluteDate("2014-02-11T00:00:00Z", TimeScalesFactory.getUTC())
    sgp4 = TLEPropagator.selectExtrapolator(TLE(TLE1, TLE2)).getPVCoordinates(
        epoch, FramesFactory.getGCRF()).getPosition()
    assert np.linalg.norm(positions[0] - [sgp4.getX(), sgp4.getY(), sgp4.getZ()]) < 1.0
    altitude_km = np.linalg.norm(positions, axis=1) / 1e3 - 6378.137
    assert 380 < altitude_km.min() and altitude_km.max() < 460  # a 400-odd km orbit, flown


def test_oem_state_at_the_epoch_is_the_files(orekit, tmp_path):
    from validation.config.timeutil import parse_utc
    from validation.orekit.oem import oem_text

    doc = _doc()
    positions, rows = _positions(doc)
    t = rows[:, COLUMNS.index("elapsed_s")]
    v = rows[:, [COLUMNS.index(c) for c in ("vx_m_s", "vy_m_s", "vz_m_s")]]
    epoch = parse_utc(doc["epoch"])
    (tmp_path / "eph").mkdir()
    (tmp_path / "eph" / "a.oem").write_text(oem_text(epoch, t, positions, v, object_name="a",
                                                      object_id="a", created_utc=epoch))
    later = _doc({"kind": "oem", "file": "eph/a.oem"}, epoch="2014-02-11T01:00:00Z",
                 duration_days=0.1)
    own, _ = _positions(later, tmp_path)
    assert np.linalg.norm(own[0] - positions[6]) < 1e-3  # the sample at 3600 s, read back
    # and `validate` makes the check `run` makes
    (tmp_path / "s.yaml").write_text(yaml.safe_dump(later))
    assert main(["validate", str(tmp_path / "s.yaml"), "--out", str(tmp_path / "out")]) == 0
    late = copy.deepcopy(later)
    late["epoch"] = (epoch + timedelta(days=1)).strftime("%Y-%m-%dT%H:%M:%SZ")
    (tmp_path / "late.yaml").write_text(yaml.safe_dump(late))
    assert main(["validate", str(tmp_path / "late.yaml"), "--out", str(tmp_path / "out")]) == 2


@pytest.mark.parametrize("doc, field, words", [
    (_doc({"kind": "tle", "line1": TLE1[:-1] + "0", "line2": TLE2}),
     "fleet.satellites[0].initial_state.line1", "checksum"),
    (_doc({"kind": "tle", "line1": TLE1, "line2": TLE2[:-3]}),
     "fleet.satellites[0].initial_state.line2", "69"),
    (_doc({"kind": "tle", "line1": TLE1, "line2": TLE2}, epoch="2014-04-11T00:00:00Z"),
     "fleet.satellites[0].initial_state.line1", "days from the scenario epoch"),
    (_doc({"kind": "tle", "line1": TLE1, "line2": TLE2_LOW}),
     "fleet.satellites[0].initial_state", "perigee"),
    (_doc({"kind": "cartesian", "position_m": [6478137.0, 0, 0], "velocity_m_s": [0, 7000.0, 0]}),
     "fleet.satellites[0].initial_state", "perigee"),
    (_doc({"kind": "cartesian", "position_m": [6778137.0, 0, 0], "velocity_m_s": [0, 11000.0, 0]}),
     "fleet.satellites[0].initial_state", "apogee"),
    (_doc({"kind": "cartesian", "position_m": [6778137.0, 0], "velocity_m_s": [0, 7600.0, 0]}),
     "fleet.satellites[0].initial_state.position_m", "3"),
    (_doc({"kind": "oem", "file": "../x.oem"}), "fleet.satellites[0].initial_state.file", "relative"),
    (_doc({"kind": "oem", "file": "x.oem"}), "fleet.satellites[0].initial_state.file", "not exist"),
    (_doc({"kind": "oem", "file": "junk.oem"}), "fleet.satellites[0].initial_state.file",
     "Orekit can read"),
    (_doc({"kind": "tle", "line1": TLE1, "line2": TLE2}, offsets={"altitude_km": 1}),
     "fleet.satellites[0].offsets", "initial_state"),
    (_doc({"kind": "tle", "line1": TLE1, "line2": TLE2}, schedule={"kind": "planner"},
          planner={"method": "li-mason-sbb"}), "fleet.satellites[0].initial_state", "planner"),
    (_doc({"kind": "keplerian"}), "fleet.satellites[0].initial_state", "kind"),
], ids=["tle checksum", "tle short line", "tle too old", "tle below the floor", "cartesian low",
        "cartesian escape", "cartesian 2-vector", "oem climbing out", "oem missing", "oem junk",
        "with offsets", "with a planner", "unknown kind"])
def test_bad_initial_state_exits_2_naming_the_field(tmp_path, capsys, orekit, doc, field, words):
    (tmp_path / "junk.oem").write_text("hunter2\n" * 5)
    (tmp_path / "s.yaml").write_text(yaml.safe_dump(doc))
    assert main(["validate", str(tmp_path / "s.yaml"), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and field in err[0] and words in err[0], err
    assert "hunter2" not in err[0] and "fix:" in err[0]
