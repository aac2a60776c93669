"""Plan -> schedule DataFrame, planned series, and Table 1 with and without a replay."""

import numpy as np
import pandas as pd
import pytest

from validation.planners.li_mason.sbb import closed_form, plan_from_times
from validation.planners.li_mason.schedule import Plan, planned_timeseries, schedule_dataframe
from validation.planners.li_mason.taylor import PhasingProblem
from validation.planners.li_mason.utility import HyperbolicTangentUtility
from validation.reports.li_mason_2014 import as_replay, build_table1, plan_trajectory

DAY = 86400.0


def test_schedule_merges_equal_areas_and_writes_iso_z():
    plan = Plan("test", "hbt", np.array([0.0, 3600.0, 7200.0, 10800.0]),
                np.array([[0.225, 0.225, 0.0371], [0.0371, 0.1, 0.1]]), 10800.0)
    df = schedule_dataframe(plan, "2014-02-11T00:00:00Z")
    assert list(df.columns) == ["satellite", "start_utc", "end_utc", "area_m2"]
    assert df.to_dict("records") == [
        {"satellite": 0, "start_utc": "2014-02-11T00:00:00Z", "end_utc": "2014-02-11T02:00:00Z", "area_m2": 0.225},
        {"satellite": 0, "start_utc": "2014-02-11T02:00:00Z", "end_utc": "2014-02-11T03:00:00Z", "area_m2": 0.0371},
        {"satellite": 1, "start_utc": "2014-02-11T00:00:00Z", "end_utc": "2014-02-11T01:00:00Z", "area_m2": 0.0371},
        {"satellite": 1, "start_utc": "2014-02-11T01:00:00Z", "end_utc": "2014-02-11T03:00:00Z", "area_m2": 0.1}]
    extended = schedule_dataframe(plan, "2014-02-11T00:00:00Z", until_s=DAY, area_nominal_m2=0.0371)
    assert extended.iloc[-1]["end_utc"] == "2014-02-12T00:00:00Z"
    assert len(extended[extended.satellite == 0]) == 2  # the nominal tail merges into the last run


@pytest.fixture(scope="module")
def sbb_plan():
    problem = PhasingProblem()
    return problem, plan_from_times(closed_form(problem, 2.8 * DAY), problem, "hbt")


def test_planned_timeseries_columns(sbb_plan):
    problem, plan = sbb_plan
    df = planned_timeseries(plan, problem, HyperbolicTangentUtility(), "2014-02-11T00:00:00Z")
    assert df["time_s"].iloc[-1] == pytest.approx(problem.horizon_s)
    assert {"theta_0_deg", "theta_3_deg", "speed_4_m_s", "area_4_m2", "altitude_0_m",
            "utility_cum_deg_days", "time_utc"} <= set(df.columns)
    assert df["theta_3_deg"].iloc[-1] == pytest.approx(20.0, abs=0.05)
    assert np.all(np.diff(df["utility_cum_deg_days"]) >= 0)


def _short_replay(planned: pd.DataFrame, factor: float) -> pd.DataFrame:
    """A perfect replay of `planned` whose separations from satellite 0 fall short by `factor`."""
    run = as_replay(planned, "constant")
    lead = run.groupby("elapsed_s")["arglat_mean_deg"].transform("first")
    behind = np.mod(lead - run["arglat_mean_deg"] + 180.0, 360.0) - 180.0
    run["arglat_mean_deg"] = np.mod(lead - factor * behind, 360.0)
    return run


def test_table1_without_and_with_replay(tmp_path, sbb_plan):
    problem, plan = sbb_plan
    plans = {"optimal": plan, "sbb": plan}
    table = build_table1(tmp_path, None, problem, plans=plans)
    assert (table.loc[table.evaluation != "Taylor", "total utility [deg*days]"] == "not run").all()
    assert {p.name for p in tmp_path.iterdir()} >= {"table1.md", "table1.csv", "table1.tex"}
    short = _short_replay(plan_trajectory(plan, problem), 0.9)  # ... that falls 10 % short
    replays = {m: {"constant": short} for m in plans}
    table = build_table1(tmp_path, replays, problem, plans=plans)
    taylor = float(table.loc[table.evaluation == "Taylor", "acquisition part"].iloc[0])
    achieved = float(table.loc[table.evaluation == "Orekit, constant rho", "acquisition part"].iloc[0])
    assert achieved < taylor
    row = table[table.evaluation == "Orekit, constant rho"].iloc[0]
    assert row["time to target [days]"] == "not reached"
    planned_final = table.loc[table.evaluation == "Taylor", "final successive separations [deg]"].iloc[0]
    short_final = [float(v) for v in row["final successive separations [deg]"].split(", ")]
    assert short_final == pytest.approx([0.9 * float(v) for v in planned_final.split(", ")], abs=0.01)
    assert (table.loc[table.evaluation == "Orekit, variable rho", "total utility [deg*days]"] == "not run").all()
    # 6 rows scored with the scenario's lifetime, 6 rescored with the Orekit-fitted one (f3fe77e)
    assert pd.read_csv(tmp_path / "table1.csv").shape[0] == 12
