"""Taylor model (Li & Mason Eqs 2-8) against closed forms."""


import numpy as np
import pytest

from validation.planners.li_mason.taylor import (
    MU_EARTH_M3_S2,
    ConstantDensity,
    ExponentialDensity,
    PhasingProblem,
    altitude_from_speed,
    circular_speed,
    eq4_speed,
    eq5_speed_step,
    mean_motion_rate,
    propagate,
    radius_from_speed,
    speed_from_altitude,
)

SC = PhasingProblem().spacecraft
RHO = 2.5e-12


def exact_phase(v0, t, area):
    """int_0^t v^3 / mu dt with v from Eq 4: v0^3 / (2 b mu) ((1 - b t)^-2 - 1), b = C_D A rho v0 / 2m."""
    b = SC.drag_coefficient * area * RHO * v0 / (2 * SC.mass_kg)
    return v0**3 / (2 * b * MU_EARTH_M3_S2) * ((1 - b * t) ** -2 - 1)


def test_taylor_speed_matches_eq4_constant_area_and_density():
    problem = PhasingProblem()
    end = 30 * 86400.0
    traj = propagate(problem, [0.0, end], [[SC.area_max_m2], [SC.area_min_m2]], end)
    for row, area in ((0, SC.area_max_m2), (1, SC.area_min_m2)):
        exact = eq4_speed(problem.initial_speed_m_s, traj.times_s, area, RHO, SC.drag_coefficient, SC.mass_kg)
        assert np.max(np.abs(traj.speed_m_s[row] / exact - 1)) < 1e-6
    # the speed gain itself (~19 m/s at max area) carries Eq 5's first-order error, ~kappa v dt = 5e-6
    gain = traj.speed_m_s[0, -1] - problem.initial_speed_m_s
    exact_gain = eq4_speed(problem.initial_speed_m_s, end, SC.area_max_m2, RHO, SC.drag_coefficient,
                           SC.mass_kg) - problem.initial_speed_m_s
    assert gain == pytest.approx(exact_gain, rel=1e-5)


def test_taylor_separation_matches_eq4_integral_to_first_order():
    end = 10 * 86400.0
    errors = []
    for step in (5550.0, 2775.0):
        problem = PhasingProblem(step_s=step)
        traj = propagate(problem, [0.0, end], [[SC.area_max_m2], [SC.area_min_m2]], end)
        v0 = problem.initial_speed_m_s
        exact = exact_phase(v0, end, SC.area_max_m2) - exact_phase(v0, end, SC.area_min_m2)
        errors.append(traj.separations_rad[0, -1] / exact - 1)
    assert abs(errors[0]) < 3e-5  # one ISS orbit per step: ~1.2e-5 of ~59 deg
    assert errors[1] / errors[0] == pytest.approx(0.5, abs=0.05)  # Eqs 5-7 are first order in dt


def test_one_step_is_the_papers_pair_equations_6_and_7():
    """Eqs 6 and 7 exactly as printed, for a pair, against the per-satellite implementation."""
    problem = PhasingProblem(step_s=5550.0)
    dt = 5550.0
    traj = propagate(problem, [0.0, dt], [[SC.area_max_m2], [SC.area_min_m2]], dt)
    v = problem.initial_speed_m_s
    bracket = SC.area_max_m2 * RHO * v**4 - SC.area_min_m2 * RHO * v**4
    theta_1 = 3 * SC.drag_coefficient / (4 * MU_EARTH_M3_S2 * SC.mass_kg) * bracket * dt**2 + 0.0 * dt + 0.0
    rate_1 = 3 * SC.drag_coefficient / (2 * MU_EARTH_M3_S2 * SC.mass_kg) * bracket * dt + 0.0
    assert traj.separations_rad[0, 1] == pytest.approx(theta_1, rel=1e-6)
    assert traj.mean_motion_rad_s[0, 1] - traj.mean_motion_rad_s[1, 1] == pytest.approx(rate_1, rel=1e-6)


def test_satellite_paradox_sign():
    v = 7668.0
    assert eq5_speed_step(v, SC.area_max_m2, RHO, 86400.0, SC.drag_coefficient, SC.mass_kg) > v
    assert mean_motion_rate(v, SC.area_max_m2, RHO, SC.drag_coefficient, SC.mass_kg) > 0
    problem = PhasingProblem()
    traj = propagate(problem, [0.0, 86400.0], [[SC.area_max_m2]], 86400.0)
    assert altitude_from_speed(traj.speed_m_s[0, -1]) < problem.initial_altitude_m


def test_circular_relations():
    # Appendix: 400 km and 7668 m/s (rounded)
    assert speed_from_altitude(400e3) == pytest.approx(7668.0, abs=1.0)
    r = 6.778137e6
    assert radius_from_speed(circular_speed(r)) == pytest.approx(r, rel=1e-14)
    assert altitude_from_speed(speed_from_altitude(400e3)) == pytest.approx(400e3, abs=1e-6)


def test_density_callable_is_evaluated_per_step():
    """A density that doubles after day 5: Eq 4 piecewise is the exact answer."""
    class Doubling:
        def __call__(self, altitude_m, t_s):
            return np.full(np.shape(altitude_m), RHO * (2.0 if t_s >= 5 * 86400 - 1 else 1.0))

    problem = PhasingProblem(density=Doubling())
    end = 10 * 86400.0
    traj = propagate(problem, [0.0, 5 * 86400.0, end], [[SC.area_max_m2, SC.area_max_m2]], end)
    v5 = eq4_speed(problem.initial_speed_m_s, 5 * 86400.0, SC.area_max_m2, RHO, SC.drag_coefficient, SC.mass_kg)
    v10 = eq4_speed(v5, 5 * 86400.0, SC.area_max_m2, 2 * RHO, SC.drag_coefficient, SC.mass_kg)
    assert traj.speed_m_s[0, -1] - problem.initial_speed_m_s == pytest.approx(
        v10 - problem.initial_speed_m_s, rel=1e-5)


def test_exponential_density_fit_recovers_parameters():
    truth = ExponentialDensity(3.1e-12, 400e3, 48e3)
    h = np.linspace(350e3, 450e3, 11)
    fitted = ExponentialDensity.fit(h, truth(h))
    assert fitted.density_ref_kg_m3 == pytest.approx(3.1e-12, rel=1e-10)
    assert fitted.scale_height_m == pytest.approx(48e3, rel=1e-10)
    assert ConstantDensity()(h, 0.0) == pytest.approx(np.full(11, RHO))
    with pytest.raises(ValueError):
        ExponentialDensity.fit(h, truth(h)[::-1])
