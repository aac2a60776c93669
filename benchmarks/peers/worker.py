"""One tool's measurements in a process of its own: `python worker.py TOOL < request.json`.

The request: {"days": float, "state0": [x, y, z, vx, vy, vz] (GCRF, m, m/s), "warmup": bool,
"jobs": [{"case": ..., "setting": ...}, ...], "settings": {name: {...}}}, the last optional:
settings beyond case.py's, by name (a sweep's). The tool's data are loaded first (untimed), then,
with "warmup", its first job is run once untimed (dragval: the whole job, the JIT's warm-up;
a peer: one day, to fault in its lazy data such as the JPL file), with "warmup": "all" every
job once, and with "warmup": "steady" the first job once and then, before each of dragval's
timed jobs, that job again until its JIT has settled (SETTLED: the process spent at most 1.2x
the propagating thread's CPU over one replay, i.e. the compilers were idle; at most
MAX_SETTLING replays, the count in the result as "settling_replays"). Then each job is timed:
wall (perf_counter), the calling thread's CPU (every peer propagates on it, one thread) and the
process's CPU. The answer is one JSON line on stdout: a list of results in job order.
"""

from __future__ import annotations

import importlib
import json
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

SETTLED = 1.2  # process CPU over the propagating thread's in one replay: the compilers idle
MAX_SETTLING = 10


def tool_module(name: str):
    return importlib.import_module(f"tool_{name}")


def serve(name: str, request: dict) -> list[dict]:
    tool = tool_module(name)
    import case

    case.SETTINGS[name].update(request.get("settings", {}))  # a sweep's extra settings
    days, state0 = request["days"], request.get("state0")
    t0 = time.perf_counter()
    prop = tool.Propagator(days)
    load_s = time.perf_counter() - t0
    jobs = request["jobs"]
    warmup = request.get("warmup")
    for job in (jobs if warmup == "all" else jobs[:1] if warmup else []):
        prop.propagate(state0, job["case"], job["setting"], days if name == "dragval" else
                       min(days, 1.0))
    results = []
    for job in jobs:
        if name == "dragval":
            settling = 0
            while warmup == "steady" and settling < MAX_SETTLING:
                settling += 1
                r = prop.run(job["case"], job["setting"], days)
                if r["process_cpu_s"] <= SETTLED * r["thread_cpu_s"]:
                    break
            res = prop.run(job["case"], job["setting"], days)
            res["settling_replays"] = settling
        else:
            w0, th0, p0 = time.perf_counter(), time.thread_time(), time.process_time()
            state = prop.propagate(state0, job["case"], job["setting"], days)
            w1, th1, p1 = time.perf_counter(), time.thread_time(), time.process_time()
            res = {"state": state, "wall_s": w1 - w0, "thread_cpu_s": th1 - th0,
                   "process_cpu_s": p1 - p0}
        res.update(job)
        res["load_s"] = load_s
        results.append(res)
    return results


def main() -> int:
    name = sys.argv[1]
    request = json.loads(sys.stdin.read())
    print(json.dumps(serve(name, request)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
