"""The N = 105 closed-loop study (issue #20, scenarios/closed_loop_sin_2017_n105.yaml): it
validates as `run` would check it, and its truth is long enough for the horizon the planner's
own model needs in 2018's air (the study itself: reports/closed_loop/)."""

from pathlib import Path

import pytest

from validation.cli import main

SCENARIO = Path(__file__).resolve().parents[1] / "scenarios" / "closed_loop_sin_2017_n105.yaml"
DAY_S = 86400.0


def test_the_n105_closed_loop_validates_and_writes_nothing(tmp_path, capsys, orekit):
    assert main(["validate", str(SCENARIO), "--out", str(tmp_path / "out")]) == 0
    out = capsys.readouterr().out
    assert "105 satellites" in out and "operations: closed loop" in out
    assert "estimated density" in out
    assert not (tmp_path / "out").exists()


def test_the_n105_truth_covers_the_shortest_feasible_horizon_in_2018_air():
    # The N = 5 loop estimated 2018's air at 0.26-0.40x the planner's Harris-Priester minimum
    # (reports/closed_loop/replans_closed_loop_sin_2017_n5.csv.gz). Differential drag scales with
    # the density, so at 0.26x the paper's 71 days cannot spread 105 satellites; the LP's own
    # verdicts (bisection) must find a horizon the truth still covers.
    from validation.config.scenario import load_scenario
    from validation.planners.replan import replanner
    from validation.planners.snapshot import deployment_snapshot, shortest_feasible_horizon_s

    scenario, _ = load_scenario(SCENARIO)
    planner = replanner(scenario)
    p = planner.params
    snap = deployment_snapshot(p.n_sat, p.r0_m, p.area_min_m2)
    paper_s, truth_s = scenario.planner.horizon_days * DAY_S, scenario.duration_days * DAY_S
    # even in the paper's air 71 days close the ring to 0.98 deg at best
    # (reports/sin_2017/planner_table.md, lp_relaxed_n105), not to the study's 0.5 deg
    assert not planner.feasible(snap, paper_s, 1.0)
    assert planner.feasible(snap, paper_s + 5 * DAY_S, 1.0)
    shortest = shortest_feasible_horizon_s(lambda h: planner.feasible(snap, h, 0.26),
                                           paper_s, truth_s, DAY_S)
    assert shortest is not None and shortest <= truth_s - 5 * DAY_S
    # the drift needed scales as 1 / density: horizon ~ 71 d / sqrt(0.26) = 139 d, give or take
    # the time the LP spends matching rates
    assert shortest / DAY_S == pytest.approx(71 / 0.26 ** 0.5, rel=0.1)
