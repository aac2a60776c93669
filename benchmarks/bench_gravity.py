"""The 10 x 10 field: Orekit's HolmesFeatherstoneAttractionModel against dragval's
DragvalGravityField (the tabulated Earth frame's transform taken directly, the same sum in
Cartesian form), in one JVM.

    .venv/bin/python benchmarks/bench_gravity.py [--rounds 8] [--calls 2000]
    .venv/bin/python benchmarks/bench_gravity.py --replay [--rounds 12]

The first: ns per gradient call.
Both on the same time-variable EIGEN-6S 10 x 10 field (dragval's tabulated one), at the same
positions (400 km, random directions) and dates (30 s apart, so that each call interpolates the
coefficients anew, as in a propagation); the rounds alternate the two models, and the first two
are the JIT's warm-up. Needs javac for the timing loop (benchmarks/purejava/GradientLoop.java).
`--replay`: the propagating thread's CPU of benchmarks/cold_one_sat.yaml's replay (1 satellite,
10 days, NRLMSISE-00) with either field, alternating, the first three rounds the warm-up.
"""

from __future__ import annotations

import argparse
import glob
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--rounds", type=int, default=8)
    ap.add_argument("--calls", type=int, default=2000)
    ap.add_argument("--repeats", type=int, default=200, help="passes over the calls per round")
    ap.add_argument("--replay", action="store_true", help="whole replays instead of gradient calls")
    args = ap.parse_args()
    if args.replay:
        replay_rounds(max(args.rounds, 4))
        return
    javac = shutil.which("javac")
    if javac is None:
        sys.exit("bench_gravity: needs javac for its timing loop")
    import jpype
    import numpy as np
    import orekit_jpype

    with tempfile.TemporaryDirectory() as tmp:
        jars = sorted(glob.glob(os.path.join(os.path.dirname(orekit_jpype.__file__), "jars", "*.jar")))
        subprocess.run([javac, "--release", "17", "-nowarn", "-cp", os.pathsep.join(jars), "-d", tmp,
                        str(ROOT / "benchmarks" / "purejava" / "GradientLoop.java")], check=True)
        jpype.addClassPath(tmp)
        from validation.orekit import runtime

        runtime.start()
        from org.hipparchus.geometry.euclidean.threed import Vector3D
        from org.orekit.forces.gravity import HolmesFeatherstoneAttractionModel
        from org.orekit.forces.gravity.potential import GravityFieldFactory
        from org.orekit.time import AbsoluteDate, TimeScalesFactory

        from validation.orekit.forces import environment
        from validation.orekit.helpers import gravity_field, tabulated_field

        loop = jpype.JClass("GradientLoop")
        env = environment()
        field = tabulated_field(GravityFieldFactory.getNormalizedProvider(10, 10))
        body = env.earth.getBodyFrame()
        models = {"orekit": HolmesFeatherstoneAttractionModel(body, field),
                  "dragval": gravity_field(body, field)}
        if models["dragval"].getClass().getSimpleName() != "DragvalGravityField":
            sys.exit("bench_gravity: the helpers are not loaded (no jar, no javac)")
        rng = np.random.default_rng(1)
        units = rng.normal(size=(args.calls, 3))
        positions = jpype.JArray(Vector3D)([Vector3D(*(6.778e6 * u / np.linalg.norm(u))) for u in units])
        start = AbsoluteDate(2014, 2, 11, 0, 0, 0.0, TimeScalesFactory.getUTC())
        dates = jpype.JArray(AbsoluteDate)([start.shiftedBy(30.0 * i) for i in range(args.calls)])
        mu = field.getMu()
        times: dict[str, list[float]] = {name: [] for name in models}
        for k in range(args.rounds):
            order = list(models) if k % 2 == 0 else list(reversed(models))
            for name in order:
                ns = float(loop.nsPerCall(models[name], dates, positions, mu, args.repeats))
                if k >= 2:
                    times[name].append(ns)
        med = {name: statistics.median(v) for name, v in times.items()}
        for name, v in times.items():
            print(f"{name:8s} median {med[name]:6.0f} ns per gradient (rounds: {', '.join(f'{x:.0f}' for x in v)})")
        print(f"orekit / dragval: {med['orekit'] / med['dragval']:.2f}")


def replay_rounds(rounds: int) -> None:
    """Thread CPU of one replay per field, alternating; medians after three warm-up rounds."""
    import time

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

    runtime.start()
    from org.orekit.forces.gravity import HolmesFeatherstoneAttractionModel

    sc, base = load_scenario(ROOT / "benchmarks" / "cold_one_sat.yaml")
    profile = resolve_profiles(sc, base)[0]
    env = environment()
    dens = density_spec(sc.truth.density[0])
    start = to_absolute_date(sc.epoch_utc)
    atm = build_atmosphere(dens, env.earth, sun=env.sun,
                           span=(start, start.shiftedBy(sc.duration_days * 86400.0), env.utc))
    fields = {"dragval": jvm_helpers.gravity_field, "orekit": HolmesFeatherstoneAttractionModel}
    cpu: dict[str, list[float]] = {name: [] for name in fields}
    try:
        for k in range(rounds):
            for name in (list(fields) if k % 2 == 0 else list(reversed(fields))):
                jvm_helpers.gravity_field = fields[name]
                t0 = time.thread_time()
                propagate_satellite(sc, 0, profile, atm, env, weather=weather_grid(dens))
                if k >= 3:
                    cpu[name].append(time.thread_time() - t0)
    finally:
        jvm_helpers.gravity_field = fields["dragval"]
    ratios = [o / d for o, d in zip(cpu["orekit"], cpu["dragval"])]
    for name, v in cpu.items():
        print(f"{name:8s} median {statistics.median(v):.3f} s a replay (thread CPU)")
    print(f"orekit / dragval per round: {', '.join(f'{r:.2f}' for r in ratios)}; "
          f"median {statistics.median(ratios):.2f}")


if __name__ == "__main__":
    main()
