"""Peer benchmark (issue #18 item 1): dragval against satkit and brahe on one satellite, 10 days.

The case (benchmarks/peers/case.py): 400 km, 51.6 deg, from 2014-02-11, 10 x 10 gravity, Sun and
Moon, SRP with a conical shadow, drag in NRLMSISE-00 (CSSI space weather) or in a constant
2.5e-12 kg/m^3. Every peer starts from dragval's GCRF state at t = 0 (the first row of its run).

1. References: each tool's "tight" setting once per case (dragval: Cartesian DP853 1e-8 m, 15 s,
   converged to ~0.2 m); a tool's own error is its distance from its own tight run at the end,
   and "vs dragval" the distance from dragval's tight run.
2. Repeats, interleaved (the order rotates each repeat): per tool a fresh worker process
   (worker.py) that loads its data, warms up, and times each case at its "best", "5m" and "fast"
   settings; dragval also as one cold `dragval run` per case in a fresh process. Each unit is
   stamped with the 1-minute load average: the machine is shared, so read ratios within a
   repeat, not absolute times.

Peers come from the optional extra (`pip install -e '.[peers]'`); a missing one is skipped with
one line saying so. nyx-space is in the extra but not run: it needs ANISE kernels (de440s.bsp,
an Earth orientation PCK, a gravity file) that it downloads and that no package ships
(reports/benchmarks.md, "Against peers").

    .venv/bin/python benchmarks/peers/run.py                      # 10 days, 6 repeats
    .venv/bin/python benchmarks/peers/run.py --quick              # 1 day, 1 repeat
    .venv/bin/python benchmarks/peers/run.py --json reports/benchmarks/peers.json
    .venv/bin/python benchmarks/peers/run.py --sweep --repeats 3 --json reports/benchmarks/peers_sweep.json
"""

from __future__ import annotations

import argparse
import importlib
import json
import math
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import case  # noqa: E402

PEERS = ("satkit", "brahe")
TIMED = ("best", "5m", "fast")  # each tool runs those of its settings it has


def _load() -> float:
    return round(os.getloadavg()[0], 2)


def skipped_reason(tool: str) -> str | None:
    """None when the tool can run here, else one line saying why not."""
    return importlib.import_module(f"tool_{tool}").available()


def call_worker(tool: str, request: dict) -> list[dict]:
    done = subprocess.run([sys.executable, str(HERE / "worker.py"), tool],
                          input=json.dumps(request), capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"{tool} worker failed ({done.returncode}):\n{done.stderr[-3000:]}")
    return json.loads(done.stdout.strip().splitlines()[-1])


def distance(a, b) -> float:
    return math.dist(a[:3], b[:3])


def cases_of(tool: str, cases) -> list[str]:
    mod = importlib.import_module(f"tool_{tool}")
    return [c for c in cases if mod.supports(c) is None]


