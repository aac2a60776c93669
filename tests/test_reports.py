"""The paper tables take their planned-versus-achieved numbers from `runs.comparison`."""

import numpy as np
import pandas as pd
import pytest

from validation.planners.li_mason.lifetime import LifetimeModel
from validation.planners.li_mason.sbb import closed_form, plan_from_times
from validation.planners.li_mason.taylor import PhasingProblem
from validation.planners.li_mason.utility import HyperbolicTangentUtility
from validation.planners.plan import trajectory_frame
from validation.reports.li_mason_2014 import as_replay, build_table1, plan_trajectory
from validation.reports.tables import _orekit_cells, ring_spacing_error_deg
from validation.runs import comparison
from validation.runs.folder import Run

DAY = 86400.0


@pytest.fixture(scope="module")
def sbb():
    problem = PhasingProblem()
    plan = plan_from_times(closed_form(problem, 2.8 * DAY), problem, "hbt")
    return problem, plan, plan_trajectory(plan, problem)


def _replay(planned: pd.DataFrame) -> pd.DataFrame:
    """The plan as a replay whose fleet ends at different heights (satellite k 0.5 k km lower
    at the end), so that a lifetime term taken at the fleet's mean speed, not satellite 0's,
    would show."""
    run = as_replay(planned, "constant")
    frac = run["elapsed_s"] / run["elapsed_s"].max()
    run["sma_mean_km"] = run["sma_mean_km"] - 0.5 * run["sat_index"] * frac
    return run


def test_li_mason_table_numbers_are_the_comparison_layers(tmp_path, sbb):
    problem, plan, planned = sbb
    replay = _replay(planned)
    table = build_table1(tmp_path, {"sbb": {"constant": replay}}, problem, plans={"optimal": plan, "sbb": plan},
                         planned={"optimal": planned, "sbb": planned}).set_index(["method", "evaluation"])
    scoring = comparison.Scoring(problem.theta_target_deg, HyperbolicTangentUtility(), LifetimeModel())
    taylor = table.loc[("SBB/HBT", "Taylor")]
    want = comparison.planned_utility(planned, scoring, problem.horizon_s)
    assert taylor["total utility [deg*days]"] == f"{want.total_deg_days:.1f}"
    assert taylor["acquisition part"] == f"{want.acquisition_deg_days:.1f}"
    c = comparison.compare(replay, planned, scoring, problem.horizon_s)
    s = c.summary.iloc[0]
    row = table.loc[("SBB/HBT", "Orekit, constant rho")]
    assert row["total utility [deg*days]"] == f"{s.achieved_utility_deg_days:.1f}"
    assert row["altitude lost [km]"] == f"{c.altitude.achieved_drop_km.mean():.2f}"
    assert row["time to target [days]"] == f"{s.achieved_time_to_target_days:.2f}"
    # satellite 0 keeps the planned height: its lifetime term is the plan's, the fleet mean's is not
    assert row["lifetime part"] == taylor["lifetime part"]
    assert table.loc[("optimal/HBT", "Orekit, constant rho"), "total utility [deg*days]"] == "not run"


def _fake_run(final_seps_deg, drops_km, cases=("constant", "nrlmsise00")) -> Run:
    """A run folder's tables without Orekit: satellites drift linearly to the given final
    successive separations and altitude drops over 10 days."""
    n = len(drops_km)
    t = np.linspace(0.0, 10 * DAY, 11)
    behind = np.concatenate([[0.0], np.cumsum(final_seps_deg)])
    frac = t / t[-1]
    frames = []
    for k, case in enumerate(cases):
        plan = trajectory_frame("2018-01-01T00:00:00Z", [f"s{i}" for i in range(n)], t,
                                [30.0 - behind[i] * frac * (1 + 0.1 * k) for i in range(n)],
                                [6853.0 - d * frac for d in drops_km], [[0.01] * t.size] * n)
        frames.append(as_replay(plan, case))
    traj = pd.concat(frames, ignore_index=True)
    return Run(None, traj, {"cases": list(cases)}, {}, {})


def test_sin_orekit_columns_are_the_comparison_layers():
    run = _fake_run([70.0, 75.0, 72.0, 71.0], [8.0, 7.5, 7.0, 6.0, 5.0])
    cells = _orekit_cells(run)
    result = comparison.compare(run.trajectories, None, comparison.Scoring(72.0))
    summary = result.summary.set_index("case")
    for case, prefix in (("constant", "orekit_const"), ("nrlmsise00", "orekit_var")):
        assert cells[f"{prefix}_drop_km"] == summary.loc[case, "achieved_altitude_spent_km"] == 8.0
        last = result.separations[result.separations.case == case].groupby("pair", sort=False).last()
        assert cells[f"{prefix}_spacing_err_deg"] == pytest.approx(
            ring_spacing_error_deg(last["achieved_sep_deg"]), rel=1e-12, abs=1e-12)
    assert cells["orekit_const_spacing_err_deg"] == pytest.approx(3.0)  # 75 deg against 72
    assert cells["orekit_var_spacing_err_deg"] == pytest.approx(abs(360 - 1.1 * 288 - 72))  # closing pair
    assert set(_orekit_cells(_fake_run([72.0], [1.0, 2.0], ("constant",)))) == {
        "orekit_const_drop_km", "orekit_const_spacing_err_deg"}
