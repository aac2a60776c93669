"""Where a replay's CPU goes besides the propagating thread (issue #18 item 3), per JVM option set.

Each configuration runs in its own process (`DRAGVAL_JVM_ARGS`), which replays the scenario
once to warm up and then again, timed; during the timed replay's propagation every thread's CPU
is read from /proc/self/task/*/stat and grouped by the name HotSpot gives its threads (C1/C2
compiler, GC, VM thread, ...; threads JPype attached keep the interpreter's name). The target
is process CPU <= 1.2 x the propagating thread's. Configurations are interleaved across repeats;
CPU, not wall time, is the number (the machine is shared), and the load average is recorded.

    .venv/bin/python benchmarks/bench_cpu_threads.py --repeats 3 \
        --json reports/benchmarks/cpu_threads.json [--config default --config serial ...]

`--days`, `--model` (nrlmsise00 | constant), `--sats`/`--threads` (two satellites on two threads
give the scaling), `--warmups` (replays before the timed one; 0: the process's first). A
configuration is NAME=ARGS (comma-separated JVM options) or a preset name; DRAGVAL_JIT in the
environment applies to every one. BENCH_JFR=PATH also records the process (compilations,
deoptimisations, allocation samples) into PATH for `jfr print`.
"""

from __future__ import annotations

import argparse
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
CLK = os.sysconf("SC_CLK_TCK")

PRESETS = {
    "default": "",
    "serial": "-XX:+UseSerialGC",
    "parallel1": "-XX:+UseParallelGC,-XX:ParallelGCThreads=1",
    "g1-young": "-Xms1g,-Xmn512m",
    "serial-young": "-XX:+UseSerialGC,-Xms1g,-Xmn512m",
    "ci1": "-XX:CICompilerCount=2",  # the minimum with tiered compilation: one C1, one C2
    "c1only": "-XX:TieredStopAtLevel=1",
}


def thread_group(name: str) -> str:
    """The role of a thread from its Linux name (HotSpot sets them; 15 characters at most)."""
    rules = (("C2 Compiler", "JIT C2"), ("C1 Compiler", "JIT C1"), ("GC Thread", "GC"),
             ("G1 ", "GC"), ("VM Thread", "VM thread"), ("VM Periodic", "VM periodic"))
    return next((group for prefix, group in rules if name.startswith(prefix)), name)


def thread_cpu() -> dict[int, tuple[str, float]]:
    """CPU seconds (user + system) of each thread of this process, by tid, with its name."""
    out = {}
    for task in Path("/proc/self/task").iterdir():
        try:
            stat = (task / "stat").read_text()
            name = (task / "comm").read_text().strip()
        except OSError:  # the thread ended meanwhile
            continue
        fields = stat[stat.rindex(")") + 2:].split()
        out[int(task.name)] = (name, (int(fields[11]) + int(fields[12])) / CLK)
    return out


def scenario_doc(days: float, model: str, sats: int, threads: int) -> dict:
    density = {"mode": "constant"} if model == "constant" else {"mode": "variable", "model": model}
    return {"name": f"cpu_{model}", "epoch": "2014-02-11T00:00:00Z", "duration_days": days,
            "sample_step_s": 600, "fleet": {"count": sats, "orbit": {"altitude_km": 400,
                                                                     "inclination_deg": 51.6}},
            "truth": {"density": density}, "execution": {"threads": threads}}


def _start_recording():
    """A JFR recording (profile settings, every compilation and deoptimisation) of this whole
    process, for BENCH_JFR=PATH: JPype's JVM does not dump -XX:StartFlightRecording at exit."""
    from validation.orekit import runtime

    runtime.start()
    from java.time import Duration
    from jdk.jfr import Configuration, Recording

    rec = Recording(Configuration.getConfiguration("profile"))
    rec.enable("jdk.Compilation").withThreshold(Duration.ofMillis(0))
    rec.enable("jdk.Deoptimization")
    rec.enable("jdk.ObjectAllocationSample")
    rec.start()
    return rec