def measure(tools: list[str], cases: list[str], days: float, repeats: int,
            timed=TIMED, cold: bool = True, check_cases=case.CHECK_CASES, log=print,
            reference: str = "tight", warmup: str = "first") -> dict:
    """Everything the table needs, as plain data (also what the JSON holds). `check_cases`
    run at the `reference` setting only, not in the timed repeats."""
    out: dict = {"days": days, "repeats": repeats, "cases": cases, "reference": reference,
                 "warmup": warmup,
                 "tools": {}, "skipped": {},
                 "references": {}, "runs": [], "check_cases": list(check_cases)}
    timed_cases, cases = cases, list(cases) + [c for c in check_cases if c not in cases]
    # 1. dragval's references: its initial state and tight end state per case
    log(f"dragval tight references ({', '.join(cases)}), load {_load()}")
    refs = call_worker("dragval", {"days": days, "jobs": [
        {"case": c, "setting": reference} for c in cases_of("dragval", cases)]})
    state0 = refs[0]["state0"]
    for r in refs:
        if r["state0"] != state0:
            raise RuntimeError("dragval's initial state differs between the cases")
        if abs(r["t_end_s"] - days * 86400.0) > 1e-6:
            raise RuntimeError(f"dragval's last row is at {r['t_end_s']} s, not {days} days")
    out["state0_gcrf"] = state0
    out["references"]["dragval"] = {r["case"]: r for r in refs}
    out["tools"]["dragval"] = {"version": _version("dragval")}
    peers = [t for t in tools if t in PEERS]
    for tool in peers:
        why = skipped_reason(tool)
        if why:
            log(f"skipped: {tool}: {why}")
            out["skipped"][tool] = why
            continue
        mine = cases_of(tool, cases)
        for c in [c for c in cases if c not in mine]:
            out["skipped"][f"{tool}/{c}"] = importlib.import_module(f"tool_{tool}").supports(c)
            log(f"skipped: {tool} {c}: {out['skipped'][f'{tool}/{c}']}")
        if not mine:
            continue
        log(f"{tool} tight references, load {_load()}")
        rs = call_worker(tool, {"days": days, "state0": state0, "warmup": False,
                                "jobs": [{"case": c, "setting": reference} for c in mine]})
        out["references"][tool] = {r["case"]: r for r in rs}
        out["tools"][tool] = {"version": _version(tool), "cases": mine}
    # 2. interleaved repeats
    units = []
    if "dragval" in tools:
        units.append("dragval")
        if cold:
            units.append("dragval-cold")
    units += [t for t in peers if t in out["tools"]]
    with tempfile.TemporaryDirectory(prefix="dragval-peers-cold-") as tmp:
        for k in range(repeats):
            order = units[k % len(units):] + units[:k % len(units)]
            for unit in order:
                load = _load()
                t0 = time.perf_counter()
                if unit == "dragval-cold":
                    import tool_dragval

                    rs = []
                    for c in timed_cases:
                        r = tool_dragval.cold_run(c, "fast", days, Path(tmp))  # the default
                        r.update(case=c, setting="fast")
                        rs.append(r)
                else:
                    mine = [c for c in (cases if unit == "dragval" else out["tools"][unit]["cases"])
                            if c in timed_cases]
                    rs = call_worker(unit, {"days": days, "state0": state0,
                                            "warmup": True if warmup == "first" else warmup,
                                            "jobs": [{"case": c, "setting": s}
                                                     for c in mine for s in timed
                                                     if s in case.SETTINGS[unit]]})
                for r in rs:
                    r.update(tool=unit, repeat=k, load=load)
                    out["runs"].append(r)
                log(f"repeat {k + 1}/{repeats} {unit}: {time.perf_counter() - t0:.1f} s "
                    f"(load {load})")
    out["load_after"] = _load()
    out["host"] = {"machine": platform.machine(), "cpus": os.cpu_count(),
                   "python": platform.python_version()}
    return out


def _version(tool: str) -> str:
    return importlib.import_module(f"tool_{tool}").version()


def summarize(data: dict) -> list[dict]:
    """One row per (tool, case, setting): medians and ranges over the repeats, errors."""
    days = data["days"]
    ref_dragval = data["references"]["dragval"]
    rows = []
    order = data["cases"] + data.get("check_cases", [])
    keys = sorted({(r["tool"], r["case"], r["setting"]) for r in data["runs"]},
                  key=lambda k: (order.index(k[1]), k[0], k[2]))
    for tool, c, s in keys:
        rs = [r for r in data["runs"] if (r["tool"], r["case"], r["setting"]) == (tool, c, s)]
        ref_tool = data["references"]["dragval" if tool.startswith("dragval") else tool][c]
        final = rs[0]["state"]
        spread = max(distance(r["state"], final) for r in rs)  # deterministic: 0
        row = {"tool": tool, "case": c, "setting": s, "n": len(rs),
               "own_error_m": distance(final, ref_tool["state"]),
               "vs_dragval_m": distance(final, ref_dragval[c]["state"]),
               "repeat_spread_m": spread, "loads": [r["load"] for r in rs]}
        for key in ("wall_s", "thread_cpu_s", "process_cpu_s", "manifest_wall_s"):
            vals = [r[key] for r in rs if r.get(key) is not None]
            if vals:
                ms = [1e3 * v / days for v in vals]
                row[key.replace("_s", "_ms_per_sat_day")] = {
                    "median": statistics.median(ms), "min": min(ms), "max": max(ms)}
        rows.append(row)
    for tool, per_case in data["references"].items():  # the tight runs, vs dragval's
        for c, r in per_case.items():
            rows.append({"tool": tool, "case": c, "setting": "tight", "n": 1, "own_error_m": 0.0,
                         "vs_dragval_m": distance(r["state"],
                                                  ref_dragval[c]["state"]),
                         "wall_ms_per_sat_day": {"median": 1e3 * r["wall_s"] / days,
                                                 "min": 1e3 * r["wall_s"] / days,
                                                 "max": 1e3 * r["wall_s"] / days}})
    return rows


