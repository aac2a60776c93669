"""Nightly runs: baselines and their verdicts, cache hits, resume after SIGKILL, Dask, determinism."""

import copy
import dataclasses
import json
import os
import shutil
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ET
from pathlib import Path
from types import SimpleNamespace

import pandas as pd
import pytest
import yaml
from conftest import BASE_SCENARIO

from validation import load_run
from validation.cli import main as dragval
from validation.ops import nightly
from validation.ops.nightly import SUMMARY_JSON, SUMMARY_MD, SUMMARY_XML
from validation.runs.folder import RunKey

SUMMARIES = {SUMMARY_JSON, SUMMARY_MD, SUMMARY_XML}


def _tiny(name: str, tags=("nightly",), duration_days=0.25) -> dict:
    doc = copy.deepcopy(BASE_SCENARIO)
    doc.update(name=name, tags=list(tags), duration_days=duration_days, sample_step_s=600)
    doc["schedule"]["intervals"][0].update(start_utc="2014-02-11T01:00:00Z",
                                           end_utc="2014-02-11T03:00:00Z")
    doc["execution"] = {"threads": 1}
    return doc


def _write(folder: Path, doc: dict, file: str | None = None) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / (file or f"{doc['name']}.yaml")
    path.write_text(yaml.safe_dump(doc) if isinstance(doc, dict) else doc)
    return path


def _nightly(scen: Path, out: Path, baselines: Path, *extra: str) -> int:
    return dragval(["nightly", str(scen), "--out", str(out), "--baselines", str(baselines),
                           *extra])


def _summary(out: Path) -> dict:
    return json.loads((out / SUMMARY_JSON).read_text())


def _metrics(summary: dict, scenario: str) -> dict:
    entry = next(s for s in summary["scenarios"] if s["name"] == scenario)
    return {m["metric"]: m for m in entry["metrics"]}


@pytest.fixture(scope="module")
def first(tmp_path_factory):
    """One nightly over a folder with a tagged and an untagged scenario, no baselines yet."""
    root = tmp_path_factory.mktemp("nightly")
    scen = root / "scenarios"
    _write(scen, _tiny("nA"))
    _write(scen, _tiny("untagged", tags=("demo",)))
    t0 = time.perf_counter()
    code = _nightly(scen, root / "out", root / "baselines", "--tag", "nightly", "--threads", "1")
    return SimpleNamespace(root=root, scen=scen, out=root / "out", baselines=root / "baselines",
                           code=code, wall_s=time.perf_counter() - t0)


@pytest.fixture
def accepted(first, tmp_path):
    """A baseline folder holding nA's baseline, accepted from the first run (tolerance 1e-3)."""
    folder = tmp_path / "baselines"
    assert dragval(["baseline", "accept", str(first.out / "nA"), "--baselines", str(folder),
                           "--tolerance-default", "1e-3"]) == 0
    return folder


def _edit_baseline(folder: Path, change) -> None:
    path = folder / "nA.yaml"
    entries = yaml.safe_load(path.read_text())
    path.write_text(yaml.safe_dump(change(entries), sort_keys=False))


def test_first_nightly_runs_tagged_scenarios_and_reports_new_metrics(first):
    assert first.code == 0  # metrics without a baseline are new, not failures
    assert {p.name for p in first.out.iterdir()} == {"nA"} | SUMMARIES  # untagged not run
    summary = _summary(first.out)
    (entry,) = summary["scenarios"]
    assert (entry["name"], entry["run"], entry["verdict"]) == ("nA", "computed", "new")
    run = load_run(first.out / "nA")
    got = {m["metric"]: m["value"] for m in entry["metrics"]}
    case = run.metrics["constant"]
    assert got["constant.max_altitude_drop_km"] == case["max_altitude_drop_km"]
    assert got["constant.final_raan_spread_deg"] == case["final_raan_spread_deg"]
    assert got["constant.final_successive_separation_deg.sat0-sat1"] == \
        case["final_successive_separation_deg"]["sat0-sat1"]
    assert got["constant.altitude_drop_km.sat1"] == case["altitude_drop_km"]["sat1"]
    assert {m["status"] for m in entry["metrics"]} == {"new"}
    assert not first.baselines.exists()  # nightly never writes baselines

    suites = ET.parse(first.out / SUMMARY_XML).getroot()
    cases = suites.findall("testsuite/testcase")
    assert sorted(c.get("name") for c in cases) == sorted(got)
    assert all(c.find("skipped") is not None for c in cases)
    assert suites.get("skipped") == str(len(got)) and suites.get("failures") == "0"
    md = (first.out / SUMMARY_MD).read_text()
    assert "| nA | computed | **new** |" in md
    assert all(f"`{m}`" in md for m in got)
    # the comparison's scores are metrics too: schedule-only, so only the achieved side
    assert got["constant.comparison.achieved.altitude_spent_km"] == case["max_altitude_drop_km"]
    assert not any(".comparison.planned." in m for m in got)
    assert entry["comparison"] == {"constant": case["comparison"]}
    assert "| constant | — | 0.25 | achieved |" in md


