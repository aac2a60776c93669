"""What would make the Li & Mason closed-loop ensemble's misses work: two experiments.

Members of closed_loop_li_mason_n5_ensemble are flown again with their own draws and
navigation seeds (`operations.ensemble.rerun_members`, `member_loop`):

- `--told`: the planner is told each satellite's true drag shape: low-drag factors in the ratio
  of the member's C_D draws (their fleet mean still the estimate's) and high-drag authorities
  equal to its high-drag area draws. The fleet's density scale stays estimated and the
  Gauss-Markov multiplier unknown, as in the ensemble. A member that meets the target so, and
  not with the estimate, misses for want of drag knowledge. (An experiment, not a capability:
  the loop's estimate is replaced by patching `operations.loop._drag_estimate`.)
- `--replan-every-days D`: the same operations replanning every D days.

    python benchmarks/closed_loop_oracle.py --told 4 10 12
    python benchmarks/closed_loop_oracle.py --replan-every-days 0.5 4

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


def main() -> None:
    from validation.config.scenario import load_scenario
    from validation.operations.ensemble import rerun_members

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("members", type=int, nargs="+")
    how = parser.add_mutually_exclusive_group(required=True)
    how.add_argument("--told", action="store_true", help="tell the planner the drag shape")
    how.add_argument("--replan-every-days", type=float, help="replan at this cadence")
    parser.add_argument("--threads", type=int, default=2, help="members in parallel (cadence)")
    args = parser.parse_args()
    scenario, base = load_scenario(SCENARIO)
    if not (scenario.operations.density.kind == "estimated" and scenario.operations.density.per_satellite):
        raise SystemExit("the scenario's planner does not estimate per-satellite drag")
    started = time.perf_counter()
    print(HEAD)
    if args.told:
        told(scenario, base, args.members)
    else:
        ops = scenario.operations.model_copy(update={"replan_every_days": args.replan_every_days})
        rows = rerun_members(scenario.model_copy(update={"operations": ops}), base, args.members,
                             threads=args.threads)
        for r in rows.to_dict("records"):
            print(_row(int(r["member"]), float(r["density_scale"]), r))
    print(f"\n{time.perf_counter() - started:.0f} s wall")


if __name__ == "__main__":
    main()