def _setting_text(tool: str, setting: str) -> str:
    if tool.startswith("dragval"):
        s = case.DRAGVAL_SETTINGS[setting]
        return f"DP853 {s['orbit_type'][:5]}. {s['position_tolerance_m']:g} m"
    s = case.SETTINGS[tool][setting]
    return f"{s.get('integrator') or s.get('method')} {s['tol']:g}"


def table(rows: list[dict], data: dict) -> str:
    def rng(d):
        return f"{d['median']:.0f} ({d['min']:.0f}–{d['max']:.0f})" if d else "–"

    lines = ["| case | tool | setting | own error (m) | vs dragval tight (m) | wall ms/sat-day | "
             "thread CPU | process CPU |", "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(
            f"| {r['case']} | {r['tool']} | {_setting_text(r['tool'], r['setting'])} "
            f"({r['setting']}) | {r['own_error_m']:.2f} | {r['vs_dragval_m']:.2f} | "
            f"{rng(r.get('wall_ms_per_sat_day'))} | {rng(r.get('thread_cpu_ms_per_sat_day'))} | "
            f"{rng(r.get('process_cpu_ms_per_sat_day'))} |")
    return "\n".join(lines)


def ratios(data: dict, ours: str = "fast") -> list[dict]:
    """Per repeat, a tool's wall and CPU over dragval's warm `ours` setting (default: its
    default, "fast"; "5m": its cheapest under the issue's 5 m), same case."""
    out = []
    for tool in [t for t in data["tools"] if t != "dragval"] + ["dragval", "dragval-cold"]:
        for c in data["cases"]:
            for s in TIMED:
                rs = []
                for k in range(data["repeats"]):
                    mine = [r for r in data["runs"] if (r["tool"], r["case"], r["setting"],
                                                        r["repeat"]) == (tool, c, s, k)]
                    base = [r for r in data["runs"] if (r["tool"], r["case"], r["setting"],
                                                        r["repeat"]) == ("dragval", c, ours, k)]
                    if mine and base:
                        rs.append({key: mine[0][key] / base[0][key]
                                   for key in ("wall_s", "process_cpu_s", "thread_cpu_s")
                                   if key in mine[0] and key in base[0]})
                if rs:
                    out.append({"tool": tool, "case": c, "setting": s, f"over_dragval_{ours}": {
                        key: {"median": statistics.median(x[key] for x in rs),
                              "min": min(x[key] for x in rs), "max": max(x[key] for x in rs)}
                        for key in rs[0]}})
    return out


