"""Per-satellite drag in the Sin 2017 model: a satellite's C_D factor is the model's C_D scaled,
its authority a share of the area above the minimum; the LP's frozen prediction keeps both, and
the LP planned with them meets the ring in their model where the identical-satellite plan
misses it."""

import math
from dataclasses import replace

import numpy as np
import pytest

from validation.planners.sin2017.lp import RATE, SPACING, build_problem, solve_lp
from validation.planners.sin2017.model import (
    Sin2017Params,
    initial_state,
    min_area_reference,
    plant_step,
    predict_terminal,
    propagate_frozen,
    spacing_error_rad,
    terminal_coefficients,
)

P = Sin2017Params(n_sat=5, eps_omega_rad_s=1e-9)
LOW = (0.92, 1.07, 1.0, 0.95, 1.1)
AUTHORITY = (0.5, 0.9, 1.0, 0.65, 0.8)
Q = replace(P, drag_low=LOW, drag_authority=AUTHORITY)


def test_a_low_drag_factor_is_the_models_drag_coefficient_scaled():
    u = np.linspace(P.area_min_m2, P.area_max_m2, P.n_sat)
    s0 = initial_state(P)
    one = replace(P, drag_low=(1.1,) * 5, drag_authority=(1.0,) * 5)
    got = plant_step(plant_step(s0, u, one), u, one)
    heavier = replace(P, cd=P.cd * 1.1)
    want = plant_step(plant_step(s0, u, heavier), u, heavier)
    np.testing.assert_allclose(got.dr_m, want.dr_m, rtol=1e-14)
    np.testing.assert_allclose(got.domega_rad_s, want.domega_rad_s, rtol=1e-14)
    np.testing.assert_allclose(got.dtheta_rad, want.dtheta_rad, rtol=1e-13)


def test_an_authority_is_the_share_of_the_area_above_the_minimum_that_drags():
    half = replace(P, drag_low=(1.0,) * 5, drag_authority=(0.5,) * 5)
    s0 = initial_state(P)
    got = plant_step(s0, np.full(5, P.area_max_m2), half)
    want = plant_step(s0, np.full(5, 0.5 * (P.area_min_m2 + P.area_max_m2)), P)
    np.testing.assert_allclose(got.dr_m, want.dr_m, rtol=1e-14)
    # at the minimum area the authority does not matter
    np.testing.assert_array_equal(plant_step(s0, np.full(5, P.area_min_m2), half).dr_m,
                                  plant_step(s0, np.full(5, P.area_min_m2), P).dr_m)


def test_the_frozen_prediction_carries_the_factors():
    s0 = initial_state(Q)
    ref = min_area_reference(s0, Q.n_steps, Q)
    coeffs = terminal_coefficients(ref.s_r, ref.s_w, Q)
    # on its reference input the linear map is the nonlinear model
    u_ref = np.full((5, Q.n_steps), Q.area_min_m2)
    dr, dw, dth = predict_terminal(s0, u_ref, coeffs, Q)
    np.testing.assert_allclose(dr, ref.dr_m[:, -1], rtol=1e-12)
    np.testing.assert_allclose(dth, ref.dtheta_rad[:, -1], rtol=1e-12, atol=1e-15)
    # and anywhere it is the frozen model's end
    u = np.random.default_rng(3).uniform(Q.area_min_m2, Q.area_max_m2, (5, Q.n_steps))
    traj = propagate_frozen(s0, u, ref.s_r, ref.s_w, Q)
    end = predict_terminal(s0, u, coeffs, Q)
    np.testing.assert_allclose(end[0], traj.dr_m[:, -1], rtol=1e-12)
    np.testing.assert_allclose(end[1], traj.domega_rad_s[:, -1], rtol=1e-12, atol=1e-21)
    np.testing.assert_allclose(end[2], traj.dtheta_rad[:, -1], rtol=1e-12, atol=1e-15)
    # the heavier satellites sink faster at the minimum area: satellite 4 (1.1) against 0 (0.92)
    assert dr[4] / dr[0] == pytest.approx(1.1 / 0.92, rel=1e-2)


def test_the_lp_with_the_factors_meets_the_ring_in_their_model_and_the_paper_lp_does_not():
    # these factors take the ring past the paper's 71 days (the LP proves it): 90 days
    from validation.planners.sin2017.lp import try_solve_lp

    assert try_solve_lp(build_problem(initial_state(Q), Q)) is None
    q, p = replace(Q, n_steps=90), replace(P, n_steps=90)
    own = solve_lp(build_problem(initial_state(q), q))
    ref = min_area_reference(initial_state(q), q.n_steps, q)

    def worst_deg(u):  # the LP's frozen model with the factors, recomputed outside the LP
        end = propagate_frozen(initial_state(q), u, ref.s_r, ref.s_w, q).dtheta_rad[:, -1]
        return np.degrees(np.max(np.abs(spacing_error_rad(end))))

    assert worst_deg(own.u_m2) <= np.degrees(q.eps_theta_rad + own.tolerance[SPACING])
    assert np.max(np.abs(own.relative_rate_rad_s)) <= q.eps_omega_rad_s + own.tolerance[RATE]
    paper = solve_lp(build_problem(initial_state(p), p))
    assert worst_deg(paper.u_m2) > 5.0
    # the heavier, weaker satellites pay: the factors' plan sinks the fleet further
    assert own.predicted_drop_m > paper.predicted_drop_m


def test_factors_are_one_per_satellite_and_given_together():
    from validation.planners.sin2017.nlp import solve_nlp

    with pytest.raises(ValueError, match="together"):
        replace(P, drag_low=LOW)
    with pytest.raises(ValueError, match="one positive factor per satellite"):
        replace(P, drag_low=LOW[:4], drag_authority=AUTHORITY[:4])
    with pytest.raises(ValueError, match="identical satellites"):
        solve_nlp(replace(Q, n_steps=3), u_guess=np.full((5, 3), Q.area_min_m2))
    assert math.isclose(Q.drag_low[4], 1.1)
