"""Planned beside achieved (runs/comparison.py) and every planner's tidy planned trajectory.

Planner runs are shortened (30-day Li & Mason horizon with a 4-orbit Taylor step and 30 IPOPT
intervals; the Sin 2017 N = 5 scenarios as they are): ~15 s for all five on one core.
"""

import doctest
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from validation.config.scenario import load_scenario, parse_scenario
from validation.planners import plan as plan_module
from validation.planners.adapters import plan_scenario
from validation.planners.li_mason.schedule import planned_states
from validation.planners.li_mason.utility import HyperbolicTangentUtility, LinearUtility
from validation.planners.plan import (
    check_planned_schedule,
    check_planned_trajectory,
    trajectory_frame,
)
from validation.runs import comparison, metrics
from validation.runs.comparison import (
    ALTITUDE_COLUMNS,
    SERIES_COLUMNS,
    SUMMARY_COLUMNS,
    Scoring,
    compare,
    compare_scenario,
    planned_utility,
    scoring_for,
    successive_separations_deg,
)

ROOT = Path(__file__).resolve().parents[1]
EPOCH = "2014-02-11T00:00:00Z"
SCENARIOS = {"li-mason-optimal": "li_mason_2014_optimal_hbt", "li-mason-sbb": "li_mason_2014_sbb_hbt",
             "sin2017-lp": "sin_2017_n5_lp", "sin2017-mpc": "sin_2017_n5_mpc",
             "sin2017-nlp": "sin_2017_n5_nlp"}
LI_MASON_DAYS = 30
LI_MASON_OPTIONS = {"li-mason-optimal": {"step_s": 22200.0, "n_intervals": 30, "rk4_substeps": 8},
                    "li-mason-sbb": {"step_s": 22200.0}}


def _scenario(method):
    doc = yaml.safe_load((ROOT / "scenarios" / f"{SCENARIOS[method]}.yaml").read_text())
    assert doc["planner"]["method"] == method
    if method in LI_MASON_OPTIONS:
        doc["duration_days"] = doc["planner"]["horizon_days"] = LI_MASON_DAYS
        doc["planner"]["options"] = LI_MASON_OPTIONS[method]
        doc["fleet"]["orbit"]["arg_latitude_deg"] = 250.0  # the start enters arglat_deg
    return parse_scenario(doc)


@pytest.fixture(scope="module")
def plans():
    return {m: (s, plan_scenario(s)) for m in SCENARIOS for s in [_scenario(m)]}


def _run_from(planned: pd.DataFrame, cases=("constant",), raan_deg=None) -> pd.DataFrame:
    """A run's trajectory table that achieves exactly the planned trajectory, in every case."""
    one = planned.rename(columns={"arglat_deg": "arglat_mean_deg", "sma_km": "sma_mean_km"})
    if raan_deg is not None:
        one = one.assign(raan_deg=raan_deg)
    frames = [one.assign(case=c) for c in cases]
    out = pd.concat(frames, ignore_index=True)
    return out[["time_utc", "elapsed_s", "case", "satellite", "sat_index", "arglat_mean_deg",
                "sma_mean_km", "area_m2"] + (["raan_deg"] if raan_deg is not None else [])]


# --- every planner's planned trajectory -----------------------------------------------------

@pytest.mark.parametrize("method", list(SCENARIOS))
def test_every_planner_trajectory_passes_the_schema(plans, method):
    scenario, result = plans[method]
    names = [m.name for m in scenario.fleet.members()]
    traj = check_planned_trajectory(result.trajectory, names)
    orbit = scenario.fleet.orbit
    horizon_s = (scenario.planner.horizon_days or scenario.duration_days) * 86400.0
    t = traj["elapsed_s"]
    assert t.iloc[0] == 0.0 and t.max() == pytest.approx(horizon_s, abs=1e-6)
    start = traj[traj["elapsed_s"] == 0]
    assert start["arglat_deg"].to_numpy() == pytest.approx(orbit.arg_latitude_deg % 360, abs=1e-9)
    a0_km = orbit.semi_major_axis_km or 6378.137 + orbit.altitude_km
    assert start["sma_km"].to_numpy() == pytest.approx(a0_km, rel=1e-12)
    sc = scenario.spacecraft
    assert traj["area_m2"].between(sc.area_nominal_m2 - 1e-12, sc.area_max_m2 + 1e-12).all()
    # the planned separations end on the planner's target
    final = successive_separations_deg(plan_module.wide(traj, "arglat_deg")).iloc[-1]
    target = scoring_for(scenario).target_deg
    assert final.to_numpy() == pytest.approx(target, abs=0.2)
    # the tidy schedule: names, and the same intervals as the one replay reads
    table = check_planned_schedule(result.schedule_table(scenario), names)
    assert len(table) == len(result.schedule)
    assert sorted(table["area_m2"]) == sorted(result.schedule["area_m2"])
    assert result.schedule_table()["satellite"].tolist() == table["satellite"].tolist()


