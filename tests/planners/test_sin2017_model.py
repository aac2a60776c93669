"""Discrete model: closed-form drag decay, Kepler's rate law, and the frozen-reference prediction."""

import math

import numpy as np
import pytest

from validation.planners.sin2017.density import density_kg_m3
from validation.planners.sin2017.model import (
    Sin2017Params,
    desired_separation_rad,
    drag_sensitivities,
    initial_state,
    min_area_reference,
    plant_step,
    predict_terminal,
    propagate,
    separation_matrix,
    terminal_coefficients,
)

P = Sin2017Params(n_sat=5)


def test_sensitivities_match_circular_orbit_decay():
    # At i = 90 deg and w = sqrt(mu/r^3): dr/dt = -rho (Cd A/m) sqrt(mu r) (textbook circular decay)
    # and dw/dr = -3/2 w/r (Kepler), so S^W = -3/2 (w/r) S^R.
    r = P.r0_m
    w = math.sqrt(P.mu_m3_s2 / r**3)
    rho = float(density_kg_m3(P.altitude0_m))
    s_r, s_w = drag_sensitivities(r, w, rho, P)
    assert s_r == pytest.approx(-rho * P.cd / P.mass_kg * math.sqrt(P.mu_m3_s2 * r), rel=1e-12)
    assert s_w == pytest.approx(-1.5 * w / r * s_r, rel=1e-12)


def test_atmosphere_rotation_enters_through_inclination():
    q = P.with_edges(inclination_rad=0.0)
    s_r_eq, _ = drag_sensitivities(P.r0_m, P.omega0_rad_s, 1e-12, q)
    s_r_polar, _ = drag_sensitivities(P.r0_m, P.omega0_rad_s, 1e-12, P)
    ratio = ((P.omega0_rad_s - P.omega_earth_rad_s) / P.omega0_rad_s) ** 2
    assert s_r_eq / s_r_polar == pytest.approx(ratio, rel=1e-12)


def test_one_step_is_kinematically_exact():
    s0 = initial_state(P)
    u = np.linspace(P.area_min_m2, P.area_max_m2, P.n_sat)
    s1 = plant_step(s0, u, P)
    rho = density_kg_m3(P.altitude0_m)
    s_r, s_w = drag_sensitivities(P.r0_m, P.omega0_rad_s, rho, P)
    dt = P.dt_s
    np.testing.assert_allclose(s1.dr_m, dt * s_r * u, rtol=1e-14)
    np.testing.assert_allclose(s1.domega_rad_s, dt * s_w * u, rtol=1e-14)
    # 1/2 dt^2 (not the report's 1/2 dt): the rate grows linearly through the day
    np.testing.assert_allclose(s1.dtheta_rad, 0.5 * dt**2 * s_w * u, rtol=1e-14)
    np.testing.assert_allclose(s1.theta_rad, P.omega0_rad_s * dt + 0.5 * dt**2 * s_w * u, rtol=1e-15)


def test_linear_prediction_matches_nonlinear_model_on_the_reference_input():
    s0 = initial_state(P)
    ref = min_area_reference(s0, P.n_steps, P)
    u_ref = np.full((P.n_sat, P.n_steps), P.area_min_m2)
    dr, dw, dth = predict_terminal(s0, u_ref, terminal_coefficients(ref.s_r, ref.s_w, P), P)
    np.testing.assert_allclose(dr, ref.dr_m[:, -1], rtol=1e-12)
    np.testing.assert_allclose(dw, ref.domega_rad_s[:, -1], rtol=1e-12)
    np.testing.assert_allclose(dth, ref.dtheta_rad[:, -1], rtol=1e-12)
    # the minimum-area decay over 71 days is ~3.3 km (45-47 m/day at 475 km)
    assert -dr[0] == pytest.approx(3270, abs=10)


def test_linear_prediction_differs_off_the_reference():
    # sanity of the test above: away from the reference the frozen S is only an approximation
    s0 = initial_state(P)
    ref = min_area_reference(s0, P.n_steps, P)
    u = np.full((P.n_sat, P.n_steps), P.area_max_m2)
    dr, _, _ = predict_terminal(s0, u, terminal_coefficients(ref.s_r, ref.s_w, P), P)
    true = propagate(s0, u, P).dr_m[:, -1]
    assert abs(dr[0] - true[0]) > 100  # m: the drag grows as the satellite sinks


def test_separation_conventions():
    n = 6
    d = separation_matrix(n).toarray()
    theta = np.arange(n, 0, -1.0)
    expected = np.append(-np.diff(theta), theta[-1] - theta[0])
    np.testing.assert_array_equal(d @ theta, expected)
    delta = desired_separation_rad(n)
    assert delta.sum() == pytest.approx(0.0, abs=1e-14)
    evenly = -np.arange(n) * 2 * math.pi / n  # satellite i trails i-1 by 2 pi / n
    np.testing.assert_allclose(d @ evenly, delta, atol=1e-14)
