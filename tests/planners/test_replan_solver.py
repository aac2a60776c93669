"""The reused replan NLP (`optimal_control.ReplanSolver`): its parameters bind the state, horizon,
speed and density of each replan, and reusing it changes no bit."""

from dataclasses import replace

import casadi as ca
import numpy as np

from validation.planners.li_mason.lifetime import LifetimeModel
from validation.planners.li_mason.optimal_control import (
    IPOPT_OPTIONS,
    TIME_SCALE_S,
    ReplanSolver,
    StartState,
    _dynamics,
    _rk4_interval,
    _transcribe,
    replan_solver,
)
from validation.planners.li_mason.taylor import (
    EARTH_RADIUS_M,
    ConstantDensity,
    PhasingProblem,
    circular_speed,
)
from validation.planners.li_mason.utility import HyperbolicTangentUtility

DAY = 86400.0
N = 20


def _case(days_in: float, density_scale: float):
    """A fleet `days_in` days into a spread (separations opening, the leader lowest), as the
    closed loop sees it, with its problem for the remaining horizon."""
    r0 = EARTH_RADIUS_M + 400e3
    drop = np.array([900.0, 600.0, 300.0, 100.0, 0.0]) * days_in / 5
    problem = PhasingProblem(initial_altitude_m=400e3 - drop[0], horizon_days=60 - days_in,
                             density=ConstantDensity(2.5e-12 * density_scale))
    start = StartState(circular_speed(r0 - drop), np.radians([3.0, 2.0, 1.0, 0.5]) * days_in / 5)
    return problem, start


def _one_shot(problem, utility, lifetime, start):
    """The same NLP with every value a number (no parameters, not expanded): the reference."""
    step = _rk4_interval(_dynamics(problem, utility), 2)
    opti = ca.Opti()
    nlp = _transcribe(opti, problem, utility, lifetime, N, step, (), start.node(problem),
                      start.min_final_time_s / TIME_SCALE_S, problem.horizon_s / TIME_SCALE_S,
                      problem.initial_speed_m_s, problem.density.density_kg_m3)
    opti.solver("ipopt", {**IPOPT_OPTIONS, "ipopt.mu_init": 1e-3})
    guess = start.guess_on_grid(problem, step, N)
    return nlp.solve(problem, guess, 2, 0.0)


def test_the_parametric_solver_finds_the_one_shot_nlps_optimum():
    utility, lifetime = HyperbolicTangentUtility(), LifetimeModel()
    solver = ReplanSolver(_case(5, 1.0)[0], utility, lifetime, N, 2)
    for days_in, scale in ((5, 1.2), (12, 0.7)):
        problem, start = _case(days_in, scale)
        ref = _one_shot(problem, utility, lifetime, start)
        got = solver.solve(problem, start)
        # a parameter bound to the wrong value (speed, density, horizon, start) moves the
        # optimum by far more than IPOPT's tolerance
        assert abs(got.final_time_s - ref.final_time_s) < 1e-6 * ref.final_time_s
        np.testing.assert_allclose(got.areas_m2, ref.areas_m2, atol=1e-6 * 0.225)
        np.testing.assert_allclose(got.info["node_speeds_m_s"], ref.info["node_speeds_m_s"],
                                   rtol=0, atol=1e-6)
        assert max(map(abs, got.info["final_theta_error_deg"])) < 1e-6


def test_reusing_a_solver_changes_no_bit():
    utility, lifetime = HyperbolicTangentUtility(), LifetimeModel()
    first, start = _case(5, 1.2)
    other, other_start = _case(12, 0.7)
    fresh = ReplanSolver(first, utility, lifetime, N, 2).solve(first, start)
    reused = ReplanSolver(first, utility, lifetime, N, 2)
    reused.solve(other, other_start)
    again = reused.solve(first, start)
    assert again.final_time_s == fresh.final_time_s
    assert np.array_equal(again.areas_m2, fresh.areas_m2)


def test_one_solver_per_problem_shape():
    utility, lifetime = HyperbolicTangentUtility(), LifetimeModel()
    a, _ = _case(5, 1.2)
    b, _ = _case(12, 0.7)
    assert replan_solver(a, utility, lifetime, N, 2) is replan_solver(b, utility, lifetime, N, 2)
    other = replace(a, theta_target_deg=15.0)  # not a parameter: another NLP
    assert replan_solver(other, utility, lifetime, N, 2) is not replan_solver(a, utility, lifetime, N, 2)
