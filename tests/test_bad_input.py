"""Bad input: one line naming the field and the fix, exit status 2, no traceback, no output."""

import copy
import subprocess
import sys

import pytest
import yaml

from validation.cli import main

from conftest import BASE_SCENARIO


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
    ("epoch before CSSI data", _doc(epoch="1950-01-01T00:00:00Z", schedule={"kind": "nominal"},
                                    truth={"density": {"mode": "variable", "model": "nrlmsise00"}}), "truth.density[0]"),
    ("threads zero", _doc(execution={"threads": 0}), "execution.threads"),
]


@pytest.mark.parametrize("label, text, field", CASES, ids=[c[0] for c in CASES])
def test_malformed_scenario_exits_2_with_one_line(tmp_path, capsys, label, text, field, orekit):
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    out = tmp_path / "out"
    code = main(["run", str(path), "--out", str(out)])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2
    assert len(err) == 1, err
    assert err[0].startswith("dragval: error: ")
    assert field in err[0], err[0]
    assert "fix:" in err[0]
    assert "Traceback" not in err[0]
    assert not out.exists() and not (tmp_path / "out.partial").exists()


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
