"""Benchmark of one daily replan (issue #20 targets: < 2 s for N = 5, < 10 s for N = 105, one
core); writes reports/closed_loop/bench_replan.md.

    .venv/bin/python benchmarks/bench_replan.py [--repeats 3] [--out reports/closed_loop/bench_replan.md]

Each case replans from a state under way, as the closed loop does every day:
- Li & Mason optimal control, N = 5: the fleet 5 days into a spread, warm-started from the
  previous day's replan (40 intervals), density 1.2x the paper's.
- Sin 2017 LP (the MPC's day), N = 5 and N = 105: the open-loop plan flown 10 days in the
  discrete model, replanned over the remaining 61 days at 1.2x density.
CPU seconds (this process, all threads) are given beside wall seconds, with the load average:
the machine is shared, and CPU time is the less disturbed of the two.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from dataclasses import replace
from datetime import datetime, timezone
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402

from validation.planners.li_mason.optimal_control import _fallback_guess  # noqa: E402
from validation.planners.li_mason.taylor import EARTH_RADIUS_M  # noqa: E402
from validation.planners.replan import LiMasonOptimalReplanner, Sin2017Replanner  # noqa: E402
from validation.planners.sin2017.lp import plan_open_loop  # noqa: E402
from validation.planners.sin2017.model import Sin2017Params, initial_state, propagate  # noqa: E402
from validation.planners.snapshot import PLANNED, FleetSnapshot, Replan  # noqa: E402

DAY = 86400.0


def _timed(fn, repeats: int):
    walls, cpus, out = [], [], None
    for _ in range(repeats):
        w, c = time.perf_counter(), time.process_time()
        out = fn()
        walls.append(time.perf_counter() - w)
        cpus.append(time.process_time() - c)
    return statistics.median(walls), statistics.median(cpus), out


def li_mason_case(repeats: int):
    from validation.config.scenario import load_scenario
    from validation.planners.adapters import li_mason_lifetime, li_mason_problem, li_mason_utility

    scenario, _ = load_scenario(ROOT / "scenarios" / "li_mason_2014_optimal_hbt.yaml")
    problem, opts = li_mason_problem(scenario)
    planner = LiMasonOptimalReplanner(problem, li_mason_utility(scenario),
                                      li_mason_lifetime(scenario), opts["n_intervals"])
    guess = _fallback_guess(problem)
    r0 = EARTH_RADIUS_M + 400e3
    yesterday = FleetSnapshot(4 * DAY, np.radians([0.0, -2.4, -4.1, -5.0, -5.4]),
                              r0 - np.array([800.0, 520.0, 260.0, 90.0, 0.0]), r0, np.full(5, 0.0371))
    previous = planner.replan(yesterday, 56 * DAY, 1.2,
                              Replan(PLANNED, "guess", 60 * DAY, "", guess.breaks_s, guess.areas_m2,
                                     info={"elapsed_s": 0.0}))
    today = FleetSnapshot(5 * DAY, np.radians([0.0, -3.0, -5.0, -6.0, -6.5]),
                          r0 - np.array([900.0, 600.0, 300.0, 100.0, 0.0]), r0, np.full(5, 0.0371))
    wall, cpu, res = _timed(lambda: planner.replan(today, 55 * DAY, 1.2, previous), repeats)
    return {"case": "Li & Mason optimal control, N = 5", "wall_s": wall, "cpu_s": cpu,
            "status": res.solver, "target_s": 2.0}


def sin_case(n: int, repeats: int):
    # N = 105 cannot close the ring to 0.1 deg in 71 days (smallest 0.98 deg): 1 deg, the
    # closed loop's target
    p = Sin2017Params(n_sat=n).with_edges(eps_theta_deg=0.1 if n <= 5 else 1.0)
    u = plan_open_loop(p).u_m2
    sim = propagate(initial_state(p), u[:, :10], p)
    snap = FleetSnapshot(10 * DAY, sim.dtheta_rad[:, -1] - sim.dtheta_rad[0, -1],
                         p.r0_m + sim.dr_m[:, -1], p.r0_m, u[:, 9])
    planner = Sin2017Replanner(replace(p), "sin2017-mpc")
    wall, cpu, res = _timed(lambda: planner.replan(snap, 61 * DAY, 1.2), repeats)
    return {"case": f"Sin 2017 LP (MPC day), N = {n}", "wall_s": wall, "cpu_s": cpu,
            "status": f"{res.status}: {res.solver}", "target_s": 2.0 if n <= 5 else 10.0}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--out", type=Path, default=ROOT / "reports" / "closed_loop" / "bench_replan.md")
    args = ap.parse_args()
    load0 = os.getloadavg()
    rows = [li_mason_case(args.repeats), sin_case(5, args.repeats), sin_case(105, args.repeats)]
    load1 = os.getloadavg()
    lines = ["# One daily replan: cost (issue #20)", "",
             f"`.venv/bin/python benchmarks/bench_replan.py --repeats {args.repeats}`, "
             f"{datetime.now(timezone.utc):%Y-%m-%d %H:%M} UTC, {os.cpu_count()} CPUs, load average "
             f"{load0[0]:.1f} before and {load1[0]:.1f} after (1 min). Medians of {args.repeats}.",
             "The Li & Mason replan reuses one NLP per process, built by its first replan "
             "(~2 s: `optimal_control.ReplanSolver`, here the warm-up's 'yesterday'); the "
             "medians are of replans that reuse it, as a closed loop's daily ones do.", "",
             "| case | wall s | CPU s | target s | status |", "|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['case']} | {r['wall_s']:.2f} | {r['cpu_s']:.2f} | < {r['target_s']:g} | "
                     f"{r['status']} |")
    text = "\n".join(lines) + "\n"
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(text)
    print(text)


if __name__ == "__main__":
    main()