def test_summary_shows_planned_beside_achieved():
    from validation.ops.nightly import markdown

    entry = {"name": "p", "run": "cached", "verdict": "pass", "file": "p.yaml", "run_dir": "out/p",
             "error": None, "wall_s": 1.0, "sat_days_computed": 0, "sat_days_resumed": 0,
             "counts": dict.fromkeys(("ok", "new", "regression", "missing"), 0), "metrics": [],
             "comparison": {"constant": {
                 "has_plan": True, "target_deg": 72.0, "window_days": 100.0,
                 "planned": {"utility_deg_days": 1234.5, "final_error_max_deg": 0.0},
                 "achieved": {"utility_deg_days": 1000.25, "final_error_max_deg": 3.5}}}}
    summary = {"verdict": "pass", "started_utc": "a", "finished_utc": "b", "dragval_version": "0",
               "runtime": {"orekit_version": "13", "java_version": "21", "data_fingerprint": "x"},
               "scenario_dir": "s", "tags": [], "baselines": "b", "executor": "threads",
               "scenarios": [entry]}
    md = markdown(summary)
    assert "| constant | 72 | 100 | planned | 1234.5 | 0 | — | — | — |" in md
    assert "| constant | 72 | 100 | achieved | 1000.25 | 3.5 | — | — | — |" in md


def test_unchanged_scenario_is_a_cache_hit(first, capsys):
    traj = first.out / "nA" / "trajectories.parquet"
    before = traj.stat().st_mtime_ns
    manifest = (first.out / "nA" / "manifest.json").read_text()
    t0 = time.perf_counter()
    assert _nightly(first.scen, first.out, first.baselines, "--tag", "nightly") == 0
    print(f"cache hit nightly: {time.perf_counter() - t0:.2f} s (first run {first.wall_s:.1f} s)",
          file=sys.stderr)
    assert "nA: cached" in capsys.readouterr().out
    (entry,) = _summary(first.out)["scenarios"]
    assert entry["run"] == "cached" and entry["sat_days_computed"] == 0
    assert traj.stat().st_mtime_ns == before
    assert (first.out / "nA" / "manifest.json").read_text() == manifest


@pytest.mark.parametrize("field, value", [("scenario_digest", "0" * 64),
                                          ("helpers", "other-helper-set")],
                         ids=["scenario changed", "other Java helper set"])
def test_run_folder_with_another_key_is_recomputed(first, tmp_path, field, value):
    out = tmp_path / "out"
    shutil.copytree(first.out / "nA", out / "nA")
    manifest_path = out / "nA" / "manifest.json"
    manifest = json.loads(manifest_path.read_text())
    manifest["run_key"][field] = value
    manifest_path.write_text(json.dumps(manifest))
    assert _nightly(first.scen, out, tmp_path / "bl", "--tag", "nightly") == 0
    (entry,) = _summary(out)["scenarios"]
    assert entry["run"] == "computed" and entry["sat_days_computed"] == pytest.approx(0.5)
    assert json.loads(manifest_path.read_text())["cache_key"] == entry["cache_key"]
    assert json.loads(manifest_path.read_text())["run_key"][field] != value


