"""Optimal-control planner: Eq 11 boundary conditions and Eq 10 bounds, for each utility."""

import numpy as np
import pytest

from validation.config.errors import InfeasiblePlan
from validation.planners.li_mason.lifetime import LifetimeModel
from validation.planners.li_mason.optimal_control import minimum_time_bound_s, solve_optimal_control
from validation.planners.li_mason.sbb import closed_form, plan_from_times
from validation.planners.li_mason.taylor import PhasingProblem
from validation.planners.li_mason.utility import (
    HyperbolicTangentUtility,
    InverseParabolicUtility,
    LinearUtility,
)

DAY = 86400.0


@pytest.fixture(scope="module")
def guess():
    """A feasible SBB plan from the closed form: cheap, and the same start for every utility."""
    problem = PhasingProblem()
    return plan_from_times(closed_form(problem, 2.8 * DAY), problem, "guess")


@pytest.mark.parametrize("utility", [HyperbolicTangentUtility(), LinearUtility(), InverseParabolicUtility()],
                         ids=lambda u: u.name)
def test_solution_meets_boundary_conditions(utility, guess):
    problem = PhasingProblem()
    plan = solve_optimal_control(problem, utility, LifetimeModel(), n_intervals=100, initial_guess=guess)
    sc = problem.spacecraft
    assert plan.info["solve_time_s"] < 60
    theta = plan.info["node_theta_deg"]
    speeds = plan.info["node_speeds_m_s"]
    assert np.all(np.abs(theta[:, -1] - 20.0) <= 0.01)
    assert np.ptp(speeds[:, -1]) <= 1e-4
    assert np.all(theta[:, 0] == 0) and np.all(speeds[:, 0] == problem.initial_speed_m_s)
    assert np.all(plan.areas_m2 >= sc.area_min_m2 - 1e-12) and np.all(plan.areas_m2 <= sc.area_max_m2 + 1e-12)
    assert minimum_time_bound_s(problem) <= plan.final_time_s <= problem.horizon_s
    # the schedule through the independent Taylor integrator lands on the same state
    traj = plan.trajectory(problem, plan.final_time_s)
    assert np.degrees(traj.separations_rad[:, -1]) == pytest.approx(theta[:, -1], abs=0.02)
    assert np.ptp(traj.speed_m_s[:, -1]) < 1e-3


def test_unreachable_target_raises_infeasible_plan():
    problem = PhasingProblem(horizon_days=12.0)
    with pytest.raises(InfeasiblePlan) as err:
        solve_optimal_control(problem, HyperbolicTangentUtility(), LifetimeModel())
    assert err.value.field == "planner.horizon_days"
    assert "at least 16.5 days" in str(err.value)
