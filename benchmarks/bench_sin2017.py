"""Benchmark of the Sin 2017 / Andenmatten 2018 planners; writes a section of
reports/sin_2017/benchmark.md.

    .venv/bin/python benchmarks/bench_sin2017.py [--repeats 3] [--out reports/sin_2017/benchmark.md]

Targets (issue 4): N=5 LP drop 7.94 km; LP N=105, T=71 in < 2 s; MPC with 71 re-solves in
< 60 s; NLP N=5 drop <= 7.13 km (published) and its time. Times are wall-clock seconds of the
public call (reference propagation, assembly and solve) with the HiGHS/IPOPT share beside it.
"""

from __future__ import annotations

import argparse
import math
import os
import platform
import statistics
import subprocess
import sys
import time
from datetime import datetime, timezone
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import casadi  # noqa: E402
import numpy as np  # noqa: E402
import scipy  # noqa: E402

from validation.planners.sin2017.lp import (  # noqa: E402
    build_problem,
    min_spacing_error_rad,
    plan_open_loop,
    try_solve_lp,
)
from validation.planners.sin2017.model import Sin2017Params, initial_state  # noqa: E402
from validation.planners.sin2017.mpc import run_mpc  # noqa: E402
from validation.planners.sin2017.nlp import solve_nlp  # noqa: E402

START, END = "<!-- bench_sin2017:start -->", "<!-- bench_sin2017:end -->"


def timed(fn, repeats: int):
    """(last result, list of wall times)."""
    times, out = [], None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return out, times


def machine() -> dict:
    cpu = platform.processor() or "unknown"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    nproc = subprocess.run(["nproc"], capture_output=True, text=True).stdout.strip() or str(os.cpu_count())
    load = os.getloadavg() if hasattr(os, "getloadavg") else (math.nan,) * 3
    return {"nproc": nproc, "cpu": cpu, "load": load, "python": platform.python_version(),
            "numpy": np.__version__, "scipy": scipy.__version__, "casadi": casadi.__version__}


def fmt_times(ts) -> str:
    return f"median {statistics.median(ts):.3f} s (min {min(ts):.3f}, max {max(ts):.3f}, n={len(ts)})"


def run(repeats: int) -> list[str]:
    p105 = Sin2017Params()
    p5 = p105.with_edges(n_sat=5)
    lines = []

    plan5, t = timed(lambda: plan_open_loop(p5), repeats)
    lines.append(f"| LP open loop N=5, T=71: altitude drop | **{plan5.predicted_drop_m / 1e3:.4f} km** "
                 f"(published 7.94) | {fmt_times(t)}; HiGHS {plan5.solve_time_s:.3f} s |")

    prob105 = build_problem(initial_state(p105), p105)
    hard, t = timed(lambda: try_solve_lp(build_problem(initial_state(p105), p105)), repeats)
    lines.append(f"| LP open loop N=105, T=71, eps_theta=0.1 deg: time to HiGHS's answer (target < 2 s) "
                 f"| {'infeasible (proved)' if hard is None else f'{hard.predicted_drop_m / 1e3:.4f} km'} "
                 f"| {fmt_times(t)} |")
    e_min, t = timed(lambda: min_spacing_error_rad(prob105), repeats)
    lines.append(f"| LP N=105: smallest achievable eps_theta | {math.degrees(e_min):.4f} deg "
                 f"| {fmt_times(t)} |")
    relaxed = p105.with_edges(eps_theta_deg=math.degrees(e_min) * (1 + 1e-6))
    plan105, t = timed(lambda: plan_open_loop(relaxed), repeats)
    lines.append(f"| LP N=105 at that eps_theta: altitude drop (target < 2 s) | {plan105.predicted_drop_m / 1e3:.4f} km "
                 f"(published 11.55 recreation, 11.64 Sin) | {fmt_times(t)}; HiGHS {plan105.solve_time_s:.3f} s |")

    for n, pub in ((5, "8.06"), (105, "11.16 recreation, 10.71 Sin")):
        q = p105.with_edges(n_sat=n)
        res, t = timed(lambda: run_mpc(q), 1)
        lines.append(f"| MPC N={n}, 71 re-solves (target < 60 s) | {res.final_drop_m / 1e3:.4f} km, "
                     f"feasible={res.feasible}, relaxed days {res.relaxed_days} (published {pub}) "
                     f"| {fmt_times(t)}; HiGHS total {res.solve_time_s:.2f} s |")

    nlp, t = timed(lambda: solve_nlp(p5), repeats)
    lines.append(f"| NLP N=5 (CasADi+IPOPT), drop (target <= 7.13 km) | {nlp.drop_m / 1e3:.4f} km, "
                 f"feasible={nlp.feasible}, {nlp.ipopt_status} | {fmt_times(t)}; IPOPT {nlp.solve_time_s:.3f} s |")
    loose, t = timed(lambda: solve_nlp(p5, enforce_rate=False), 1)
    lines.append(f"| NLP N=5 without the rate bound (what fmincon's 1e-6 tolerance solves) | "
                 f"{loose.drop_m / 1e3:.4f} km, feasible={loose.feasible}, max rate "
                 f"{np.max(np.abs(loose.relative_rate_rad_s)):.2e} rad/s | {fmt_times(t)} |")
    nlp105, t = timed(lambda: solve_nlp(p105), 1)
    lines.append(f"| NLP N=105 | {nlp105.drop_m / 1e3:.4f} km, feasible={nlp105.feasible}, "
                 f"{nlp105.ipopt_status} | {fmt_times(t)}; IPOPT {nlp105.solve_time_s:.2f} s |")
    return lines


def write_section(out: Path, lines: list[str], argv: list[str]) -> None:
    m = machine()
    section = "\n".join([
        START,
        "## Sin 2017 / Andenmatten 2018 planners (`benchmarks/bench_sin2017.py`)",
        "",
        f"Command: `.venv/bin/python {' '.join(argv)}` (from the repository root)",
        "",
        f"Machine: `nproc` = {m['nproc']}, CPU: {m['cpu']}; load average at the end "
        f"{m['load'][0]:.2f} / {m['load'][1]:.2f} / {m['load'][2]:.2f} (shared machine: other jobs "
        "were running). Python " + m["python"] + f", numpy {m['numpy']}, scipy {m['scipy']} "
        f"(HiGHS via linprog), casadi {m['casadi']} (IPOPT, MUMPS).",
        "",
        f"Run at {datetime.now(timezone.utc).strftime('%Y-%m-%dT%H:%M:%SZ')}.",
        "",
        "| measurement | result | wall time |",
        "|---|---|---|",
        *lines,
        END,
    ])
    text = out.read_text() if out.exists() else "# Benchmarks\n\n"
    if START in text and END in text:
        text = text[:text.index(START)] + section + text[text.index(END) + len(END):]
    else:
        text = text.rstrip("\n") + "\n\n" + section + "\n"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(text)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--out", type=Path, default=ROOT / "reports" / "sin_2017" / "benchmark.md")
    args = ap.parse_args()
    lines = run(args.repeats)
    print("\n".join(lines))
    write_section(args.out, lines, ["benchmarks/bench_sin2017.py", *sys.argv[1:]])


if __name__ == "__main__":
    main()
