"""Planners replan from a state: the deployment snapshot gives today's plan, a state under way
reaches the target in the planner's own model, and an unreachable target is a verdict."""

import copy
import math
from dataclasses import replace

import numpy as np
import pytest

from validation.config.scenario import Scenario
from validation.planners.adapters import plan_scenario
from validation.planners.li_mason.taylor import (
    EARTH_RADIUS_M,
    ConstantDensity,
    circular_speed,
    mean_motion,
    speed_rate,
)
from validation.planners.replan import replan_or_shortest, replanner
from validation.planners.sin2017.lp import plan_open_loop
from validation.planners.sin2017.model import Sin2017Params
from validation.planners.snapshot import (
    INFEASIBLE,
    PLANNED,
    FleetSnapshot,
    Replan,
    deployment_snapshot,
    shortest_feasible_horizon_s,
)

DAY = 86400.0

LI_MASON = {
    "name": "lm", "epoch": "2014-02-11T00:00:00Z", "duration_days": 60, "sample_step_s": 600,
    "spacecraft": {"mass_kg": 4.9, "drag_coefficient": 2.2, "area_nominal_m2": 0.0371,
                   "area_max_m2": 0.225, "srp_area_m2": 0.0371},
    "fleet": {"count": 5, "orbit": {"altitude_km": 400, "inclination_deg": 51.6}},
    "schedule": {"kind": "planner"},
    # 20 intervals: the paper's 150 take ~30 s; the path is the same
    "planner": {"method": "li-mason-optimal", "theta_target_deg": 20, "horizon_days": 60,
                "density_kg_m3": 2.5e-12, "options": {"n_intervals": 20}},
    "utility": {"kind": "hbt", "params": {"steepness": 10.0, "centre_fraction": 0.75}},
    "truth": {"density": {"mode": "constant"}},
}

SIN = {
    "name": "sin", "epoch": "2018-01-01T00:00:00Z", "duration_days": 71, "sample_step_s": 600,
    "spacecraft": {"mass_kg": 4.9, "drag_coefficient": 2.2, "area_nominal_m2": 0.0371,
                   "area_max_m2": 0.225, "srp_area_m2": 0.0371},
    "fleet": {"count": 5, "orbit": {"semi_major_axis_km": 6846.0, "inclination_deg": 90.0}},
    "schedule": {"kind": "planner"},
    "planner": {"method": "sin2017-lp", "horizon_days": 71},
    "truth": {"density": {"mode": "constant", "rho_kg_m3": 5.9616e-13}},
}


@pytest.fixture(scope="module")
def li_mason():
    scenario = Scenario.model_validate(copy.deepcopy(LI_MASON))
    return scenario, replanner(scenario)


def _sin(**planner):
    doc = copy.deepcopy(SIN)
    doc["planner"].update(planner)
    return Scenario.model_validate(doc)


def test_sin2017_lp_replan_from_deployment_is_the_open_loop_plan_bit_for_bit():
    scenario = _sin()
    replan = replanner(scenario).replan(deployment_snapshot(5, 6846e3, 0.0371), 71 * DAY)
    assert replan.status == PLANNED
    assert np.array_equal(replan.areas_m2, plan_open_loop(Sin2017Params(n_sat=5)).u_m2)
    assert np.array_equal(replan.breaks_s, np.arange(72) * DAY)


@pytest.mark.nightly  # two SBB searches and two IPOPT solves: ~1 min
def test_li_mason_replan_from_deployment_is_the_adapters_plan_bit_for_bit(li_mason):
    scenario, planner = li_mason
    today = plan_scenario(scenario).plan
    replan = planner.replan(deployment_snapshot(5, EARTH_RADIUS_M + 400e3, 0.0371), 60 * DAY)
    assert np.array_equal(replan.areas_m2, today.areas_m2)
    assert np.array_equal(replan.breaks_s, today.breaks_s)


