"""What would make the Li & Mason closed-loop ensemble's misses work: experiments.

Members of closed_loop_li_mason_n5_ensemble are flown again with their own draws and
navigation seeds (`operations.ensemble.rerun_members`, `member_loop`):

- `--told`: the planner is told each satellite's true drag shape: low-drag factors in the ratio
  of the member's C_D draws (their fleet mean still the estimate's) and high-drag authorities
  equal to its high-drag area draws. The fleet's density scale stays estimated and the
  Gauss-Markov multiplier unknown, as in the ensemble. A member that meets the target so, and
  not with the estimate, misses for want of drag knowledge. (An experiment, not a capability:
  the loop's estimate is replaced by patching `operations.loop._drag_estimate`.)
- `--replan-every-days D`: the same operations replanning every D days.
- `--margin-replan-every-days D`: replanning every D days through the arrival margin alone.
- `--fit-window-h H`, `--fit-angles` / `--no-fit-angles`: the navigation's fit window and
  whether the along-track fixes enter it.
- `--margin-hold`: through the margin, each replan asks for the target at the next replan
  (`operations.margin_hold`), not only at the horizon end.
- `--density-window-days D`: the density scale the planner plans with fitted over a trailing
  D days (the scenario's `operations.density.window_days`).
- `--margin-window-days D`: that window through the arrival margin alone
  (`operations.density.margin_window_days`).
- `--free-final-time`: the Li & Mason replans end at their free t_f, as before the planner
  held the target to the horizon end (`LiMasonOptimalReplanner.hold_to_horizon` off).
- `--zonal-truth`: the truth's gravity field without its tesseral terms (order 0), which
  tells the navigation's share of a miss (its semi-major-axis fixes then carry none of them).
- `--no-markov`: the members' day-to-day density multiplier off (their scale kept).
- `--calibration-h H`: a high-drag calibration before the first plan
  (`operations.calibration_h`).
- `--scenario PATH`: another closed-loop ensemble with per-satellite drag, e.g. the Sin 2017
  N = 5 one (`scenarios/closed_loop_sin_2017_n5_ensemble.yaml`).

    python benchmarks/closed_loop_oracle.py --told 4 10 12
    python benchmarks/closed_loop_oracle.py --replan-every-days 0.5 4
    python benchmarks/closed_loop_oracle.py --free-final-time --zonal-truth 4 61
    python benchmarks/closed_loop_oracle.py --calibration-h 24 \
        --scenario scenarios/closed_loop_sin_2017_n5_ensemble.yaml 0 4 8 10 12 20 21 23 24

Prints a markdown table (one row per member, the scores of `operations.metrics.loop_scores`).
"""

from __future__ import annotations

import argparse
import copy
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

SCENARIO = Path(__file__).resolve().parents[1] / "scenarios" / "closed_loop_li_mason_n5_ensemble.yaml"
HEAD = ("| member | density scale | error (deg) | drift (deg/day) | horizon end (d) | verdicts | "
        "on target |\n|---|---|---|---|---|---|---|")


def _row(m: int, density_scale: float, s: dict) -> str:
    return (f"| {m} | {density_scale:.3f} | {s['max_error_deg']:.3f} | "
            f"{s['max_drift_deg_day']:.3f} | {s['horizon_end_days']:g} | "
            f"{s['infeasible_verdicts']} | {s['on_target']} |")


def told(scenario, base, members: list[int]) -> None:
    """The members flown one after another, the planner told their drag shape."""
    from validation.ensemble.dispersions import sample_member
    from validation.operations import loop
    from validation.operations.ensemble import member_loop, member_navigation_seed
    from validation.operations.metrics import loop_scores
    from validation.operations.runfolder import check_closed_loop

    n_sat = len(scenario.fleet.members())
    planner = check_closed_loop(scenario, base)
    planner.paper_plan(n_sat)
    estimate, shape = loop._drag_estimate, {}

    def told_estimate(*args, **kwargs):
        belief = estimate(*args, **kwargs)
        cd = shape["cd"]
        return replace(belief, low=float(np.mean(belief.low)) * cd / cd.mean(),
                       authority=shape["authority"].copy())

    loop._drag_estimate = told_estimate
    try:
        for m in members:
            draw = sample_member(scenario.monte_carlo, m, n_sat, scenario.duration_days)
            shape["cd"] = np.array([s.drag_coefficient_scale for s in draw.satellites])
            shape["authority"] = np.array([s.high_drag_area_scale for s in draw.satellites])
            seed = member_navigation_seed(scenario.operations.navigation.seed, m)
            res = member_loop(scenario, base, scenario.truth.density[0].label, draw,
                              navigation_seed=seed, planner=copy.copy(planner))
            print(_row(m, draw.density_scale, loop_scores(res, scenario.comparison.tolerance_deg)),
                  flush=True)
    finally:
        loop._drag_estimate = estimate


