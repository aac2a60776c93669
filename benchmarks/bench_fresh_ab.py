"""A fresh `dragval run` of this tree against the same in a git worktree of another commit,
interleaved (issue #18, cold start): the two alternate run by run, so that the drift of a shared
VM (30 % within minutes) falls on both alike; the per-round ratio is the measure.

    python benchmarks/bench_fresh_ab.py --against e0811a2 [--rounds 10] [--scenario FILE]

Each run is `python -m validation run SCENARIO --out DIR` from the tree's root (so `validation`
is that tree's package, with its own helper jar), DRAGVAL_SERVER=0; wall and CPU (user +
system, the JVM's threads included). The worktree is made in a temporary folder and removed.
"""

from __future__ import annotations

import argparse
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SCENARIO = ROOT / "benchmarks" / "cold_one_sat.yaml"


def fresh_run(tree: Path, scenario: Path, out: Path) -> tuple[float, float]:
    shutil.rmtree(out, ignore_errors=True)
    env = {**os.environ, "DRAGVAL_SERVER": "0"}
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-m", "validation", "run", str(scenario), "--out", str(out)],
                   cwd=tree, env=env, capture_output=True, check=True)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--against", required=True, help="the other commit (any git revision)")
    ap.add_argument("--rounds", type=int, default=10)
    ap.add_argument("--scenario", type=Path, default=SCENARIO)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix="dragval_fresh_ab_") as tmp:
        other = Path(tmp) / "other"
        subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", "-q", str(other),
                        args.against], check=True)
        try:
            trees = {args.against: other, "this tree": ROOT}
            runs: dict[str, list[tuple[float, float]]] = {name: [] for name in trees}
            for k in range(args.rounds):
                order = list(trees) if k % 2 == 0 else list(reversed(trees))
                for name in order:
                    runs[name].append(fresh_run(trees[name], args.scenario.resolve(),
                                                Path(tmp) / "run"))
                print(f"round {k + 1}: " + ", ".join(
                    f"{n} {runs[n][-1][0]:.2f} s wall / {runs[n][-1][1]:.2f} s CPU" for n in trees),
                    f"(load {os.getloadavg()[0]:.2f})", flush=True)
        finally:
            subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(other)],
                           check=False)
    med = statistics.median
    base, ours = runs[args.against], runs["this tree"]
    for name, rs in runs.items():
        print(f"{name:>12}: median wall {med(r[0] for r in rs):.2f} s, CPU {med(r[1] for r in rs):.2f} s")
    print(f"this tree / {args.against}, per round: wall median "
          f"{med(o[0] / b[0] for o, b in zip(ours, base)):.3f}, CPU median "
          f"{med(o[1] / b[1] for o, b in zip(ours, base)):.3f}")


if __name__ == "__main__":
    main()