@pytest.mark.parametrize("method, key", [("sin2017-lp", "predicted_drop_km"),
                                         ("sin2017-mpc", "model_drop_km"),
                                         ("sin2017-nlp", "model_drop_km")])
def test_sin2017_planned_drop_is_the_methods_own(plans, method, key):
    """The LP predicts with frozen sensitivities (7.94 km for N = 5), MPC and NLP in the
    nonlinear daily model; sma_km starts at the scenario's radius on the 6371 km sphere."""
    _, result = plans[method]
    drops = comparison.altitude_spent(_run_from(result.trajectory), result.trajectory)
    assert drops["planned_drop_km"].max() == pytest.approx(result.info[key], rel=1e-9)
    if method == "sin2017-lp":
        assert result.info[key] == pytest.approx(7.94, abs=0.01)


def test_frozen_sensitivity_trajectory_ends_on_the_lps_terminal_prediction():
    from validation.planners.sin2017.model import (
        Sin2017Params,
        initial_state,
        min_area_reference,
        predict_terminal,
        propagate_frozen,
        terminal_coefficients,
    )

    p = Sin2017Params(n_sat=3, n_steps=5)
    state = initial_state(p)
    ref = min_area_reference(state, p.n_steps, p)
    u = np.linspace(p.area_min_m2, p.area_max_m2, 15).reshape(3, 5)
    traj = propagate_frozen(state, u, ref.s_r, ref.s_w, p)
    end = predict_terminal(state, u, terminal_coefficients(ref.s_r, ref.s_w, p), p)
    for got, want in zip((traj.dr_m, traj.domega_rad_s, traj.dtheta_rad), end):
        assert got[:, -1] == pytest.approx(want, rel=1e-12, abs=1e-300)
    # at minimum area the frozen model is the reference itself
    flat = propagate_frozen(state, np.full((3, 5), p.area_min_m2), ref.s_r, ref.s_w, p)
    assert flat.dr_m == pytest.approx(ref.dr_m, rel=1e-12)


# SBB scores its plan with total_utility itself: the same numbers. Optimal control integrates its
# acquisition by RK4 between IPOPT's nodes; the planned trajectory samples its model exactly
# between the nodes (schedule.planned_states), so the comparison's trapezoid meets IPOPT's
# objective to the RK4 error: 1.2e-7 at 30 intervals with the paper's 2 RK4 steps, 3e-10 at
# the paper's 150 intervals, and below 1e-9 with this test's 8 steps on 30 intervals.
@pytest.mark.parametrize("method, key, rel", [("li-mason-sbb", "total_deg_days", 1e-9),
                                              ("li-mason-optimal", "objective_deg_days", 1e-9)])
def test_planned_utility_is_the_planners_own_objective(plans, method, key, rel):
    scenario, result = plans[method]
    objective = result.info[key]
    got = planned_utility(result.trajectory, scoring_for(scenario))
    assert got.total_deg_days == pytest.approx(objective, rel=rel)
    row = compare_scenario(_run_from(result.trajectory), scenario, result).summary.iloc[0]
    assert row["planned_utility_deg_days"] == pytest.approx(objective, rel=rel)
    if "acquisition_deg_days" in result.info:  # IPOPT's to t_f, then the coast on target
        coast_days = LI_MASON_DAYS - result.plan.final_time_s / 86400.0
        n_pairs = len(scenario.fleet.members()) - 1
        assert got.acquisition_deg_days == pytest.approx(
            result.info["acquisition_deg_days"] + n_pairs * 20.0 * coast_days, rel=1e-9)