def _varied(scenario, args):
    """`scenario` with the experiment's changes of operations, truth and dispersions."""
    ops, nav = scenario.operations, scenario.operations.navigation
    nav = nav.model_copy(update={k: v for k, v in (("fit_window_h", args.fit_window_h),
                                                   ("fit_angles", args.fit_angles))
                                 if v is not None})
    changes = {k: v for k, v in (("replan_every_days", args.replan_every_days),
                                 ("margin_replan_every_days", args.margin_replan_every_days))
               if v is not None}
    if args.margin_hold:
        changes["margin_hold"] = True
    if args.calibration_h is not None:
        changes["calibration_h"] = args.calibration_h
    density = {k: v for k, v in (("window_days", args.density_window_days),
                                 ("margin_window_days", args.margin_window_days))
               if v is not None}
    if density:
        if args.density_window_days is not None:
            density["minimum_days"] = min(ops.density.minimum_days, args.density_window_days)
        changes["density"] = ops.density.model_copy(update=density)
    ops = ops.model_copy(update={"navigation": nav, **changes})
    update = {"operations": ops}
    if args.zonal_truth:
        gravity = scenario.truth.gravity.model_copy(update={"order": 0})
        update["truth"] = scenario.truth.model_copy(update={"gravity": gravity})
    if args.no_markov:
        mc = scenario.monte_carlo
        update["monte_carlo"] = mc.model_copy(update={"density": mc.density.model_copy(
            update={"markov_log_sigma": 0.0})})
    return scenario.model_copy(update=update)


def main() -> None:
    from validation.config.scenario import load_scenario
    from validation.operations import ensemble

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("members", type=int, nargs="+")
    parser.add_argument("--told", action="store_true", help="tell the planner the drag shape")
    parser.add_argument("--replan-every-days", type=float, help="replan at this cadence")
    parser.add_argument("--margin-replan-every-days", type=float,
                        help="replan at this cadence through the arrival margin")
    parser.add_argument("--fit-window-h", type=float, help="the navigation's fit window (h)")
    parser.add_argument("--fit-angles", action=argparse.BooleanOptionalAction, default=None,
                        help="fit the along-track fixes too (default: the scenario's)")
    parser.add_argument("--margin-hold", action="store_true",
                        help="through the margin, back on target by every next replan")
    parser.add_argument("--density-window-days", type=float,
                        help="the trailing window of the density-scale fit (days)")
    parser.add_argument("--margin-window-days", type=float,
                        help="the density window through the arrival margin (days)")
    parser.add_argument("--free-final-time", action="store_true",
                        help="Li & Mason replans end at their free t_f")
    parser.add_argument("--zonal-truth", action="store_true", help="truth gravity of order 0")
    parser.add_argument("--no-markov", action="store_true", help="no day-to-day multiplier")
    parser.add_argument("--calibration-h", type=float,
                        help="hours of high-drag calibration before the first plan")
    parser.add_argument("--scenario", type=Path, default=SCENARIO,
                        help="the closed-loop ensemble (default: the Li & Mason one)")
    parser.add_argument("--threads", type=int, default=2, help="members in parallel")
    args = parser.parse_args()
    scenario, base = load_scenario(args.scenario)
    if not (scenario.operations.density.kind == "estimated" and scenario.operations.density.per_satellite):
        raise SystemExit("the scenario's planner does not estimate per-satellite drag")
    scenario = _varied(scenario, args)
    if args.free_final_time:
        made = ensemble._member_planner

        def free(*a, **k):
            planner = made(*a, **k)
            planner.hold_to_horizon = False
            return planner

        ensemble._member_planner = free
    started = time.perf_counter()
    print(HEAD)
    if args.told:
        if args.free_final_time:
            raise SystemExit("--told flies its own members: no --free-final-time with it")
        told(scenario, base, args.members)
    else:
        rows = ensemble.rerun_members(scenario, base, args.members, threads=args.threads)
        for r in rows.to_dict("records"):
            print(_row(int(r["member"]), float(r["density_scale"]), r))
    print(f"\n{time.perf_counter() - started:.0f} s wall")


if __name__ == "__main__":
    main()
