"""NLP (CasADi + IPOPT) on the discrete nonlinear model: feasible, fast, and the 7.13 km story."""

import math
import time

import numpy as np
import pytest

from validation.planners.sin2017.lp import plan_open_loop
from validation.planners.sin2017.model import Sin2017Params, initial_state, propagate
from validation.planners.sin2017.mpc import run_mpc
from validation.planners.sin2017.nlp import solve_nlp

P5 = Sin2017Params(n_sat=5)


@pytest.fixture(scope="module")
def nlp5():
    t0 = time.perf_counter()
    res = solve_nlp(P5)
    return res, time.perf_counter() - t0


def test_nlp_n5_is_feasible_in_the_nonlinear_model_and_fast(nlp5):
    res, seconds = nlp5
    assert seconds < 60
    assert res.ipopt_status == "Solve_Succeeded"
    sim = propagate(initial_state(P5), res.u_m2, P5)
    dth, dw = sim.dtheta_rad[:, -1], sim.domega_rad_s[:, -1]
    spacing = (dth - np.roll(dth, -1)) - np.append(np.full(4, 2 * math.pi / 5), -8 * math.pi / 5)
    assert np.max(np.abs(spacing)) <= P5.eps_theta_rad * 1.01
    assert np.max(np.abs(dw - np.roll(dw, -1))) <= P5.eps_omega_rad_s
    assert res.feasible
    assert res.drop_m == pytest.approx(np.max(-sim.dr_m[:, -1]), abs=1e-6)


def test_nlp_beats_the_feasible_closed_loop(nlp5):
    # Same model, exact instead of frozen sensitivities: never worse than MPC's feasible answer.
    res, _ = nlp5
    assert res.drop_m < run_mpc(P5).final_drop_m


def test_nlp_answer_does_not_depend_on_the_initial_guess(nlp5):
    res, _ = nlp5
    other = solve_nlp(P5, u_guess=np.full((5, 71), P5.area_max_m2))
    assert other.drop_m == pytest.approx(res.drop_m, abs=1.0)


def test_dropping_the_rate_bound_reproduces_the_published_7_13_km():
    # fmincon's default absolute tolerance (1e-6) cannot see |D w| <= 1e-18 rad/s; without that
    # constraint our NLP lands on the recreation's 7.13 km, with rate errors just under 1e-6.
    res = solve_nlp(P5, enforce_rate=False)
    assert res.drop_m / 1e3 == pytest.approx(7.13, abs=0.015)
    assert not res.feasible
    assert 1e-8 < np.max(np.abs(res.relative_rate_rad_s)) < 1e-6
    assert res.drop_m < plan_open_loop(P5).predicted_drop_m


@pytest.mark.nightly
def test_nlp_scales_to_n105():
    p = Sin2017Params()
    res = solve_nlp(p)
    assert res.feasible
    assert res.drop_m < run_mpc(p).final_drop_m