def test_optimal_trajectory_is_ipopts_nodes_then_the_coast(plans):
    scenario, result = plans["li-mason-optimal"]
    from validation.planners.adapters import li_mason_problem
    from validation.planners.li_mason.taylor import eq4_speed

    problem, _ = li_mason_problem(scenario)
    samples = 16
    states = planned_states(result.plan, problem, samples_per_interval=samples)
    nodes = result.plan.info["node_times_s"]
    n_nodes = len(nodes)
    at_nodes = np.arange(n_nodes) * samples  # every node is a sample, then 15 between
    assert states.times_s[at_nodes] == pytest.approx(nodes, abs=0)
    assert states.speed_m_s[:, at_nodes] == pytest.approx(result.plan.info["node_speeds_m_s"], abs=0)
    seps = np.degrees(states.phase_rad[:-1] - states.phase_rad[1:])
    assert seps[:, at_nodes] == pytest.approx(result.plan.info["node_theta_deg"], abs=1e-9)
    # between two nodes the model is solved from the first: it lands on IPOPT's next node to
    # the RK4 error of the multiple-shooting constraint
    sc = problem.spacecraft
    rho = problem.density.density_kg_m3
    v_end = eq4_speed(states.speed_m_s[:, at_nodes[:-1]], np.diff(nodes), result.plan.areas_m2, rho,
                      sc.drag_coefficient, sc.mass_kg)
    assert v_end == pytest.approx(np.asarray(result.plan.info["node_speeds_m_s"])[:, 1:], rel=1e-10)
    assert np.abs(np.diff(seps[:, :at_nodes[-1] + 1], axis=1)).max() < 0.5  # no jumps at nodes
    assert states.times_s[-1] == problem.horizon_s
    # coast at nominal area with the separations held
    last = at_nodes[-1]
    assert np.all(states.areas_m2[:, last:] == problem.spacecraft.area_min_m2)
    assert np.ptp(seps[:, last:], axis=1) == pytest.approx(0, abs=1e-12)


# --- comparisons on synthetic runs --------------------------------------------------------------

def _synthetic_plan(step_s=600.0, days=2.0, ramp_days=1.5):
    """Three satellites separating linearly to 20 deg in ramp_days, with angles wrapping
    through 360 and the orbits falling 50, 60 and 70 m a day."""
    t = np.arange(0.0, days * 86400.0 + 1, step_s)
    frac = np.clip(t / (ramp_days * 86400.0), 0, 1)
    n_deg_s = 360.0 / 5550.0
    common = 350.0 + n_deg_s * t
    arglat = np.array([common + 20.0 * frac * (2 - k) for k in range(3)])
    sma = np.array([6778.0 - (0.05 + 0.01 * k) * t / 86400.0 for k in range(3)])
    area = np.where(t[None, :] < 86400.0, 0.225, 0.0371) * np.ones((3, 1))
    return trajectory_frame(EPOCH, ["a", "b", "c"], t, arglat, sma, area)


def test_a_plan_achieved_exactly_has_zero_error_and_utility_ratio_one():
    planned = _synthetic_plan()
    run = _run_from(planned, cases=("constant", "nrlmsise00"), raan_deg=0.0)
    result = compare(run, planned, Scoring(target_deg=20.0, tolerance_deg=0.5))
    seps, alt, summary = result.separations, result.altitude, result.summary
    assert tuple(seps.columns) == SERIES_COLUMNS and tuple(alt.columns) == ALTITUDE_COLUMNS
    assert tuple(summary.columns) == SUMMARY_COLUMNS
    assert len(seps) == 2 * 2 * planned["elapsed_s"].nunique()
    assert set(seps["pair"]) == {"a-b", "b-c"}
    assert np.all(seps["error_deg"].to_numpy() == pytest.approx(0.0, abs=1e-9))
    assert seps["planned_sep_deg"].notna().all()
    assert alt["error_km"].to_numpy() == pytest.approx(0.0, abs=1e-12)
    assert alt["achieved_drop_km"].to_numpy() == pytest.approx([0.1, 0.12, 0.14, 0.1, 0.12, 0.14])
    assert summary["case"].tolist() == ["constant", "nrlmsise00"]
    assert summary["has_plan"].all()
    assert summary["utility_ratio"].to_numpy() == pytest.approx(1.0, rel=1e-12)
    for name in ("utility_deg_days", "final_error_max_deg", "final_error_rms_deg",
                 "time_to_target_days", "altitude_spent_km"):
        assert summary[f"achieved_{name}"].to_numpy() == pytest.approx(summary[f"planned_{name}"].to_numpy(),
                                                                       rel=1e-12, abs=1e-12)
    # 20 deg * t / 1.5 d reaches 19.5 deg at 1.4625 d; the next 600 s sample is 1.46528 d
    assert summary["planned_time_to_target_days"].iloc[0] == pytest.approx(126600 / 86400, abs=1e-12)
    assert summary["final_raan_spread_deg"].to_numpy() == pytest.approx(0.0)


