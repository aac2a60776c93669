"""Stress: N pairs of concurrent `dragval run` processes; counts JVM crashes (issue #13 item 4).

    nice -n 10 .venv/bin/python benchmarks/stress_pairs.py [--pairs N] [--scenario YAML] [--same-out]
                                                          [--workdir DIR] [--json FILE] [--keep]

Each pair starts two `python -m validation run` processes at once, so they compete for the
cores (the crash was only seen that way: 2 in ~70 processes paired, 0 in 12 solo). By default
each process writes its own fresh --out; with --same-out both write the same one, which checks a
run-folder lock: exactly one process must compute, the other must wait and succeed or exit 2
(which of the two is not asserted, only counted).

A crash is exit 134 (JVM abort), death by a signal, or an hs_err_pid<pid>.log in the process's
working folder; hs_err logs are kept in <workdir>/crashes/ even without --keep. The children use
this interpreter and inherit the environment, so PYTHONPATH selects the checkout under test (the
summary records which `validation` they imported). Exit status: 0 no crash and every pair as
required, 1 otherwise.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from conftest import BASE_SCENARIO  # noqa: E402

# A process that needs longer than this on the tiny scenario is hung, which counts as a failure.
TIMEOUT_S = 600.0
ABORT = 134  # 128 + SIGABRT: the JVM's fatal-error handler aborts after writing hs_err
COMPUTED = re.compile(r"([\d.]+) sat-days computed")


@dataclass
class Proc:
    pair: int
    slot: str
    out: str
    pid: int = 0
    rc: int | None = None
    hung: bool = False
    hs_err: list[str] = field(default_factory=list)
    sat_days_computed: float | None = None
    stderr_tail: str = ""

    @property
    def crashed(self) -> bool:
        return self.rc == ABORT or (self.rc is not None and self.rc < 0 and not self.hung) or bool(self.hs_err)


def _start(cmd: list[str], cwd: Path, proc: Proc) -> subprocess.Popen:
    p = subprocess.Popen(cmd + [proc.out], cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True)
    proc.pid = p.pid
    return p


def _finish(p: subprocess.Popen, proc: Proc, cwd: Path, crashes: Path) -> None:
    try:
        stdout, stderr = p.communicate(timeout=TIMEOUT_S)
    except subprocess.TimeoutExpired:
        proc.hung = True
        p.kill()
        stdout, stderr = p.communicate()
    proc.rc = p.returncode
    found = COMPUTED.search(stdout)
    proc.sat_days_computed = float(found.group(1)) if found else None
    proc.stderr_tail = "\n".join(stderr.strip().splitlines()[-5:])
    for log in cwd.glob(f"hs_err_pid{proc.pid}.log"):
        crashes.mkdir(parents=True, exist_ok=True)
        kept = crashes / f"pair{proc.pair:04d}{proc.slot}_{log.name}"
        shutil.copy2(log, kept)
        proc.hs_err.append(str(kept))


def _loads(out: Path) -> bool:
    from validation import load_run

    try:
        load_run(out)
        return True
    except Exception:
        return False


def run_pair(k: int, cmd: list[str], work: Path, same_out: bool, crashes: Path) -> dict:
    cwd = work / f"pair{k:04d}"
    cwd.mkdir(parents=True)
    outs = ["run", "run"] if same_out else ["run_a", "run_b"]
    procs = [Proc(k, slot, out) for slot, out in zip("ab", outs)]
    popens = [_start(cmd, cwd, proc) for proc in procs]
    try:
        for p, proc in zip(popens, procs):
            _finish(p, proc, cwd, crashes)
    finally:  # interrupted: leave no run behind
        for p in popens:
            if p.poll() is None:
                p.kill()
                p.wait()
    folders = sorted({cwd / proc.out for proc in procs if proc.rc == 0})
    loadable = all(_loads(f) for f in folders)
    if same_out:
        computing = [p for p in procs if p.rc == 0 and (p.sat_days_computed or 0) > 0]
        # a waiter that found the result committed may print no "computed" line at all
        others_ok = all(p.rc == 2 or (p.rc == 0 and not p.sat_days_computed)
                        for p in procs if p not in computing)
        as_required = len(computing) == 1 and others_ok
    else:
        as_required = all(p.rc == 0 for p in procs)
    return {"pair": k, "procs": [asdict(p) | {"crashed": p.crashed} for p in procs],
            "loadable": loadable and bool(folders), "as_required": as_required and loadable,
            "crashed": any(p.crashed for p in procs)}


def summarize(pairs: list[dict], meta: dict) -> dict:
    procs = [p for pair in pairs for p in pair["procs"]]
    return meta | {
        "pairs": len(pairs),
        "processes": len(procs),
        "crashed_processes": sum(p["crashed"] for p in procs),
        "hs_err_logs": [log for p in procs for log in p["hs_err"]],
        "hung_processes": sum(p["hung"] for p in procs),
        "exit_status_counts": {str(rc): sum(p["rc"] == rc for p in procs)
                               for rc in sorted({p["rc"] for p in procs}, key=str)},
        "pairs_not_as_required": [pair["pair"] for pair in pairs if not pair["as_required"]],
        "pairs_unloadable": [pair["pair"] for pair in pairs if not pair["loadable"]],
        "failures": [p for p in procs if p["crashed"] or p["rc"] not in (0, 2)],
        "per_pair": pairs,
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--pairs", type=int, default=20)
    parser.add_argument("--scenario", type=Path,
                        help="scenario YAML (default: tests/conftest.py's BASE_SCENARIO, 2 sats, 1 day)")
    parser.add_argument("--same-out", action="store_true", help="both runs of a pair share one --out")
    parser.add_argument("--workdir", type=Path, help="scratch folder (default: a new temporary one)")
    parser.add_argument("--json", type=Path, help="summary file (default: <workdir>/stress_pairs.json)")
    parser.add_argument("--keep", action="store_true", help="keep the run folders")
    args = parser.parse_args(argv)
    # Stopped by hand or by `kill` (a background job ignores SIGINT), the loop still reports
    # the pairs it finished.
    signal.signal(signal.SIGINT, signal.default_int_handler)
    signal.signal(signal.SIGTERM, signal.default_int_handler)

    work = (args.workdir or Path(tempfile.mkdtemp(prefix="dragval-stress-"))).resolve()
    work.mkdir(parents=True, exist_ok=True)
    scenario = args.scenario.resolve() if args.scenario else work / "stress.yaml"
    if args.scenario is None:
        scenario.write_text(yaml.safe_dump(BASE_SCENARIO, sort_keys=False))
    crashes = work / "crashes"
    cmd = [sys.executable, "-m", "validation", "run", str(scenario), "--out"]
    imported = subprocess.run([sys.executable, "-c", "import validation; print(validation.__file__)"],
                              capture_output=True, text=True, check=True).stdout.strip()
    meta = {"mode": "same-out" if args.same_out else "separate-out", "scenario": str(scenario),
            "validation": imported, "nice": os.nice(0), "cpus": os.cpu_count()}
    print(f"{args.pairs} pairs ({meta['mode']}) of {scenario.name}, validation from {imported}, "
          f"work in {work}", flush=True)

    pairs = []
    t0 = time.perf_counter()
    interrupted = False
    for k in range(args.pairs):
        try:
            pair = run_pair(k, cmd, work, args.same_out, crashes)
        except KeyboardInterrupt:
            interrupted = True
            break
        pairs.append(pair)
        if pair["crashed"] or not pair["as_required"]:
            print(f"  pair {k}: " + ", ".join(f"{p['slot']} rc={p['rc']} computed={p['sat_days_computed']}"
                                              + (" CRASH" if p["crashed"] else "") for p in pair["procs"]),
                  flush=True)
        if not args.keep:
            for p in pair["procs"]:
                for folder in (work / f"pair{k:04d}").glob(p["out"] + "*"):
                    shutil.rmtree(folder, ignore_errors=True)
        if (k + 1) % 10 == 0:
            done = summarize(pairs, meta)
            print(f"  {k + 1}/{args.pairs} pairs, {done['crashed_processes']} crashed, "
                  f"{time.perf_counter() - t0:.0f} s", flush=True)

    summary = summarize(pairs, meta) | {"wall_s": time.perf_counter() - t0, "interrupted": interrupted}
    out_json = args.json or work / "stress_pairs.json"
    out_json.parent.mkdir(parents=True, exist_ok=True)
    out_json.write_text(json.dumps(summary, indent=2) + "\n")
    print(f"{summary['pairs']} pairs, {summary['processes']} processes in {summary['wall_s']:.0f} s: "
          f"{summary['crashed_processes']} crashed, {summary['hung_processes']} hung, exit statuses "
          f"{summary['exit_status_counts']}, {len(summary['pairs_not_as_required'])} pairs not as "
          f"required, {len(summary['pairs_unloadable'])} with an unloadable folder -> {out_json}")
    for log in summary["hs_err_logs"]:
        print(f"  hs_err: {log}")
    ok = (not interrupted and summary["crashed_processes"] == 0 and summary["hung_processes"] == 0
          and not summary["pairs_not_as_required"])
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
