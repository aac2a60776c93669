"""The `estimated` density recovers a known scale: exactly on the model's own decay, and within
5 % from two days of Orekit truth whose constant density is twice the planner's."""

import copy

import numpy as np
import pytest

from validation.config.scenario import Scenario
from validation.operations.estimate import fit_density_scale, predicted_decay_m
from validation.planners.replan import replanner

DAY = 86400.0

# inertial air (co_rotating: false) and no SRP, Sun or Moon: the truth's drag is then what Li &
# Mason's Taylor model describes, up to the density's factor of 2
LM2 = {
    "name": "lm2", "epoch": "2014-02-11T00:00:00Z", "duration_days": 2, "sample_step_s": 600,
    "spacecraft": {"mass_kg": 4.9, "drag_coefficient": 2.2, "area_nominal_m2": 0.0371,
                   "area_max_m2": 0.225, "srp_area_m2": 0.0371},
    "fleet": {"count": 2, "orbit": {"altitude_km": 400, "inclination_deg": 51.6}},
    "schedule": {"kind": "planner"},
    "planner": {"method": "li-mason-optimal", "theta_target_deg": 1, "horizon_days": 2,
                "density_kg_m3": 2.5e-12},
    "truth": {"gravity": {"degree": 10, "order": 10}, "srp": {"enabled": False},
              "third_bodies": {"sun": False, "moon": False},
              "density": {"mode": "constant", "rho_kg_m3": 5.0e-12, "co_rotating": False}},
}


def _areas(t):
    t = np.atleast_1d(t)
    return np.vstack([np.full(t.size, 0.0371), np.where(t < DAY, 0.225, 0.0371)])


def test_fit_returns_the_scale_of_a_decay_that_is_the_model_times_it():
    planner = replanner(Scenario.model_validate(copy.deepcopy(LM2)))
    a_ref = 6778137.0
    times = np.linspace(0.0, 2 * DAY, 9)
    # the model's own decay at 1.7x its density, integrated finely (Euler, 60 s)
    a, fixes = np.full(2, a_ref), []
    for t in np.arange(0.0, 2 * DAY + 1e-6, 60.0):
        if np.any(np.isclose(t, times)):
            fixes.append(a.copy())
        a = a + 60.0 * 1.7 * planner.decay_rate_m_s(a - a_ref, _areas(t)[:, 0])
    sma = np.column_stack(fixes)
    rate = lambda t, aa, area: planner.decay_rate_m_s(aa - a_ref, area)  # noqa: E731
    pred = predicted_decay_m(times, sma, _areas, rate, substep_s=60.0)
    assert fit_density_scale(sma, pred) == pytest.approx(1.7, rel=2e-3)
    assert np.isnan(fit_density_scale(sma[:, :1], pred[:, :1]))


def test_the_decay_of_fixes_a_sub_step_apart_is_the_sub_stepped_one_bit_for_bit():
    """Fixes every sample (600 s, the sub-step): `predicted_decay_m` takes every interval at
    once, and its bits are those of the interval-by-interval integral; with a gap between two
    fixes it goes interval by interval."""
    from validation.operations.estimate import _sub_stepped

    planner = replanner(Scenario.model_validate(copy.deepcopy(LM2)))
    rng = np.random.default_rng(7)
    times = np.arange(0.0, 2 * DAY + 1.0, 600.0)
    sma = 6778137.0 - np.cumsum(rng.uniform(0.0, 5.0, size=(2, times.size)), axis=1)
    rate = lambda t, aa, area: planner.decay_rate_m_s(aa - 6778137.0, area)  # noqa: E731
    fast = predicted_decay_m(times, sma, _areas, rate)
    slow = _sub_stepped(times, sma, _areas, rate, 600.0, np.zeros_like(sma))
    assert np.array_equal(fast.view(np.int64), slow.view(np.int64))
    assert np.all(fast[:, -1] < -100.0)  # it decays: a real integral, not zeros
    gap = np.delete(np.arange(times.size), 5)  # a 1,200 s interval: sub-stepped
    assert np.array_equal(predicted_decay_m(times[gap], sma[:, gap], _areas, rate),
                          _sub_stepped(times[gap], sma[:, gap], _areas, rate, 600.0,
                                       np.zeros((2, gap.size))))


def test_estimate_recovers_twice_the_assumed_density_from_orekit_truth(orekit):
    from validation.operations.loop import FlownSchedule
    from validation.runs.plant import FleetTruth

    scenario = Scenario.model_validate(copy.deepcopy(LM2))
    planner = replanner(scenario)
    flown = FlownSchedule(2, 0.0371)
    flown.command(0.0, np.array([0.0, DAY]), np.array([[0.0371], [0.225]]))
    truth = FleetTruth(scenario, scenario.truth.density[0], threads=2)
    times, fixes = [0.0], [truth.sma_m.copy()]
    for k in range(1, 9):  # a fix every 6 h
        truth.fly(k * DAY / 4, flown.profiles())
        times.append(truth.t_s)
        fixes.append(truth.sma_m.copy())
    sma = np.column_stack(fixes)
    ref = truth.sma_reference_m
    pred = predicted_decay_m(np.array(times), sma, flown.area_at,
                             lambda t, a, area: planner.decay_rate_m_s(a - ref, area))
    assert fit_density_scale(sma, pred) == pytest.approx(2.0, rel=0.05)
