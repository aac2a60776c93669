"""Cold start (issue #18 item 2): a fresh `dragval run` against the same replay in a warm process.

For benchmarks/cold_one_sat.yaml (1 satellite, 10 days, NRLMSISE-00, 600 s samples), each repeat
measures, in interleaved order, each mode (MODES: the AOT cache off or on, DRAGVAL_AOT, and the
JIT compilers, DRAGVAL_JIT: C1 then C2 or C1 only; the same for the fresh and the warm runs):

* fresh: `dragval run SCENARIO --out DIR` in a new process, as a user runs it: wall and CPU (user +
  system of the process and its children, the JVM's threads included);
* phases: the same command in a new process with its phases stamped (Python start and imports,
  the runtime's start phases from manifest runtime.startup_s, Earth frames, bodies, atmosphere and
  force models (replay._propagate's entry to its propagator), propagation of the
  first day and of the other nine, the rest): the run is `validation.cli.main(["run", ...])`
  with thin wrappers around the replay's own functions;
* warm: in one process, `validation.run_scenario` into one folder, then again into another; the
  second call's wall and CPU (time.process_time: every thread of the process) is the warm cost.

Mode "served": the fresh `dragval run` finds a warm server (`dragval server start`, started once
before the repeats, its warm-up included; validation.cliserver) and runs in it. Its CPU is the
client's plus the server's over the command (/proc/<pid>/stat); no phases. Every other mode
sets DRAGVAL_SERVER=0, so that a server the user has running changes nothing here.

The machine is shared: each number is printed with the load average when it was taken, and the
fresh / warm ratios are formed within one repeat. Output: a table on stdout and `--json`.

    python benchmarks/bench_cold_start.py --repeats 3 --json reports/benchmarks/cold_start.json
    python benchmarks/bench_cold_start.py --modes off,c1 --repeats 3 --json ...
    python benchmarks/bench_cold_start.py --modes auto,served --repeats 5 --json ...
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SCENARIO = ROOT / "benchmarks" / "cold_one_sat.yaml"
DRAGVAL = Path(sys.executable).with_name("dragval")
ONE_DAY_ROWS = 145  # rows after one day at 600 s (the first row is the epoch)
# mode: (DRAGVAL_AOT, DRAGVAL_JIT); "auto" leaves the JIT to the runtime (runtime.jit_mode)
MODES = {"off": ("0", "tiered"), "on": ("1", "tiered"), "c1": ("0", "c1"), "c1-aot": ("1", "c1"),
         "auto": ("0", "auto"), "served": ("0", "auto")}


def _load() -> float:
    return round(os.getloadavg()[0], 2)


def _child(args: list[str], env: dict) -> tuple[float, float, subprocess.CompletedProcess]:
    """Wall and CPU seconds of a child process (and its children)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    done = subprocess.run(args, env=env, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    if done.returncode != 0:
        raise RuntimeError(f"{args} failed ({done.returncode}): {done.stderr[-2000:]}")
    return wall, cpu, done


# ---- instrumented runs (in the child processes) --------------------------------------------

def _instrument(stamps: dict) -> None:
    """Wrap the replay's own functions so that a run stamps its phases into `stamps`. The run
    layer is wrapped when the runtime starts, by which time the run has imported it: importing
    it here would move pandas and the rest before the JVM's boot, which the CLI overlaps with
    Java's reading of the data (runtime.boot)."""
    from validation.orekit import runtime

    def wrap(module, name, before=None, after=None):
        original = getattr(module, name)

        def wrapped(*a, **k):
            if before:
                before()
            result = original(*a, **k)
            if after:
                after(result)
            return result

        setattr(module, name, wrapped)

    def stamp(key):
        return lambda *_: stamps.setdefault(key, time.perf_counter())

    def wrap_replay():
        from validation.runs import replay

        # from the propagation's entry to its propagator: frames, bodies, atmosphere, forces
        wrap(replay, "_propagate", before=stamp("forces_start"))
        wrap(replay, "build_propagator", after=stamp("propagator_built"))

        def watch(sampler):  # the first day's rows, read as the progress bar reads them
            stamps["propagation_start"] = time.perf_counter()

            def poll():
                while sampler.size() < ONE_DAY_ROWS and "propagation_done" not in stamps:
                    time.sleep(0.02)
                stamps.setdefault("first_day_done", time.perf_counter())

            threading.Thread(target=poll, daemon=True).start()

        wrap(replay, "make_sampler", after=watch)
        wrap(replay, "sampler_values", before=stamp("propagation_done"))

    wrapped_replay = []

    def on_start():
        stamps.setdefault("runtime_start", time.perf_counter())
        if not wrapped_replay:
            wrapped_replay.append(True)
            wrap_replay()

    wrap(runtime, "start", before=on_start, after=stamp("runtime_done"))
    # the CLI boots the JVM (and the data's Java preload) before its imports and run-folder check
    wrap(runtime, "boot", before=stamp("boot_start"), after=stamp("boot_done"))


def _phases(stamps: dict, t_begin: float, t_end: float, startup: dict) -> dict:
    s = stamps
    boot_s = s["boot_done"] - s["boot_start"] if "boot_start" in s else 0.0
    runtime_s = s["runtime_done"] - s["runtime_start"] + boot_s
    out = {
        "runtime_start_s": runtime_s,
        "jvm_start_s": startup.get("jvm_start", 0.0) + startup.get("find_helpers", 0.0),
        "orekit_init_s": startup.get("orekit_init", 0.0),
        "data_load_checks_s": sum(startup.get(k, 0.0) for k in (
            "aot_check", "data_load", "check_utc", "check_ephemerides", "check_potential",
            "check_eop", "helpers_check", "fingerprint", "preload_wait")),
        "forces_s": s["propagator_built"] - s["forces_start"],
        "first_day_s": s["first_day_done"] - s["propagation_start"],
        "days_2_10_s": s["propagation_done"] - s["first_day_done"],
    }
    # after the imports, before the runtime, less the boot: the scenario, the run layer's imports
    # (while Java reads the data), the run-folder and planner checks
    out["checks_s"] = s["runtime_start"] - s.get("imported", t_begin) - boot_s
    out["rest_s"] = (t_end - t_begin) - (s["runtime_start"] - t_begin - boot_s) - runtime_s \
        - out["forces_s"] - out["first_day_s"] - out["days_2_10_s"] \
        - (s["propagation_start"] - s["propagator_built"])
    return out


def child_phases(out: str, t_launch: float) -> None:
    """A fresh `dragval run`, phases stamped. `t_launch`: time.time() when the parent started us."""
    t_enter = time.time()
    t0 = time.perf_counter()
    from validation import cli

    stamps: dict = {"imported": time.perf_counter()}
    _instrument(stamps)
    code = cli.main(["run", str(SCENARIO), "--out", out])
    t_end = time.perf_counter()
    manifest = json.loads((Path(out) / "manifest.json").read_text())
    phases = _phases(stamps, t0, t_end, manifest["runtime"]["startup_s"])
    phases["python_start_s"] = t_enter - t_launch  # interpreter up to our first line
    phases["python_import_s"] = stamps["imported"] - t0
    print(json.dumps({"code": code, "phases": phases, "aot": manifest["runtime"]["aot"]}))


def child_warm(work: str) -> None:
    """The same replay twice in one process; the second is the warm cost."""
    import validation

    stamps: dict = {}
    _instrument(stamps)
    scenario, base = validation.load_scenario(SCENARIO)
    validation.run_scenario(scenario, base, Path(work) / "first")
    stamps.clear()
    t0, c0 = time.perf_counter(), time.process_time()
    stamps["imported"] = t0
    scenario, base = validation.load_scenario(SCENARIO)
    run = validation.run_scenario(scenario, base, Path(work) / "second")
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    phases = _phases(stamps, t0, time.perf_counter(), {})
    print(json.dumps({"wall_s": wall, "cpu_s": cpu, "phases": phases,
                      "aot": json.loads((run / "manifest.json").read_text())["runtime"]["aot"]}))


# ---- the parent --------------------------------------------------------------------------

def _mode_env(mode: str) -> dict:
    env = dict(os.environ)
    env.pop("PYTEST_CURRENT_TEST", None)
    env["DRAGVAL_AOT"], env["DRAGVAL_JIT"] = MODES[mode]
    env["DRAGVAL_SERVER"] = "1" if mode == "served" else "0"
    return env


def _server_pid(env: dict) -> int | None:
    """The pid of the warm server of `env`'s key, if one answers."""
    from validation import cliserver

    with cliserver._context(env, os.getcwd()):  # the key is of that environment
        status = cliserver._reply({"op": "status"})
    return None if status is None else int(status["pid"])


def _process_cpu_s(pid: int) -> float:
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")  # utime, stime


def _ensure_cache(mode: str) -> None:
    """Build the AOT cache now if it is missing, as the first run would in the background."""
    from validation.orekit import runtime

    os.environ.update(DRAGVAL_JIT=MODES[mode][1])  # the key holds the JIT options
    _, _, helpers = runtime._find_helpers()
    path = runtime.aot_cache_path(helpers)
    if not path.exists():
        print(f"building the AOT cache {path} ...", flush=True)
        t0 = time.perf_counter()
        path.parent.mkdir(parents=True, exist_ok=True)
        ok = runtime.build_aot_cache(path)
        print(f"  {'done' if ok else 'FAILED'} in {time.perf_counter() - t0:.1f} s", flush=True)


def one_repeat(mode: str, work: Path) -> dict:
    env = _mode_env(mode)
    res: dict = {"mode": mode}
    out = work / f"fresh_{mode}"
    load = _load()
    server = _server_pid(env) if mode == "served" else None
    server_cpu = _process_cpu_s(server) if server else 0.0
    wall, cpu, _ = _child([str(DRAGVAL), "run", str(SCENARIO), "--out", str(out)], env)
    manifest = json.loads((out / "manifest.json").read_text())
    if mode == "served":
        if not manifest["runtime"].get("served"):
            raise RuntimeError("the served mode's run did not run in the server")
        cpu += _process_cpu_s(server) - server_cpu
    res["fresh"] = {"wall_s": wall, "cpu_s": cpu, "load": load, "aot": manifest["runtime"]["aot"],
                    "jit": manifest["runtime"].get("jit"), "propagation_wall_s": manifest["wall_s"],
                    "served": bool(manifest["runtime"].get("served"))}
    shutil.rmtree(out)
    if mode == "served":
        res["fresh_phases"] = {"phases": {}}
    else:
        res.update(_fresh_phases(mode, env, work))
    load = _load()
    w = work / f"warm_{mode}"
    _, _, done = _child([sys.executable, __file__, "--child-warm", str(w)], env)
    res["warm"] = {"load": load, **json.loads(done.stdout.strip().splitlines()[-1])}
    shutil.rmtree(w)
    res["ratio_wall"] = res["fresh"]["wall_s"] / res["warm"]["wall_s"]
    res["ratio_cpu"] = res["fresh"]["cpu_s"] / res["warm"]["cpu_s"]
    return res


def _fresh_phases(mode: str, env: dict, work: Path) -> dict:
    load = _load()
    out = work / f"phases_{mode}"
    wall, cpu, done = _child([sys.executable, __file__, "--child-phases", str(out),
                              "--launched", repr(time.time())], env)
    shutil.rmtree(out)
    return {"fresh_phases": {"wall_s": wall, "cpu_s": cpu, "load": load,
                             **json.loads(done.stdout.strip().splitlines()[-1])}}


PHASES = ["python_start_s", "python_import_s", "checks_s", "jvm_start_s", "orekit_init_s",
          "data_load_checks_s", "forces_s", "first_day_s", "days_2_10_s", "rest_s"]


def report(results: list[dict]) -> None:
    med = statistics.median
    for mode in MODES:
        rs = [r for r in results if r["mode"] == mode]
        if not rs:
            continue
        print(f"\nmode {mode} ({len(rs)} repeats; loads "
              f"{', '.join(str(r['fresh']['load']) for r in rs)})")
        print(f"  fresh dragval run: wall {med(r['fresh']['wall_s'] for r in rs):.2f} s, CPU "
              f"{med(r['fresh']['cpu_s'] for r in rs):.2f} s (aot {rs[0]['fresh']['aot']}, jit "
              f"{rs[0]['fresh'].get('jit')})")
        print(f"  warm run_scenario: wall {med(r['warm']['wall_s'] for r in rs):.2f} s, CPU "
              f"{med(r['warm']['cpu_s'] for r in rs):.2f} s")
        print(f"  fresh / warm: wall {[round(r['ratio_wall'], 2) for r in rs]} median "
              f"{med(r['ratio_wall'] for r in rs):.2f}; CPU "
              f"{[round(r['ratio_cpu'], 2) for r in rs]} median {med(r['ratio_cpu'] for r in rs):.2f}")
        print("  phase (median s)       fresh    warm")
        for p in PHASES:
            fresh = med(r["fresh_phases"]["phases"].get(p, 0.0) for r in rs)
            warm = med(r["warm"]["phases"].get(p, 0.0) for r in rs)
            print(f"    {p:22s} {fresh:7.2f} {warm:7.2f}")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--modes", default="off,on", help=f"modes to compare, of {','.join(MODES)}")
    ap.add_argument("--json", type=Path)
    ap.add_argument("--child-phases", help=argparse.SUPPRESS)
    ap.add_argument("--launched", type=float, help=argparse.SUPPRESS)
    ap.add_argument("--child-warm", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.child_phases:
        child_phases(args.child_phases, args.launched)
        return 0
    if args.child_warm:
        child_warm(args.child_warm)
        return 0
    modes = args.modes.split(",")
    for mode in modes:
        if MODES[mode][0] == "1":
            _ensure_cache(mode)
    ours = "served" in modes and _server_pid(_mode_env("served")) is None
    if ours:
        subprocess.run([str(DRAGVAL), "server", "start"], env=_mode_env("served"), check=True)
    results = []
    with tempfile.TemporaryDirectory(prefix="dragval-cold-") as tmp:
        for k in range(args.repeats):
            for mode in (modes if k % 2 == 0 else modes[::-1]):  # alternate the order
                r = one_repeat(mode, Path(tmp))
                results.append(r)
                print(f"repeat {k + 1} mode {mode}: fresh {r['fresh']['wall_s']:.1f} s wall "
                      f"{r['fresh']['cpu_s']:.1f} s CPU (load {r['fresh']['load']}); warm "
                      f"{r['warm']['wall_s']:.2f} s wall {r['warm']['cpu_s']:.2f} s CPU (load "
                      f"{r['warm']['load']}); ratio wall {r['ratio_wall']:.2f} CPU "
                      f"{r['ratio_cpu']:.2f}", flush=True)
    if ours:
        subprocess.run([str(DRAGVAL), "server", "stop"], env=_mode_env("served"), check=True)
    report(results)
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps({"scenario": str(SCENARIO.relative_to(ROOT)),
                                         "results": results}, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
