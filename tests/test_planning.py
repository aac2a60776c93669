"""Scenario planner blocks: the bridge from YAML to the planners and into replay."""

from pathlib import Path

import pytest
import yaml

from validation.cli import main
from validation.config.errors import InfeasiblePlan, InputError
from validation.config.scenario import load_scenario, parse_scenario
from validation.config.schedule import intervals_from_frame, resolve_profiles
from validation.planners.adapters import PlanResult, check_planner, plan_scenario
from validation.reports.tables import ring_spacing_error_deg

ROOT = Path(__file__).resolve().parents[1]


def _sin_doc(**planner):
    doc = yaml.safe_load((ROOT / "scenarios" / "sin_2017_n5_lp.yaml").read_text())
    doc["planner"].update(planner)
    return doc


def test_sin2017_lp_scenario_reproduces_the_recreation_drop():
    scenario = parse_scenario(_sin_doc())
    result = plan_scenario(scenario)
    # Andenmatten et al. 2018: N = 5, T = 71 days LP open loop, 7.94 km
    assert result.info["predicted_drop_km"] == pytest.approx(7.94, abs=0.01)
    assert result.info["model_drop_km"] > result.info["predicted_drop_km"]  # linearisation error
    profiles = resolve_profiles(scenario, ROOT, intervals_from_frame(result.schedule))
    assert len(profiles) == 5
    sc = scenario.spacecraft
    assert all(sc.area_nominal_m2 <= a <= sc.area_max_m2 for p in profiles for a in p.areas_m2)
    assert sum(len(p.switch_s) for p in profiles) > 0


def test_unknown_planner_option_names_itself():
    scenario = parse_scenario(_sin_doc(options={"eps_thata_deg": 0.1}))
    with pytest.raises(InputError, match="planner.options.eps_thata_deg"):
        check_planner(scenario)


def test_planner_block_needs_planner_schedule():
    doc = _sin_doc()
    doc["schedule"] = {"kind": "nominal"}
    with pytest.raises(InputError, match="planner"):
        parse_scenario(doc)