@pytest.mark.parametrize("method", list(SCENARIOS))
def test_each_planners_own_trajectory_replayed_exactly_compares_to_nothing(plans, method):
    """Planner grids are coarse (6 h nodes, one orbit, a day): separations still come out whole."""
    scenario, result = plans[method]
    out = compare_scenario(_run_from(result.trajectory), scenario, result)
    assert out.separations["error_deg"].abs().max() < 1e-9
    assert out.summary["utility_ratio"].iloc[0] == pytest.approx(1.0, rel=1e-12)


def test_a_schedule_only_run_has_nan_planned_columns_and_the_flag():
    run = _run_from(_synthetic_plan(), cases=("constant",), raan_deg=0.0)
    result = compare(run, None, Scoring(target_deg=20.0))
    row = result.summary.iloc[0]
    assert not row["has_plan"]
    planned_cols = [c for c in SUMMARY_COLUMNS if c.startswith("planned_")] + ["utility_ratio"]
    assert all(math.isnan(row[c]) for c in planned_cols)
    achieved_cols = [c for c in SUMMARY_COLUMNS if c.startswith("achieved_")]
    assert all(math.isfinite(row[c]) for c in achieved_cols)
    assert row["window_days"] == pytest.approx(2.0)
    assert result.separations["planned_sep_deg"].isna().all() and result.separations["error_deg"].isna().all()
    assert result.separations["achieved_sep_deg"].notna().all()
    assert result.altitude["planned_drop_km"].isna().all()
    assert result.altitude["achieved_drop_km"].notna().all()


def test_achieved_separations_are_those_of_metrics_on_a_replay_grid():
    run = _run_from(_synthetic_plan(step_s=60.0))
    ours = successive_separations_deg(metrics.wide(run, "arglat_mean_deg"))
    theirs = metrics.successive_separations_deg(run)
    assert ours.columns.tolist() == theirs.columns.tolist()
    assert ours.to_numpy() == pytest.approx(theirs.to_numpy(), abs=1e-9)
    assert ours.iloc[-1].to_numpy() == pytest.approx([20.0, 20.0])


def test_planned_is_interpolated_onto_achieved_times_and_nan_beyond_the_plan():
    planned = _synthetic_plan(step_s=21600.0, days=1.0)  # ends after one day
    run = _run_from(_synthetic_plan(step_s=600.0, days=2.0))
    seps = compare(run, planned, Scoring(20.0)).separations
    ab = seps[seps["pair"] == "a-b"].set_index("elapsed_s")
    inside = ab.index <= 86400.0
    # the synthetic separation is linear in time up to 1.5 days: interpolation is exact
    assert ab.loc[inside, "planned_sep_deg"].to_numpy() == pytest.approx(
        20.0 * ab.index[inside] / (1.5 * 86400.0), abs=1e-9)
    assert ab.loc[inside, "error_deg"].to_numpy() == pytest.approx(0.0, abs=1e-9)
    assert ab.loc[~inside, "planned_sep_deg"].isna().all()
    assert str(seps["time_utc"].dtype) == "datetime64[ns, UTC]"
    # the scoring window is the plan's: one day
    assert compare(run, planned, Scoring(20.0)).summary["window_days"].iloc[0] == pytest.approx(1.0)


