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
`--replay`: whole replays with either field, alternating (benchmarks/bench_helper_ab.py).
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
        from bench_helper_ab import replay_rounds, report

        report(replay_rounds("gravity", max(args.rounds, 4)))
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


if __name__ == "__main__":
    main()
