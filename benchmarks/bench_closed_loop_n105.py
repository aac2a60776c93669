"""The Sin 2017 N = 105 closed loop for its first days: where the time of a loop day goes (the
truth, the replans and their infeasibility bisection, the navigation fit) and the memory it
holds; writes reports/closed_loop/bench_closed_loop_n105.md.

    .venv/bin/python benchmarks/bench_closed_loop_n105.py [--days 3] [--out ...md]

The scenario is scenarios/closed_loop_sin_2017_n105.yaml (NRLMSISE-00 2018 truth), flown with
`run_closed_loop(..., stop_after_s=days)`. Each timed piece is the loop's own function wrapped
by a timer (wall and process CPU: the truth's Java threads are in the process's CPU, so CPU >
wall means they ran in parallel). Then two replans from the last day's state in the air the
loop will estimate (0.27x and 0.3x the planner's density, the N = 5 study's range): the
verdict, its bisection for the shortest feasible horizon, and a feasible daily replan.
The machine is shared: the load average is given, and CPU time is the less disturbed number.
"""

from __future__ import annotations

import argparse
import functools
import os
import resource
import sys
import time
from datetime import datetime, timezone
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402

import validation.operations.loop as loop  # noqa: E402
from validation.operations.navigation import NavigationModel  # noqa: E402
from validation.planners.replan import replan_or_shortest, replanner  # noqa: E402
from validation.runs.plant import FleetTruth  # noqa: E402

DAY_S = 86400.0
SCENARIO = ROOT / "scenarios" / "closed_loop_sin_2017_n105.yaml"


def _rss_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


class Timers:
    """Calls, wall and CPU seconds per wrapped function."""

    def __init__(self):
        self.acc: dict[str, list] = {}

    def wrap(self, name, fn):
        @functools.wraps(fn)
        def timed(*args, **kwargs):
            w, c = time.perf_counter(), time.process_time()
            try:
                return fn(*args, **kwargs)
            finally:
                x = self.acc.setdefault(name, [0, 0.0, 0.0])
                x[0] += 1
                x[1] += time.perf_counter() - w
                x[2] += time.process_time() - c
        return timed


