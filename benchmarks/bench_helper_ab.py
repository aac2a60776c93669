"""One Java helper against the plain Orekit object it stands in for, in whole replays of one
process: benchmarks/cold_one_sat.yaml (1 satellite, 10 days, NRLMSISE-00), the two alternating
round by round, the propagating thread's CPU of each replay, the first three rounds the JIT's
warm-up. Alternating in one JVM is the only A/B this shared VM resolves to a few per cent
(separate runs drift by 30 % within minutes: reports/benchmarks.md).

    .venv/bin/python benchmarks/bench_helper_ab.py --helper propagator [--rounds 20]
    .venv/bin/python benchmarks/bench_helper_ab.py --helper gravity [--rounds 20]
    .venv/bin/python benchmarks/bench_helper_ab.py --helper mean [--rounds 20]
    .venv/bin/python benchmarks/bench_helper_ab.py --helper shadow-checks [--rounds 20]
    .venv/bin/python benchmarks/bench_helper_ab.py --helper weather-stops [--rounds 20]

`propagator`: DragvalNumericalPropagator (velocity columns of the orbit's Jacobian) against
Orekit's NumericalPropagator; `gravity`: DragvalGravityField against Orekit's
HolmesFeatherstoneAttractionModel; `mean`: DragvalEcksteinHechlerTheory (the samples' mean
elements) against Orekit's EcksteinHechlerTheory; `shadow-checks`: DragvalConicalFlux's eclipse
detectors checked at their adaptive interval against the fixed 300 s ("orekit" in the printout;
not the same bits: the two locate the same events from different checks); `weather-stops`: our
DP853 ending steps on both sides of the space weather's jumps against date detectors resetting
the derivatives after them (not the same bits: the state after a jump is integrated, not
interpolated). Prints the medians and the per-round ratios plain / helper.

`--against REV --class NAME` compares a helper class with its own version at an earlier commit:
REV's `validation/orekit/jvm/NAME.java`, renamed NAME_old, is compiled with the machine's javac
against Orekit's jars and this tree's helper jar and put on the class path; the old variant's
replays build everything with it in NAME's place (helpers._java). `--threads 2` runs two
replays at once per variant and round and compares the wall time of the pair (the cores'
shared memory: reports/benchmarks.md, Round 12).

    .venv/bin/python benchmarks/bench_helper_ab.py --against e0811a2 --class DragvalTabulatedEarthFrame
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def _plain(helper: str):
    """(attribute of validation.orekit.helpers, the plain Orekit stand-in for it)."""
    if helper == "gravity":
        from org.orekit.forces.gravity import HolmesFeatherstoneAttractionModel

        return "gravity_field", HolmesFeatherstoneAttractionModel
    if helper == "mean":
        from org.orekit.propagation.conversion.osc2mean import EcksteinHechlerTheory

        return "eckstein_hechler_theory", EcksteinHechlerTheory
    if helper == "shadow-checks":
        from validation.orekit import helpers as jvm_helpers

        adaptive = jvm_helpers.conical_flux

        def fixed(*args):
            flux = adaptive(*args)
            if hasattr(flux, "setAdaptiveChecks"):
                flux.setAdaptiveChecks(False)
            return flux

        return "conical_flux", fixed
    if helper == "weather-stops":
        from validation.orekit import helpers as jvm_helpers

        both = jvm_helpers.stop_at

        def with_detectors(integrator, offsets, after_s=None):
            both(integrator, offsets)  # the stops before the jumps only
            return False  # so the propagator gets Orekit's date detectors after them

        return "stop_at", with_detectors
    from org.orekit.propagation.numerical import NumericalPropagator

    return "numerical_propagator", NumericalPropagator


def replay_rounds(helper: str, rounds: int) -> dict[str, list[float]]:
    """Thread CPU (s) of one replay per variant and round, after three warm-up rounds."""
    from validation.config.scenario import load_scenario
    from validation.config.schedule import resolve_profiles
    from validation.config.timeutil import to_absolute_date
    from validation.orekit import helpers as jvm_helpers
    from validation.orekit import runtime
    from validation.orekit.atmosphere import build_atmosphere
    from validation.orekit.forces import environment
    from validation.orekit.space_weather import weather_grid
    from validation.runs.replay import propagate_satellite
    from validation.runs.specs import density_spec

    if not runtime.start().compiled_helpers:
        sys.exit("bench_helper_ab: the helpers are not loaded (no jar, no javac)")
    attr, plain = _plain(helper)
    variants = {"dragval": getattr(jvm_helpers, attr), "orekit": plain}
    sc, base = load_scenario(ROOT / "benchmarks" / "cold_one_sat.yaml")
    profile = resolve_profiles(sc, base)[0]
    env = environment()
    dens = density_spec(sc.truth.density[0])
    start = to_absolute_date(sc.epoch_utc)
    atm = build_atmosphere(dens, env.earth, sun=env.sun,
                           span=(start, start.shiftedBy(sc.duration_days * 86400.0), env.utc))
    cpu: dict[str, list[float]] = {name: [] for name in variants}
    rows = {}
    try:
        for k in range(rounds):
            for name in (list(variants) if k % 2 == 0 else list(reversed(variants))):
                setattr(jvm_helpers, attr, variants[name])
                t0 = time.thread_time()
                rows[name] = propagate_satellite(sc, 0, profile, atm, env, weather=weather_grid(dens))
                if k >= 3:
                    cpu[name].append(time.thread_time() - t0)
    finally:
        setattr(jvm_helpers, attr, variants["dragval"])
    same = rows["dragval"].tobytes() == rows["orekit"].tobytes()
    print(f"{helper}: the two replays' rows are {'bit-identical' if same else 'NOT bit-identical'}")
    return cpu


def compile_old(rev: str, name: str, out: Path) -> str:
    """REV's NAME.java compiled as NAME_old into `out`; returns the new name."""
    import re
    import shutil
    import subprocess

    from validation.orekit import runtime

    javac = shutil.which("javac")
    if javac is None:
        sys.exit("bench_helper_ab: --against needs a JDK's javac on PATH")
    source = subprocess.run(["git", "-C", str(ROOT), "show", f"{rev}:validation/orekit/jvm/{name}.java"],
                            capture_output=True, text=True, check=True).stdout
    old = f"{name}_old"
    path = out / f"{old}.java"
    path.write_text(re.sub(rf"\b{name}\b", old, source))
    jars = [*runtime._orekit_jars(), runtime.JVM_SOURCES / runtime.JAR_NAME]
    subprocess.run(runtime.javac_command(javac, out, [path], jars), check=True)
    return old