def test_run_keys_are_compared_as_fields():
    key = RunKey("digest", "0.1.0", "code", "13.1.9", "data", "java")
    assert key.same_scenario_run(key)
    assert key.same_scenario_run(dataclasses.replace(key, schedule_digest="plan"))  # planned run
    for field in ("scenario_digest", "dragval_version", "code_digest", "orekit_version",
                  "data_fingerprint", "helpers"):
        assert not key.same_scenario_run(dataclasses.replace(key, **{field: "other"})), field
    assert not key.same_scenario_run(None)
    assert RunKey.from_manifest({"run_key": key.as_dict()}) == key
    assert RunKey.from_manifest({"cache_key": "digest|0.1.0|code"}) is None  # dragval 0.1 folder


def _shift_baseline(accepted, metric, delta):
    def shift(entries):
        for e in entries:
            if e["metric"] == metric:
                e["value"] += delta
        return entries

    _edit_baseline(accepted, shift)


def test_within_tolerance_passes(first, accepted, capsys):
    entries = yaml.safe_load((accepted / "nA.yaml").read_text())
    assert [sorted(e) for e in entries] == [["metric", "tolerance", "value", "why"]] * len(entries)
    metric = "constant.max_altitude_drop_km"
    _shift_baseline(accepted, metric, 0.5e-3)  # half the tolerance
    assert _nightly(first.scen, first.out, accepted, "--tag", "nightly") == 0
    assert "nA: cached, pass" in capsys.readouterr().out
    got = _metrics(_summary(first.out), "nA")
    assert {m["status"] for m in got.values()} == {"ok"}
    assert got[metric]["drift"] == pytest.approx(-0.5e-3)
    assert got[metric]["tolerance"] == 1e-3


def test_tolerance_breach_exits_1_and_names_the_metric(first, accepted, capsys):
    metric = "constant.final_successive_separation_deg.sat0-sat1"
    _shift_baseline(accepted, metric, 2e-3)  # twice the tolerance
    assert _nightly(first.scen, first.out, accepted, "--tag", "nightly") == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("dragval: regression: nA: " + metric), err
    summary = _summary(first.out)
    assert summary["verdict"] == "fail" and summary["scenarios"][0]["verdict"] == "fail"
    got = _metrics(summary, "nA")
    assert [m for m, v in got.items() if v["status"] != "ok"] == [metric]
    assert got[metric]["status"] == "regression"
    failures = [c.get("name") for c in ET.parse(first.out / SUMMARY_XML).getroot().iter("testcase")
                if c.find("failure") is not None]
    assert failures == [metric]
    assert f"| `{metric}` |" in (first.out / SUMMARY_MD).read_text()


def test_baseline_metric_missing_from_run_fails_and_unbaselined_metric_is_new(first, accepted,
                                                                             capsys):
    dropped = "constant.altitude_drop_km.sat0"
    _edit_baseline(accepted, lambda entries: [e for e in entries if e["metric"] != dropped] + [
        {"metric": "constant.retired_metric_deg", "value": 1.0, "tolerance": 0.1, "why": "test"}])
    assert _nightly(first.scen, first.out, accepted, "--tag", "nightly") == 1
    assert "constant.retired_metric_deg is missing from the run" in capsys.readouterr().err
    got = _metrics(_summary(first.out), "nA")
    assert got["constant.retired_metric_deg"]["status"] == "missing"
    assert got[dropped]["status"] == "new"

    _edit_baseline(accepted, lambda entries: entries[:-1])  # only the new metric is left
    assert _nightly(first.scen, first.out, accepted, "--tag", "nightly") == 0


def test_accept_again_keeps_chosen_tolerance_and_reason(first, accepted, capsys):
    metric = "constant.final_raan_spread_deg"

    def choose(entries):
        for e in entries:
            if e["metric"] == metric:
                e.update(value=123.0, tolerance=0.25, why="SRP shadow model differs by platform")
        return entries

    _edit_baseline(accepted, choose)
    capsys.readouterr()
    assert dragval(["baseline", "accept", str(first.out / "nA"), "--baselines",
                           str(accepted)]) == 0
    assert f"changed: {metric}" in capsys.readouterr().out
    entry = next(e for e in yaml.safe_load((accepted / "nA.yaml").read_text())
                 if e["metric"] == metric)
    assert entry["value"] == load_run(first.out / "nA").metrics["constant"][metric.split(".")[1]]
    assert (entry["tolerance"], entry["why"]) == (0.25, "SRP shadow model differs by platform")


