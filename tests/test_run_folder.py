"""The run-folder contract: a run never touches what it did not create, one writer per folder,
a damaged result is recomputed, and the size of a run is known (and bounded) before it starts."""

import copy
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
import yaml
from conftest import BASE_SCENARIO, ROOT, restore_sigint

from validation import load_run
from validation.cli import main
from validation.config.scenario import parse_scenario
from validation.runs.folder import WRITTEN, RunLock
from validation.runs.replay import replay


def _doc(**changes) -> dict:
    doc = copy.deepcopy(BASE_SCENARIO)
    doc.update(duration_days=0.25, sample_step_s=600, execution={"threads": 1})
    doc["schedule"]["intervals"][0].update(start_utc="2014-02-11T01:00:00Z",
                                           end_utc="2014-02-11T03:00:00Z")
    doc.update(changes)
    return doc


def _write(path: Path, doc: dict) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(yaml.safe_dump(doc))
    return path


def _tree(root: Path) -> dict[str, bytes]:
    return {str(p.relative_to(root)): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}


def _one_error_line(capsys) -> str:
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1, err
    assert err[0].startswith("dragval: error: ") and "fix:" in err[0]
    return err[0]


@pytest.fixture(scope="module")
def finished(tmp_path_factory):
    """One finished run of the small scenario, to copy from."""
    root = tmp_path_factory.mktemp("finished")
    scenario = _write(root / "tiny.yaml", _doc())
    assert main(["run", str(scenario), "--out", str(root / "tiny")]) == 0
    return root / "tiny", scenario


def test_out_holding_a_users_files_is_refused_and_left_alone(tmp_path, capsys, orekit):
    folder = tmp_path / "t"
    folder.mkdir()
    (folder / "ch1.tex").write_text("x")
    scenario = _write(folder / "tiny.yaml", _doc())
    before = _tree(tmp_path)
    assert main(["run", str(scenario), "--out", str(folder)]) == 2
    line = _one_error_line(capsys)
    assert "not a dragval run folder" in line and "ch1.tex" in line
    assert _tree(tmp_path) == before


def test_out_that_is_a_file_is_refused_and_not_renamed(tmp_path, capsys, orekit):
    scenario = _write(tmp_path / "tiny.yaml", _doc())
    target = tmp_path / "results.txt"
    target.write_text("mine")
    before = _tree(tmp_path)
    assert main(["run", str(scenario), "--out", str(target)]) == 2
    assert "not a dragval run folder" in _one_error_line(capsys)
    assert _tree(tmp_path) == before


def test_run_folder_of_another_scenario_is_refused(finished, tmp_path, capsys):
    run_dir, _ = finished
    shutil.copytree(run_dir, tmp_path / "tiny")
    other = _write(tmp_path / "other.yaml", _doc(name="other"))
    before = _tree(tmp_path)
    assert main(["validate", str(other), "--out", str(tmp_path / "tiny")]) == 2
    assert "run folder of scenario 'tiny'" in _one_error_line(capsys)
    assert main(["run", str(other), "--out", str(tmp_path / "tiny")]) == 2
    assert _tree(tmp_path) == before


@pytest.mark.parametrize("name", [".", "..", ".hidden", "a.partial"])
def test_scenario_name_that_is_not_a_plain_file_name_is_refused(tmp_path, capsys, monkeypatch,
                                                                orekit, name):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "runs" / "sibling").mkdir(parents=True)
    (tmp_path / "runs" / "sibling" / "keep.txt").write_text("x")
    scenario = _write(tmp_path / "s.yaml", _doc(name=name))
    before = _tree(tmp_path)
    assert main(["run", str(scenario)]) == 2
    assert "name" in _one_error_line(capsys)
    assert _tree(tmp_path) == before and sorted(os.listdir(tmp_path / "runs")) == ["sibling"]