def sweep(days: float, repeats: int, log=print) -> dict:
    """Own error and cost of dragval (with and without its weather stops) and satkit over
    case.SWEEP's tolerances, NRLMSISE-00: a worker per tool and repeat, interleaved, every
    setting in one worker after a warm-up; errors against each tool's tight run."""
    refs = call_worker("dragval", {"days": days, "jobs": [{"case": "nrlmsise00", "setting": "tight"}]})
    state0 = refs[0]["state0"]
    tight = {"dragval": refs[0]["state"]}
    tools = ["dragval"] + [t for t in ("satkit",) if skipped_reason(t) is None]
    for tool in tools[1:]:
        tight[tool] = call_worker(tool, {"days": days, "state0": state0, "jobs": [
            {"case": "nrlmsise00", "setting": "tight"}]})[0]["state"]
    units = [("dragval", True), ("dragval", False)] + [(t, True) for t in tools[1:]]
    runs = []
    for k in range(repeats):
        for tool, stops in units[k % len(units):] + units[:k % len(units)]:
            settings = case.sweep_settings(tool, stops)
            rs = call_worker(tool, {"days": days, "state0": state0, "warmup": True,
                                    "settings": settings, "jobs": [
                                        {"case": "nrlmsise00", "setting": n} for n in settings]})
            for r in rs:
                runs.append({"tool": tool, "setting": r["setting"], "repeat": k, "load": _load(),
                             "own_error_m": distance(r["state"], tight[tool]),
                             **{key: r[key] for key in ("wall_s", "thread_cpu_s", "process_cpu_s")}})
            log(f"sweep repeat {k + 1}/{repeats} {tool}{'' if stops else ' unstopped'}")
    rows = []
    for tool, setting in dict.fromkeys((r["tool"], r["setting"]) for r in runs):
        rs = [r for r in runs if (r["tool"], r["setting"]) == (tool, setting)]
        rows.append({"tool": tool, "setting": setting, "own_error_m": rs[0]["own_error_m"],
                     **{key.replace("_s", "_ms_per_sat_day"): statistics.median(
                         1e3 * r[key] / days for r in rs)
                        for key in ("wall_s", "thread_cpu_s", "process_cpu_s")}})
    return {"days": days, "repeats": repeats, "runs": runs, "rows": rows}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--days", type=float, default=10.0)
    ap.add_argument("--repeats", type=int, default=6)
    ap.add_argument("--quick", action="store_true", help="1 day, 1 repeat, no cold run")
    ap.add_argument("--tools", default="dragval,satkit,brahe")
    ap.add_argument("--cases", default=",".join(case.CASES))
    ap.add_argument("--no-cold", action="store_true", help="skip the fresh `dragval run`")
    ap.add_argument("--warmup", choices=["first", "all", "steady"], default="first",
                    help="untimed before the timed jobs of a worker: its first job (default), "
                         "every job once, or (steady) the first job and then each dragval job "
                         "again until its JIT compilers are idle (worker.SETTLED)")
    ap.add_argument("--json", type=Path, help="write the measurements and summary here")
    ap.add_argument("--sweep", action="store_true",
                    help="NRLMSISE-00 only: own error and cost over case.SWEEP's tolerances")
    args = ap.parse_args(argv)
    if args.sweep:
        data = sweep(1.0 if args.quick else args.days, 1 if args.quick else args.repeats)
        print("| tool | setting | own error after %g d (m) | wall | thread CPU | process CPU "
              "(ms/sat-day, medians of %d) |" % (data["days"], data["repeats"]))
        print("|---|---|---|---|---|---|")
        for r in data["rows"]:
            print(f"| {r['tool']} | {r['setting']} | {r['own_error_m']:.2f} | "
                  f"{r['wall_ms_per_sat_day']:.0f} | {r['thread_cpu_ms_per_sat_day']:.0f} | "
                  f"{r['process_cpu_ms_per_sat_day']:.0f} |")
        if args.json:
            args.json.parent.mkdir(parents=True, exist_ok=True)
            args.json.write_text(json.dumps(data, indent=1) + "\n")
            print(f"wrote {args.json}")
        return 0
    days, repeats, cold = args.days, args.repeats, not args.no_cold
    if args.quick:
        days, repeats, cold = 1.0, 1, False
    tools = args.tools.split(",")
    data = measure(tools, args.cases.split(","), days, repeats, cold=cold, warmup=args.warmup)
    rows = summarize(data)
    data["summary"] = rows
    data["ratios"] = ratios(data)  # over dragval's default
    data["ratios_over_5m"] = ratios(data, "5m")
    print()
    print(f"{days:g} days, {repeats} repeats, loads {sorted(r['load'] for r in data['runs'])}")
    print(table(rows, data))
    print()
    for ours, title in (("fast", "dragval's warm default (DP853 equinoctial 1e-4 m)"),
                        ("5m", "dragval's warm 5m (DP853 equinoctial 5e-5 m, the issue's <= 5 m)")):
        print(f"over {title}, same repeat:")
        for r in data["ratios" if ours == "fast" else "ratios_over_5m"]:
            text = ", ".join(f"{k[:-2]} {d['median']:.2f} ({d['min']:.2f}–{d['max']:.2f})"
                             for k, d in r[f"over_dragval_{ours}"].items())
            print(f"  {r['tool']:13s} {r['case']:10s} {r['setting']:5s} {text}")
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(data, indent=1) + "\n")
        print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