def test_accept_refuses_a_folder_that_is_not_a_finished_run(first, tmp_path, capsys):
    (tmp_path / "half").mkdir()
    code = dragval(["baseline", "accept", str(tmp_path / "half"), "--baselines",
                           str(tmp_path / "bl")])
    assert code == 2
    assert "RUN_DIR" in capsys.readouterr().err
    assert not (tmp_path / "bl").exists()


def test_a_broken_run_does_not_hide_the_other_scenarios(first, tmp_path, monkeypatch, capsys):
    scen = tmp_path / "scen"
    _write(scen, _tiny("nA"))  # the scenario of `first`, so its run is a cache hit
    _write(scen, _tiny("nB"))

    def boom(scenario, *args, **kwargs):
        raise RuntimeError(f"propagation diverged in {scenario.name}")

    monkeypatch.setattr(nightly, "run_scenario", boom)  # nA is cached, so only nB calls it
    assert _nightly(scen, first.out, tmp_path / "bl") == 1
    assert "dragval: run failed: nB: RuntimeError: propagation diverged in nB" in capsys.readouterr().err
    runs = {s["name"]: (s["run"], s["verdict"]) for s in _summary(first.out)["scenarios"]}
    assert runs == {"nA": ("cached", "new"), "nB": ("error", "error")}
    errors = ET.parse(first.out / SUMMARY_XML).getroot().findall("testsuite/testcase/error")
    assert len(errors) == 1 and "diverged" in errors[0].get("message")


def _bad_dirs():
    good = _tiny("good")
    bad = copy.deepcopy(good)
    bad.update(name="bad")
    bad["fleet"]["count"] = 0
    return [
        ("bad scenario", {"good.yaml": good, "bad.yaml": bad}, ["bad.yaml", "fleet.count"]),
        ("not yaml", {"good.yaml": good, "broken.yaml": "name: [unclosed\n"},
         ["broken.yaml", "valid YAML"]),
        ("same name twice", {"good.yaml": good, "copy.yaml": good}, ["good.yaml: name", "copy.yaml"]),
        ("nothing tagged", {"untagged.yaml": _tiny("u", tags=())}, ["SCENARIO_DIR", "tagged nightly"]),
    ]


@pytest.mark.parametrize("label, files, expected", _bad_dirs(), ids=[c[0] for c in _bad_dirs()])
def test_bad_scenario_folder_exits_2_naming_file_and_field(tmp_path, capsys, label, files,
                                                          expected):
    for name, doc in files.items():
        _write(tmp_path / "scen", doc, name)
    code = _nightly(tmp_path / "scen", tmp_path / "out", tmp_path / "bl", "--tag", "nightly")
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2
    assert len(err) == 1 and err[0].startswith("dragval: error: "), err
    assert all(text in err[0] for text in expected), err[0]
    assert "Traceback" not in err[0]
    assert not (tmp_path / "out").exists()  # refused before anything ran


def test_malformed_baseline_exits_2_before_running(first, tmp_path, capsys):
    (tmp_path / "bl").mkdir()
    (tmp_path / "bl" / "nA.yaml").write_text(yaml.safe_dump(
        [{"metric": "constant.max_altitude_drop_km", "value": "about 0.2", "tolerance": 1e-3,
          "why": "x"}]))
    assert _nightly(first.scen, tmp_path / "out", tmp_path / "bl", "--tag", "nightly") == 2
    err = capsys.readouterr().err
    assert "nA.yaml [0].value" in err and "Traceback" not in err
    assert not (tmp_path / "out").exists()


