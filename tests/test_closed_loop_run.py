"""`dragval run` / `dragval validate` of a closed loop (issue #20): a run folder with every
replan, a foreign --out refused, and bad combinations exit 2 naming the
field with nothing written."""

import copy
import json

import pandas as pd
import pytest
import yaml
from test_closed_loop_ensemble import TINY

from validation.cli import main


def _write(path, **changes):
    doc = copy.deepcopy(TINY)
    doc.update(changes)
    path.write_text(yaml.safe_dump(doc))
    return path


def _nothing_written(tmp_path, before):
    assert sorted(p.name for p in tmp_path.iterdir()) == before


def test_dragval_run_of_an_operations_scenario_writes_every_replan(orekit, tmp_path, capsys,
                                                                   monkeypatch):
    monkeypatch.chdir(tmp_path)
    path = _write(tmp_path / "cl.yaml")
    assert main(["validate", str(path)]) == 0
    assert "operations: closed loop, a replan every 1 d" in capsys.readouterr().out
    assert not (tmp_path / "runs").exists()  # validate writes nothing

    out = tmp_path / "cl_tiny"
    assert main(["run", str(path), "--out", str(out), "--threads", "1"]) == 0
    printed = capsys.readouterr().out
    lines = [line for line in printed.splitlines() if " replan " in line]
    replans = pd.read_parquet(out / "replans.parquet")
    # one row per replan, each printed as it was made, with the solver's status and verdict
    assert len(replans) == len(lines) >= 2 and list(replans["replan"]) == list(range(len(lines)))
    assert "constant replan 0 at day 0: planned (IPOPT" in lines[0]
    assert set(replans["status"]) <= {"planned", "infeasible"}
    assert replans["solver"].str.startswith("IPOPT").all()
    assert replans["elapsed_s"].tolist() == [86400.0 * j for j in range(len(replans))]
    metrics = json.loads((out / "metrics.json").read_text())
    loop = metrics["constant"]["closed_loop"]
    assert loop["replans"] == len(replans)
    assert loop["infeasible_verdicts"] == int((replans["status"] != "planned").sum())
    # the flown schedule is the one the trajectories fly (their commanded area column)
    traj = pd.read_parquet(out / "trajectories.parquet")
    flown = pd.read_parquet(out / "flown_schedule.parquet")
    assert len(flown) > 0 and set(flown["case"]) == {"constant"}
    high = traj[traj["area_m2"] > TINY["spacecraft"]["area_nominal_m2"]]
    assert set(high["sat_index"]) <= set(flown["satellite"])
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["kind"] == "closed_loop" and manifest["replans"] == len(replans)
    assert (out / "figures" / "separations_constant.png").is_file()
    # `dragval compare` rewrites the same metrics.json, the closed-loop scores included
    written = (out / "metrics.json").read_bytes()
    assert main(["compare", str(out)]) == 0
    assert (out / "metrics.json").read_bytes() == written


def test_a_foreign_out_is_refused_with_nothing_written(tmp_path, capsys):
    path = _write(tmp_path / "cl.yaml")
    foreign = tmp_path / "mine"
    foreign.mkdir()
    (foreign / "notes.txt").write_text("keep")
    before = sorted(p.name for p in tmp_path.iterdir())
    assert main(["run", str(path), "--out", str(foreign)]) == 2
    assert "--out" in capsys.readouterr().err
    _nothing_written(tmp_path, before)
    assert [p.name for p in foreign.iterdir()] == ["notes.txt"]


@pytest.mark.parametrize("changes, args, field", [
    ({"planner": None, "schedule": {"kind": "nominal"}, "utility": None}, [], "operations"),
    ({}, ["--dask", "local"], "--dask"),
    ({"epoch": "2018-01-01T00:00:00Z", "utility": None,
      "fleet": {"count": 2, "orbit": {"semi_major_axis_km": 6846.0, "inclination_deg": 90.0}},
      "planner": {"method": "sin2017-lp", "horizon_days": 2},
      "operations": {"replan_every_days": 0.5}}, [], "operations.replan_every_days"),
    ({"operations": {"replan_every_days": 1, "latency_h": 30}}, [], "operations"),
    ({"operations": {"replan_every_days": 1, "calibration_h": 6}}, [], "operations"),  # no fit
    ({"planner": {**TINY["planner"], "options": {"n_intervals": 2}}}, [],
     "planner.options.n_intervals"),
])
@pytest.mark.parametrize("command", ["run", "validate"])
def test_bad_closed_loop_input_exits_2_naming_the_field(tmp_path, capsys, changes, args, field,
                                                        command):
    path = _write(tmp_path / "cl.yaml", **changes)
    before = sorted(p.name for p in tmp_path.iterdir())
    if command == "validate" and args:
        pytest.skip("validate has no --dask")
    assert main([command, str(path), "--out", str(tmp_path / "out"), *args]) == 2
    err = capsys.readouterr().err
    assert f"error: {field}" in err, err
    _nothing_written(tmp_path, before)
