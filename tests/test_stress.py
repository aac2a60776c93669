"""Pairs of concurrent `dragval run` processes never crash the JVM (issue #13 item 4).

The crash was a JPype race between Python threads (runtime.jpype_lock says which); it showed in
~3 % of processes when two runs shared the cores. Long (a pair is ~10-25 s on 2 cores), so these
run only when selected: DRAGVAL_STRESS_PAIRS sets the number of pairs (default 200).
"""

import json
import os
import subprocess
import sys

import pytest
from conftest import ROOT

pytestmark = pytest.mark.stress

PAIRS = int(os.environ.get("DRAGVAL_STRESS_PAIRS", "200"))


@pytest.fixture(autouse=True)
def _only_when_selected(request):
    # an hour of both cores: never part of a plain `pytest`, even before the marker is excluded
    if "stress" not in (request.config.getoption("markexpr") or ""):
        pytest.skip("stress test: select it with -m stress")


def _stress(tmp_path, *options) -> dict:
    summary = tmp_path / "summary.json"
    subprocess.run([sys.executable, str(ROOT / "benchmarks" / "stress_pairs.py"), "--pairs", str(PAIRS),
                    "--workdir", str(tmp_path / "work"), "--json", str(summary), *options],
                   cwd=ROOT, check=False)
    return json.loads(summary.read_text())


def test_concurrent_runs_do_not_crash(tmp_path):
    s = _stress(tmp_path)
    assert s["pairs"] == PAIRS
    assert s["crashed_processes"] == 0, s["hs_err_logs"]
    assert s["hung_processes"] == 0
    assert s["exit_status_counts"] == {"0": 2 * PAIRS}, s["failures"]
    assert s["pairs_unloadable"] == []


def test_concurrent_runs_into_one_folder(tmp_path):
    """Both runs of a pair share --out: one computes, the other waits and succeeds or exits 2."""
    s = _stress(tmp_path, "--same-out")
    assert s["crashed_processes"] == 0, s["hs_err_logs"]
    assert s["hung_processes"] == 0
    assert s["pairs_not_as_required"] == [], s["failures"]
    assert s["pairs_unloadable"] == []
