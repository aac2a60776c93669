"""Bad input: one line naming the field and the fix, exit status 2, no traceback, no output."""

import copy
import os
import subprocess
import sys

import pytest
import yaml
from conftest import BASE_SCENARIO

from validation.cli import main


def _doc(**changes):
    doc = copy.deepcopy(BASE_SCENARIO)
    for dotted, value in changes.items():
        node = doc
        *parents, leaf = dotted.split(".")
        for key in parents:
            node = node.setdefault(key, {})
        if value is _DELETE:
            node.pop(leaf)
        else:
            node[leaf] = value
    return yaml.safe_dump(doc)


_DELETE = object()

CASES = [
    ("not yaml", "name: [unclosed\n  epoch: 2014", "valid YAML"),
    ("a list, not a mapping", "- 1\n- 2\n", "mapping"),
    ("empty file", "", "mapping"),
    ("unknown top-level key", _doc(colour="red"), "colour"),
    ("unknown nested key", _doc(**{"spacecraft.mass_g": 4900}), "spacecraft.mass_g"),
    ("missing name", _doc(name=_DELETE), "name"),
    ("missing epoch", _doc(epoch=_DELETE), "epoch"),
    ("naive epoch", _doc(epoch="2014-02-11T00:00:00"), "epoch"),
    ("epoch not a date", _doc(epoch="yesterday"), "epoch"),
    ("negative duration", _doc(duration_days=-1), "duration_days"),
    ("duration wrong type", _doc(duration_days="ten"), "duration_days"),
    ("negative mass", _doc(**{"spacecraft.mass_kg": -4.9}), "spacecraft.mass_kg"),
    ("max area below nominal", _doc(**{"spacecraft.area_max_m2": 0.01}), "spacecraft"),
    ("zero satellites", _doc(**{"fleet.count": 0}), "fleet.count"),
    ("count and list", _doc(**{"fleet.satellites": [{"name": "a"}]}), "fleet"),
    ("altitude and sma", _doc(**{"fleet.orbit.semi_major_axis_km": 6778.0}), "fleet.orbit"),
    ("inclination out of range", _doc(**{"fleet.orbit.inclination_deg": 200}), "fleet.orbit.inclination_deg"),
    ("unknown schedule kind", _doc(schedule={"kind": "planner-x"}), "schedule"),
    ("missing schedule file", _doc(schedule={"kind": "csv", "file": "nope.csv"}), "schedule.file"),
    ("interval satellite out of fleet", _doc(schedule={"kind": "intervals", "intervals": [
        {"satellite": 9, "start_utc": "2014-02-11T01:00:00Z", "end_utc": "2014-02-11T02:00:00Z"}]}),
     "satellite"),
    ("interval area above max", _doc(schedule={"kind": "intervals", "intervals": [
        {"satellite": 0, "start_utc": "2014-02-11T01:00:00Z", "end_utc": "2014-02-11T02:00:00Z",
         "area_m2": 1.0}]}), "area_m2"),
    ("interval reversed", _doc(schedule={"kind": "intervals", "intervals": [
        {"satellite": 0, "start_utc": "2014-02-11T03:00:00Z", "end_utc": "2014-02-11T02:00:00Z"}]}),
     "end_utc"),
    ("unknown density model", _doc(truth={"density": {"mode": "variable", "model": "jb2006"}}), "truth.density"),
    ("density mode missing", _doc(truth={"density": {"rho_kg_m3": 1e-12}}), "truth.density"),
    ("negative density", _doc(truth={"density": {"mode": "constant", "rho_kg_m3": -1}}), "rho_kg_m3"),
    ("gravity order above degree", _doc(truth={"gravity": {"degree": 4, "order": 8}}), "truth.gravity"),
    ("bad integrator steps", _doc(truth={"integrator": {"min_step_s": 500, "max_step_s": 300}}), "truth.integrator"),
    ("epoch outside JB2008 data", _doc(epoch="2030-01-01T00:00:00Z", schedule={"kind": "nominal"},
                                       truth={"density": {"mode": "variable", "model": "jb2008"}}), "truth.density[0]"),
    # (CSSI's start, 1957, is now before the epochs the Sun ephemerides allow: its end is tested)
    ("epoch after CSSI data", _doc(epoch="2100-01-01T00:00:00Z", schedule={"kind": "nominal"},
                                   truth={"density": {"mode": "variable", "model": "nrlmsise00"}}), "truth.density[0]"),
    ("threads zero", _doc(execution={"threads": 0}), "execution.threads"),
    # issue 19: the monte_carlo block and per-satellite spacecraft parameters
    ("monte carlo without members", _doc(monte_carlo={"seed": 1}), "monte_carlo.members"),
    ("monte carlo zero members", _doc(monte_carlo={"members": 0, "seed": 1}), "monte_carlo.members"),
    ("monte carlo negative seed", _doc(monte_carlo={"members": 2, "seed": -1}), "monte_carlo.seed"),
    ("monte carlo seed not a whole number", _doc(monte_carlo={"members": 2, "seed": 1.5}),
     "monte_carlo.seed"),
    ("monte carlo unknown dispersion", _doc(monte_carlo={"members": 2, "seed": 1, "mass_sigma": 1}),
     "monte_carlo.mass_sigma"),
    ("monte carlo negative density sigma", _doc(monte_carlo={
        "members": 2, "seed": 1, "density": {"scale_log_sigma": -0.3}}),
     "monte_carlo.density.scale_log_sigma"),
    ("monte carlo zero correlation time", _doc(monte_carlo={
        "members": 2, "seed": 1, "density": {"markov_correlation_days": 0}}),
     "monte_carlo.density.markov_correlation_days"),
    ("monte carlo reversed C_D range", _doc(monte_carlo={
        "members": 2, "seed": 1, "drag_coefficient_scale_range": [1.1, 0.9]}),
     "monte_carlo.drag_coefficient_scale_range"),
    ("monte carlo area range of three", _doc(monte_carlo={
        "members": 2, "seed": 1, "high_drag_area_scale_range": [0.4, 0.6, 1.0]}),
     "monte_carlo.high_drag_area_scale_range"),
    ("monte carlo negative area scale", _doc(monte_carlo={
        "members": 2, "seed": 1, "high_drag_area_scale_range": [-0.1, 1.0]}),
     "monte_carlo.high_drag_area_scale_range"),
    ("monte carlo along-track sigma too large", _doc(monte_carlo={
        "members": 2, "seed": 1, "initial_state_sigma": {"along_track_m": 1e6}}),
     "monte_carlo.initial_state_sigma.along_track_m"),
    ("monte carlo sigma without its unit", _doc(monte_carlo={
        "members": 2, "seed": 1, "initial_state_sigma": {"radial": 10}}),
     "monte_carlo.initial_state_sigma.radial"),
    ("satellite mass negative", _doc(fleet={"satellites": [
        {"name": "a", "spacecraft": {"mass_kg": -1}}], "orbit": {"altitude_km": 400}}),
     "fleet.satellites[0].spacecraft.mass_kg"),
    ("satellite max area below its nominal", _doc(fleet={"satellites": [
        {"name": "a"}, {"name": "b", "spacecraft": {"area_max_m2": 0.01}}],
        "orbit": {"altitude_km": 400}}), "fleet.satellites[1].spacecraft"),
    # issue 20: the operations block
    ("operations without a planner", _doc(operations={"replan_every_days": 1}), "operations"),
    ("operations cadence zero", _doc(operations={"replan_every_days": 0}),
     "operations.replan_every_days"),
    ("operations sigma without its unit", _doc(operations={"navigation": {"along_track": 1}}),
     "operations.navigation.along_track"),
]


