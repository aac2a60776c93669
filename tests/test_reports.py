"""The paper tables take their planned-versus-achieved numbers from `runs.comparison`."""

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from validation.planners.li_mason.lifetime import OREKIT_FIT, LifetimeModel
from validation.planners.li_mason.sbb import closed_form, plan_from_times
from validation.planners.li_mason.taylor import MU_EARTH_M3_S2, PhasingProblem
from validation.planners.li_mason.utility import HyperbolicTangentUtility
from validation.planners.plan import trajectory_frame
from validation.reports.li_mason_2014 import (
    FITTED_ROWS,
    as_replay,
    build_table1,
    plan_trajectory,
    separation_rate_deg_per_day,
)
from validation.reports.tables import _orekit_cells, ring_spacing_error_deg
from validation.runs import comparison
from validation.runs.folder import Run

DAY = 86400.0
ROOT = Path(__file__).resolve().parents[1]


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
                         planned={"optimal": planned, "sbb": planned})
    table = table[table["L(v) in Eq 12"] == "provisional"].set_index(["method", "evaluation"])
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


def test_table1_rescored_and_replanned_blocks(tmp_path, sbb):
    """Block 2 is block 1's plans and replays with the Orekit-fitted L(v) in Eq 12 (the same
    acquisition, the lifetime part of that L); block 3 is plans made with it, scored with it;
    each block's relative performance is against its own Taylor optimal row."""
    problem, plan, planned = sbb
    replay = _replay(planned)
    other = _replay(planned.assign(sma_km=planned["sma_km"] - 0.2))  # a different 'replan'
    table = build_table1(tmp_path, {"sbb": {"constant": replay}}, problem,
                         plans={"optimal": plan, "sbb": plan}, planned={"optimal": planned, "sbb": planned},
                         replanned={"lifetime": OREKIT_FIT, "planned": {"optimal": planned, "sbb": planned},
                                    "replays": {"sbb": {"constant": other}}})
    key = ["L(v) planned with", "L(v) in Eq 12"]
    assert table.groupby(key, sort=False).size().to_dict() == {
        ("provisional", "provisional"): 6, ("provisional", "Orekit fit"): 6, ("Orekit fit", "Orekit fit"): 6}
    rows = table.set_index(["method", "evaluation", *key])
    fitted = comparison.Scoring(problem.theta_target_deg, HyperbolicTangentUtility(), OREKIT_FIT)
    c = comparison.compare(replay, planned, fitted, problem.horizon_s).summary.iloc[0]
    old = rows.loc[("SBB/HBT", "Orekit, constant rho", "provisional", "provisional")]
    new = rows.loc[("SBB/HBT", "Orekit, constant rho", "provisional", "Orekit fit")]
    assert new["total utility [deg*days]"] == f"{c.achieved_utility_deg_days:.1f}"
    assert new["acquisition part"] == old["acquisition part"]
    # only L differs: the lifetime parts are in the ratio of the two L at satellite 0's speed
    end = replay[(replay["sat_index"] == 0) & (replay["elapsed_s"] == problem.horizon_s)]
    v = np.sqrt(MU_EARTH_M3_S2 / (float(end["sma_mean_km"].iloc[0]) * 1e3))
    ratio = float(new["lifetime part"]) / float(old["lifetime part"])
    assert ratio == pytest.approx(OREKIT_FIT(v) / LifetimeModel()(v), rel=1e-4)
    assert ratio < 0.8  # L(400 km) 225 days against 292
    assert new["paper total [deg*days]"] == "-" and old["paper total [deg*days]"] != "-"
    taylor = comparison.planned_utility(planned, fitted, problem.horizon_s).total_deg_days
    assert new["relative performance [%]"] == f"{100 * c.achieved_utility_deg_days / taylor:.2f}"
    replanned = rows.loc[("SBB/HBT", "Orekit, constant rho", "Orekit fit", "Orekit fit")]
    c3 = comparison.compare(other, planned, fitted, problem.horizon_s).summary.iloc[0]
    assert replanned["total utility [deg*days]"] == f"{c3.achieved_utility_deg_days:.1f}"
    assert replanned["total utility [deg*days]"] != new["total utility [deg*days]"]


