"""The JIT mode (runtime.jit_mode): a process that says it will propagate little starts the JVM
with C1 only; DRAGVAL_JIT overrides; a bad value is one clear error; and the compilers change
no bit of a run."""

import json
import os
import subprocess
import sys

import pytest

from validation.config.errors import InputError
from validation.orekit import runtime

HALF_DAY = """\
name: half_day
epoch: "2014-02-11T00:00:00Z"
duration_days: 0.5
sample_step_s: 600
fleet: {count: 1, orbit: {altitude_km: 400, inclination_deg: 51.6}}
truth:
  density: {mode: variable, model: nrlmsise00}
execution: {threads: 1}
"""


@pytest.fixture
def expected(monkeypatch):
    monkeypatch.delenv(runtime.JIT_ENV, raising=False)
    monkeypatch.setattr(runtime, "_expected_sat_days", None)

    def expect(sat_days):
        runtime.expect_work(sat_days)
        return runtime.jit_mode()

    return expect


def test_auto_picks_c1_only_for_a_process_that_expects_little_work(expected):
    assert runtime.jit_mode() == "tiered"  # nobody said: a notebook may propagate for hours
    assert expected(0) == "c1"
    assert expected(runtime.C1_MAX_SAT_DAYS) == "c1"
    assert "-XX:TieredStopAtLevel=1" in runtime.jvm_args()
    assert runtime.YOUNG_GENERATION in runtime.jvm_args()
    assert not set(runtime.C2_THRESHOLDS) & set(runtime.jvm_args())  # C2 is off: no thresholds
    assert expected(runtime.C1_MAX_SAT_DAYS * 1.01) == "tiered"
    assert not any("TieredStopAtLevel" in a for a in runtime.jvm_args())
    args = runtime.jvm_args()  # C2 waits for ten times HotSpot's counts (jvm_threads.md)
    assert all(a in args for a in runtime.C2_THRESHOLDS)


@pytest.mark.parametrize("value, mode", [("c1", "c1"), ("TIERED", "tiered"), (" auto ", "c1"),
                                         ("", "c1")])
def test_dragval_jit_overrides_the_choice(expected, monkeypatch, value, mode):
    monkeypatch.setenv(runtime.JIT_ENV, value)
    assert expected(1.0) == mode


def test_a_bad_dragval_jit_names_the_variable_and_the_values(expected, monkeypatch):
    monkeypatch.setenv(runtime.JIT_ENV, "c2")
    with pytest.raises(InputError) as err:
        runtime.jit_mode()
    assert err.value.field == "DRAGVAL_JIT" and "auto, c1 or tiered" in err.value.fix


def _run(scenario, out, jit):
    env = {k: v for k, v in os.environ.items() if k not in ("DRAGVAL_AOT", "DRAGVAL_JVM_ARGS")}
    done = subprocess.run([sys.executable, "-m", "validation", "run", str(scenario), "--out",
                           str(out)], env={**env, runtime.JIT_ENV: jit, "DRAGVAL_AOT": "0"},
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    manifest = json.loads((out / "manifest.json").read_text())
    return (out / "trajectories.parquet").read_bytes(), manifest["runtime"]


def test_c1_alone_and_tiered_compilers_write_the_same_bits(tmp_path):
    # tiered runs with runtime.C2_THRESHOLDS: the late C2 compiles change no bit either
    scenario = tmp_path / "half_day.yaml"
    scenario.write_text(HALF_DAY)
    c1, rt_c1 = _run(scenario, tmp_path / "c1", "c1")
    tiered, rt_tiered = _run(scenario, tmp_path / "tiered", "tiered")
    assert (rt_c1["jit"], rt_tiered["jit"]) == ("c1", "tiered")
    assert c1 == tiered


def test_a_started_runtime_puts_the_python_heap_out_of_the_collectors_sight(orekit):
    """JPype runs a full Python collection after every Java one: the objects alive when the
    runtime has started (imports, JPype's wrappers) are frozen, so those collections walk only
    what came after (runtime.freeze_python_heap; measured: the collecting thread's CPU in a
    30-satellite, 71-day replay 5.3 s -> 0.4 s)."""
    import gc

    assert gc.get_freeze_count() > 10_000  # the imports of pandas, scipy, Orekit's wrappers...
    before = gc.get_freeze_count()
    runtime.freeze_python_heap()  # again: only what was made since joins
    assert gc.get_freeze_count() >= before


FIGURES_FROZEN = """
import gc, sys
from pathlib import Path
from validation import load_scenario, replay
scenario, base = load_scenario(sys.argv[1])
replay(scenario, base, Path(sys.argv[2]))
import matplotlib.figure
print(any(o is matplotlib.figure.Figure for o in gc.get_objects()))
"""


def test_the_figures_imported_while_java_propagates_are_out_of_the_collectors_sight(tmp_path):
    """A replay imports matplotlib on a thread while Java propagates (runs.replay), then
    freezes it: otherwise JPype's full collection after every Java one walks its objects for the
    rest of the run (measured: that thread's CPU 0.7 -> 6.8 s over the 105 x 71-day replay)."""
    import subprocess
    import sys

    (tmp_path / "s.yaml").write_text(
        "name: frozen\nepoch: '2014-02-11T00:00:00Z'\nduration_days: 0.1\nsample_step_s: 600\n"
        "fleet: {count: 1, orbit: {altitude_km: 400, inclination_deg: 51.6}}\n"
        "truth: {density: {mode: constant, rho_kg_m3: 2.5e-12}}\n")
    out = subprocess.run([sys.executable, "-c", FIGURES_FROZEN, str(tmp_path / "s.yaml"),
                          str(tmp_path / "run")], capture_output=True, text=True, check=True)
    assert out.stdout.strip().splitlines()[-1] == "False"