def test_nightly_refuses_a_scenario_named_dot(tmp_path, capsys, orekit):
    _write(tmp_path / "scen" / "dot.yaml", _doc(name=".", tags=["nightly"]))
    (tmp_path / "out" / "sibling").mkdir(parents=True)
    before = _tree(tmp_path)
    assert main(["nightly", str(tmp_path / "scen"), "--out", str(tmp_path / "out"),
                 "--baselines", str(tmp_path / "bl")]) == 2
    assert "name" in _one_error_line(capsys)
    assert _tree(tmp_path) == before and (tmp_path / "out" / "sibling").is_dir()


def test_second_writer_exits_2_naming_the_holder(tmp_path, capsys, orekit):
    scenario = _write(tmp_path / "tiny.yaml", _doc())
    out = tmp_path / "tiny"
    with RunLock(out):
        assert main(["run", str(scenario), "--out", str(out)]) == 2
        assert f"being written by process {os.getpid()}" in _one_error_line(capsys)
    assert not out.exists() and not (tmp_path / "tiny.partial").exists()
    assert not (tmp_path / ".tiny.lock").exists()  # the holder removes its lock file


def test_two_processes_into_one_folder_commit_one_whole_result(tmp_path):
    scenario = _write(tmp_path / "tiny.yaml", _doc())
    out = tmp_path / "tiny"
    cmd = [sys.executable, "-m", "validation", "run", str(scenario), "--out", str(out)]
    procs = [subprocess.Popen(cmd, cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              text=True) for _ in range(2)]
    results = [(p.wait(timeout=600), p.stderr.read()) for p in procs]
    codes = sorted(code for code, _ in results)
    assert codes in ([0, 0], [0, 2]), results
    for code, err in results:
        assert "Traceback" not in err, err
        if code == 2:
            assert "is being written by process" in err
    run = load_run(out)
    assert len(run.trajectories) == 2 * 37
    assert sorted(os.listdir(tmp_path)) == ["tiny", "tiny.yaml"]


def test_rerun_into_its_own_folder_replaces_it_whole(finished, tmp_path, capsys):
    run_dir, scenario = finished
    shutil.copytree(run_dir, tmp_path / "tiny")
    assert main(["run", str(scenario), "--out", str(tmp_path / "tiny")]) == 0
    assert load_run(tmp_path / "tiny").manifest["sat_days_computed"] == pytest.approx(0.5)
    assert sorted(os.listdir(tmp_path)) == ["tiny"]


def _interrupted_run(tmp_path: Path, monkeypatch) -> tuple[Path, Path]:
    """A staging folder with every piece finished, as a run killed while assembling leaves it."""
    replay_module = sys.modules["validation.runs.replay"]  # `validation.runs.replay` is also the function
    scenario = _write(tmp_path / "tiny.yaml", _doc())
    out = tmp_path / "tiny"

    def killed(*args, **kwargs):
        raise RuntimeError("killed while assembling")

    with monkeypatch.context() as m:
        m.setattr(replay_module, "_assemble", killed)
        with pytest.raises(RuntimeError):
            main(["run", str(scenario), "--out", str(out)])
    staging = tmp_path / "tiny.partial"
    assert len(list((staging / "pieces").glob("*.parquet"))) == 2
    return scenario, staging


def test_damaged_and_copied_pieces_are_recomputed_with_a_warning(finished, tmp_path, monkeypatch,
                                                                 capsys):
    scenario, staging = _interrupted_run(tmp_path, monkeypatch)
    first, second = sorted((staging / "pieces").glob("*.parquet"))
    shutil.copy(first, second)  # a copied piece: another satellite's rows under this name
    first.write_bytes(first.read_bytes()[:300])  # a truncated piece
    capsys.readouterr()
    assert main(["run", str(scenario), "--out", str(tmp_path / "tiny")]) == 0
    err = capsys.readouterr().err
    assert "2 damaged piece(s)" in err and "recomputed" in err
    run = load_run(tmp_path / "tiny")
    assert run.manifest["sat_days_computed"] == pytest.approx(0.5)
    pd.testing.assert_frame_equal(run.trajectories, load_run(finished[0]).trajectories,
                                  check_exact=True)