def _fleet(*offsets, orbit=None):
    """A fleet listed satellite by satellite, with per-satellite offsets."""
    return {"satellites": [{"name": f"s{k}", "offsets": o} for k, o in enumerate(offsets)],
            "orbit": orbit or {"altitude_km": 400, "inclination_deg": 51.6}}


def _csv(file):
    return _doc(schedule={"kind": "csv", "file": file})


_CSV_HEADER = b"satellite,start_utc,end_utc,area_m2\n"
SECRET = "hunter2"
# a file outside the scenario's folder that must be neither read nor quoted
_OUTSIDE = {"../secret.csv": f"{SECRET}={SECRET}\n".encode()}
# Found by a hostile user (issue 13). Files are {path relative to the scenario's folder: content},
# content bytes, an int (a sparse file of that size) or ("symlink", target); '{tmp}' in the
# scenario text is the test's temporary folder, whose subfolder 'scen' holds the scenario.
HOSTILE = [
    # 5: schedule CSVs are read only from the scenario's own folder tree, and within limits
    ("csv path climbing out of the folder", _csv("../secret.csv"), "schedule.file", _OUTSIDE),
    ("csv absolute path", _csv("{tmp}/secret.csv"), "schedule.file", _OUTSIDE),
    ("csv symlink leaving the folder", _csv("sched.csv"), "schedule.file",
     {**_OUTSIDE, "sched.csv": ("symlink", "../secret.csv")}),
    ("csv symlinked folder leaving the folder", _csv("data/secret.csv"), "schedule.file",
     {**_OUTSIDE, "data": ("symlink", "..")}),
    ("csv path naming the environment", _csv("/proc/self/environ"), "schedule.file", {}),
    ("csv not text", _csv("sched.csv"), "schedule.file", {"sched.csv": bytes(range(256)) * 8}),
    ("csv above 20 MB", _csv("sched.csv"), "schedule.file", {"sched.csv": 21 * 2**20}),
    ("csv row with a bad time", _csv("sched.csv"), "schedule.file line 2",
     {"sched.csv": _CSV_HEADER + b"0,2014-02-11T01:00:00+02:00,2014-02-11T02:00:00Z,0.1\n"}),
    # 7: validate ok, then run crashes or flies something else
    ("sample step of a nanosecond", _doc(sample_step_s=1e-9), "sample_step_s", {}),
    ("more samples than a Java int", _doc(duration_days=3650, sample_step_s=0.1), "sample_step_s", {}),
    ("epoch in year 1", _doc(epoch="0001-01-02T00:00:00Z", schedule={"kind": "nominal"}), "epoch", {}),
    ("epoch in year 9999", _doc(epoch="9999-12-31T00:00:00Z", duration_days=0.5,
                                schedule={"kind": "nominal"}), "epoch", {}),
    ("epoch before the Sun ephemerides", _doc(epoch="1975-01-01T00:00:00Z", schedule={"kind": "nominal"}),
     "epoch", {}),
    ("run ending after the Sun ephemerides", _doc(epoch="2149-12-31T00:00:00Z", duration_days=2,
                                                  schedule={"kind": "nominal"}), "duration_days", {}),
    ("altitude offset into the ground", _doc(fleet=_fleet({}, {"altitude_km": -500})),
     "fleet.satellites[1].offsets.altitude_km", {}),
    ("altitude offset of 1e9 km", _doc(fleet=_fleet({"altitude_km": 1e9}, {})),
     "fleet.satellites[0].offsets.altitude_km", {}),
    ("apogee above the ceiling", _doc(fleet=_fleet({"altitude_km": 4700}, {})),
     "fleet.satellites[0].offsets.altitude_km", {}),
    ("perigee below ground", _doc(**{"fleet.orbit.altitude_km": 200, "fleet.orbit.eccentricity": 0.09}),
     "fleet.orbit", {}),
    ("inclination offset of 1000 deg", _doc(fleet=_fleet({"inclination_deg": 1000}, {})),
     "fleet.satellites[0].offsets.inclination_deg", {}),
    ("inclination plus offset above 180 deg", _doc(fleet=_fleet({}, {"inclination_deg": 150})),
     "fleet.satellites[1].offsets.inclination_deg", {}),
    ("raan of 1e300 deg", _doc(**{"fleet.orbit.raan_deg": 1e300}), "fleet.orbit.raan_deg", {}),
    ("drag coefficient 1e308", _doc(**{"spacecraft.drag_coefficient": 1e308}),
     "spacecraft.drag_coefficient", {}),
    ("mass 1e-300 kg", _doc(**{"spacecraft.mass_kg": 1e-300}), "spacecraft.mass_kg", {}),
    ("area of a football pitch", _doc(**{"spacecraft.area_max_m2": 7000}), "spacecraft.area_max_m2", {}),
    ("position tolerance 1e-300 m", _doc(truth={"integrator": {"position_tolerance_m": 1e-300}}),
     "truth.integrator.position_tolerance_m", {}),
    # 8: the satellite list obeys the limit the count does
    ("10,000 listed satellites", _doc(fleet=_fleet(*[{}] * 10_000)), "fleet.satellites", {}),
    # 9: nesting deeper than the YAML reader's recursion
    ("deeply nested YAML", _doc() + "description: " + "[" * 1000 + "]" * 1000 + "\n", "bad.yaml", {}),
    # 11: silent oddities
    ("key given twice", _doc() + "spacecraft:\n  mass_kg: 4.9\n  mass_kg: 49\n",
     "spacecraft.mass_kg", {}),
    ("epoch with a +02:00 offset", _doc(epoch="2014-02-11T02:00:00+02:00"), "epoch", {}),
    ("interval with a -05:00 offset", _doc(schedule={"kind": "intervals", "intervals": [
        {"satellite": 0, "start_utc": "2014-02-10T22:00:00-05:00", "end_utc": "2014-02-11T09:00:00Z"}]}),
     "schedule.intervals[0].start_utc", {}),
    ("count true", _doc(**{"fleet.count": True}), "fleet.count", {}),
    ("duration as a string", _doc(duration_days="1"), "duration_days", {}),
    ("satellite index true", _doc(schedule={"kind": "intervals", "intervals": [
        {"satellite": True, "start_utc": "2014-02-11T03:00:00Z", "end_utc": "2014-02-11T09:00:00Z"}]}),
     "schedule.intervals[0].satellite", {}),
]