def test_infeasible_target_exits_2_with_reason_and_no_output(tmp_path, capsys):
    doc = _sin_doc(horizon_days=2)
    doc["duration_days"] = 2
    doc["planner"]["options"] = {"eps_theta_deg": 0.01, "eps_omega_rad_s": 1e-18}
    path = tmp_path / "infeasible.yaml"
    path.write_text(yaml.safe_dump(doc))
    code = main(["run", str(path), "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1
    assert "infeasible" in err[0].lower()
    assert not (tmp_path / "out").exists()


def test_li_mason_sbb_scenario_plans_one_manoeuvre_each():
    scenario, _ = load_scenario(ROOT / "scenarios" / "li_mason_2014_sbb_hbt.yaml")
    result = plan_scenario(scenario)
    high = result.schedule[result.schedule.area_m2 > scenario.spacecraft.area_nominal_m2 * 1.01]
    counts = high.groupby("satellite").size()
    assert counts.max() == 1  # singular bang-bang: at most one maximum-drag interval each
    assert result.info["concave"]


def test_ring_spacing_error():
    assert ring_spacing_error_deg([72.0, 72.0, 72.0, 72.0]) == pytest.approx(0.0)
    assert ring_spacing_error_deg([73.0, 72.0, 72.0, 72.0]) == pytest.approx(1.0)
    assert ring_spacing_error_deg([72.0, 72.0, 72.0, 71.5]) == pytest.approx(0.5)


def test_mpc_closed_on_orekit_applies_its_commands(orekit):
    """The Orekit plant flies the MPC's daily commands and feeds back a consistent state."""
    import numpy as np

    from validation.planners.sin2017.adapter import sin2017_params
    from validation.planners.sin2017.mpc import run_mpc
    from validation.runs.plant import OrekitPlant

    doc = _sin_doc(horizon_days=2, options={"eps_theta_deg": 0.1, "eps_omega_rad_s": 1e-9})
    doc["duration_days"] = 2
    doc["truth"]["density"] = [{"mode": "constant", "rho_kg_m3": 5.9616e-13}]
    scenario = parse_scenario(doc)
    p, _ = sin2017_params(scenario)
    plant = OrekitPlant(scenario, scenario.truth.density[0])
    res = run_mpc(p, plant=plant)
    sc = scenario.spacecraft
    assert res.u_m2.shape == (5, 2)
    assert np.all((res.u_m2 >= sc.area_nominal_m2 - 1e-12) & (res.u_m2 <= sc.area_max_m2 + 1e-12))
    assert np.array_equal(plant.area, res.u_m2[:, -1])  # the last command is what Orekit flew
    # two days cannot spread a ring: the hard problem is infeasible, so every day is relaxed
    assert not res.feasible and all(d.relaxed for d in res.days)
    drop = -res.dr_m[:, -1]
    assert np.all(drop > 0) and np.all(drop < 2e3)  # metres of decay in two days at 475 km
    # satellites flying more maximum-area time lose more altitude
    high_time = (res.u_m2 > sc.area_nominal_m2 * 1.5).sum(axis=1)
    if high_time.max() > high_time.min():
        assert drop[np.argmax(high_time)] > drop[np.argmin(high_time)]


def _li_mason_doc(name="li_mason_2014_sbb_hbt", **planner):
    doc = yaml.safe_load((ROOT / "scenarios" / f"{name}.yaml").read_text())
    doc["planner"].update(planner)
    return doc


@pytest.mark.parametrize("method, name, value", [
    ("li-mason-optimal", "n_intervals", "many"),
    ("li-mason-optimal", "n_intervals", 0),
    ("li-mason-optimal", "n_intervals", 10**9),
    ("li-mason-optimal", "n_intervals", True),
    ("li-mason-sbb", "step_s", -5),
    ("sin2017-lp", "eps_theta_deg", 0),
    ("sin2017-lp", "eps_theta_deg", "many"),
    ("sin2017-nlp", "eps_omega_rad_s", 1.0),
    ("sin2017-mpc", "lp_method", "simplex"),
])
def test_planner_option_of_the_wrong_type_or_range_is_refused_by_check_planner(method, name, value):
    doc = _li_mason_doc(method=method) if method.startswith("li-mason") else _sin_doc(method=method)
    doc["planner"]["options"] = {name: value}
    with pytest.raises(InputError, match=rf"^planner\.options\.{name}: .*not (a whole number|a number|one of)"):
        check_planner(parse_scenario(doc))


def test_infeasible_sin2017_target_is_found_by_check_planner():
    doc = _sin_doc(horizon_days=2, options={"eps_theta_deg": 0.01})
    doc["duration_days"] = 2
    with pytest.raises(InfeasiblePlan, match="infeasible"):
        check_planner(parse_scenario(doc))


def test_too_short_li_mason_horizon_is_found_by_check_planner():
    doc = _li_mason_doc(horizon_days=10)  # back-to-back SBB manoeuvres need 20.6 days
    doc["duration_days"] = 10
    with pytest.raises(InfeasiblePlan, match=r"^planner\.horizon_days: .*20\.6 days"):
        check_planner(parse_scenario(doc))


def test_check_planner_returns_the_sin2017_plan_it_had_to_compute_and_none_for_li_mason():
    planned = check_planner(parse_scenario(_sin_doc()))
    assert isinstance(planned, PlanResult)
    assert planned.info["predicted_drop_km"] == pytest.approx(7.94, abs=0.01)
    assert check_planner(parse_scenario(_li_mason_doc())) is None  # analytic bound, no solve


def test_sin2017_orbit_below_the_models_range_is_refused_naming_the_range():
    doc = _sin_doc()
    doc["fleet"]["orbit"]["semi_major_axis_km"] = 6550  # gave linprog inf/nan, or a 7.7e22 km drop
    with pytest.raises(InputError, match=r"^fleet\.orbit\.semi_major_axis_km: .*range 6709-7371 km"):
        check_planner(parse_scenario(doc))


def test_sin2017_model_range_holds_the_paper_orbit_and_not_179_km():
    from validation.planners.sin2017.model import Sin2017Params, valid_altitude_range_m

    low_m, high_m = valid_altitude_range_m(Sin2017Params(n_sat=5))
    assert low_m < 475e3 < high_m == 1000e3
    assert low_m > 179e3


@pytest.mark.parametrize("orbit, field", [({"altitude_km": 120}, "altitude_km"),
                                          ({"altitude_km": 2500}, "altitude_km"),
                                          ({"eccentricity": 0.02}, "eccentricity")])
def test_li_mason_orbit_outside_the_taylor_models_range_is_refused(orbit, field):
    doc = _li_mason_doc()
    doc["fleet"]["orbit"].update(orbit)
    scenario = parse_scenario(doc)
    with pytest.raises(InputError, match=rf"^fleet\.orbit\.{field}: .*(200-1000 km|circular)"):
        check_planner(scenario)


def test_planner_adapters_cover_every_method_the_schema_allows():
    # (that the adapters import without a cycle is tests/test_layers.py's business)
    from validation.config import scenario
    from validation.planners.adapters import ADAPTERS
    from validation.planners.registry import PLANNER_METHODS

    assert tuple(ADAPTERS) == PLANNER_METHODS == scenario.PLANNER_METHODS


def test_li_mason_optimal_plans_a_horizon_too_short_for_sbb_but_within_its_own_bound():
    # SBB needs 20.6 days for 5 satellites 20 deg apart, optimal control's bound is 16.5 days;
    # the optimal planner used to fail on its SBB initial guess instead of planning
    doc = _li_mason_doc("li_mason_2014_optimal_hbt", horizon_days=19)
    doc["duration_days"] = 19
    scenario = parse_scenario(doc)
    assert check_planner(scenario) is None
    result = plan_scenario(scenario)
    assert result.info["status"] == "Solve_Succeeded"
    assert max(abs(e) for e in result.info["final_theta_error_deg"]) < 1e-6


def test_a_solver_that_gives_up_is_one_line_naming_the_planner(tmp_path, capsys, monkeypatch):
    # A PlannerError was a traceback. HiGHS gave up on the MPC's daily LPs at eps_theta_deg 90
    # with the scipy of earlier installs and solves them with scipy 1.17.1: which problems a
    # solver gives up on is its version's business, so here every LP ends in "numerical
    # difficulties" (HiGHS status 4).
    from scipy.optimize import OptimizeResult

    import validation.planners.sin2017.lp as lp

    monkeypatch.setattr(lp, "linprog", lambda *a, **k: OptimizeResult(
        x=None, status=4, success=False, message="Numerical difficulties encountered."))
    doc = _sin_doc(method="sin2017-mpc")
    path = tmp_path / "mpc.yaml"
    path.write_text(yaml.safe_dump(doc))
    assert main(["validate", str(path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("dragval: error: planner: sin2017-mpc could not "
                                               "solve"), err
    assert list(tmp_path.iterdir()) == [path]


def test_replay_of_a_planner_scenario_without_its_plan_is_refused(tmp_path):
    """`replay` flies the scenario's own schedule, which for {kind: planner} is empty: it used to
    fly every satellite at nominal area and report 0° separations."""
    from validation import replay

    scenario = parse_scenario(_sin_doc())
    with pytest.raises(InputError, match="run_scenario"):
        replay(scenario, ROOT, tmp_path / "lp")
    assert not any(tmp_path.iterdir())