def test_stray_temporary_files_in_staging_never_reach_the_result(tmp_path, monkeypatch):
    scenario, staging = _interrupted_run(tmp_path, monkeypatch)
    (staging / "result").mkdir()
    (staging / "result" / ".trajectories.parquet.x1y2.tmp").write_bytes(b"half a file")
    (staging / ".key.json.a1b2.tmp").write_text("{")
    assert main(["run", str(scenario), "--out", str(tmp_path / "tiny")]) == 0
    assert sorted(os.listdir(tmp_path / "tiny")) == sorted([*WRITTEN, "figures"])
    assert load_run(tmp_path / "tiny").manifest["sat_days_resumed"] == pytest.approx(0.5)
    assert sorted(os.listdir(tmp_path)) == ["tiny", "tiny.yaml"]


def test_a_users_file_in_the_staging_folder_stops_the_run_and_is_kept(tmp_path, monkeypatch,
                                                                      capsys):
    scenario, staging = _interrupted_run(tmp_path, monkeypatch)
    (staging / "notes.txt").write_text("mine")
    capsys.readouterr()
    before = _tree(tmp_path)
    assert main(["run", str(scenario), "--out", str(tmp_path / "tiny")]) == 2
    assert "notes.txt" in _one_error_line(capsys)
    assert _tree(tmp_path) == before


def test_truncated_result_in_a_nightly_folder_is_recomputed_with_a_warning(finished, tmp_path,
                                                                         capsys):
    run_dir, scenario = finished
    doc = yaml.safe_load(scenario.read_text())
    _write(tmp_path / "scen" / "tiny.yaml", {**doc, "tags": ["nightly"]})
    out = tmp_path / "out"
    shutil.copytree(run_dir, out / "tiny")
    traj = out / "tiny" / "trajectories.parquet"
    traj.write_bytes(traj.read_bytes()[:1000])
    argv = ["nightly", str(tmp_path / "scen"), "--out", str(out), "--baselines", str(tmp_path / "bl")]
    assert main(argv) == 0
    assert "damaged" in capsys.readouterr().err
    summary = json.loads((out / "summary.json").read_text())
    assert summary["scenarios"][0]["run"] == "computed"
    assert len(load_run(out / "tiny").trajectories) == 2 * 37


def test_validate_prints_the_size_and_refuses_a_run_beyond_the_limit(tmp_path, capsys, orekit):
    small = _write(tmp_path / "small.yaml", _doc())
    assert main(["validate", str(small)]) == 0
    assert "74 rows" in capsys.readouterr().out
    huge = _write(tmp_path / "huge.yaml", _doc(
        name="huge", duration_days=3650, sample_step_s=1, schedule={"kind": "nominal"},
        fleet={"satellites": [{"name": f"s{k}"} for k in range(1000)],
               "orbit": {"altitude_km": 400}}))
    for command in ("validate", "run"):
        assert main([command, str(huge), "--out", str(tmp_path / "huge")]) == 2
        line = _one_error_line(capsys)
        assert "rows" in line and "--yes-large" in line
    assert sorted(os.listdir(tmp_path)) == ["huge.yaml", "small.yaml"]


@pytest.mark.parametrize("threads", ["-1", "0", "100000", "two"])
def test_bad_thread_count_exits_2_before_anything_is_written(tmp_path, capsys, threads):
    scenario = _write(tmp_path / "tiny.yaml", _doc())
    with pytest.raises(SystemExit) as exc:
        main(["run", str(scenario), "--out", str(tmp_path / "o"), "--threads", threads])
    assert exc.value.code == 2
    assert "--threads" in capsys.readouterr().err
    assert sorted(os.listdir(tmp_path)) == ["tiny.yaml"]


@pytest.mark.parametrize("sig, code, word", [(signal.SIGINT, 130, "interrupted"),
                                             (signal.SIGTERM, 143, "terminated")])
