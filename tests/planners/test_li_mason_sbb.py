"""Singular bang-bang planner against its constant-density closed form (sbb.py docstring)."""


import numpy as np
import pytest

from validation.config.errors import InfeasiblePlan
from validation.planners.li_mason.lifetime import LifetimeModel
from validation.planners.li_mason.sbb import (
    closed_form,
    differential_acceleration,
    plan_from_times,
    plan_sbb,
    solve_times,
    t1_range,
)
from validation.planners.li_mason.taylor import ExponentialDensity, PhasingProblem
from validation.planners.li_mason.utility import HyperbolicTangentUtility

DAY = 86400.0


@pytest.fixture(scope="module")
def numeric():
    problem = PhasingProblem()
    return problem, solve_times(problem, 3.0 * DAY)


def test_durations_match_closed_form(numeric):
    problem, times = numeric
    # Eq 8: equal final speeds need equal time at maximum area
    assert times.durations_s == pytest.approx(np.full(problem.n_sat, 3.0 * DAY), rel=1e-6)


def test_staggers_match_closed_form(numeric):
    problem, times = numeric
    cf = closed_form(problem, 3.0 * DAY)
    # (*) is good to ~1e-6; the Taylor step (one orbit) adds a first-order error of ~1.2e-5
    assert times.staggers_s == pytest.approx(cf.staggers_s, rel=5e-5)
    # the leading order alone is ~1e-3 off: the test resolves the second-order terms
    lead = closed_form(problem, 3.0 * DAY, second_order=False)
    assert np.max(np.abs(times.staggers_s / lead.staggers_s - 1)) > 5e-4
    # and the leading order itself: t1 * d = theta_target / alpha
    assert lead.staggers_s[0] * 3.0 * DAY == pytest.approx(
        problem.theta_target_rad / differential_acceleration(problem), rel=1e-12)
    assert np.all(times.drifts_s > 0)


def test_numeric_sbb_meets_eq11_with_exponential_density():
    problem = PhasingProblem(density=ExponentialDensity())
    times = solve_times(problem, 3.0 * DAY)
    traj = plan_from_times(times, problem, "hbt").trajectory(problem)
    assert np.degrees(traj.separations_rad[:, -1]) == pytest.approx(np.full(4, 20.0), abs=0.01)
    assert np.ptp(traj.speed_m_s[:, -1]) < 1e-4
    # altitude-dependent drag: a satellite that has manoeuvred flies lower and decays faster at
    # nominal area, so each later satellite needs a slightly longer manoeuvre to match its speed
    assert np.all(np.diff(times.durations_s) > 0)


def test_plan_sbb_curve_is_concave_with_an_interior_optimum():
    problem = PhasingProblem()
    result = plan_sbb(problem, HyperbolicTangentUtility(), LifetimeModel(), n_curve=7)
    assert result.concave
    t1 = result.plan.info["t1_s"]
    lo, hi = t1_range(problem)
    assert lo < t1 < hi
    assert result.plan.info["total_deg_days"] >= result.curve["total_deg_days"].max() - 1e-6
    areas = result.plan.areas_m2
    sc = problem.spacecraft
    # one manoeuvre per satellite: exactly one switch up and one down
    for row in areas:
        assert np.sum(np.diff((row > sc.area_min_m2).astype(int)) != 0) <= 2


def test_unreachable_target_raises_infeasible_plan():
    problem = PhasingProblem(horizon_days=15.0)
    with pytest.raises(InfeasiblePlan) as err:
        plan_sbb(problem, HyperbolicTangentUtility(), LifetimeModel())
    assert err.value.field == "planner.horizon_days"
    assert "at least 20.6 days" in str(err.value)