def test_the_orekit_fit_is_the_lifetime_fit_runs():
    """OREKIT_FIT, the fitted scenarios' lifetime and `dragval lifetime-fit`'s JSON agree, and
    the fit is the log-linear least squares of its own samples."""
    fit = json.loads((ROOT / "reports" / "li_mason_2014" / "lifetime_fit.json").read_text())
    assert (OREKIT_FIT.c1_s, OREKIT_FIT.c2_s_per_m) == (fit["c1_s"], fit["c2_s_per_m"])
    samples = [s for s in fit["samples"] if s["reached_floor"]]
    refit = LifetimeModel.from_samples([s["speed_m_s"] for s in samples],
                                       [s["lifetime_days"] * DAY for s in samples])
    assert refit.c2_s_per_m == pytest.approx(OREKIT_FIT.c2_s_per_m, rel=1e-9)
    for name in FITTED_ROWS.values():
        doc = yaml.safe_load((ROOT / "scenarios" / name).read_text())
        assert doc["lifetime"] == {"c1_s": OREKIT_FIT.c1_s, "c2_s_per_m": OREKIT_FIT.c2_s_per_m}
        base = yaml.safe_load((ROOT / "scenarios" / name.replace("_fitted", "")).read_text())
        # only the lifetime (and the name, words and tags) differ from the paper scenario
        strip = {"name", "description", "tags", "lifetime"}
        assert {k: v for k, v in doc.items() if k not in strip} == \
            {k: v for k, v in base.items() if k not in strip}


@pytest.mark.parametrize("step_s, atol", [(50.0, 1e-6), (600.0, 1e-3)])
def test_measured_separation_rate_is_the_derivative(step_s, atol):
    """Figure 2's measured rate: a separation growing as a t^2 plus a 0.01 deg orbital ripple
    reads 2 a t (deg/day), the ripple cancelled by the one-period window, also on the replays'
    600 s samples, which do not divide the period."""
    period, a = 5550.0, 3e-11  # deg/s^2: 11 deg/day after 5 days, like Figure 2
    t = np.arange(0.0, 3 * DAY + 1, step_s)
    sep = a * t**2 + 0.01 * np.sin(2 * np.pi * t / period)
    traj = pd.concat([pd.DataFrame({"elapsed_s": t, "satellite": name, "sat_index": k,
                                    "arglat_mean_deg": np.mod(250.0 * k + s, 360.0)})
                      for k, (name, s) in enumerate((("a", sep), ("b", 0.0 * t)))])
    rate = separation_rate_deg_per_day(traj, period)
    assert rate["time_s"][0] >= period / 2 and rate["time_s"][-1] <= t[-1] - period / 2
    err = np.abs(rate["rate_deg_per_day"] - 2 * a * rate["time_s"] * DAY)
    assert err.max() < atol
    # the ripple's own rate (0.01 deg * 2 pi / period, ~1 deg/day) would show without the window
    assert 0.01 * 2 * np.pi / period * DAY > 500 * atol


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


def test_figure2_experiment_is_one_satellite_at_maximum_area():
    """Figure 2's Orekit runs: the paper scenario's spacecraft and orbit, two satellites, the
    first at area_max for the whole run, in each ladder rung's truth and nothing else changed."""
    from validation.config.scenario import load_scenario
    from validation.config.schedule import resolve_profiles
    from validation.reports import error_budget as eb
    from validation.reports.li_mason_2014 import FIG2_RUNGS, figure2_scenario

    scenario, base = load_scenario(ROOT / "scenarios" / "li_mason_2014_optimal_hbt.yaml")
    rungs = {r.key: r for r in eb.ladder(scenario)}
    for key in FIG2_RUNGS:
        fig2 = figure2_scenario(scenario, rungs[key], duration_days=10.0)
        assert fig2.name == f"{scenario.name}.fig2.r{key}" and fig2.truth == rungs[key].truth
        assert fig2.fleet.count == 2 and fig2.planner is None and fig2.duration_days == 10.0
        assert (fig2.spacecraft, fig2.fleet.orbit) == (scenario.spacecraft, scenario.fleet.orbit)
        fast, slow = resolve_profiles(fig2, base)
        t = np.linspace(0.0, 10 * DAY - 1.0, 50)
        assert np.all(fast.area_at(t) == scenario.spacecraft.area_max_m2), key
        assert np.all(slow.area_at(t) == scenario.spacecraft.area_nominal_m2), key