def test_li_mason_replan_under_way_reaches_the_target_in_its_model(li_mason):
    """From a fleet already spreading (separations 0-3 deg, satellite 0 fastest) at 1.2x the
    density, the replan, integrated independently of IPOPT's transcription, ends on 20 deg with
    matched speeds. The warm start is the staggered fallback plan (no SBB: it costs ~25 s)."""
    scenario, planner = li_mason
    previous = _fallback_replan(planner)
    r0 = EARTH_RADIUS_M + 400e3
    snap = FleetSnapshot(5 * DAY, np.radians([0.0, -3.0, -5.0, -6.0, -6.5]),
                         r0 - np.array([900.0, 600.0, 300.0, 100.0, 0.0]), r0, np.full(5, 0.0371))
    replan = planner.replan(snap, 55 * DAY, 1.2, previous)
    assert replan.status == PLANNED, replan.reason
    dense = replace(planner.problem, density=ConstantDensity(1.2 * 2.5e-12))
    seps_end, speeds_end = _from_state(dense, snap, replan, replan.info["final_time_s"])
    assert np.max(np.abs(np.degrees(seps_end) - 20.0)) < 1e-3
    drift_deg_day = np.degrees(np.diff(mean_motion(speeds_end))) * DAY
    assert np.max(np.abs(drift_deg_day)) < 1e-3


def test_li_mason_replan_flies_each_satellites_own_drag(li_mason):
    """Satellites whose C_D and high-drag authority differ from the planner's spacecraft, as
    the navigation estimates them (FleetSnapshot.drag_low / drag_authority): the replan,
    integrated with each satellite's own effective area, ends on 20 deg with matched speeds;
    the same plan flown as if every satellite were nominal does not."""
    scenario, planner = li_mason
    previous = _fallback_replan(planner)
    r0 = EARTH_RADIUS_M + 400e3
    low, authority = np.array([1.05, 0.95, 1.1, 0.9, 1.0]), np.array([0.5, 0.8, 1.0, 0.6, 0.45])
    snap = FleetSnapshot(5 * DAY, np.radians([0.0, -3.0, -5.0, -6.0, -6.5]),
                         r0 - np.array([900.0, 600.0, 300.0, 100.0, 0.0]), r0, np.full(5, 0.0371),
                         drag_low=low, drag_authority=authority)
    replan = planner.replan(snap, 55 * DAY, 1.2, previous)
    assert replan.status == PLANNED, replan.reason
    dense = replace(planner.problem, density=ConstantDensity(1.2 * 2.5e-12))
    a_min = planner.problem.spacecraft.area_min_m2
    own = lambda area: low * (a_min + authority * (area - a_min))  # noqa: E731
    seps_end, speeds_end = _from_state(dense, snap, replan, replan.info["final_time_s"], own)
    assert np.max(np.abs(np.degrees(seps_end) - 20.0)) < 1e-3
    assert np.max(np.abs(np.degrees(np.diff(mean_motion(speeds_end))) * DAY)) < 1e-3
    seps_nominal, _ = _from_state(dense, snap, replan, replan.info["final_time_s"])
    assert np.max(np.abs(np.degrees(seps_nominal) - 20.0)) > 0.5


def _fallback_replan(planner) -> Replan:
    """The staggered fallback plan as a previous replan (no SBB guess: it costs ~25 s)."""
    from validation.planners.li_mason.optimal_control import _fallback_guess

    guess = _fallback_guess(planner.problem)
    return Replan(PLANNED, "li-mason-optimal", 60 * DAY, "guess", guess.breaks_s,
                  guess.areas_m2, info={"elapsed_s": 0.0})


def _from_state(problem, snap, replan, duration_s, effective=lambda area: area):
    """Integrate the replan from the snapshot's state, independently of IPOPT's transcription:
    midpoint steps of 600 s of Eq 8 (speeds) and Eq 2 (phases), each satellite flying
    `effective(commanded areas)`; separations and speeds at the end."""
    sc = problem.spacecraft
    v = circular_speed(EARTH_RADIUS_M + 400e3 + snap.sma_offset_m)
    phi = snap.along_track_rad.copy()
    # steps of at most 600 s that end on every switch of the plan
    grid = np.unique(np.concatenate([np.arange(0.0, duration_s, 600.0), [duration_s],
                                     replan.breaks_s[replan.breaks_s < duration_s]]))
    for t, h in zip(grid[:-1], np.diff(grid)):
        area = effective(replan.area_at(t + 0.5 * h, sc.area_min_m2)[:, 0])
        rho = problem.density.density_kg_m3
        k1v = speed_rate(v, area, rho, sc.drag_coefficient, sc.mass_kg)
        vm = v + 0.5 * h * k1v
        k2v = speed_rate(vm, area, rho, sc.drag_coefficient, sc.mass_kg)
        phi = phi + h * mean_motion(vm)
        v = v + h * k2v
    return phi[:-1] - phi[1:], v