def test_summary_of_an_achieved_run_that_misses_the_plan():
    planned = _synthetic_plan()
    t = planned["elapsed_s"].to_numpy()
    run = _run_from(planned, raan_deg=np.where(planned["sat_index"] == 2, 0.5 * t / 86400, 0.0))
    # on the second day satellite c closes 1 deg on b (19 deg apart) and sinks 50 m more
    lag = np.where(run["sat_index"] == 2, np.clip(t / 86400 - 1, 0, 1), 0.0)
    run["arglat_mean_deg"] = np.mod(run["arglat_mean_deg"] + lag, 360)
    run["sma_mean_km"] = run["sma_mean_km"] - 0.05 * lag
    row = compare(run, planned, Scoring(20.0, tolerance_deg=0.5)).summary.iloc[0]
    assert row["planned_final_error_max_deg"] == pytest.approx(0.0, abs=1e-9)
    assert row["achieved_final_error_max_deg"] == pytest.approx(1.0)
    assert row["achieved_final_error_rms_deg"] == pytest.approx(math.sqrt(0.5))
    assert math.isnan(row["achieved_time_to_target_days"])  # off target at the end
    assert row["achieved_altitude_spent_km"] == pytest.approx(row["planned_altitude_spent_km"] + 0.05)
    assert row["achieved_utility_deg_days"] < row["planned_utility_deg_days"]
    assert 0 < row["utility_ratio"] < 1
    assert row["final_raan_spread_deg"] == pytest.approx(1.0)


def test_the_utility_function_is_the_scorings():
    planned = _synthetic_plan()
    run = _run_from(planned)
    hbt = compare(run, planned, Scoring(20.0, HyperbolicTangentUtility())).summary.iloc[0]
    linear = compare(run, planned, Scoring(20.0, LinearUtility())).summary.iloc[0]
    assert hbt["planned_acquisition_deg_days"] != pytest.approx(linear["planned_acquisition_deg_days"])
    # constant separations theta: the acquisition is (pairs) f(theta) T exactly
    flat = trajectory_frame(EPOCH, ["a", "b"], [0.0, 86400.0], [[20.0, 20.0], [0.0, 0.0]],
                            [[6778.0] * 2] * 2, [[0.0371] * 2] * 2)
    u = planned_utility(flat, Scoring(20.0, HyperbolicTangentUtility()))
    assert u.acquisition_deg_days == pytest.approx(20.0, rel=1e-12)


def test_a_plan_for_another_fleet_is_refused():
    planned = _synthetic_plan()
    run = _run_from(planned)
    run["satellite"] = run["satellite"].map({"a": "x", "b": "b", "c": "c"})
    with pytest.raises(ValueError, match="not the run's"):
        compare(run, planned, Scoring(20.0))


def test_scoring_follows_the_scenario():
    li, _ = load_scenario(ROOT / "scenarios" / "li_mason_2014_sbb_hbt.yaml")
    sin, _ = load_scenario(ROOT / "scenarios" / "sin_2017_n5_lp.yaml")
    demo, _ = load_scenario(ROOT / "scenarios" / "demo.yaml")
    assert scoring_for(li).target_deg == 20.0
    assert scoring_for(sin).target_deg == 72.0
    assert scoring_for(demo).target_deg == demo.comparison.target_deg == 4.0  # its own block
    assert scoring_for(sin).utility == HyperbolicTangentUtility()  # the documented default
    assert scoring_for(sin, tolerance_deg=1.0).tolerance_deg == 1.0


@pytest.mark.parametrize("module", [comparison, plan_module], ids=lambda m: m.__name__)
def test_docstring_examples_run(module):
    result = doctest.testmod(module)
    assert result.attempted > 0 and result.failed == 0


def test_summary_lines_put_planned_beside_achieved():
    planned = _synthetic_plan()
    run = _run_from(planned, cases=("constant", "nrlmsise00"), raan_deg=0.0)
    lines = comparison.summary_lines(compare(run, planned, Scoring(20.0)).summary)
    assert len(lines) == 2 and lines[1].startswith("nrlmsise00 (planned -> achieved, 2 d, target 20 deg)")
    assert "(100.00 %)" in lines[0] and "on target after 1.47 -> 1.47 d" in lines[0]
    assert "altitude spent 0.14 -> 0.14 km" in lines[0]
    alone = comparison.summary_lines(compare(run, None, Scoring(20.0)).summary)
    assert "no plan" in alone[0] and "->" not in alone[0] and "%" not in alone[0]


