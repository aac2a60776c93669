"""Ensemble benchmark (issue 19): ms per satellite-day of a Monte-Carlo ensemble against one
plain replay of the same schedule, on local threads and on a Dask LocalCluster, and whether
the ensembles' ensemble.parquet are the same bytes.

    .venv/bin/python benchmarks/bench_ensemble.py [--scenario scenarios/robustness_sin_lp_constant.yaml]
        [--members 10] [--days 71] [--threads 2] [--workers 1 2] [--parts single threads dask]

The scenario's plan is made once; its intervals, cut to the first `--days`, are replayed by a
copy without planner (`single`, a plain replay) and by ensembles of `--members` members with
the scenario's dispersions (`threads`: one process, `--threads` threads; `dask`: a
LocalCluster of each `--workers` count, one thread per worker process, each worker starting
its own JVM). The machine is shared: every row gives wall and CPU time (this process; a Dask
worker's CPU is its own and not counted) and the load average before and after. Writes
reports/benchmarks/ensemble.json.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from validation.config.scenario import Scenario, load_scenario  # noqa: E402
from validation.config.schedule import intervals_from_frame  # noqa: E402
from validation.config.timeutil import parse_utc  # noqa: E402
from validation.ensemble.run import run_ensemble  # noqa: E402
from validation.orekit import runtime  # noqa: E402
from validation.planners.adapters import plan_scenario  # noqa: E402
from validation.runs.replay import replay  # noqa: E402

OUT_JSON = ROOT / "reports" / "benchmarks" / "ensemble.json"


def cut_scenarios(path: Path, members: int, days: float) -> tuple[Scenario, Scenario, Path]:
    """(plain replay, ensemble) of the scenario's plan over its first `days` days."""
    scenario, base = load_scenario(path)
    doc = scenario.resolved_dict()
    if scenario.planner is not None:
        end = parse_utc(scenario.epoch).timestamp() + days * 86400.0
        kept = []
        for iv in intervals_from_frame(plan_scenario(scenario).schedule):
            if parse_utc(iv.start_utc).timestamp() < end:
                stop = min(parse_utc(iv.end_utc).timestamp(), end)
                kept.append({**iv.model_dump(mode="json"),
                             "end_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime(stop))})
        doc.update(planner=None, schedule={"kind": "intervals", "intervals": kept})
    doc.update(duration_days=days, name=f"bench_{scenario.name}")
    mc = {**doc["monte_carlo"], "members": members}
    plain = Scenario.model_validate({**doc, "monte_carlo": None})
    return plain, Scenario.model_validate({**doc, "monte_carlo": mc}), base


def _load() -> list[float]:
    return [round(x, 2) for x in os.getloadavg()]


def timed(label: str, fn, sat_days: float) -> dict:
    load0, wall0, cpu0 = _load(), time.perf_counter(), time.process_time()
    fn()
    wall, cpu = time.perf_counter() - wall0, time.process_time() - cpu0
    row = {"part": label, "sat_days": sat_days, "wall_s": round(wall, 2), "cpu_s": round(cpu, 2),
           "ms_per_sat_day_wall": round(1e3 * wall / sat_days, 2),
           "load_before": load0, "load_after": _load()}
    print(json.dumps(row), flush=True)
    return row


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scenario", default=str(ROOT / "scenarios" / "robustness_sin_lp_constant.yaml"))
    ap.add_argument("--members", type=int, default=10)
    ap.add_argument("--days", type=float, default=71.0)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--workers", type=int, nargs="+", default=[2])
    ap.add_argument("--parts", nargs="+", default=["single", "threads", "dask"],
                    choices=["single", "threads", "dask"])
    args = ap.parse_args()

    import logging

    logging.getLogger("distributed").setLevel(logging.WARNING)  # no per-worker chatter
    rt = runtime.start()
    plain, ensemble, base = cut_scenarios(Path(args.scenario), args.members, args.days)
    n_sats = len(plain.fleet.members()) * len(plain.truth.density)
    rows, parquet = [], {}
    with tempfile.TemporaryDirectory(prefix="bench_ensemble_") as tmp:
        tmp = Path(tmp)
        # warm-up: the JIT compiles the propagator during the first run in a process
        warm = Scenario.model_validate({**plain.resolved_dict(), "duration_days": 2.0,
                                        "schedule": {"kind": "nominal"}})
        replay(warm, base, tmp / "warm", threads=args.threads)
        if "single" in args.parts:
            rows.append(timed("single replay", lambda: replay(plain, base, tmp / "single",
                                                              threads=args.threads),
                              n_sats * plain.duration_days))
        sat_days = args.members * n_sats * plain.duration_days
        if "threads" in args.parts:
            out = tmp / "threads"
            rows.append(timed(f"ensemble, {args.threads} threads",
                              lambda: run_ensemble(ensemble, base, out, threads=args.threads),
                              sat_days))
            parquet["threads"] = (out / "ensemble.parquet").read_bytes()
        if "dask" in args.parts:
            from distributed import Client, LocalCluster

            for workers in args.workers:
                out = tmp / f"dask{workers}"
                with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                  host="127.0.0.1", dashboard_address="127.0.0.1:0",
                                  scheduler_kwargs={"dashboard": False}) as cluster, \
                        Client(cluster) as client:
                    rows.append(timed(f"ensemble, Dask LocalCluster {workers} worker(s)",
                                      lambda: run_ensemble(ensemble, base, out, executor=client),
                                      sat_days))
                parquet[f"dask{workers}"] = (out / "ensemble.parquet").read_bytes()
    same = len(set(parquet.values())) <= 1
    result = {"scenario": str(Path(args.scenario).relative_to(ROOT)), "members": args.members,
              "days": args.days, "satellites": n_sats, "rows": rows,
              "ensemble_parquet_identical": {"runs": sorted(parquet), "identical": same},
              "host": {"machine": platform.machine(), "cpus": os.cpu_count()},
              "orekit": rt.orekit_version, "command": "benchmarks/bench_ensemble.py " + " ".join(sys.argv[1:])}
    OUT_JSON.parent.mkdir(parents=True, exist_ok=True)
    OUT_JSON.write_text(json.dumps(result, indent=2) + "\n")
    print(f"ensemble.parquet identical across {sorted(parquet)}: {same}")
    print(f"-> {OUT_JSON}")


if __name__ == "__main__":
    main()
