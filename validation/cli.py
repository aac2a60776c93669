"""`dragval`: a thin command line over the library API.

Exit status: EXIT_STATUS below, also the epilog of `dragval --help`.
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import sys
from pathlib import Path

from . import cliargs
from .config.errors import InputError

EXIT_STATUS = """exit status:
  0    success
  1    the run failed; nightly: a metric regressed or a scenario failed
  2    bad input: one line on stderr naming the field and the fix, nothing written
  130  interrupted (Ctrl-C): one line; finished satellites are kept and resumed
  143  terminated (SIGTERM: kill, timeout, a scheduler): the same as 130
  141  the output pipe closed early (e.g. `| head`): no traceback"""


def _cmd_schema(args) -> int:
    from .config.scenario import json_schema

    print(json.dumps(json_schema(), indent=2))
    return 0


def _checked(args):
    """The checks `run` makes before any output, cheapest first, which `validate` makes too:
    the scenario, the run folder, the size, the planner (its plan, when proving it feasible
    meant solving it). The JVM boots once those before the planner have passed (the size picks
    its compilers), so that Java reads Orekit's data while Python imports and checks the rest;
    none of them imports pandas, so a bad input fails before the JVM starts.
    Returns (scenario, base, out, size, plan)."""
    from .config.scenario import load_scenario
    from .orekit import runtime
    from .runs.folder import check_out, default_out
    from .runs.size import check_resources

    scenario, base = load_scenario(args.scenario)
    if scenario.operations is not None:
        for option in ("dask", "rerun"):
            if getattr(args, option, None) is not None:
                raise InputError(f"--{option}", "is not for a closed loop: it flies in this "
                                 "process's JVM and keeps no replay to stream",
                                 f"drop --{option}, or drop the operations block")
    if getattr(args, "members", None) is not None:
        if scenario.monte_carlo is None:
            raise InputError("--members", "is given but the scenario has no monte_carlo block",
                             "drop --members, or add a monte_carlo block")
        from .ensemble.run import with_members

        scenario = with_members(scenario, args.members)
    out = Path(args.out) if args.out is not None else default_out(scenario.name)
    check_out(out, scenario.name)
    size = check_resources(scenario, args.yes_large)
    members = scenario.monte_carlo.members if scenario.monte_carlo is not None else 1
    runtime.expect_work(members * size.sat_days)  # picks the JIT compilers (runtime.jit_mode)
    # Java reads the data on its own thread from here (runtime.boot), while Python imports the
    # run layer (pandas first) and checks the planner on the other core.
    runtime.boot(weather=any(d.reads_packaged_cssi for d in scenario.truth.density))
    plan = None
    if scenario.operations is not None:  # the loop plans as it flies: no plan up front
        from .operations.runfolder import check_operations

        check_operations(scenario)
    elif scenario.planner is not None:  # the planners (scipy, casadi) load only when needed
        from .planners.adapters import check_planner

        plan = check_planner(scenario)
    return scenario, base, out, size, plan


def _cmd_validate(args) -> int:
    from .orekit import runtime
    from .runs.replay import check_scenario

    scenario, base, _, size, _ = _checked(args)
    runtime.expect_work(0)  # validate propagates nothing
    profiles = check_scenario(scenario, base, allow_large=args.yes_large)
    what = (f"schedule from planner {scenario.planner.method}" if scenario.planner else
            f"{sum(len(p.switch_s) for p in profiles)} area switches")
    print(f"{args.scenario}: ok ({len(profiles)} satellites, {len(scenario.truth.density)} density "
          f"case(s), {what}, {scenario.duration_days:g} days)")
    print(f"  will produce {size.line()}")
    if scenario.operations is not None:
        ops = scenario.operations
        per_sat = " and per-satellite drag" if getattr(ops.density, "per_satellite", False) else ""
        print(f"  operations: closed loop, a replan every {ops.replan_every_days:g} d from "
              f"navigation, {ops.density.kind} density{per_sat}, latency {ops.latency_h:g} h, "
              f"arrival {ops.arrival_margin_days:g} d before the horizon end"
              + (f" (replanned every {ops.margin_cadence_days:g} d through it)"
                 if ops.margin_cadence_days != ops.replan_every_days else "")
              + (f"; a {ops.calibration_h:g} h high-drag calibration of each half of the fleet "
                 "first" if ops.calibration_h else "")
              + (f"; the truth stops {ops.truth_after_horizon_days:g} d after the horizon end "
                 "(satellite-days below: at most)" if ops.truth_after_horizon_days else ""))
    if scenario.monte_carlo is not None:
        mc = scenario.monte_carlo
        print(f"  monte_carlo: {mc.members} members (seed {mc.seed}) x {size.sat_days:,.6g} "
              f"satellite-days = {mc.members * size.sat_days:,.6g} satellite-days; each member "
              "keeps only its scores and 6-hourly series")
    return 0


def _cmd_run(args) -> int:
    scenario, base, out, size, plan = _checked(args)  # bad input: exit 2, nothing written
    from .runs.folder import load_run
    from .runs.pipeline import run_scenario
    from .runs.progress import Progress
    from .view import streamer_from_args

    if scenario.operations is not None:
        return _run_closed_loop(args, scenario, base, out, size)
    if scenario.monte_carlo is not None:
        return _run_ensemble(args, scenario, base, out, plan)
    print(f"{scenario.name}: {size.line()} -> {out}", flush=True)
    streamer = streamer_from_args(args, scenario, out)  # None without --rerun
    progress = Progress(scenario.name)
    from .ops.nightly import dask_client

    try:
        with dask_client(args.dask) as client:
            run_dir = run_scenario(scenario, base, out, progress=progress, threads=args.threads,
                                   on_piece=streamer.on_piece if streamer else None,
                                   allow_large=args.yes_large, plan=plan, executor=client)
    except BaseException:
        if streamer:
            streamer.close()
        raise
    finally:
        progress.close()
    if streamer:
        streamer.close(run_dir)
    run = load_run(run_dir)
    m = run.manifest
    print(f"{scenario.name}: {m['sat_days_computed']:g} sat-days computed "
          f"({m['sat_days_resumed']:g} resumed) in {m['wall_s']:.1f} s on {m['threads']} thread(s) "
          f"-> {run_dir}")
    for case, values in run.metrics.items():
        seps = ", ".join(f"{v:.2f}" for v in values["final_successive_separation_deg"].values())
        print(f"  {case}: final successive separations [{seps}] deg; max altitude drop "
              f"{values['max_altitude_drop_km']:.2f} km; RAAN spread {values['final_raan_spread_deg']:.3f} deg")
    _print_comparison(run_dir)
    return 0


def _run_ensemble(args, scenario, base, out, plan) -> int:
    from .ensemble.run import run_ensemble
    from .ops.nightly import dask_client
    from .runs.progress import Progress

    mc = scenario.monte_carlo
    if getattr(args, "rerun", None) is not None:
        raise InputError("--rerun", "streams one replay's satellites; an ensemble keeps only each "
                         "member's scores", "drop --rerun, or run the scenario without monte_carlo")
    print(f"{scenario.name}: ensemble of {mc.members} members -> {out}", flush=True)
    progress = Progress(scenario.name)
    try:
        with dask_client(args.dask) as client:
            run_dir = run_ensemble(scenario, base, out, progress=progress, threads=args.threads,
                                   executor=client, plan=plan, allow_large=args.yes_large,
                                   members_done=progress.members)
    finally:
        progress.close()
    _print_ensemble(scenario.name, run_dir)
    return 0


def _print_ensemble(name: str, run_dir: Path) -> None:
    """An ensemble's last words: members computed and resumed, and ensemble.md's targets."""
    m = json.loads((run_dir / "manifest.json").read_text())
    print(f"{name}: {m['members_computed']} members computed ({m['members_resumed']} "
          f"resumed), {m['sat_days_computed']:g} sat-days in {m['wall_s']:.1f} s -> {run_dir}")
    text = (run_dir / "ensemble.md").read_text()
    print("\n".join(line for line in text.splitlines() if line.startswith(("## ", "Target"))))


def _run_closed_loop(args, scenario, base, out, size) -> int:
    from .runs.progress import Progress

    mc = scenario.monte_carlo
    if mc is not None:
        from .operations.ensemble import run_closed_loop_ensemble

        print(f"{scenario.name}: closed-loop ensemble of {mc.members} members -> {out}", flush=True)
        progress = Progress(scenario.name, unit="member loops")
        try:
            run_dir = run_closed_loop_ensemble(scenario, base, out, threads=args.threads,
                                               progress=progress, allow_large=args.yes_large,
                                               members_done=progress.members)
        finally:
            progress.close()
        _print_ensemble(scenario.name, run_dir)
        return 0
    from .operations.runfolder import run_closed_loop_folder

    print(f"{scenario.name}: closed loop, {size.line()} -> {out}", flush=True)

    def on_replan(case, row):
        print(f"  {case} replan {row['replan']} at day {row['elapsed_s'] / 86400:g}: "
              f"{row['status']} ({row['solver']}), density scale {row['density_scale']:.3g}, "
              f"horizon end day {row['horizon_end_days']:g}", flush=True)

    run_dir = run_closed_loop_folder(scenario, base, out, threads=args.threads,
                                     on_replan=on_replan, allow_large=args.yes_large)
    metrics = json.loads((run_dir / "metrics.json").read_text())
    print(f"{scenario.name}: -> {run_dir}")
    for case, values in metrics.items():
        c = values["closed_loop"]
        print(f"  {case}: separations {c['separations_deg']} deg at day {c['horizon_end_days']:g}, "
              f"worst error {c['max_error_deg']:.3f} deg, drift {c['max_drift_deg_day']:.3f} "
              f"deg/day, {c['replans']} replans ({c['infeasible_verdicts']} infeasible), "
              f"on target: {c['on_target']}")
    return 0


def _cmd_nightly(args) -> int:
    from .ops.baseline import DEFAULT_DIR
    from .ops.nightly import SUMMARY_MD, run_nightly

    summary = run_nightly(Path(args.scenario_dir), Path(args.out), tags=args.tag,
                          baselines=Path(args.baselines or DEFAULT_DIR), dask=args.dask,
                          threads=args.threads, allow_large=args.yes_large)
    for s in summary["scenarios"]:
        n = s["counts"]
        print(f"{s['name']}: {s['run']}, {s['verdict']} ({n['ok']} ok, {n['new']} new, "
              f"{n['regression'] + n['missing']} failed)")
        if s["error"]:
            print(f"dragval: run failed: {s['name']}: {s['error']}", file=sys.stderr)
        for m in s["metrics"]:
            if m["failure"]:
                print(f"dragval: regression: {s['name']}: {m['failure']}", file=sys.stderr)
    print(f"nightly {summary['verdict']}: {Path(args.out) / SUMMARY_MD}")
    return summary["exit_status"]


def _cmd_accept(args) -> int:
    from .ops import baseline

    tolerance = (baseline.DEFAULT_TOLERANCE if args.tolerance_default is None
                 else args.tolerance_default)
    path, changes = baseline.accept(Path(args.run_dir),
                                    Path(args.baselines or baseline.DEFAULT_DIR),
                                    tolerance_default=tolerance, why=args.why)
    print(f"{path}: {len(changes['added'])} added, {len(changes['changed'])} changed, "
          f"{len(changes['removed'])} removed")
    for kind in ("added", "changed", "removed"):
        for metric in changes[kind]:
            print(f"  {kind}: {metric}")
    return 0


def _cmd_export(args) -> int:
    from .runs.export import export_run

    files = export_run(Path(args.run_dir), args.oem, args.csv)
    folders = sorted({str(p.parent) for p in files})
    print(f"{len(files)} file(s) -> {', '.join(folders)}")
    return 0


def _cmd_compare(args) -> int:
    from .runs.folder import REPLANS, rebuild_comparison

    path = Path(args.run_dir)
    if (path / REPLANS).is_file():  # a closed loop: its scores read its replans too
        from .operations.runfolder import rebuild_closed_loop_scores

        run_dir = rebuild_closed_loop_scores(path)
    else:
        run_dir = rebuild_comparison(path)
    _print_comparison(run_dir)
    return 0


def _print_comparison(run_dir: Path) -> None:
    import pandas as pd

    from .runs.comparison import summary_lines
    from .runs.folder import COMPARISON_CSV

    print("planned beside achieved (comparison.md):")
    for line in summary_lines(pd.read_csv(Path(run_dir) / COMPARISON_CSV)):
        print(f"  {line}")


def _cmd_tables(args) -> int:
    from .reports import tables
    from .runs.progress import Progress

    progress = Progress(args.paper)
    try:
        if args.paper == "error-budget":
            from .reports import error_budget

            out = Path(args.out or error_budget.DEFAULT_OUT)
            table = error_budget.error_budget(
                Path(args.scenarios), out, Path(args.runs) / error_budget.DEFAULT_RUNS.name,
                n105=args.n105, progress=progress, threads=args.threads)
            table = table[["plan", "rung", "term", *error_budget.SCORES]]
        elif args.paper == "robustness":
            from .ops.nightly import dask_client

            out = Path(args.out or "reports/robustness")
            with dask_client(args.dask) as client:
                table = tables.robustness(Path(args.scenarios), out, Path(args.runs),
                                          members=args.members, progress=progress,
                                          threads=args.threads, executor=client,
                                          from_runs=args.from_runs)
        elif args.paper == "closed-loop":
            from .reports import closed_loop

            out = Path(args.out or "reports/closed_loop")
            table = closed_loop.main(Path(args.scenarios), out, threads=args.threads or 2,
                                     members=args.members, runs=Path(args.runs))
        elif args.paper == "li-mason-2014":
            out = Path(args.out or "reports/li_mason_2014")
            table = tables.li_mason_2014(Path(args.scenarios), out, Path(args.runs), progress=progress,
                                         threads=args.threads)
        elif args.mpc_orekit:
            out = Path(args.out or "reports/sin_2017")
            table = tables.sin_2017_mpc_orekit(Path(args.scenarios), out, threads=args.threads)
        elif args.n105_from_runs:
            out = Path(args.out or "reports/sin_2017")
            table = tables.sin_2017_n105_from_runs(out, Path(args.runs))
        else:
            out = Path(args.out or "reports/sin_2017")
            table = tables.sin_2017(Path(args.scenarios), out, Path(args.runs), progress=progress,
                                    threads=args.threads, full=args.full,
                                    n105_mpc_constant=args.n105_mpc_constant)
    finally:
        progress.close()
    print(table.to_string(index=False))
    print(f"-> {out}")
    return 0


def _cmd_lifetime_fit(args) -> int:
    from .planners.li_mason.lifetime import LifetimeModel
    from .reports import lifetime_fit as fit
    from .reports.li_mason_2014 import plot_lifetime_figure
    from .runs.storage import write_json_atomic

    out = fit.check_out(Path(args.out or fit.DEFAULT_OUT))  # before the decay runs: bad input is free
    density = ({"mode": "constant", "rho_kg_m3": args.rho_kg_m3} if args.rho_kg_m3
               else {"mode": "variable", "model": args.model})
    samples = fit.decay_lifetimes(args.altitudes_km, epoch=args.epoch, floor_km=args.floor_km,
                                  max_days=args.max_days, density=density, threads=args.threads)
    for s in samples:
        print(f"  {s.altitude_km:6.1f} km  v = {s.speed_m_s:8.2f} m/s  lifetime "
              + (f"{s.lifetime_days:8.1f} days" if s.reached_floor else f"> {args.max_days:g} days"))
    try:
        c1, c2 = fit.fit_samples(samples)
    except ValueError as exc:
        raise InputError("--max-days", str(exc), "raise --max-days or lower the altitudes") from None
    out.mkdir(parents=True, exist_ok=True)
    write_json_atomic(out / fit.FIT_JSON, {
        "c1_s": c1, "c2_s_per_m": c2, "floor_km": args.floor_km, "epoch": args.epoch,
        "density": density, "samples": [s.__dict__ for s in samples],
        "command": "dragval lifetime-fit " + " ".join(sys.argv[2:])})
    ok = [s for s in samples if s.reached_floor]
    plot_lifetime_figure([s.speed_m_s for s in ok], [s.lifetime_days * 86400 for s in ok],
                         LifetimeModel(c1, c2), out / fit.FIT_FIGURE,
                         f"Lifetime to {args.floor_km:g} km from Orekit decay runs ({density.get('model', 'constant')})")
    print(f"lifetime: {{c1_s: {c1:.6e}, c2_s_per_m: {c2:.8g}}}   -> {out}")
    return 0


def _own_version() -> str:
    from importlib import metadata

    try:
        return metadata.version("dragval")
    except metadata.PackageNotFoundError:
        return "(not installed)"


def runtime_lines() -> list[str]:
    """The Orekit and Java versions and the Orekit data `dragval --version` names; this starts
    the JVM (a few seconds)."""
    from .orekit import runtime

    runtime.expect_work(0)  # --version propagates nothing
    rt = runtime.start()
    helpers = "Java helpers " + ("on" if rt.compiled_helpers else "off (plain Orekit)")
    return [f"Orekit {rt.orekit_version} (orekit-jpype {rt.orekit_jpype_version}), "
            f"Java {rt.java_version}, {helpers}",
            f"Orekit data: {rt.data_kind}, fingerprint {rt.data_fingerprint} ({rt.data_source})"]


def _progress_help() -> str:
    from .runs import progress as p

    return (f"progress (stderr): a bar on a terminal; elsewhere a line after {p.EVERY_S:g} s, then "
            f"at every {100 * p.STEP_FRACTION:g} %\n  (at least every "
            f"{p.SILENCE_FACTOR * p.EVERY_S / 60:g} min), ETA after warm-up; "
            f"{p.EVERY_ENV}=SECONDS sets the {p.EVERY_S:g} s")


class _Version(argparse.Action):
    """--version: the JVM starts only when asked, not for every command line parsed."""

    def __init__(self, option_strings, dest=argparse.SUPPRESS, help=None):
        super().__init__(option_strings, dest, nargs=0, default=argparse.SUPPRESS, help=help)

    def __call__(self, parser, namespace, values, option_string=None):
        print(f"dragval {_own_version()}", flush=True)
        try:
            lines = runtime_lines()
        except InputError as exc:  # e.g. OREKIT_DATA pointing at nothing usable
            parser.exit(exc.exit_code, f"dragval: error: {exc.one_line()}\n")
        print("\n".join(lines), flush=True)
        parser.exit(0)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="dragval", epilog=f"{EXIT_STATUS}\n\n{_progress_help()}",
        formatter_class=argparse.RawDescriptionHelpFormatter,
        description="High-fidelity Orekit validation of differential-drag phasing schedules.")
    parser.add_argument("--version", action=_Version,
                        help="print the versions of dragval, Orekit and Java and the Orekit data "
                             "in use, and exit")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND",
                                help="one of the commands below; `dragval COMMAND -h` for its options")

    p = sub.add_parser("run", help="replay a scenario in Orekit and write a run folder")
    p.add_argument("scenario", help="scenario YAML file")
    p.add_argument("--out", help="run folder (default: runs/<scenario name>); an existing one must "
                                 "be a run folder of the same scenario")
    p.add_argument("--threads", type=cliargs.threads,
                   help="propagation threads (default: the scenario's execution.threads)")
    cliargs.add_yes_large(p)
    p.add_argument("--dask", metavar="local|ADDRESS",
                   help="satellites (an ensemble's members x satellites) on Dask: 'local' (a "
                        "2-worker LocalCluster) or a scheduler address (default: local threads)")
    p.add_argument("--members", type=int,
                   help="an ensemble with this many members instead of monte_carlo.members")
    from .view import add_run_options
    from .view import register as register_view

    add_run_options(p)
    p.set_defaults(func=_cmd_run)

    p = sub.add_parser("validate", help="make every check `run` makes, without propagating")
    p.add_argument("scenario", help="scenario YAML file")
    p.add_argument("--out", help="the run folder `run --out` would write (default: "
                                 "runs/<scenario name>); checked, not written")
    p.add_argument("--members", type=int,
                   help="check an ensemble with this many members instead of monte_carlo.members")
    cliargs.add_yes_large(p)
    p.set_defaults(func=_cmd_validate)

    p = sub.add_parser("tables", help="regenerate a paper's tables and figures (plan, replay, compare)")
    p.add_argument("paper", choices=["li-mason-2014", "sin-2017", "error-budget", "robustness",
                                     "closed-loop"],
                   help="the paper, the truth ladder of every plan (issue #17), the plans' "
                        "Monte-Carlo ensembles (issue #19) or the plans flown closed loop "
                        "(issue #20): %(choices)s")
    p.add_argument("--scenarios", default="scenarios",
                   help="folder of the paper's scenario files (default: %(default)s)")
    p.add_argument("--out", help="report folder (default: reports/li_mason_2014, reports/sin_2017, "
                                 "reports/error_budget, reports/robustness or reports/closed_loop)")
    p.add_argument("--runs", default="runs",
                   help="where the replay run folders go, reused when unchanged (default: %(default)s; "
                        "error-budget: RUNS/error_budget)")
    p.add_argument("--threads", type=cliargs.threads,
                   help="propagation threads (default: each scenario's execution.threads)")
    p.add_argument("--full", action="store_true",
                   help="sin-2017: also replay the N = 105 LP (relaxed), MPC and NLP plans in both densities "
                        "(3 × 14,910 satellite-days, ~1 h on 2 cores: 17.6 min measured per plan)")
    p.add_argument("--n105-mpc-constant", action="store_true",
                   help="sin-2017: replay the N = 105 MPC plan in constant density only (~7,500 satellite-days)")
    p.add_argument("--n105-from-runs", action="store_true",
                   help="sin-2017: tabulate the finished N = 105 replays in --runs (n105_orekit.*) "
                        "without planning or propagating")
    p.add_argument("--mpc-orekit", action="store_true",
                   help="sin-2017: run the MPC closed on the Orekit truth (N = 5) instead of the tables")
    p.add_argument("--members", type=int,
                   help="robustness: this many members per ensemble instead of the scenarios' 100; "
                        "closed-loop: also run each study as an ensemble of this many members")
    p.add_argument("--from-runs", action="store_true",
                   help="robustness: tabulate the finished ensembles in RUNS/robustness as they "
                        "are, without running any")
    p.add_argument("--dask", metavar="local|ADDRESS",
                   help="robustness: members on Dask ('local' or a scheduler address)")
    p.add_argument("--n105", action="store_true",
                   help="error-budget: also the three N = 105 Sin 2017 plans (hours on 2 cores)")
    p.set_defaults(func=_cmd_tables)

    p = sub.add_parser("lifetime-fit", help="fit L(v) = c1 exp(c2 v) to Orekit decay runs (Li & Mason Fig. 1)")
    p.add_argument("--altitudes-km", type=float, nargs="+", default=[350, 375, 400, 425, 450],
                   metavar="KM", help="initial circular altitudes, one decay run each "
                                      "(default: %(default)s)")
    p.add_argument("--floor-km", type=float, default=150.0,
                   help="lifetime ends at this geodetic altitude (default: %(default)s)")
    p.add_argument("--max-days", type=float, default=3650.0,
                   help="longest decay run; one that lasts longer does not count in the fit "
                        "(default: %(default)s)")
    p.add_argument("--model", default="nrlmsise00", choices=["nrlmsise00", "dtm2000", "jb2008", "harris-priester"],
                   help="thermosphere model: %(choices)s (default: %(default)s)")
    p.add_argument("--rho-kg-m3", type=float,
                   help="constant density instead of a model (default: none, use --model)")
    p.add_argument("--epoch", default="2014-02-11T00:00:00Z",
                   help="start of the decay runs, UTC (default: %(default)s)")
    p.add_argument("--threads", type=cliargs.threads, default=2,
                   help="propagation threads (default: %(default)s)")
    # The default is resolved in the command: importing reports.lifetime_fit here, to build the
    # parser, cost every dragval command 1.2 s of imports (the whole replay layer and scipy).
    p.add_argument("--out", help="folder for lifetime_fit.json and the figure; an existing one "
                   "must hold only those (default: runs/lifetime_fit)")
    p.set_defaults(func=_cmd_lifetime_fit)

    p = sub.add_parser("compare", help="rebuild a finished run folder's planned-beside-achieved "
                                       "files (comparison.*) from its own tables, without Orekit")
    p.add_argument("run_dir", help="a run folder written by `dragval run`")
    p.set_defaults(func=_cmd_compare)

    p = sub.add_parser("schema", help="print the scenario JSON Schema (for editor completion)")
    p.set_defaults(func=_cmd_schema)

    _add_nightly(sub)
    register_view(sub)
    from .cliserver import register as register_server

    register_server(sub, main, _Terminated)
    p = sub.add_parser("export", help="write a run's trajectories as CCSDS OEM and/or CSV "
                       "ephemerides, one file per case and satellite")
    p.add_argument("run_dir", metavar="RUN_DIR", help="a folder written by `dragval run`")
    p.add_argument("--oem", metavar="DIR", help="folder for <case>__<satellite>.oem (KVN, GCRF, UTC)")
    p.add_argument("--csv", metavar="DIR", help="folder for <case>__<satellite>.csv")
    p.set_defaults(func=_cmd_export)
    return parser


# Defaults that live in the library (ops.baseline) are resolved in the commands and only named
# in the help here: building the parser must not import the library, which every dragval
# command paid for (1.2 s) while it did (tests/test_cli.py checks the names).
BASELINES_DEFAULT = "reports/baselines"
TOLERANCE_DEFAULT = "1e-06"


def _add_nightly(sub) -> None:
    """`nightly` and `baseline accept`."""
    p = sub.add_parser("nightly", help="run a folder of scenarios and compare every "
                       "metric with its baseline")
    p.add_argument("scenario_dir", nargs="?", default="scenarios",
                   help="folder of scenario YAML files (default: scenarios)")
    p.add_argument("--tag", action="append",
                   help="only scenarios with this tag (repeat for any of several)")
    p.add_argument("--out", default="runs/nightly",
                   help="folder for the run folders and the summary (default: runs/nightly)")
    p.add_argument("--baselines", help=f"baseline folder (default: {BASELINES_DEFAULT})")
    p.add_argument("--dask", metavar="ADDRESS|local",
                   help="run satellites on a Dask scheduler, or on a local 2-worker cluster")
    p.add_argument("--threads", type=cliargs.threads,
                   help="propagation threads (default: each scenario's execution.threads)")
    cliargs.add_yes_large(p)
    p.set_defaults(func=_cmd_nightly)

    p = sub.add_parser("baseline", help="manage the baselines nightly runs compare with")
    accept = p.add_subparsers(dest="baseline_command", required=True)
    p = accept.add_parser("accept", help="make a finished run the baseline of its scenario")
    p.add_argument("run_dir", help="a run folder, e.g. runs/nightly/demo")
    p.add_argument("--tolerance-default", type=cliargs.tolerance,
                   help=f"tolerance of metrics new to the baseline (default: {TOLERANCE_DEFAULT}); "
                        "existing tolerances are kept")
    p.add_argument("--baselines", help=f"baseline folder (default: {BASELINES_DEFAULT})")
    p.add_argument("--why", help="reason recorded on every entry (default: keep existing "
                   "reasons; new entries name the run)")
    p.set_defaults(func=_cmd_accept)


class _Terminated(KeyboardInterrupt):
    """SIGTERM (a scheduler, `timeout`, `kill`), handled like ^C."""


def _on_sigterm(signum, frame):
    raise _Terminated()


def main(argv: list[str] | None = None) -> int:
    if argv is None:  # the real command: a warm server of this environment may run it
        from .cliserver import forward

        served = forward(sys.argv[1:])
        if served is not None:
            return served
    parser = build_parser()
    args = parser.parse_args(argv)
    if argv is None:  # the real command: its process, its signals
        # Without a Python handler the JVM's signal thread met SIGTERM by calling into Python
        # without the GIL (JPype's interruptPy) and crashed the process with an hs_err file
        # in the user's folder; with one, SIGTERM is an interruption like ^C.
        signal.signal(signal.SIGTERM, _on_sigterm)
    try:
        return args.func(args)
    except InputError as exc:
        print(f"dragval: error: {exc.one_line()}", file=sys.stderr)
        return exc.exit_code
    except BrokenPipeError:
        # `dragval schema | head`: the reader left; no traceback, and no second error when
        # Python flushes stdout at exit
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 128 + signal.SIGPIPE
    except KeyboardInterrupt as exc:
        terminated = isinstance(exc, _Terminated)
        print(f"dragval: {'terminated' if terminated else 'interrupted'}; finished pieces are "
              "kept and the next run resumes them", file=sys.stderr, flush=True)
        code = 128 + (signal.SIGTERM if terminated else signal.SIGINT)
        if argv is None:  # the real command, not a caller in this process
            # Propagation threads are inside the JVM and cannot be interrupted; a normal exit
            # would wait for them and then shut the JVM down under them (and under the progress
            # thread), which printed a JVMNotRunning traceback. Every finished piece is already
            # on disk, atomically, and the run-folder lock dies with the process.
            from .runs.folder import RunLock

            RunLock.release_all()
            sys.stdout.flush()
            os._exit(code)
        return code


if __name__ == "__main__":
    sys.exit(main())