def _clock(fn):
    w, c = time.perf_counter(), time.process_time()
    out = fn()
    return out, time.perf_counter() - w, time.process_time() - c


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--days", type=int, default=3)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--out", type=Path,
                    default=ROOT / "reports" / "closed_loop" / "bench_closed_loop_n105.md")
    args = ap.parse_args()
    load0 = os.getloadavg()
    scenario, base, ops = loop.load_closed_loop(SCENARIO)
    case = scenario.truth.density[0]
    planner = replanner(scenario)
    timers = Timers()
    (truth, build_wall, build_cpu) = _clock(lambda: FleetTruth(scenario, case, args.threads, base))
    truth.fly = timers.wrap("truth: FleetTruth.fly (105 satellites, one day)", truth.fly)
    # the loop's own module-level functions, wrapped where the loop looks them up
    loop.replan_or_shortest = timers.wrap("replans: replan_or_shortest (verdicts: + bisection)",
                                          loop.replan_or_shortest)
    loop.predicted_decay_m = timers.wrap("navigation + estimate: predicted_decay_m",
                                         loop.predicted_decay_m)
    loop.FlownSchedule.profiles = timers.wrap("schedule: FlownSchedule.profiles",
                                              loop.FlownSchedule.profiles)
    loop._window = timers.wrap("navigation: _window (truth samples)", loop._window)
    days = []

    def on_replan(row):
        days.append((time.perf_counter(), time.process_time(), row, _rss_mb()))

    res, wall, cpu = _clock(lambda: loop.run_closed_loop(
        scenario, base, ops, case.label, threads=args.threads, planner=planner,
        on_replan=on_replan, stop_after_s=args.days * DAY_S, truth=truth))
    rss_loop = _rss_mb()
    nav = NavigationModel.from_block(ops.navigation)
    snap, _ = nav.observe(truth.t_s, truth.along_track_rad, truth.sma_m, truth.sma_reference_m,
                          np.full(truth.n_sat, scenario.spacecraft.area_nominal_m2))
    remaining = scenario.planner.horizon_days * DAY_S - truth.t_s
    longest = scenario.duration_days * DAY_S - truth.t_s
    extra = []
    for scale in (0.27, 0.3):
        (verdict, shortest), w1, c1 = _clock(lambda: replan_or_shortest(
            planner, snap, remaining, scale, None, longest))
        if shortest is None:
            extra.append(f"| {scale} | {verdict.status} | none up to {longest / DAY_S:g} d | "
                         f"{w1:.2f} / {c1:.2f} | | |")
            continue
        applied, w2, c2 = _clock(lambda: planner.replan(snap, shortest, scale, None))
        daily, w3, c3 = _clock(lambda: planner.replan(snap, shortest + DAY_S, scale, None))
        extra.append(f"| {scale} | {verdict.status} | {shortest / DAY_S:g} d "
                     f"(day {(truth.t_s + shortest) / DAY_S:g}) | {w1:.2f} / {c1:.2f} | "
                     f"{w2:.2f} / {c2:.2f} ({applied.status}) | {w3:.2f} / {c3:.2f} "
                     f"({daily.status}) |")
    load1 = os.getloadavg()
    lines = [
        "# Sin 2017 N = 105 closed loop: the first days, timed (issue #20)", "",
        f"`.venv/bin/python benchmarks/bench_closed_loop_n105.py --days {args.days} --threads "
        f"{args.threads}`, {datetime.now(timezone.utc):%Y-%m-%d %H:%M} UTC, {os.cpu_count()} "
        f"CPUs, load average {load0[0]:.1f} before and {load1[0]:.1f} after (1 min; the machine is "
        "shared: wall times are inflated, CPU is process CPU, Java threads included).", "",
        f"Truth built (105 orbits, mean-element converters) in {build_wall:.1f} s wall. The loop, "
        f"{args.days} days: {wall:.1f} s wall, {cpu:.1f} s CPU; peak resident memory "
        f"{rss_loop:.0f} MB.", "",
        "| replan | day | status | shortest feasible days | horizon end day | density scale "
        "| replan s | loop day wall s | loop day CPU s | peak RSS MB |",
        "|---|---|---|---|---|---|---|---|---|---|"]
    marks = days + [(days[0][0] + wall, days[0][1] + cpu, None, rss_loop)]
    for (w0, c0, row, rss), (w1, c1, _, _) in zip(days, marks[1:]):
        lines.append(f"| {row['replan']} | {row['elapsed_s'] / DAY_S:g} | {row['status']} | "
                     f"{row['shortest_feasible_days']:g} | {row['horizon_end_days']:g} | "
                     f"{row['density_scale']:.3f} | {row['solve_time_s']:.2f} | {w1 - w0:.1f} | "
                     f"{c1 - c0:.1f} | {rss:.0f} |")
    lines += ["", "Where the loop's time went (the first day's truth includes the JVM's warm-up):", "",
              "| piece | calls | wall s | CPU s |", "|---|---|---|---|"]
    for name, (n, w, c) in timers.acc.items():
        lines.append(f"| {name} | {n} | {w:.2f} | {c:.2f} |")
    lines += ["", f"From the state on day {truth.t_s / DAY_S:g}, in the air the loop estimates in "
              "2018 (the paper's 71-day horizon has "
              f"{remaining / DAY_S:g} days left; the truth {longest / DAY_S:g}):", "",
              "| density scale | verdict | shortest feasible horizon | verdict + bisection wall / "
              "CPU s | the plan it flies, wall / CPU s | a feasible daily replan, wall / CPU s |",
              "|---|---|---|---|---|---|", *extra]
    text = "\n".join(lines) + "\n"
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(text)
    print(text)
    del res


if __name__ == "__main__":
    main()