def test_ctrl_c_or_sigterm_prints_one_line_and_exits(tmp_path, sig, code, word):
    """^C, and SIGTERM (kill, timeout, a scheduler), which used to crash the JVM's signal thread
    (JPype calling into Python without the GIL: exit 134 and an hs_err_pid*.log here)."""
    # ~2 min of propagation with the helpers: far longer than the wait below, on any machine
    doc = _doc(duration_days=365, sample_step_s=600)
    scenario = _write(tmp_path / "long.yaml", doc)
    proc = subprocess.Popen([sys.executable, "-m", "validation", "run", str(scenario), "--out",
                             str(tmp_path / "long")], cwd=tmp_path, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, preexec_fn=restore_sigint)
    try:
        # the size line is printed once the scenario is checked, before propagation starts
        assert "rows" in proc.stdout.readline()
        key = tmp_path / "long.partial" / "key.json"
        deadline = time.monotonic() + 120
        while not key.is_file() and time.monotonic() < deadline:  # staged: JVM up, run keyed
            time.sleep(0.2)
        time.sleep(2)  # satellites propagating
        proc.send_signal(sig)
        got = proc.wait(timeout=120)
    finally:
        if proc.poll() is None:
            proc.kill()
    err = proc.stderr.read()
    assert got == code, err
    lines = [ln for ln in err.splitlines() if ln.strip() and "%|" not in ln]
    assert lines == [f"dragval: {word}; finished pieces are kept and the next run resumes "
                     "them"], err
    assert not (tmp_path / "long").exists()
    assert not (tmp_path / ".long.lock").exists()
    assert not list(tmp_path.glob("hs_err_pid*.log"))
    assert (tmp_path / "long.partial" / "key.json").is_file()  # resumable


def test_replay_library_call_checks_the_folder_too(tmp_path, orekit):
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine" / "thesis.tex").write_text("x")
    from validation.config.errors import InputError

    with pytest.raises(InputError, match="not a dragval run folder"):
        replay(parse_scenario(_doc()), ROOT, tmp_path / "mine")
    assert (tmp_path / "mine" / "thesis.tex").read_text() == "x"


def test_out_below_a_file_is_refused_and_the_file_kept(tmp_path, capsys, orekit):
    scenario = _write(tmp_path / "tiny.yaml", _doc())
    (tmp_path / "file.txt").write_text("mine")
    before = _tree(tmp_path)
    assert main(["run", str(scenario), "--out", str(tmp_path / "file.txt" / "o")]) == 2
    assert "is not a folder" in _one_error_line(capsys)
    assert _tree(tmp_path) == before


def test_a_planned_run_prints_and_keeps_planned_beside_achieved(tmp_path, capsys, orekit):
    """Issue #15: the run folder of a planner scenario holds the comparison, and `dragval run`
    prints it; the planned numbers are the planner's (the N = 5 LP spends 7.94 km)."""
    doc = yaml.safe_load((ROOT / "scenarios" / "sin_2017_n5_lp.yaml").read_text())
    doc.update(duration_days=71, sample_step_s=86400, truth={"density": {"mode": "constant",
                                                                          "rho_kg_m3": 5.9616e-13}})
    scenario = _write(tmp_path / "lp.yaml", doc)
    assert main(["run", str(scenario), "--out", str(tmp_path / "lp")]) == 0
    out = capsys.readouterr().out
    assert "planned beside achieved" in out and "constant (planned -> achieved, 71 d, target 72 deg)" in out
    table = pd.read_csv(tmp_path / "lp" / "comparison.csv")
    assert bool(table["has_plan"].iloc[0])
    assert table["planned_altitude_spent_km"].iloc[0] == pytest.approx(7.94, abs=0.01)
    series = pd.read_parquet(tmp_path / "lp" / "comparison.parquet")
    assert {"planned_sep_deg", "achieved_sep_deg", "error_deg"} <= set(series.columns)
    assert series["planned_sep_deg"].notna().all()


def test_a_schedule_only_run_says_it_has_no_plan(finished):
    run_dir, _ = finished
    table = pd.read_csv(run_dir / "comparison.csv")
    assert not table["has_plan"].any() and table["planned_utility_deg_days"].isna().all()
    assert "No plan" in (run_dir / "comparison.md").read_text()


