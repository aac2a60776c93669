"""JVM options against the CPU a replay spends off the propagating thread (issue #18 item 3).

    .venv/bin/python benchmarks/bench_jvm_threads.py [--repeats 3] [--replays 4] [--days 10]
        [--config NAME ...] [--json reports/benchmarks/jvm_threads.json]
    .venv/bin/python benchmarks/bench_jvm_threads.py --report [--json ...]   # markdown tables

Each configuration (CONFIGS: a JIT mode and JVM options) runs in its own process, which replays
one satellite (400 km, 51.6 deg, NRLMSISE-00, the default truth model and integrator, 600 s
samples) `--replays` times in a row. For every replay it reads, while the propagation runs,
every thread's CPU (user + system, /proc/self/task/*/stat; bench_cpu_threads.thread_cpu),
grouped by the name HotSpot gives its threads (C1/C2 compiler, GC, VM thread, ...; JPype's
reference-queue thread keeps its own), and the propagating thread's CPU (time.thread_time).
The first replay is the process's cold one, the later ones are warm. Configurations are
interleaved, their order rotated every repeat, and the load average is recorded with each: the
machine is shared, so the numbers to read are ratios (process / propagating thread) and their
ranges across repeats. Every replay's trajectories are digested (SHA-256 of the rows each
propagation returns): the options must not change a bit, and the report says whether they did.

bench_cpu_threads.py (one timed replay after warm-ups, more thread detail, JFR) is the
single-configuration companion; this one is the option matrix.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))

from bench_cpu_threads import scenario_doc, thread_cpu, thread_group  # noqa: E402

from validation.orekit.runtime import C2_THRESHOLDS  # noqa: E402

OUT_JSON = ROOT / "reports" / "benchmarks" / "jvm_threads.json"
# name -> (DRAGVAL_JIT, extra JVM options for DRAGVAL_JVM_ARGS). runtime.jvm_args() puts its
# own (-Xmn512m; with both compilers, runtime.C2_THRESHOLDS) before the extra options; HotSpot
# takes the last of a repeated one. In the first two runs of jvm_threads.json, before
# C2_THRESHOLDS became the default, "tiered" had HotSpot's C2 thresholds (C2_DEFAULT) and
# "tiered-c2late" added C2_THRESHOLDS as extra options; the GC variants had HotSpot's too.
C2_LATE = ",".join(C2_THRESHOLDS)  # the default since; "tiered-c2late" repeats it
C2_DEFAULT = ("-XX:Tier4InvocationThreshold=5000,-XX:Tier4MinInvocationThreshold=600,"
              "-XX:Tier4CompileThreshold=15000,-XX:Tier4BackEdgeThreshold=40000")
CONFIGS = {
    "tiered": ("tiered", ""),  # the defaults for a process that said nothing: G1, -Xmn512m
    "tiered-c2default": ("tiered", C2_DEFAULT),  # HotSpot's own C2 thresholds
    "tiered-serial": ("tiered", "-XX:+UseSerialGC"),
    "tiered-parallel": ("tiered", "-XX:+UseParallelGC"),
    "tiered-c2late": ("tiered", C2_LATE),
    "c1": ("c1", ""),  # what `dragval run` gives a small run (runtime.jit_mode)
    "c1-serial": ("c1", "-XX:+UseSerialGC"),
    "c1-parallel": ("c1", "-XX:+UseParallelGC"),
    "c1-xmn128": ("c1", "-Xmn128m"),  # a quarter of the default young generation
    "c1-xmn1g": ("c1", "-Xmn1g"),
    "c1-xmn2g": ("c1", "-Xmn2g"),
}
# thread groups (bench_cpu_threads.thread_group, or a thread's own name) -> column label. Serial
# GC collects on the VM thread; JPype's reference-queue thread runs a Python collection after
# each Java one (reports/benchmarks/cold_start_cpu.md).
GROUPS = {"propagating": "propagating", "JIT C2": "JIT C2", "JIT C1": "JIT C1", "GC": "GC",
          "VM thread": "VM thread", "Python Referenc": "JPype reference queue"}


def child(days: float, model: str, replays: int) -> dict:
    """In this process: `replays` replays, each with its threads' CPU and trajectory digest."""
    sys.path.insert(0, str(ROOT))
    from validation.config.scenario import parse_scenario
    from validation.runs import replay as replay_mod

    original = replay_mod.propagate_satellite
    current: dict = {}  # the replay being measured: spans, rows digests, window

    def measured(scenario, sat_index, *a, **k):
        tid = threading.get_native_id()
        current.setdefault("start", (thread_cpu(), time.process_time()))
        t0 = time.thread_time()
        rows = original(scenario, sat_index, *a, **k)
        current["propagating_s"] = current.get("propagating_s", 0.0) + time.thread_time() - t0
        current["end"] = (thread_cpu(), time.process_time())
        current.setdefault("tids", set()).add(tid)
        current.setdefault("digests", []).append(hashlib.sha256(rows.tobytes()).hexdigest())
        return rows

    replay_mod.propagate_satellite = measured
    doc = scenario_doc(days, model, 1, 1)
    out = []
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(replays):
            current.clear()
            replay_mod.replay(parse_scenario({**doc, "name": f"r{k}"}), ROOT, Path(tmp) / f"r{k}")
            (before, p0), (after, p1) = current["start"], current["end"]
            groups: dict[str, float] = {}
            for tid, (name, cpu) in after.items():
                group = "propagating" if tid in current["tids"] else thread_group(name)
                groups[group] = groups.get(group, 0.0) + cpu - before.get(tid, (name, 0.0))[1]
            prop = current["propagating_s"]
            out.append({"replay": k, "process_cpu_s": p1 - p0, "propagating_cpu_s": prop,
                        "ratio": (p1 - p0) / prop,
                        "groups": {g: round(v, 3) for g, v in
                                   sorted(groups.items(), key=lambda kv: -kv[1]) if v > 0.0005},
                        "digest": hashlib.sha256("".join(current["digests"]).encode()).hexdigest()})
    from validation.orekit import runtime

    return {"replays": out, "jvm_args": runtime.jvm_args(), "jit": runtime.jit_mode()}


