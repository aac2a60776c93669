"""The reference cross-check in small (reports/crosscheck.md): one day of the constant-density
case, dragval at the reference's integrator against benchmarks/crosscheck_orekit.py, a
plain-Orekit propagation that shares no code with dragval, compared through their OEM files.

46 s on the shared 2-core machine (30 s CPU): two JVM starts, one satellite-day on each side."""

import json
import subprocess
import sys
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
# After one day the two agree to 0.3 mm (10 days: 6 cm). Of the deliberate configuration mistakes
# of reports/crosscheck.md's sensitivity table, the smallest the comparison is meant to catch (the
# SRP shadow of the oblate Earth instead of a sphere) moves the one-day position by 0.145 m, the
# others by 3.6 m (no SRP) to 1 km (air at rest); 1 cm is 35x the agreement and 14x below that.
# (The EOP tidal corrections and the IERS 2003 frames, 1.7 mm and 0.5 mm, are below any bound.)
BOUND_1D_M = 0.01


def test_one_day_against_plain_orekit(tmp_path):
    doc = yaml.safe_load((ROOT / "benchmarks" / "crosscheck_matched.yaml").read_text())
    doc.update(name="crosscheck_1d", duration_days=1)
    doc["truth"]["density"] = [d for d in doc["truth"]["density"] if d["mode"] == "constant"]
    scenario = tmp_path / "crosscheck_1d.yaml"
    scenario.write_text(yaml.safe_dump(doc))
    dragval = str(Path(sys.executable).with_name("dragval"))
    for cmd in ([dragval, "run", str(scenario), "--out", str(tmp_path / "run"), "--threads", "1"],
                [dragval, "export", str(tmp_path / "run"), "--oem", str(tmp_path / "oem")],
                [sys.executable, str(ROOT / "benchmarks" / "crosscheck_orekit.py"), "--cases",
                 "constant", "--days", "1", "--out", str(tmp_path / "ref"), "--compare",
                 str(tmp_path / "oem"), "--json", str(tmp_path / "crosscheck.json")]):
        done = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=300)
        assert done.returncode == 0, done.stderr
    (result,) = json.loads((tmp_path / "crosscheck.json").read_text())["comparisons"]
    assert result["samples"] == 145  # every 600 s over the day, both ends
    assert result["start_m"] < 1e-6  # the same osculating state at the epoch
    assert result["at_1d_m"] < BOUND_1D_M, result