def _write_beside(folder, files):
    folder.mkdir(exist_ok=True)
    for name, content in files.items():
        target = folder / name
        if isinstance(content, tuple):
            os.symlink(content[1], target)
        elif isinstance(content, int):
            with target.open("wb") as fh:
                fh.truncate(content)
        else:
            target.write_bytes(content)


@pytest.mark.parametrize("label, text, field, files", [(*c, {}) for c in CASES] + HOSTILE,
                         ids=[c[0] for c in CASES + HOSTILE])
def test_malformed_scenario_exits_2_with_one_line(tmp_path, capsys, label, text, field, files, orekit):
    _write_beside(tmp_path / "scen", files)
    path = tmp_path / "scen" / "bad.yaml"
    path.write_text(text.replace("{tmp}", str(tmp_path)))
    out = tmp_path / "out"
    code = main(["run", str(path), "--out", str(out)])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2
    assert len(err) == 1, err
    assert err[0].startswith("dragval: error: ")
    assert field in err[0], err[0]
    assert "fix:" in err[0]
    assert "Traceback" not in err[0]
    assert SECRET not in err[0] and len(err[0]) < 500  # a short excerpt at most, never a file
    assert not out.exists() and not (tmp_path / "out.partial").exists()


def _closed_loop_doc(**operations) -> dict:
    from pathlib import Path

    doc = yaml.safe_load((Path(__file__).parents[1] / "scenarios"
                          / "closed_loop_li_mason_n5.yaml").read_text())
    doc["operations"].update(operations)
    return doc