def against_rounds(rev: str, name: str, rounds: int, threads: int) -> dict[str, list[float]]:
    """Replays with this tree's NAME and with REV's, alternating; per round the thread CPU of
    one replay (threads=1) or the wall time of `threads` replays at once."""
    import tempfile
    import threading

    import jpype

    with tempfile.TemporaryDirectory(prefix="dragval_ab_") as tmp:
        old = compile_old(rev, name, Path(tmp))
        jpype.addClassPath(tmp)
        from validation.config.scenario import load_scenario
        from validation.config.schedule import resolve_profiles
        from validation.config.timeutil import to_absolute_date
        from validation.orekit import helpers as jvm_helpers
        from validation.orekit import runtime
        from validation.orekit.atmosphere import build_atmosphere
        from validation.orekit.forces import environment
        from validation.orekit.space_weather import weather_grid
        from validation.runs.replay import propagate_satellite
        from validation.runs.specs import density_spec

        if not runtime.start().compiled_helpers:
            sys.exit("bench_helper_ab: the helpers are not loaded (no jar, no javac)")
        own_java = jvm_helpers._java

        def java(cls_name: str):
            return own_java(old if cls_name == name else cls_name)

        sc, base = load_scenario(ROOT / "benchmarks" / "cold_one_sat.yaml")
        profile = resolve_profiles(sc, base)[0]
        dens = density_spec(sc.truth.density[0])
        start = to_absolute_date(sc.epoch_utc)
        variants = {"dragval": own_java, rev: java}
        built = {}
        for label, lookup in variants.items():
            jvm_helpers._java = lookup
            env = environment()
            built[label] = (env, build_atmosphere(
                dens, env.earth, sun=env.sun,
                span=(start, start.shiftedBy(sc.duration_days * 86400.0), env.utc)))
        jvm_helpers._java = own_java

        def replay(label):
            env, atm = built[label]
            return propagate_satellite(sc, 0, profile, atm, env, weather=weather_grid(dens))

        cost: dict[str, list[float]] = {label: [] for label in variants}
        rows = {}
        try:
            for k in range(rounds):
                for label in (list(variants) if k % 2 == 0 else list(reversed(variants))):
                    jvm_helpers._java = variants[label]
                    if threads == 1:
                        t0 = time.thread_time()
                        rows[label] = replay(label)
                        dt = time.thread_time() - t0
                    else:
                        pair = [threading.Thread(target=replay, args=(label,)) for _ in range(threads)]
                        t0 = time.perf_counter()
                        for t in pair:
                            t.start()
                        for t in pair:
                            t.join()
                        dt = time.perf_counter() - t0
                        rows[label] = replay(label) if k == 0 else rows[label]
                    if k >= 3:
                        cost[label].append(dt)
        finally:
            jvm_helpers._java = own_java
    same = rows["dragval"].tobytes() == rows[rev].tobytes()
    print(f"{name} against {rev}: the two replays' rows are "
          f"{'bit-identical' if same else 'NOT bit-identical'}")
    return cost


def report(cpu: dict[str, list[float]], what: str = "s a replay (thread CPU)") -> None:
    other = next(name for name in cpu if name != "dragval")
    ratios = [o / d for o, d in zip(cpu[other], cpu["dragval"])]
    for name, v in cpu.items():
        print(f"{name:8s} median {statistics.median(v):.3f} {what}")
    print(f"{other} / dragval per round: {', '.join(f'{r:.2f}' for r in ratios)}; "
          f"median {statistics.median(ratios):.3f}")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--helper", choices=("propagator", "gravity", "mean", "shadow-checks", "weather-stops"),
                    default="propagator")
    ap.add_argument("--rounds", type=int, default=20)
    ap.add_argument("--against", metavar="REV", help="compare --class with its version at REV")
    ap.add_argument("--class", dest="cls", metavar="NAME", help="a helper class, e.g. DragvalNRLMSISE00")
    ap.add_argument("--threads", type=int, default=1, choices=(1, 2),
                    help="with --against: replays at once per variant and round")
    args = ap.parse_args()
    if (args.against is None) != (args.cls is None):
        ap.error("--against and --class go together")
    if args.against:
        what = "s a replay (thread CPU)" if args.threads == 1 else f"s for {args.threads} at once (wall)"
        report(against_rounds(args.against, args.cls, max(args.rounds, 4), args.threads), what)
    else:
        report(replay_rounds(args.helper, max(args.rounds, 4)))


if __name__ == "__main__":
    main()
