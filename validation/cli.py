"""`dragval`: a thin command line over the library API.

Exit status: 0 success, 1 a failure of the run itself, 2 bad input (one line on stderr naming
the field and the fix).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from .errors import InputError


def _cmd_schema(args) -> int:
    from .scenario import json_schema

    print(json.dumps(json_schema(), indent=2))
    return 0


def _cmd_validate(args) -> int:
    from .replay import check_scenario
    from .scenario import load_scenario

    from .planning import check_planner

    scenario, base = load_scenario(args.scenario)
    check_planner(scenario)
    profiles = check_scenario(scenario, base)
    what = (f"schedule from planner {scenario.planner.method}" if scenario.planner else
            f"{sum(len(p.switch_s) for p in profiles)} area switches")
    print(f"{args.scenario}: ok ({len(profiles)} satellites, {len(scenario.truth.density)} density "
          f"case(s), {what}, {scenario.duration_days:g} days)")
    return 0


def _progress_bar(description: str):
    from tqdm import tqdm

    bar = tqdm(total=1.0, unit="sat-day", desc=description, disable=None, dynamic_ncols=True,
               bar_format="{desc}: {percentage:3.0f}%|{bar}| {n:.1f}/{total:.0f} sat-days "
                          "[{elapsed}<{remaining}]")

    def update(done: float, total: float) -> None:
        bar.total = total
        bar.n = done
        bar.refresh()

    return bar, update


def _cmd_run(args) -> int:
    from .pipeline import run_scenario
    from .replay import load_run
    from .scenario import load_scenario

    scenario, base = load_scenario(args.scenario)
    out = Path(args.out) if args.out else Path("runs") / scenario.name
    bar, update = _progress_bar(scenario.name)
    try:
        run_dir = run_scenario(scenario, base, out, progress=update, threads=args.threads)
    finally:
        bar.close()
    run = load_run(run_dir)
    m = run.manifest
    print(f"{scenario.name}: {m['sat_days_computed']:g} sat-days computed "
          f"({m['sat_days_resumed']:g} resumed) in {m['wall_s']:.1f} s on {m['threads']} thread(s) "
          f"-> {run_dir}")
    for case, values in run.metrics.items():
        seps = ", ".join(f"{v:.2f}" for v in values["final_successive_separation_deg"].values())
        print(f"  {case}: final successive separations [{seps}] deg; max altitude drop "
              f"{values['max_altitude_drop_km']:.2f} km; RAAN spread {values['final_raan_spread_deg']:.3f} deg")
    return 0


def _cmd_tables(args) -> int:
    from . import tables

    bar, update = _progress_bar(args.paper)
    try:
        if args.paper == "li-mason-2014":
            out = Path(args.out or "reports/li_mason_2014")
            table = tables.li_mason_2014(Path(args.scenarios), out, Path(args.runs), progress=update,
                                         threads=args.threads)
        else:
            out = Path(args.out or "reports/sin_2017")
            table = tables.sin_2017(Path(args.scenarios), out, Path(args.runs), progress=update,
                                    threads=args.threads, full=args.full)
    finally:
        bar.close()
    print(table.to_string(index=False))
    print(f"-> {out}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="dragval",
        description="High-fidelity Orekit validation of differential-drag phasing schedules.")
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("run", help="replay a scenario in Orekit and write a run folder")
    p.add_argument("scenario", help="scenario YAML file")
    p.add_argument("--out", help="run folder (default: runs/<scenario name>)")
    p.add_argument("--threads", type=int, help="propagation threads (default: execution.threads)")
    p.set_defaults(func=_cmd_run)

    p = sub.add_parser("validate", help="check a scenario file without running it")
    p.add_argument("scenario")
    p.set_defaults(func=_cmd_validate)

    p = sub.add_parser("tables", help="regenerate a paper's tables and figures (plan, replay, compare)")
    p.add_argument("paper", choices=["li-mason-2014", "sin-2017"])
    p.add_argument("--scenarios", default="scenarios", help="folder of the paper's scenario files")
    p.add_argument("--out", help="report folder (default reports/<paper>)")
    p.add_argument("--runs", default="runs", help="where the replay run folders go (reused when unchanged)")
    p.add_argument("--threads", type=int)
    p.add_argument("--full", action="store_true",
                   help="sin-2017: also replay the N = 105 plans (~15,000 satellite-days each)")
    p.set_defaults(func=_cmd_tables)

    p = sub.add_parser("schema", help="print the scenario JSON Schema (for editor completion)")
    p.set_defaults(func=_cmd_schema)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return args.func(args)
    except InputError as exc:
        print(f"dragval: error: {exc.one_line()}", file=sys.stderr)
        return exc.exit_code
    except KeyboardInterrupt:
        print("dragval: interrupted; finished pieces are kept and the next run resumes them",
              file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
