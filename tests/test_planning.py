"""Scenario planner blocks: the bridge from YAML to the planners and into replay."""

from pathlib import Path

import pytest
import yaml

from validation.cli import main
from validation.errors import InputError
from validation.planning import check_planner, plan_scenario
from validation.scenario import load_scenario, parse_scenario
from validation.schedule import intervals_from_frame, resolve_profiles
from validation.tables import ring_spacing_error_deg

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

    from validation.orekit_plant import OrekitPlant
    from validation.planners.sin2017.mpc import run_mpc
    from validation.planning_sin2017 import sin2017_params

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
