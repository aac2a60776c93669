"""Open-loop LP: constraints met (checked outside the LP), infeasibility reported, published drop."""

import math

import numpy as np
import pytest

from validation.config.errors import InfeasiblePlan
from validation.planners.sin2017.lp import (
    FEASIBILITY_RTOL,
    RATE,
    SPACING,
    InfeasibleLP,
    bisect_boundary,
    build_problem,
    min_spacing_error_rad,
    plan_open_loop,
    smallest_feasible_eps_theta_deg,
    solve_soft_lp,
)
from validation.planners.sin2017.model import (
    Sin2017Params,
    initial_state,
    min_area_reference,
    predict_terminal,
    terminal_coefficients,
)

P5 = Sin2017Params(n_sat=5)


def _independent_terminal(p, u):
    """Terminal deviations recomputed with plain numpy, not through the LP's matrices."""
    s0 = initial_state(p)
    ref = min_area_reference(s0, p.n_steps, p)
    dr, dw, dth = predict_terminal(s0, u, terminal_coefficients(ref.s_r, ref.s_w, p), p)
    spacing = (dth - np.roll(dth, -1)) - np.append(np.full(p.n_sat - 1, 2 * math.pi / p.n_sat),
                                                   -2 * math.pi * (p.n_sat - 1) / p.n_sat)
    rate = dw - np.roll(dw, -1)
    return dr, spacing, rate


@pytest.fixture(scope="module")
def plan5():
    return plan_open_loop(P5)


def test_lp_meets_every_constraint_within_solver_tolerance(plan5):
    u = plan5.u_m2
    assert u.shape == (5, 71)
    assert u.min() >= P5.area_min_m2 and u.max() <= P5.area_max_m2
    dr, spacing, rate = _independent_terminal(P5, u)
    assert np.max(np.abs(spacing)) <= P5.eps_theta_rad + plan5.tolerance[SPACING]
    assert np.max(np.abs(rate)) <= P5.eps_omega_rad_s + plan5.tolerance[RATE]
    # the tolerance handed back keeps even the 1e-18 rad/s bound meaningful
    assert plan5.tolerance[RATE] <= FEASIBILITY_RTOL * P5.eps_omega_rad_s * 1.0001
    assert plan5.predicted_drop_m == pytest.approx(np.max(-dr), abs=1e-6)
    assert plan5.status == 0


def test_n5_open_loop_drop_matches_published_7_94_km(plan5):
    # Andenmatten et al. 2018, Sect. 5.4: "the linear open-loop had a drop of 7.94 km"
    assert plan5.predicted_drop_m / 1e3 == pytest.approx(7.94, abs=0.01)


def test_spreading_is_not_free(plan5):
    # the drop exceeds the all-minimum-area decay (~3.27 km) and stays below all-maximum (~23 km)
    assert 3.3e3 < plan5.predicted_drop_m < 23e3


def test_short_horizon_tight_tolerance_is_reported_infeasible():
    p = P5.with_edges(duration_days=3, eps_theta_deg=0.01)
    with pytest.raises(InfeasibleLP) as info:
        plan_open_loop(p)
    exc = info.value
    assert isinstance(exc, InfeasiblePlan)
    assert exc.family == SPACING and "spacing" in str(exc)
    assert exc.min_eps_theta_rad > p.eps_theta_rad


def test_min_eps_theta_agrees_with_bisection():
    p = P5.with_edges(duration_days=10)
    direct = math.degrees(min_spacing_error_rad(build_problem(initial_state(p), p)))
    bisected = smallest_feasible_eps_theta_deg(p, hi_deg=400.0, tol_deg=1e-3)
    assert direct == pytest.approx(bisected, abs=2e-3)
    assert 200 < direct < 288  # 10 days cannot spread 5 satellites over 288 deg


def test_soft_lp_equals_hard_lp_when_feasible(plan5):
    soft = solve_soft_lp(build_problem(initial_state(P5), P5))
    assert not soft.relaxed
    assert soft.predicted_drop_m == pytest.approx(plan5.predicted_drop_m, abs=1e-3)


def test_soft_lp_reports_the_relaxation_it_needed():
    p = P5.with_edges(duration_days=10)
    prob = build_problem(initial_state(p), p)
    soft = solve_soft_lp(prob)
    needed = min_spacing_error_rad(prob) - p.eps_theta_rad
    assert soft.relaxed
    assert np.max(soft.slack_spacing_rad) == pytest.approx(needed, rel=1e-6)


def test_bisect_boundary_finds_the_edge_and_checks_its_ends():
    assert bisect_boundary(lambda x: x >= 0.3, 1.0, 0.0, tol=1e-6) == pytest.approx(0.3, abs=1e-6)
    assert bisect_boundary(lambda n: n <= 17, 2, 100, integer=True) == 17
    with pytest.raises(ValueError):
        bisect_boundary(lambda x: False, 1.0, 0.0, tol=1e-3)


def test_n105_t71_is_infeasible_at_0_1_deg():
    # The recreation's "11.55 km" came from a solver whose status was never checked; HiGHS
    # proves the LP infeasible and says by how much.
    p = Sin2017Params()
    with pytest.raises(InfeasibleLP) as info:
        plan_open_loop(p)
    e_min_deg = math.degrees(info.value.min_eps_theta_rad)
    assert 0.1 < e_min_deg < 2.0
    relaxed = plan_open_loop(p.with_edges(eps_theta_deg=e_min_deg * (1 + 1e-6)))
    # at the smallest feasible tolerance the drop is the recreation's 11.55 km
    assert relaxed.predicted_drop_m / 1e3 == pytest.approx(11.55, abs=0.01)


@pytest.mark.parametrize("n_sat, per_satellite", [(5, False), (105, True)])
def test_the_equilibration_is_diag_products_of_max_norms_bit_for_bit(n_sat, per_satellite):
    """`_ruiz` works on the stored entries for speed; it must give the factors of the plain
    definition (R <- R / sqrt(row max), C <- C / sqrt(col max), A <- diag A diag) exactly."""
    from dataclasses import replace

    import scipy.sparse as sp

    from validation.planners.sin2017.lp import _assemble, _ruiz

    p = Sin2017Params(n_sat=n_sat, n_steps=40, eps_omega_rad_s=1e-9)
    if per_satellite:
        rng = np.random.default_rng(1)
        p = replace(p, drag_low=tuple(rng.uniform(0.9, 1.1, n_sat)),
                    drag_authority=tuple(rng.uniform(0.4, 1.0, n_sat)))
    a = _assemble(build_problem(initial_state(p), p), spacing="soft", rate="soft",
                  objective="drop").a
    r, c = np.ones(a.shape[0]), np.ones(a.shape[1])
    work = abs(a).tocsr()
    for _ in range(12):
        dr = 1 / np.sqrt(work.max(axis=1).toarray().ravel())
        dc = 1 / np.sqrt(work.max(axis=0).toarray().ravel())
        r, c = r * dr, c * dc
        work = sp.diags(dr) @ work @ sp.diags(dc)
    got_r, got_c = _ruiz(a)
    np.testing.assert_array_equal(got_r, r)
    np.testing.assert_array_equal(got_c, c)
    assert np.max(np.abs(work)) == pytest.approx(1.0, rel=1e-2)  # equilibrated
