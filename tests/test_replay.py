"""The replay pipeline end to end: outputs, manifest, determinism, resume after SIGKILL."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from validation import load_run, metrics
from validation.config.scenario import parse_scenario
from validation.runs.replay import replay
from validation.runs.specs import density_spec

EXPECTED_COLUMNS = {
    "time_utc", "elapsed_s", "case", "satellite", "sat_index", "x_m", "y_m", "z_m", "vx_m_s",
    "vy_m_s", "vz_m_s", "altitude_km", "sma_km", "sma_mean_km", "ecc", "inc_deg", "raan_deg",
    "arglat_osc_deg", "arglat_mean_deg", "area_m2", "density_kg_m3"}


@pytest.fixture(scope="module")
def tiny_run(tmp_path_factory, orekit):
    from conftest import BASE_SCENARIO

    doc = dict(BASE_SCENARIO)
    doc["truth"] = {"density": [{"mode": "constant"}, {"mode": "variable", "model": "harris-priester"}]}
    out = tmp_path_factory.mktemp("runs") / "tiny"
    replay(parse_scenario(doc), Path("."), out)
    return load_run(out), doc


def test_run_folder_contents(tiny_run):
    run, doc = tiny_run
    traj = run.trajectories
    assert EXPECTED_COLUMNS <= set(traj.columns)
    n = int(86400 / 300) + 1
    assert len(traj) == 2 * 2 * n  # cases × satellites × samples
    assert sorted(traj["case"].unique()) == ["constant", "harris-priester"]
    assert str(traj["time_utc"].dt.tz) == "UTC"
    first = traj[(traj.case == "constant") & (traj.satellite == "sat0")]
    assert first["time_utc"].iloc[0] == pd.Timestamp("2014-02-11T00:00:00Z")
    assert first["time_utc"].iloc[-1] == pd.Timestamp("2014-02-12T00:00:00Z")
    assert np.allclose(first["altitude_km"].iloc[0], 400.0, atol=25)  # geodetic vs a − R_E
    assert np.allclose(first["density_kg_m3"], 2.5e-12, rtol=1e-9, atol=0)
    # the scheduled interval shows in the area column, switching exactly at 03:00 and 09:00
    on = first[first["area_m2"] == 0.225]["time_utc"]
    assert on.iloc[0] == pd.Timestamp("2014-02-11T03:00:00Z")
    assert on.iloc[-1] == pd.Timestamp("2014-02-11T08:55:00Z")
    assert run.manifest["runtime"]["orekit_version"].startswith("13")
    assert run.manifest["runtime"]["data_kind"]
    assert run.manifest["runtime"]["java_version"]
    assert set(run.metrics) == {"constant", "harris-priester"}
    resolved = yaml.safe_load((run.path / "scenario.resolved.yaml").read_text())
    assert resolved["truth"]["integrator"]["max_step_s"] == 3000.0
    assert resolved["truth"]["integrator"]["orbit_type"] == "equinoctial"


def test_high_drag_satellite_drops_and_leads(tiny_run):
    run, _ = tiny_run
    traj = run.case("constant")
    drop = metrics.altitude_drop_km(traj)
    assert drop["sat0"] > 2.0 * drop["sat1"] > 0
    sep = metrics.successive_separations_deg(traj)
    assert sep["sat0-sat1"].iloc[-1] > 0.01  # lower satellite moves ahead
    assert sep["sat0-sat1"].iloc[0] == pytest.approx(0.0, abs=1e-9)


def test_metrics_on_synthetic_table():
    t = np.arange(0, 5) * 60.0
    rows = []
    for k, (rate, raan) in enumerate([(100.0, 0.0), (90.0, 359.5)]):
        for ti in t:
            rows.append({"elapsed_s": ti, "satellite": f"s{k}", "sat_index": k,
                         "arglat_mean_deg": (350.0 + rate * ti / 60.0) % 360.0,
                         "sma_mean_km": 6778.0 - k * ti / 240.0, "raan_deg": raan})
    traj = pd.DataFrame(rows)
    sep = metrics.successive_separations_deg(traj)
    assert sep["s0-s1"].tolist() == pytest.approx([0.0, 10.0, 20.0, 30.0, 40.0])
    assert metrics.altitude_drop_km(traj).tolist() == pytest.approx([0.0, 1.0])
    assert metrics.raan_spread_deg(traj).iloc[-1] == pytest.approx(0.5)
    # satellites either side of 0°/360° at the epoch are 2° apart, not 358°
    a = np.array([[359.0], [1.0], [3.0]])
    b = np.array([[1.0], [2.0], [3.0]])
    assert metrics.angle_difference_deg(a, b)[:, 0].tolist() == pytest.approx([-2.0, -1.0, 0.0])


def test_same_scenario_same_bits(tiny_run, tmp_path):
    """Fresh processes, 1 and 2 threads: identical bits. (Within one process, the first run after
    a run at another epoch was seen to differ by ~1 mm: Orekit's frame and ephemeris caches keep
    history. Repeated runs in a process then agree again; see README, Outputs.)"""
    _, doc = tiny_run
    path = tmp_path / "tiny.yaml"
    path.write_text(yaml.safe_dump(doc))
    frames = []
    for threads in (1, 2):
        out = tmp_path / f"t{threads}"
        subprocess.run([sys.executable, "-m", "validation", "run", str(path), "--out", str(out),
                        "--threads", str(threads)], check=True, stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL)
        frames.append(load_run(out).trajectories)
    pd.testing.assert_frame_equal(frames[0], frames[1], check_exact=True)


def test_java_and_python_samplers_agree_bit_for_bit(orekit, monkeypatch):
    """The same forces, sampled by the Java helper and by the Python fallback."""
    if not orekit.compiled_helpers:
        pytest.skip("no javac: only the Python sampler exists here")
    import importlib

    from conftest import BASE_SCENARIO

    from validation.config.schedule import resolve_profiles
    from validation.orekit.atmosphere import build_atmosphere
    from validation.orekit.forces import environment
    from validation.runs.replay import propagate_satellite

    replay_module = importlib.import_module("validation.runs.replay")
    sc = parse_scenario(dict(BASE_SCENARIO, duration_days=0.4))
    env = environment()
    profile = resolve_profiles(sc, Path("."))[0]
    atm = build_atmosphere(density_spec(sc.truth.density[0]), env.earth)
    java = propagate_satellite(sc, 0, profile, atm, env)
    real = replay_module.make_sampler
    monkeypatch.setattr(replay_module, "make_sampler", lambda compiled, *args: real(False, *args))
    python = propagate_satellite(sc, 0, profile, atm, env)
    assert type(python) is np.ndarray and python.shape == java.shape
    np.testing.assert_array_equal(java, python)


def test_sigkill_then_resume_finishes_only_the_rest(tmp_path):
    from conftest import BASE_SCENARIO

    doc = dict(BASE_SCENARIO, name="killme", duration_days=3, sample_step_s=600)
    doc["fleet"] = {"count": 4}
    doc["execution"] = {"threads": 1}
    path = tmp_path / "killme.yaml"
    path.write_text(yaml.safe_dump(doc))
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "validation", "run", str(path), "--out", str(out)]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    pieces = tmp_path / "out.partial" / "pieces"
    deadline = time.time() + 240
    while time.time() < deadline and len(list(pieces.glob("*.parquet"))) < 1:
        time.sleep(0.05)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    finished = {p.name: p.stat().st_mtime_ns for p in pieces.glob("*.parquet")}
    assert 1 <= len(finished) < 4, "kill landed too late to test resuming"
    assert not out.exists()  # nothing that looks like a complete result

    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    run = load_run(out)
    assert run.manifest["sat_days_resumed"] == pytest.approx(3.0 * len(finished))
    assert run.manifest["sat_days_computed"] == pytest.approx(3.0 * (4 - len(finished)))
    counts = run.trajectories.groupby("satellite").size()
    assert counts.tolist() == [int(3 * 86400 / 600) + 1] * 4
    assert not (tmp_path / "out.partial").exists()

    fresh = tmp_path / "fresh"
    subprocess.run(cmd[:-1] + [str(fresh)], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    pd.testing.assert_frame_equal(run.trajectories, load_run(fresh).trajectories, check_exact=True)


def test_load_run_rejects_incomplete_folder(tmp_path):
    from validation.config.errors import InputError

    (tmp_path / "manifest.json").write_text(json.dumps({}))
    with pytest.raises(InputError, match="incomplete"):
        load_run(tmp_path)


def test_schedule_override_is_what_gets_flown(tmp_path, orekit):
    """A planner's intervals replace the scenario's own schedule, in the physics and the table."""
    from conftest import BASE_SCENARIO

    from validation.config.scenario import Interval

    doc = dict(BASE_SCENARIO, duration_days=0.5, schedule={"kind": "nominal"})
    override = [Interval(satellite=1, start_utc="2014-02-11T01:00:00Z", end_utc="2014-02-11T05:00:00Z",
                         area_m2=0.2)]
    run = load_run(replay(parse_scenario(doc), Path("."), tmp_path / "o", intervals=override))
    traj = run.case("constant")
    flown = traj[traj.area_m2 == 0.2]
    assert set(flown.satellite) == {"sat1"}
    assert flown.time_utc.iloc[0] == pd.Timestamp("2014-02-11T01:00:00Z")
    drop = metrics.altitude_drop_km(traj)
    assert drop["sat1"] > 1.5 * drop["sat0"]


def test_replay_bits_do_not_depend_on_what_the_process_computed_before(orekit):
    """Orekit anchors its celestial-pole interpolation grid at the first date a frame tree is
    asked for; forces.environment() builds a tree per call so that earlier work cannot move it."""
    from conftest import BASE_SCENARIO
    from org.orekit.frames import FramesFactory
    from org.orekit.utils import IERSConventions

    from validation.config.schedule import resolve_profiles
    from validation.config.timeutil import to_absolute_date
    from validation.orekit.atmosphere import build_atmosphere
    from validation.orekit.forces import environment
    from validation.runs.replay import propagate_satellite

    sc = parse_scenario(dict(BASE_SCENARIO, duration_days=0.5))
    profile = resolve_profiles(sc, Path("."))[0]
    elsewhere = to_absolute_date(sc.epoch_utc).shiftedBy(-0.37 * 86400.0)

    def run(env):
        return propagate_satellite(sc, 0, profile, build_atmosphere(density_spec(sc.truth.density[0]), env.earth), env)

    clean = run(environment())
    polluted = environment()
    polluted.inertial.getTransformTo(polluted.earth.getBodyFrame(), elsewhere)
    # the hazard is real: a tree first asked at another date gives other bits (else this test
    # could not fail)
    assert not np.array_equal(run(polluted), clean)
    FramesFactory.getGCRF().getTransformTo(FramesFactory.getITRF(IERSConventions.IERS_2010, True), elsewhere)
    np.testing.assert_array_equal(run(environment()), clean)


def test_n105_table_is_built_from_finished_run_folders(tiny_run, tmp_path):
    import shutil

    from validation.config.errors import InputError
    from validation.reports.tables import ring_spacing_error_deg, sin_2017_n105_from_runs
    from validation.runs.comparison import Scoring, compare

    run, _ = tiny_run
    runs = tmp_path / "runs"
    shutil.copytree(run.path, runs / "sin_2017_nlp_n105")
    out = tmp_path / "report"
    out.mkdir()
    pd.DataFrame({"case_id": ["nlp_n105"], "predicted_drop_km": [10.23]}).to_csv(out / "planner_table.csv", index=False)
    table = sin_2017_n105_from_runs(out, runs)
    (row,) = table.to_dict("records")
    m = run.metrics["constant"]
    assert row["case_id"] == "nlp_n105" and row["predicted_drop_km"] == 10.23
    # the cells are the comparison layer's, which agrees with the run's own metrics.json
    summary = compare(run.trajectories, None, Scoring(360.0 / 2)).summary.set_index("case")
    assert row["orekit_const_drop_km"] == summary.loc["constant", "achieved_altitude_spent_km"]
    assert row["orekit_const_drop_km"] == pytest.approx(m["max_altitude_drop_km"], abs=1e-12)
    assert row["orekit_var_drop_km"] == pytest.approx(
        run.metrics["harris-priester"]["max_altitude_drop_km"], abs=1e-12)
    assert row["orekit_const_spacing_err_deg"] == pytest.approx(
        ring_spacing_error_deg(m["final_successive_separation_deg"].values()), abs=1e-9)
    assert row["code_digest"] == run.manifest["run_key"]["code_digest"]
    assert {p.name for p in out.iterdir()} >= {"n105_orekit.md", "n105_orekit.csv", "n105_orekit.tex", "runs_n105.json"}
    with pytest.raises(InputError, match="no finished N = 105 run folder"):
        sin_2017_n105_from_runs(tmp_path / "empty", tmp_path / "none")