def test_compare_recreates_identical_comparison_files_without_orekit(finished, tmp_path, capsys):
    run_dir, _ = finished
    shutil.copytree(run_dir, tmp_path / "tiny")
    figures = sorted(f"figures/{p.name}" for p in (run_dir / "figures").iterdir())
    assert figures == ["figures/altitude_constant.png", "figures/area.png",
                       "figures/separations_constant.png"]
    names = ("comparison.parquet", "comparison.csv", "comparison.md", "metrics.json", *figures)
    before = {n: (tmp_path / "tiny" / n).read_bytes() for n in names}
    for n in names[:3] + names[4:]:  # metrics.json stays: load_run needs it (it is rewritten)
        (tmp_path / "tiny" / n).unlink()
    assert main(["compare", str(tmp_path / "tiny")]) == 0
    assert {n: (tmp_path / "tiny" / n).read_bytes() for n in names} == before
    assert "planned beside achieved" in capsys.readouterr().out
    assert sorted(os.listdir(tmp_path)) == ["tiny"]


@pytest.mark.parametrize("entry", ["figures/notes.txt", "figures/sub/", "extra/"])
def test_a_users_entry_beside_the_figures_makes_the_folder_foreign(finished, tmp_path, capsys,
                                                                   entry):
    run_dir, scenario = finished
    shutil.copytree(run_dir, tmp_path / "tiny")
    target = tmp_path / "tiny" / entry
    if entry.endswith("/"):
        target.mkdir()
    else:
        target.write_text("mine")
    before = _tree(tmp_path)
    assert main(["run", str(scenario), "--out", str(tmp_path / "tiny")]) == 2
    assert "not a dragval run folder" in _one_error_line(capsys)
    assert _tree(tmp_path) == before and target.exists()


def test_a_staging_file_that_vanishes_while_it_is_checked_was_dragvals(tmp_path, monkeypatch):
    """check_out runs before the lock, while another process may rename a temporary piece or
    commit result/: an entry gone by the time it is looked at is not a user's file."""
    from validation.runs import folder

    staging = tmp_path / "tiny.partial"
    (staging / "pieces").mkdir(parents=True)
    ghost = staging / "pieces" / ".constant__0000.parquet.ab12.tmp"
    listed = [ghost, staging / "result"]  # neither exists any more when it is examined
    real = folder._entries
    monkeypatch.setattr(folder, "_entries",
                        lambda p: listed[:1] if p == staging / "pieces" else
                        real(p) + listed[1:] if p == staging else real(p))
    assert folder.PartialRun.foreign_entries(staging) == []
    folder.check_out(tmp_path / "tiny", "tiny")  # no error


def test_the_run_key_digests_the_files_a_scenario_names(tmp_path, orekit):
    """A CSV schedule (or a space-weather or OEM file) edited under the same name changes the
    bits, so it must change the key: a cached or resumed result is never reused for it."""
    from validation.config.scenario import load_scenario
    from validation.runs.replay import run_key

    csv = tmp_path / "schedule.csv"
    csv.write_text("satellite,start_utc,end_utc,area_m2\n0,2014-02-11T01:00:00Z,2014-02-11T03:00:00Z,0.225\n")
    path = _write(tmp_path / "csv.yaml", _doc(schedule={"kind": "csv", "file": "schedule.csv"}))
    scenario, base = load_scenario(path)
    first = run_key(scenario, base)
    assert first.inputs_digest is not None
    assert run_key(scenario, base) == first  # the same file, the same key
    csv.write_text(csv.read_text().replace("03:00:00Z", "04:00:00Z"))
    second = run_key(scenario, base)
    assert second.inputs_digest != first.inputs_digest and not first.same_scenario_run(second)
    plain, plain_base = load_scenario(_write(tmp_path / "plain.yaml", _doc()))
    assert run_key(plain, plain_base).inputs_digest is None  # nothing named: no digest


def test_a_jvm_crash_log_goes_to_the_temporary_folder_not_the_users(orekit):
    """The JVM writes hs_err_pid<N>.log into the working directory unless told otherwise."""
    import tempfile

    from java.lang.management import ManagementFactory

    args = [str(a) for a in ManagementFactory.getRuntimeMXBean().getInputArguments()]
    (error_file,) = [a.split("=", 1)[1] for a in args if a.startswith("-XX:ErrorFile=")]
    assert Path(error_file).parent == Path(tempfile.gettempdir())
    assert "%p" in Path(error_file).name  # one file per process