def test_sin2017_unreachable_ring_is_a_verdict_with_the_shortest_feasible_horizon():
    scenario = _sin()
    planner = replanner(scenario)
    snap = deployment_snapshot(5, 6846e3, 0.0371)
    result, shortest = replan_or_shortest(planner, snap, 10 * DAY, 1.0, None, 71 * DAY)
    assert result.status == INFEASIBLE and result.areas_m2 is None
    assert "infeasible" in result.reason
    assert shortest is not None and 10 * DAY < shortest <= 71 * DAY
    assert planner.feasible(snap, shortest)
    assert not planner.feasible(snap, shortest - DAY)


def test_an_infeasible_replan_cannot_carry_a_plan():
    with pytest.raises(ValueError, match="never relaxed"):
        Replan(INFEASIBLE, "x", 1.0, "s", np.zeros(2), np.zeros((2, 1)))


def test_shortest_feasible_horizon_bisects_to_the_first_feasible_step():
    calls = []

    def feasible(h):
        calls.append(h)
        return h >= 37.0

    assert shortest_feasible_horizon_s(feasible, 10.0, 100.0, 1.0) == 37.0
    assert len(calls) <= 2 + math.ceil(math.log2(90))
    assert shortest_feasible_horizon_s(lambda h: False, 10.0, 100.0, 1.0) is None


def test_snapshot_refuses_mismatched_or_non_physical_values():
    with pytest.raises(ValueError):
        FleetSnapshot(0.0, np.zeros(3), np.full(2, 7e6), 7e6, np.full(2, 0.1))
    with pytest.raises(ValueError):
        FleetSnapshot(0.0, np.zeros(2), np.array([7e6, -1.0]), 7e6, np.full(2, 0.1))


def test_li_mason_unreachable_target_is_ipopts_verdict_not_a_plan(li_mason):
    """Four successive 1 deg separations cannot grow to 20 deg in 3 days: IPOPT proves it, and
    the replan says so instead of returning whatever point IPOPT stopped at."""
    _, planner = li_mason
    previous = _fallback_replan(planner)
    r0 = EARTH_RADIUS_M + 400e3
    snap = FleetSnapshot(5 * DAY, np.radians([0.0, -1.0, -2.0, -3.0, -4.0]), np.full(5, r0), r0,
                         np.full(5, 0.0371))
    result = planner.replan(snap, 3 * DAY, 1.0, previous)
    assert result.status == INFEASIBLE and result.areas_m2 is None
    assert "Infeasible_Problem_Detected" in result.reason


def test_a_warm_start_ipopt_calls_infeasible_is_solved_once_more_before_a_verdict(li_mason):
    """IPOPT's infeasibility is local to its start: a replan whose warm start (the previous plan)
    is declared infeasible is solved again from no previous plan, and only a second proof is a
    verdict (the unreachable target above is one); SBB, which re-targets, does not retry."""
    from validation.config.errors import InfeasiblePlan

    _, planner = li_mason
    mine = copy.copy(planner)
    calls, real = [], planner._solve

    def warm_start_fails(snapshot, horizon_s, scale, previous):
        calls.append(previous)
        if previous is not None:
            raise InfeasiblePlan("planner.horizon_days", "warm start (test)", "")
        return real(snapshot, horizon_s, scale, previous)

    mine._solve = warm_start_fails
    previous = _fallback_replan(planner)
    r0 = EARTH_RADIUS_M + 400e3
    snap = FleetSnapshot(5 * DAY, np.radians([0.0, -5.0, -10.0, -15.0, -20.0]), np.full(5, r0),
                         r0, np.full(5, 0.0371))
    result = mine.replan(snap, 40 * DAY, 1.0, previous)
    assert result.status == PLANNED and calls == [previous, None]
    from validation.planners.replan import LiMasonSbbReplanner

    assert not LiMasonSbbReplanner.retry_unguessed