def test_a_one_satellite_run_is_scored_on_altitude_alone():
    """No pair, no separation: the scores that need one are NaN (it used to raise)."""
    import numpy as np
    import pandas as pd

    from validation.runs.comparison import Scoring, compare

    t = np.array([0.0, 600.0, 1200.0])
    run = pd.DataFrame({"time_utc": pd.to_datetime("2014-02-11T00:00:00Z") + pd.to_timedelta(t, "s"),
                        "elapsed_s": t, "case": "constant", "satellite": "sat0", "sat_index": 0,
                        "arglat_mean_deg": [0.0, 36.0, 72.0], "sma_mean_km": [6778.0, 6777.9, 6777.8],
                        "area_m2": 0.0371, "raan_deg": 0.0})
    row = compare(run, None, Scoring(target_deg=360.0)).summary.iloc[0]
    assert np.isnan(row.achieved_utility_deg_days) and np.isnan(row.achieved_final_error_max_deg)
    assert row.achieved_altitude_spent_km == pytest.approx(0.2)


def test_target_comes_from_the_comparison_block_then_the_planner_else_none(plans):
    sin, _ = plans["sin2017-lp"]
    li, _ = plans["li-mason-sbb"]
    n = len(sin.fleet.members())
    assert scoring_for(sin).target_deg == pytest.approx(360.0 / n)
    assert scoring_for(li).target_deg == 20.0
    given = sin.model_copy(update={"planner": sin.planner.model_copy(update={"theta_target_deg": 50.0})})
    assert scoring_for(given).target_deg == 50.0
    block = type(sin.comparison)(target_deg=4.0, tolerance_deg=0.25)
    own = scoring_for(li.model_copy(update={"comparison": block}))
    assert (own.target_deg, own.tolerance_deg) == (4.0, 0.25)
    bare = li.model_copy(update={"planner": None})
    assert np.isnan(scoring_for(bare).target_deg)


def test_case_metrics_put_planned_beside_achieved_and_drop_what_is_not_a_number(plans):
    scenario, result = plans["li-mason-sbb"]
    table = compare_scenario(_run_from(result.trajectory), scenario, result).summary
    got = comparison.case_metrics(table.iloc[0])
    assert set(got["planned"]) == set(got["achieved"])
    for key, value in got["planned"].items():
        assert value == pytest.approx(got["achieved"][key], rel=1e-12, abs=1e-12), key
        assert value == table.iloc[0][f"planned_{key}"]
    assert got["utility_ratio"] == pytest.approx(1.0, rel=1e-12)
    assert "final_raan_spread_deg" not in got  # NaN without raan_deg: left out
    none = comparison.case_metrics(compare(_run_from(result.trajectory), None,
                                           Scoring(math.nan)).summary.iloc[0])
    assert none["has_plan"] is False and "planned" not in none and "target_deg" not in none
    assert set(none["achieved"]) == {"altitude_spent_km"}


def test_a_ring_target_scores_the_closing_pair_too(plans):
    scenario, result = plans["sin2017-lp"]
    scoring = scoring_for(scenario)
    assert scoring.ring and scoring.target_deg == 72.0
    run = _run_from(result.trajectory)
    # move the last satellite 10 deg back: the last successive pair opens by 10 deg and the
    # closing pair (last -> first) closes by 10 deg, both off target by 10
    last = run["sat_index"] == run["sat_index"].max()
    final = run["elapsed_s"] == run["elapsed_s"].max()
    run.loc[last & final, "arglat_mean_deg"] -= 10.0
    row = compare(run, result.trajectory, scoring).summary.iloc[0]
    planned_closing = 360.0 - successive_separations_deg(
        plan_module.check_planned_trajectory(result.trajectory).pivot(
            index="elapsed_s", columns="satellite", values="arglat_deg")[
                [m.name for m in scenario.fleet.members()]]).iloc[-1].sum()
    assert row["planned_final_error_max_deg"] == pytest.approx(abs(planned_closing - 72.0), abs=0.2)
    errors = row["achieved_final_error_max_deg"], row["achieved_final_error_rms_deg"]
    assert errors[0] >= 10.0 - 0.2  # the moved pair and the closing one
    n = len(scenario.fleet.members())  # n pairs on a ring of n satellites
    assert errors[1] == pytest.approx(np.sqrt((2 * 10.0**2) / n), abs=0.2)
    line = scoring_for(scenario.model_copy(update={"comparison": type(scenario.comparison)(
        target_deg=50.0)}))
    assert not line.ring  # 5 x 50 deg is no ring
