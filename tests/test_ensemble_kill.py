"""A real SIGKILL in the middle of an ensemble (issue 19): the next `dragval run` resumes with
only the unfinished members and writes the same ensemble.parquet as an uninterrupted run.
The in-process version (an interruption after a member, a damaged piece) is in
test_ensemble.py and runs in the default suite."""

import copy
import json
import signal
import subprocess
import sys
import time

import pytest
import yaml
from conftest import BASE_SCENARIO

pytestmark = pytest.mark.nightly


def _scenario(path):
    doc = copy.deepcopy(BASE_SCENARIO)
    doc.update(name="ens_kill", sample_step_s=600, comparison={"target_deg": 1.0},
               execution={"threads": 1},
               monte_carlo={"members": 6, "seed": 4, "density": {"scale_log_sigma": 0.3},
                            "initial_state_sigma": {"along_track_m": 1000}})
    path.write_text(yaml.safe_dump(doc))
    return path


def _run(scenario, out, cwd):
    return subprocess.Popen([sys.executable, "-m", "validation", "run", str(scenario), "--out",
                             str(out)], cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True)


def test_a_sigkilled_ensemble_resumes_with_only_its_unfinished_members(tmp_path):
    scenario = _scenario(tmp_path / "ens.yaml")
    clean = _run(scenario, tmp_path / "clean", tmp_path)
    assert clean.wait(timeout=900) == 0, clean.stderr.read()
    proc = _run(scenario, tmp_path / "killed", tmp_path)
    try:
        second = tmp_path / "killed.partial" / "pieces" / "member_00001.parquet"
        deadline = time.monotonic() + 600
        while not second.is_file() and time.monotonic() < deadline:
            time.sleep(0.05)
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
    kept = {p.name for p in (tmp_path / "killed.partial" / "pieces").glob("member_?????.parquet")}
    assert 2 <= len(kept) < 6
    resumed = _run(scenario, tmp_path / "killed", tmp_path)
    assert resumed.wait(timeout=900) == 0, resumed.stderr.read()
    manifest = json.loads((tmp_path / "killed" / "manifest.json").read_text())
    # (a key mismatch, e.g. another checkout editing validation/ in between, recomputes all)
    assert (manifest["members_resumed"], manifest["members_computed"]) == \
        (len(kept), 6 - len(kept)), manifest["run_key"]
    assert (tmp_path / "killed" / "ensemble.parquet").read_bytes() == \
        (tmp_path / "clean" / "ensemble.parquet").read_bytes()
