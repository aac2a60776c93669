"""The issue's headline number: a real 105-satellite, 71-day plan replayed with the default truth
model, wall time per density case.

    .venv/bin/python benchmarks/bench_fleet105.py [--density constant|nrlmsise00|both] [--threads 2]

Plans the Sin 2017 / Andenmatten 2018 NLP for N = 105 (CasADi + IPOPT, ~10 s), then replays its
schedule with the truth model of scenarios/sin_2017_n5_lp.yaml (10 x 10, SRP, Sun, Moon, drag;
DP853 equinoctial 1e-4 m; 600 s sampling), each density case as its own run, timed from start
to the written run folder. Appends the run to reports/benchmarks/fleet105.json ("runs").
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from bench_cpu_threads import thread_cpu, thread_group  # noqa: E402

from validation.config.scenario import load_scenario  # noqa: E402
from validation.config.schedule import intervals_from_frame  # noqa: E402
from validation.planners.sin2017 import plan_to_schedule  # noqa: E402
from validation.planners.sin2017.adapter import sin2017_params  # noqa: E402
from validation.reports.sin_2017 import nlp_case  # noqa: E402
from validation.reports.tables import SIN_TEMPLATE, plan_replay_scenario  # noqa: E402
from validation.runs.folder import load_run  # noqa: E402
from validation.runs.replay import replay  # noqa: E402

OUT_JSON = ROOT / "reports" / "benchmarks" / "fleet105.json"


def nlp_schedule(template):
    params, _ = sin2017_params(template)
    q = params.with_edges(n_sat=105)
    t0 = time.perf_counter()
    case = nlp_case(q)
    plan_s = time.perf_counter() - t0
    schedule = plan_to_schedule(case.u_m2, template.epoch, q.dt_s)
    return schedule, plan_s


def cpu_groups(before: dict, after: dict) -> dict[str, float]:
    """CPU seconds per thread role (bench_cpu_threads.thread_group) between two snapshots, of
    the threads alive at the second."""
    groups: dict[str, float] = {}
    for tid, (name, cpu) in after.items():
        group = thread_group(name)
        groups[group] = groups.get(group, 0.0) + cpu - before.get(tid, (name, 0.0))[1]
    return {k: round(v, 2) for k, v in sorted(groups.items(), key=lambda kv: -kv[1]) if v > 0.005}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--density", choices=["constant", "nrlmsise00", "both"], default="both")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--satellites", type=int, default=105,
                    help="replay only the first N satellites of the plan (thread-scaling checks)")
    args = ap.parse_args()
    template, base = load_scenario(ROOT / "scenarios" / SIN_TEMPLATE)
    schedule, plan_s = nlp_schedule(template)
    intervals = [i for i in intervals_from_frame(schedule) if i.satellite < args.satellites]
    print(f"NLP N=105 planned in {plan_s:.1f} s: {len(intervals)} high-drag intervals", flush=True)
    commit = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"],
                            capture_output=True, text=True).stdout.strip()
    dirty = bool(subprocess.run(["git", "-C", str(ROOT), "status", "--porcelain", "--", "validation"],
                                capture_output=True, text=True).stdout.strip())
    result = {"command": "python benchmarks/bench_fleet105.py " + " ".join(sys.argv[1:]),
              "commit": commit + ("+dirty" if dirty else ""), "threads": args.threads,
              "satellites": args.satellites,
              "plan": "Sin 2017 NLP, N = 105, 71 days", "high_drag_intervals": len(intervals),
              "started_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()), "cases": {}}
    if os.environ.get("DRAGVAL_JVM_ARGS"):  # a variant's options: the commit alone does not say
        result["dragval_jvm_args"] = os.environ["DRAGVAL_JVM_ARGS"]
    labels = ["constant", "nrlmsise00"] if args.density == "both" else [args.density]
    with tempfile.TemporaryDirectory() as tmp:
        for label in labels:
            scenario = plan_replay_scenario(template, f"fleet105_{label}", args.satellites, [label])
            t0 = time.perf_counter()
            last = [0.0]

            def progress(done, total):
                now = time.perf_counter()
                if now - last[0] > 30:
                    last[0] = now
                    print(f"  {label}: {done:.0f}/{total:.0f} satellite-days, {now - t0:.0f} s", flush=True)

            threads0, cpu0 = thread_cpu(), time.process_time()
            out = replay(scenario, base, Path(tmp) / scenario.name, progress=progress,
                         threads=args.threads, intervals=intervals)
            wall = time.perf_counter() - t0
            process_cpu, groups = time.process_time() - cpu0, cpu_groups(threads0, thread_cpu())
            manifest = load_run(out).manifest
            # the manifest's wall time covers the propagation, not the final table and metrics
            result["cases"][label] = {"wall_s": wall, "wall_min": wall / 60.0,
                                      "propagation_s": manifest["wall_s"],
                                      "sat_days": manifest["sat_days_total"],
                                      "ms_per_sat_day_wall": 1e3 * wall / manifest["sat_days_total"],
                                      "process_cpu_s": process_cpu,
                                      # threads that ended (the propagating pool's) as "ended"
                                      "thread_cpu_s": {"ended": process_cpu - sum(groups.values()),
                                                       **groups}}
            print(f"{label}: {wall / 60:.2f} min ({result['cases'][label]['ms_per_sat_day_wall']:.1f} ms "
                  "per satellite-day)", flush=True)
    print(json.dumps(result, indent=2))
    if args.satellites != 105:
        return  # a scaling check, not the headline number: printed only
    OUT_JSON.parent.mkdir(parents=True, exist_ok=True)
    old = json.loads(OUT_JSON.read_text()) if OUT_JSON.exists() else {}
    runs = old.get("runs", []) + [result]  # keep every run: one run on this VM is +-10-30 %
    # "latest" is the headline (2 threads); other thread counts are kept as scaling runs
    latest = result if args.threads == 2 else old.get("latest", result)
    OUT_JSON.write_text(json.dumps({"latest": latest, "runs": runs}, indent=2) + "\n")


if __name__ == "__main__":
    main()