@pytest.fixture(scope="module")
def sbb():
    """An SBB replanner and a plan in force at a fixed t1 (the t1 search alone takes ~1 min)."""
    from validation.planners.li_mason.sbb import plan_from_times, solve_times

    doc = copy.deepcopy(LI_MASON)
    doc["planner"].update(method="li-mason-sbb", options={})
    planner = replanner(Scenario.model_validate(doc))
    times = solve_times(planner.problem, 2.9 * DAY)
    plan = plan_from_times(times, planner.problem, "hbt")
    in_force = Replan(PLANNED, "li-mason-sbb", planner.problem.horizon_s, "SBB", plan.breaks_s,
                      plan.areas_m2, info={"elapsed_s": 0.0, "starts_s": times.starts_s.tolist(),
                                           "durations_s": times.durations_s.tolist()})
    return planner, times, in_force


def _model_snapshot(planner, in_force, day: float, speed_error_m_s: float = 0.0) -> FleetSnapshot:
    """The fleet of the Taylor model flying `in_force` until `day`, as a snapshot (satellite 2's
    speed off by `speed_error_m_s`)."""
    from validation.planners.li_mason.taylor import propagate, radius_from_speed

    pr = planner.problem
    traj = propagate(pr, in_force.breaks_s, in_force.areas_m2, day * DAY)
    v = traj.speed_m_s[:, -1] + np.array([0.0, 0.0, speed_error_m_s, 0.0, 0.0])
    r0 = EARTH_RADIUS_M + pr.initial_altitude_m
    phi = traj.phase_rad[:, -1]
    return FleetSnapshot(day * DAY, phi - phi[0], 7e6 + radius_from_speed(v) - r0, 7e6,
                         np.full(5, 0.0371))


@pytest.mark.parametrize("day", [10.0, 12.0, 20.0])
def test_sbb_retargets_its_remaining_manoeuvres_to_the_plan_it_flies(sbb, day):
    """From the model's own state under way (day 10: satellites 0 and 1 done; 12: satellite 2
    under way; 20: satellite 3 under way) the re-targeted manoeuvres are the plan's own: every
    remaining start and end within 10 s (the Taylor grid restarts at the snapshot: ~3 s), and
    finished satellites stay at nominal area."""
    planner, times, in_force = sbb
    pr = planner.problem
    result = planner.replan(_model_snapshot(planner, in_force, day), pr.horizon_s - day * DAY,
                            1.0, in_force)
    assert result.status == PLANNED, result.reason
    starts = np.array(result.info["starts_s"]) + day * DAY
    ends = starts + np.array(result.info["durations_s"])
    left = times.ends_s > day * DAY
    assert np.all(np.abs(ends[left] - times.ends_s[left]) < 10.0)
    not_begun = times.starts_s > day * DAY
    assert np.all(np.abs(starts[not_begun] - times.starts_s[not_begun]) < 10.0)
    assert np.all(np.array(result.info["durations_s"])[~left] == 0.0)
    assert result.solver == "SBB: re-targeted"


def test_sbb_reports_a_pair_it_cannot_retarget_and_a_horizon_too_short(sbb):
    """Satellite 2 (done by day 14) 0.5 m/s faster than satellite 1: one more manoeuvre of the
    trailing satellite only speeds it up further, so the SBB structure cannot meet Eq 11: a
    verdict, no plan. A horizon ending before the last manoeuvre can: a verdict too."""
    planner, _, in_force = sbb
    pr = planner.problem
    result = planner.replan(_model_snapshot(planner, in_force, 14.0, speed_error_m_s=0.5),
                            pr.horizon_s - 14 * DAY, 1.0, in_force)
    assert result.status == INFEASIBLE and result.areas_m2 is None
    assert "satellite 2" in result.reason
    short = planner.replan(_model_snapshot(planner, in_force, 10.0), 5 * DAY, 1.0, in_force)
    assert short.status == INFEASIBLE and "would end on day" in short.reason


@pytest.mark.nightly  # two t1 searches: ~1-2 min
def test_sbb_replan_from_deployment_is_the_adapters_plan_bit_for_bit(sbb):
    planner, _, _ = sbb
    doc = copy.deepcopy(LI_MASON)
    doc["planner"].update(method="li-mason-sbb", options={})
    today = plan_scenario(Scenario.model_validate(doc)).plan
    replan = planner.replan(deployment_snapshot(5, EARTH_RADIUS_M + 400e3, 0.0371), 60 * DAY)
    assert replan.solver == "SBB: t1 searched"
    assert np.array_equal(replan.areas_m2, today.areas_m2)
    assert np.array_equal(replan.breaks_s, today.breaks_s)