def test_a_closed_loop_scenario_validates_and_writes_nothing(tmp_path, capsys, orekit):
    # `dragval run` flies closed loops (issue #20; tests/test_closed_loop_run.py): validate
    # accepts the published one and says it is a closed loop
    path = tmp_path / "loop.yaml"
    path.write_text(yaml.safe_dump(_closed_loop_doc()))
    assert main(["validate", str(path), "--out", str(tmp_path / "out")]) == 0
    assert "operations: closed loop" in capsys.readouterr().out
    assert not (tmp_path / "out").exists()


def test_replanning_cadence_off_the_sample_grid_is_refused(tmp_path, capsys):
    # 25,920 s: not a multiple of 600 s samples (the margin keeps the cadence: not finer)
    doc = _closed_loop_doc(replan_every_days=0.3, margin_replan_every_days=None)
    doc["sample_step_s"] = 600
    path = tmp_path / "loop.yaml"
    path.write_text(yaml.safe_dump(doc))
    assert main(["validate", str(path)]) == 2
    err = capsys.readouterr().err
    assert "operations.replan_every_days" in err and "sample_step_s" in err, err


def test_missing_scenario_file(tmp_path, capsys):
    assert main(["validate", str(tmp_path / "nope.yaml")]) == 2
    assert "is not a file" in capsys.readouterr().err


def test_real_process_exit_status_and_no_traceback(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(_doc(**{"spacecraft.mass_kg": -1}))
    proc = subprocess.run([sys.executable, "-m", "validation", "run", str(path), "--out",
                           str(tmp_path / "o")], capture_output=True, text=True)
    assert proc.returncode == 2
    assert "spacecraft.mass_kg" in proc.stderr and "Traceback" not in proc.stderr
    assert not (tmp_path / "o").exists()