def test_killed_nightly_resumes_only_what_was_unfinished(tmp_path):
    scen = tmp_path / "scen"
    for name in ("k1", "k2", "k3"):
        _write(scen, _tiny(name, duration_days=0.5))
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "validation", "nightly", str(scen), "--out", str(out),
           "--baselines", str(tmp_path / "bl"), "--threads", "1"]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    # Kill once k1 is whole and k2 has one finished satellite, so that the restart has to
    # tell a result (k1) from a partial folder (k2) and resume the latter.
    k2_pieces = out / "k2.partial" / "pieces"
    deadline = time.time() + 240
    while time.time() < deadline and proc.poll() is None and not (
            (out / "k1").is_dir() and any(k2_pieces.glob("*.parquet"))):
        time.sleep(0.02)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    assert (out / "k1").is_dir()
    assert not (out / "k2").exists() and not (out / "k3").exists(), "kill landed too late"
    assert not SUMMARIES & {p.name for p in out.iterdir()}  # no summary of a half nightly
    k2_done = len(list(k2_pieces.glob("*.parquet")))
    assert k2_done == 1
    k1_mtime = (out / "k1" / "trajectories.parquet").stat().st_mtime_ns

    again = subprocess.run(cmd, capture_output=True, text=True)
    assert again.returncode == 0, again.stderr
    runs = {s["name"]: s for s in _summary(out)["scenarios"]}
    assert list(runs) == ["k1", "k2", "k3"]
    assert runs["k1"]["run"] == "cached"
    assert runs["k2"]["run"] == "resumed"
    assert (runs["k2"]["sat_days_resumed"], runs["k2"]["sat_days_computed"]) == (0.5, 0.5)
    assert runs["k3"]["run"] == "computed"
    assert (out / "k1" / "trajectories.parquet").stat().st_mtime_ns == k1_mtime
    # every result once, nothing partial or old left beside them
    assert sorted(p.name for p in out.iterdir()) == sorted({"k1", "k2", "k3"} | SUMMARIES)
    for name in runs:
        counts = load_run(out / name).trajectories.groupby("satellite").size()
        assert counts.tolist() == [int(0.5 * 86400 / 600) + 1] * 2


def _same_results(a: Path, b: Path) -> None:
    pd.testing.assert_frame_equal(load_run(a / "nA").trajectories,
                                  load_run(b / "nA").trajectories, check_exact=True)
    values = [{m: v["value"] for m, v in _metrics(_summary(out), "nA").items()} for out in (a, b)]
    assert values[0] == values[1]


def test_dask_local_cluster_gives_the_same_numbers(first, tmp_path, monkeypatch):
    from distributed import Client, get_task_stream

    seen = {}
    real = nightly.run_scenario

    def spy(*args, executor=None, **kwargs):
        assert isinstance(executor, Client)
        seen["workers"] = executor.scheduler_info()["workers"]
        with get_task_stream(executor) as stream:
            result = real(*args, executor=executor, **kwargs)
        seen["tasks"] = [t["key"] for t in stream.data]
        return result

    monkeypatch.setattr(nightly, "run_scenario", spy)
    out = tmp_path / "dask"
    assert _nightly(first.scen, out, tmp_path / "bl", "--tag", "nightly", "--dask", "local") == 0
    assert _summary(out)["scenarios"][0]["run"] == "computed"
    workers = seen["workers"]
    assert len(workers) == 2 and all(w.startswith("tcp://127.0.0.1:") for w in workers)
    assert [w["nthreads"] for w in workers.values()] == [1, 1]
    # both satellites were propagated on the cluster, not in local threads
    assert len(seen["tasks"]) == 2 and all("compute_piece" in str(k) for k in seen["tasks"])
    _same_results(first.out, out)


def test_two_runs_give_identical_results(first, tmp_path):
    out = tmp_path / "again"
    assert _nightly(first.scen, out, tmp_path / "bl", "--tag", "nightly", "--threads", "2") == 0
    assert _summary(out)["scenarios"][0]["run"] == "computed"
    _same_results(first.out, out)


def test_bad_thread_count_is_refused(tmp_path):
    with pytest.raises(SystemExit) as exc:
        _nightly(tmp_path, tmp_path / "out", tmp_path / "bl", "--threads", "0")
    assert exc.value.code == 2