def child(days: float, model: str, sats: int, threads: int, warmups: int = 1) -> dict:
    """In this process: a warm-up replay, then the timed one with every thread's CPU."""
    sys.path.insert(0, str(ROOT))
    from validation.config.scenario import parse_scenario
    from validation.runs import replay as replay_mod

    spans: dict[int, list] = {}  # propagating tid -> [cpu at start, cpu at end]
    window: dict = {}  # every thread's CPU when the first propagation starts and the last ends
    lock = threading.Lock()
    original = replay_mod.propagate_satellite

    def timed(*a, **k):
        tid = threading.get_native_id()
        with lock:
            if not any(end is None for _, end in spans.values()):
                window["start"] = (thread_cpu(), time.process_time(), time.perf_counter())
                window["epoch"] = [time.time(), None]
            spans[tid] = [time.thread_time(), None]
        try:
            return original(*a, **k)
        finally:
            with lock:
                spans[tid][1] = time.thread_time()
                if all(end is not None for _, end in spans.values()):
                    window["end"] = (thread_cpu(), time.process_time(), time.perf_counter())
                    window["epoch"][1] = time.time()

    replay_mod.propagate_satellite = timed
    doc = scenario_doc(days, model, sats, threads)
    recording = _start_recording() if os.environ.get("BENCH_JFR") else None
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(warmups):
            replay_mod.replay(parse_scenario({**doc, "name": f"warm{k}"}), ROOT, Path(tmp) / f"w{k}")
        spans.clear()
        c0, w0 = time.process_time(), time.perf_counter()
        out = replay_mod.replay(parse_scenario(doc), ROOT, Path(tmp) / "timed")
        c1, w1 = time.process_time(), time.perf_counter()
        manifest = json.loads((out / "manifest.json").read_text())
    if recording is not None:
        from java.nio.file import Paths

        recording.dump(Paths.get(os.environ["BENCH_JFR"], []))
    (before, p0, t0), (after, p1, t1) = window["start"], window["end"]
    groups: dict[str, float] = {}
    for tid, (name, cpu) in after.items():
        group = "propagating" if tid in spans else thread_group(name)
        groups[group] = groups.get(group, 0.0) + cpu - before.get(tid, (name, 0.0))[1]
    prop = sum(end - start for start, end in spans.values())
    return {"replay_cpu_s": c1 - c0, "replay_wall_s": w1 - w0,
            "process_cpu_s": p1 - p0, "wall_s": t1 - t0, "propagating_cpu_s": prop,
            "ratio": (p1 - p0) / prop, "replay_ratio": (c1 - c0) / prop,
            "groups": {k: round(v, 3) for k, v in sorted(groups.items(), key=lambda kv: -kv[1])},
            "runtime_jvm_args": manifest["runtime"].get("jvm_args", ""),
            "window_epoch_s": window["epoch"]}


def run_config(name: str, jvm_args: str, args) -> dict:
    env = dict(os.environ, DRAGVAL_JVM_ARGS=jvm_args, DRAGVAL_AOT="0")
    env.pop("PYTEST_CURRENT_TEST", None)
    load = round(os.getloadavg()[0], 2)
    done = subprocess.run([sys.executable, __file__, "--child", "--days", str(args.days),
                           "--model", args.model, "--sats", str(args.sats),
                           "--threads", str(args.threads), "--warmups", str(args.warmups)],
                          env=env, capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"{name} failed: {done.stderr[-2000:]}")
    return {"config": name, "jvm_args": jvm_args, "load": load,
            **json.loads([ln for ln in done.stdout.splitlines() if ln.startswith("{")][-1])}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", action="append", help="NAME=ARGS or a preset name")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--days", type=float, default=10.0)
    ap.add_argument("--model", default="nrlmsise00")
    ap.add_argument("--sats", type=int, default=1)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--warmups", type=int, default=1, help="replays before the timed one")
    ap.add_argument("--json", type=Path)
    ap.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.child:
        print(json.dumps(child(args.days, args.model, args.sats, args.threads, args.warmups)))
        return 0
    configs = []
    for c in args.config or ["default"]:
        name, _, value = c.partition("=")
        configs.append((name, value if _ else PRESETS[name]))
    results = []
    for k in range(args.repeats):
        for name, jvm in (configs if k % 2 == 0 else configs[::-1]):
            r = run_config(name, jvm, args)
            results.append(r)
            top = ", ".join(f"{g} {v:.2f}" for g, v in list(r["groups"].items())[:5])
            print(f"{k + 1} {name:14s} load {r['load']:5.2f}  process {r['process_cpu_s']:6.2f} s "
                  f"propagating {r['propagating_cpu_s']:6.2f} s ratio {r['ratio']:.3f} (whole "
                  f"replay {r['replay_ratio']:.3f}) wall {r['wall_s']:.2f} s | {top}", flush=True)
    med = statistics.median
    print("\nmedians, during the propagation      process CPU  propagating  ratio  wall"
          "  (whole replay: ratio)")
    for name, _ in configs:
        rs = [r for r in results if r["config"] == name]
        print(f"{name:34s} {med(r['process_cpu_s'] for r in rs):10.2f} "
              f"{med(r['propagating_cpu_s'] for r in rs):12.2f} {med(r['ratio'] for r in rs):6.3f} "
              f"{med(r['wall_s'] for r in rs):5.2f}  ({med(r['replay_ratio'] for r in rs):.3f})")
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps({"days": args.days, "model": args.model, "sats": args.sats,
                                         "threads": args.threads, "results": results}, indent=1)
                             + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
