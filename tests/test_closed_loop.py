"""The closed loop: its first segment is the open-loop replay bit for bit, schedules commanded
later replace earlier ones only from their command time, navigation errors are seeded and of
the asked size, and the operations block is strict."""

import copy

import numpy as np
import pandas as pd
import pytest

from validation.config.operations import Operations
from validation.config.scenario import Scenario
from validation.config.schedule import intervals_from_frame
from validation.operations.loop import FlownSchedule, load_closed_loop, run_closed_loop
from validation.operations.navigation import NavigationModel
from validation.planners.adapters import plan_scenario

DAY = 86400.0

SIN2 = {
    "name": "sin2", "epoch": "2018-01-01T00:00:00Z", "duration_days": 71, "sample_step_s": 600,
    "spacecraft": {"mass_kg": 4.9, "drag_coefficient": 2.2, "area_nominal_m2": 0.0371,
                   "area_max_m2": 0.225, "srp_area_m2": 0.0371},
    "fleet": {"count": 2, "orbit": {"semi_major_axis_km": 6846.0, "inclination_deg": 90.0}},
    "schedule": {"kind": "planner"},
    "planner": {"method": "sin2017-lp", "horizon_days": 71},
    "truth": {"gravity": {"degree": 10, "order": 10}, "srp": {"enabled": True},
              "third_bodies": {"sun": True, "moon": True},
              "density": {"mode": "constant", "rho_kg_m3": 5.9616e-13}},
}


def test_first_segment_equals_the_open_loop_replay_bit_for_bit(orekit, tmp_path):
    """Zero navigation error, the truth's own constant density: the loop's first replan is the
    open-loop plan and its first day of truth is the replay of that plan, every bit (the replay
    runs two days, so its steps cross the replan instant where the loop's stop)."""
    from validation.runs.replay import compute_piece

    scenario = Scenario.model_validate(copy.deepcopy(SIN2))
    loop = run_closed_loop(scenario, tmp_path, Operations(), threads=2, stop_after_s=DAY)
    plan = plan_scenario(scenario)
    first = np.array(__import__("json").loads(loop.replans["plan_areas_m2"].iloc[0]))
    assert np.array_equal(first, plan.plan)

    short = copy.deepcopy(SIN2)
    short["duration_days"], short["planner"]["horizon_days"] = 2, 2
    cut = plan.schedule[pd.to_datetime(plan.schedule["start_utc"]) < pd.Timestamp("2018-01-03T00:00:00Z")]
    cut = cut.assign(end_utc=[min(e, "2018-01-03T00:00:00Z") for e in cut["end_utc"]])
    doc = Scenario.model_validate(short).resolved_dict()
    for k in range(2):
        replay = compute_piece(doc, str(tmp_path), "constant", k, intervals_from_frame(cut))
        replay = replay[replay["elapsed_s"] <= DAY].reset_index(drop=True)
        ours = loop.trajectory[loop.trajectory["sat_index"] == k].reset_index(drop=True)
        assert len(ours) == len(replay) == 145
        numbers = [c for c in replay.columns if replay[c].dtype.kind == "f"]
        assert np.array_equal(ours[numbers].to_numpy(), replay[numbers].to_numpy())


def test_a_later_command_replaces_the_schedule_from_its_command_time_only():
    flown = FlownSchedule(2, 0.1)
    flown.command(0.0, np.array([0.0, 10.0, 20.0]), np.array([[0.5, 0.2], [0.1, 0.3]]))
    # planned at t = 5 with a latency of 3: the first schedule still flies until t = 8
    flown.command(8.0, 5.0 + np.array([0.0, 10.0]), np.array([[0.4], [0.4]]))
    areas = flown.area_at([0.0, 7.9, 8.0, 14.9, 15.0, 30.0])
    assert areas.tolist() == [[0.5, 0.5, 0.4, 0.4, 0.1, 0.1], [0.1, 0.1, 0.4, 0.4, 0.1, 0.1]]
    first, second = flown.profiles()
    assert first.switch_s == (0.0, 8.0, 15.0) and second.switch_s == (8.0, 15.0)


def test_navigation_errors_are_seeded_and_of_the_asked_size():
    a = np.full(20_000, 6.8e6)
    along = np.zeros(20_000)
    nav = NavigationModel(radial_sigma_m=50.0, along_track_sigma_m=1000.0, seed=3)
    snap, err = nav.observe(0.0, along, a, 6.8e6, np.full(20_000, 0.04))
    again, _ = NavigationModel(radial_sigma_m=50.0, along_track_sigma_m=1000.0, seed=3).observe(
        0.0, along, a, 6.8e6, np.full(20_000, 0.04))
    assert np.array_equal(snap.along_track_rad, again.along_track_rad)
    # relative to satellite 0: each angle carries its own error minus satellite 0's
    rel = (snap.along_track_rad[1:] + err[0, 1] / 6.8e6) * 6.8e6
    assert np.std(rel) == pytest.approx(1000.0, rel=0.03)
    assert np.std(snap.sma_m - a) == pytest.approx(50.0, rel=0.03)
    exact, zero = NavigationModel().observe(0.0, along[:3], a[:3], 6.8e6, np.full(3, 0.04))
    assert not zero.any() and np.array_equal(exact.sma_m, a[:3])


def test_operations_refuse_a_latency_past_the_next_replan_and_loose_types():
    with pytest.raises(ValueError, match="latency_h"):
        Operations(replan_every_days=1, latency_h=24)
    with pytest.raises(ValueError):
        Operations.model_validate({"navigation": {"seed": True}})
    with pytest.raises(ValueError):
        Operations.model_validate({"density": {"kind": "estimated", "window_days": 1,
                                               "minimum_days": 2}})


def test_a_bad_operations_block_names_its_field(tmp_path):
    from validation.config.errors import InputError

    path = tmp_path / "s.yaml"
    import yaml

    doc = copy.deepcopy(SIN2)
    doc["operations"] = {"replan_every_days": -1}
    path.write_text(yaml.safe_dump(doc))
    with pytest.raises(InputError, match="operations.replan_every_days"):
        load_closed_loop(path)
    doc["operations"] = {"replan_every_days": 2, "latency_h": 6}
    path.write_text(yaml.safe_dump(doc))
    scenario, _, ops = load_closed_loop(path)
    assert ops.latency_h == 6 and scenario.name == "sin2"