def run_config(name: str, args) -> dict:
    jit, extra = CONFIGS[name]
    env = dict(os.environ, DRAGVAL_JIT=jit, DRAGVAL_JVM_ARGS=extra, DRAGVAL_AOT="0")
    env.pop("PYTEST_CURRENT_TEST", None)
    load0 = os.getloadavg()[0]
    t0 = time.perf_counter()
    done = subprocess.run([sys.executable, __file__, "--child", "--days", str(args.days),
                           "--model", args.model, "--replays", str(args.replays)],
                          env=env, capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"{name} failed: {done.stderr[-2000:]}")
    result = json.loads([ln for ln in done.stdout.splitlines() if ln.startswith("{")][-1])
    return {"config": name, "load": [round(load0, 2), round(os.getloadavg()[0], 2)],
            "wall_s": round(time.perf_counter() - t0, 1), **result}


def _range(values) -> str:
    values = list(values)
    return f"{statistics.median(values):.3f} ({min(values):.3f}–{max(values):.3f})"


def report(data: dict) -> str:
    """Markdown: per run of this script (--append adds runs), per configuration and replay,
    medians (ranges) over the repeats."""
    return "\n\n".join(f"#### `{run['command']}`\n\n" + _run_report(run) for run in data["runs"])


def _run_report(data: dict) -> str:
    days = data["days"]
    names = list(dict.fromkeys(r["config"] for r in data["results"]))
    shown = list(GROUPS)[1:]
    lines = ["| configuration | replay | process / propagating | propagating ms per sat-day | "
             "process ms per sat-day | " + " | ".join(f"{GROUPS[g]} s" for g in shown)
             + " | other s |", "|---" * (6 + len(shown)) + "|"]
    for name in names:
        runs = [r for r in data["results"] if r["config"] == name]
        for k in range(len(runs[0]["replays"])):
            reps = [r["replays"][k] for r in runs]
            med = lambda xs: statistics.median(list(xs))  # noqa: E731
            cells = [f"{med(p['groups'].get(g, 0.0) for p in reps):.2f}" for g in shown]
            other = med(sum(v for g, v in p["groups"].items() if g not in GROUPS) for p in reps)
            lines.append(
                f"| {name} | {'first' if k == 0 else f'warm {k}'} | {_range(p['ratio'] for p in reps)} | "
                f"{1e3 * med(p['propagating_cpu_s'] for p in reps) / days:.0f} | "
                f"{1e3 * med(p['process_cpu_s'] for p in reps) / days:.0f} | "
                + " | ".join(cells) + f" | {other:.2f} |")
    digests = {r["replays"][k]["digest"] for r in data["results"] for k in range(len(r["replays"]))}
    loads = [x for r in data["results"] for x in r["load"]]
    lines += ["", f"{len(data['results'])} processes, load average {min(loads):.1f}–{max(loads):.1f}; "
              f"trajectory digests: {len(digests)} distinct "
              f"({'every replay of every configuration has the same bits' if len(digests) == 1 else 'OPTIONS CHANGED BITS'})."]
    return "\n".join(lines)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", nargs="*", default=list(CONFIGS), choices=list(CONFIGS))
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--replays", type=int, default=4, help="replays per process; the first is cold")
    ap.add_argument("--days", type=float, default=10.0)
    ap.add_argument("--model", default="nrlmsise00")
    ap.add_argument("--json", type=Path, default=OUT_JSON)
    ap.add_argument("--report", action="store_true", help="print the tables of --json")
    ap.add_argument("--append", action="store_true", help="add this run to --json's runs")
    ap.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.child:
        print(json.dumps(child(args.days, args.model, args.replays)))
        return 0
    if args.report:
        print(report(json.loads(args.json.read_text())))
        return 0
    results = []
    run = {"days": args.days, "model": args.model, "replays": args.replays,
           "configs": {n: CONFIGS[n] for n in args.config}, "results": results,
           "command": "python benchmarks/bench_jvm_threads.py " + " ".join(sys.argv[1:])}
    data = json.loads(args.json.read_text()) if args.append and args.json.exists() else {"runs": []}
    data["runs"].append(run)
    for k in range(args.repeats):
        shift = k % len(args.config)
        for name in args.config[shift:] + args.config[:shift]:
            r = run_config(name, args)
            results.append(r)
            print(f"{k + 1} {name:16s} load {r['load'][0]:5.2f} wall {r['wall_s']:6.1f} s  ratios "
                  + " ".join(f"{p['ratio']:.3f}" for p in r["replays"]) + "  propagating "
                  + " ".join(f"{p['propagating_cpu_s']:.2f}" for p in r["replays"]), flush=True)
            args.json.parent.mkdir(parents=True, exist_ok=True)
            args.json.write_text(json.dumps(data, indent=1) + "\n")  # after every process
    print(_run_report(run))
    return 0


if __name__ == "__main__":
    sys.exit(main())
