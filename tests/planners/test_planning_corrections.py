"""Planning-model corrections (issue #17 item 3): co-rotating atmosphere, J2 drift, J2 mean start.

Physics against independent computations (numerical orbit averages, Vallado's secular rates,
numerical quadrature), the options-off behaviour bit for bit against the code before the options
(commit 66eaf30), and the planners' targets met in their own corrected models.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.special import ellipe

from validation.config.constants import EARTH_MU_M3_S2 as MU
from validation.config.constants import WGS84_EQUATORIAL_RADIUS_M as R_E
from validation.config.errors import InputError
from validation.planners.corrections import (
    J2_EARTH,
    OMEGA_EARTH_RAD_S,
    corotation_drag_factor,
    j2_arglat_rate_rad_s,
    j2_drift_gradient_factor,
    j2_mean_semi_major_axis_m,
)
from validation.planners.li_mason.optimal_control import _dynamics
from validation.planners.li_mason.sbb import plan_from_times, solve_times
from validation.planners.li_mason.taylor import (
    PhasingProblem,
    eq4_phase_j2,
    eq4_speed,
    propagate,
)
from validation.planners.li_mason.utility import HyperbolicTangentUtility
from validation.planners.registry import planner_options
from validation.planners.sin2017 import model as sin_model
from validation.planners.sin2017.lp import plan_open_loop

DEG = math.pi / 180


def numerical_corotation_factor(radius_m, inclination_rad, omega_earth=OMEGA_EARTH_RAD_S, k=20000):
    """<-|v_rel| v_rel . v^> / v^2 over one circular orbit, from position and velocity vectors."""
    v = math.sqrt(MU / radius_m)
    u = np.linspace(0.0, 2 * math.pi, k, endpoint=False)
    ci, si = math.cos(inclination_rad), math.sin(inclination_rad)
    # ascending node on x; position and velocity in the inertial frame
    r_vec = radius_m * np.stack([np.cos(u), ci * np.sin(u), si * np.sin(u)], axis=1)
    v_vec = v * np.stack([-np.sin(u), ci * np.cos(u), si * np.cos(u)], axis=1)
    w = np.array([0.0, 0.0, omega_earth])
    v_rel = v_vec - np.cross(w, r_vec)
    along = np.einsum("ij,ij->i", v_rel, v_vec / v)
    return float(np.mean(np.linalg.norm(v_rel, axis=1) * along) / v**2)


@pytest.mark.parametrize("altitude_km, inclination_deg", [
    (400, 51.6), (475 - 7.137, 90), (200, 0), (1000, 98.0), (600, 135.0), (350, 28.5)])
def test_corotation_factor_is_the_orbit_average_of_the_along_track_drag(altitude_km, inclination_deg):
    r = R_E + altitude_km * 1e3
    i = inclination_deg * DEG
    closed = corotation_drag_factor(math.sqrt(MU / r), r, i)
    # the mean of a smooth periodic function on a uniform grid is spectrally accurate
    assert closed == pytest.approx(numerical_corotation_factor(r, i), rel=1e-12)


def test_corotation_factor_limits():
    r = R_E + 400e3
    v = math.sqrt(MU / r)
    wr_v = OMEGA_EARTH_RAD_S * r / v
    # equatorial: the air moves along track, v_rel = v - w r exactly
    assert corotation_drag_factor(v, r, 0.0) == pytest.approx((1 - wr_v) ** 2, rel=1e-15)
    # retrograde equatorial: head wind
    assert corotation_drag_factor(v, r, math.pi) == pytest.approx((1 + wr_v) ** 2, rel=1e-15)
    # polar: no along-track wind, only the cross wind w r cos u: (2/pi) E(-m)
    assert corotation_drag_factor(v, r, math.pi / 2) == pytest.approx(
        2 / math.pi * ellipe(-wr_v**2), rel=1e-14)
    # no rotation: the planners' model
    assert corotation_drag_factor(v, r, 51.6 * DEG, omega_earth_rad_s=0.0) == 1.0
    # the lead's first-order estimate at 400 km, 51.6 deg, and the cos^2 u term on top
    first = (1 - wr_v * math.cos(51.6 * DEG)) ** 2
    f = corotation_drag_factor(v, r, 51.6 * DEG)
    assert first == pytest.approx(0.9215, abs=1e-4)
    assert f == pytest.approx(0.9222, abs=1e-4)
    assert f / first - 1 == pytest.approx(
        (wr_v * math.sin(51.6 * DEG)) ** 2 / (4 * (1 - wr_v * math.cos(51.6 * DEG)) ** 2), rel=2e-3)


@pytest.mark.parametrize("altitude_km, inclination_deg", [(400, 51.6), (468, 90), (800, 63.4), (300, 0)])
def test_j2_arglat_rate_is_vallado_perigee_plus_mean_anomaly_rate(altitude_km, inclination_deg):
    a = R_E + altitude_km * 1e3
    i = inclination_deg * DEG
    n = math.sqrt(MU / a**3)
    e, p = 0.0, a  # circular: p = a (1 - e^2)
    # Vallado 4th ed. Eqs 9-41 (argument of perigee) and 9-42 (mean anomaly), secular J2
    omega_dot = 3 * n * J2_EARTH * R_E**2 * (4 - 5 * math.sin(i) ** 2) / (4 * p**2)
    m_dot = n + 3 * n * J2_EARTH * R_E**2 * math.sqrt(1 - e**2) * (2 - 3 * math.sin(i) ** 2) / (4 * p**2)
    assert j2_arglat_rate_rad_s(a, i) == pytest.approx(omega_dot + m_dot, rel=1e-14)


@pytest.mark.parametrize("altitude_km, inclination_deg", [(400, 51.6), (468, 90), (300, 0)])
def test_j2_drift_gradient_is_the_derivative_of_the_rate(altitude_km, inclination_deg):
    a = R_E + altitude_km * 1e3
    i = inclination_deg * DEG
    h = 10.0  # m; central difference, error ~ h^2 / a^2
    numeric = (j2_arglat_rate_rad_s(a + h, i) - j2_arglat_rate_rad_s(a - h, i)) / (2 * h)
    dn_da = -1.5 * math.sqrt(MU / a**3) / a
    assert numeric == pytest.approx(dn_da * j2_drift_gradient_factor(a, i), rel=1e-8)
    # and it is a J2-sized change: 1e-3 .. 1e-2
    assert 1e-3 < abs(j2_drift_gradient_factor(a, i) - 1) < 1.2e-2


def test_j2_mean_start_is_the_short_period_term_of_a():
    a = R_E + 400e3
    # Kozai: a_osc - a_mean = (3/2) J2 R^2 / a sin^2 i cos 2u
    assert a - j2_mean_semi_major_axis_m(a, 51.6 * DEG, 0.0) == pytest.approx(5986.0, abs=1.0)
    assert a - j2_mean_semi_major_axis_m(6846e3, math.pi / 2, 0.0) + (6846e3 - a) == pytest.approx(
        9649.9, abs=0.1)
    assert j2_mean_semi_major_axis_m(a, 0.0, 0.3) == a
    assert j2_mean_semi_major_axis_m(a, 51.6 * DEG, math.pi / 4) == pytest.approx(a, abs=1e-9)


def test_eq4_phase_j2_is_the_integral_of_the_j2_rate():
    v0, area, rho, cd, m, i = 7668.56, 0.225, 2.5e-12, 2.2, 4.9, 51.6 * DEG
    t = 30 * 86400.0
    v = lambda s: float(eq4_speed(v0, s, area, rho, cd, m))  # noqa: E731
    rate = lambda s: j2_arglat_rate_rad_s(MU / v(s) ** 2, i) - v(s) ** 3 / MU  # noqa: E731
    numeric, _ = quad(rate, 0.0, t, epsabs=0, epsrel=1e-13, limit=200)
    assert eq4_phase_j2(v0, t, area, rho, cd, m, i) == pytest.approx(numeric, rel=1e-11)


# --- options: typed, bounded, default off ---------------------------------------------------

@pytest.mark.parametrize("method", ["li-mason-sbb", "li-mason-optimal", "sin2017-lp", "sin2017-mpc", "sin2017-nlp"])
def test_options_default_off_and_take_only_booleans(method):
    opts = planner_options(method, {})
    assert (opts["corotating_atmosphere"], opts["j2_drift"], opts["j2_mean_start"]) == (False, False, False)
    assert planner_options(method, {"j2_drift": True})["j2_drift"] is True
    for bad in (1, 0, "yes", 1.0, None):
        with pytest.raises(InputError, match="planner.options.corotating_atmosphere"):
            planner_options(method, {"corotating_atmosphere": bad})


# --- options off: bit for bit the code before them (66eaf30) ---------------------------------

SBB_T1_S = 251276.60911602576  # today's SBB/HBT optimum (runs/nightly baseline's plan)
HEAD_STARTS_S = [0.0, 505798.38688398135, 1011433.3842063664, 1516905.0915200857, 2022213.6053522753]
HEAD_DURATIONS_S = [251276.60911602576, 251276.60369479418, 251276.60124005977,
                    251276.6004588919, 251276.60041694998]
HEAD_SEPARATIONS_RAD = [0.3490657897827987, 0.3490658286109465, 0.3490658471346251, 0.3490658535502007]
HEAD_XDOT = [0.04897765051062597, 0.12340268155849939, 0.2970730039020408, 0.17303980185084655,
             0.09861468832313963, -253.59909697862162, -253.6156319697679, -253.63216750175013,
             -253.64870357186535, 30.203037149474287]


def test_options_off_sbb_times_and_taylor_trajectory_are_unchanged():
    problem = PhasingProblem()
    times = solve_times(problem, SBB_T1_S)
    assert times.starts_s.tolist() == HEAD_STARTS_S
    assert times.durations_s.tolist() == HEAD_DURATIONS_S
    traj = plan_from_times(times, problem, "hbt").trajectory(problem)
    assert traj.separations_rad[:, -1].tolist() == HEAD_SEPARATIONS_RAD


def test_options_off_optimal_control_dynamics_are_unchanged():
    f = _dynamics(PhasingProblem(), HyperbolicTangentUtility())
    x = np.concatenate([np.linspace(0, 1e-3, 5), [5, 10, 15, 20], [3.0]])
    u = np.array([0, 0.3, 1, 0.5, 0.2])
    assert np.asarray(f(x, u)).ravel().tolist() == HEAD_XDOT


def test_options_off_sin2017_lp_is_unchanged():
    p = sin_model.Sin2017Params().with_edges(n_sat=5, duration_days=71, altitude0_m=6846e3 - 6371e3)
    lp = plan_open_loop(p)
    assert lp.predicted_drop_m == 7941.938476295308
    assert float(lp.u_m2.sum()) == 31.979483777495062


# --- options on: the models move as derived ---------------------------------------------------

def test_taylor_model_with_corrections_scales_drag_by_f_and_drift_by_g():
    base = PhasingProblem(n_sat=2)
    on = PhasingProblem(n_sat=2, corotating_atmosphere=True, j2_drift=True)
    v0 = base.initial_speed_m_s
    r0 = MU / v0**2
    breaks, areas = np.array([0.0, 86400.0]), np.array([[0.225], [0.0371]])
    t_base = propagate(base, breaks, areas, 86400.0)
    t_on = propagate(on, breaks, areas, 86400.0)
    f = corotation_drag_factor(v0, r0, on.inclination_rad)
    g = j2_drift_gradient_factor(r0, on.inclination_rad)
    dv_base = t_base.speed_m_s[:, -1] - v0
    dv_on = t_on.speed_m_s[:, -1] - v0
    np.testing.assert_allclose(dv_on / dv_base, f, rtol=1e-4)  # F moves with v by ~1e-6 a day
    sep_base = t_base.separations_rad[0, -1]
    sep_on = t_on.separations_rad[0, -1]
    assert sep_on / sep_base == pytest.approx(f * g, rel=1e-4)
    # the common phase advances at the J2 secular rate
    assert t_on.mean_motion_rad_s[1, 0] == pytest.approx(j2_arglat_rate_rad_s(r0, on.inclination_rad), rel=1e-14)


def test_sin2017_sensitivities_with_corrections():
    p = sin_model.Sin2017Params(n_sat=5)
    q = sin_model.Sin2017Params(n_sat=5, corotating_atmosphere=True, j2_drift=True)
    r = p.r0_m
    s_r0, s_w0 = sin_model.drag_sensitivities(r, p.omega0_rad_s, 1e-12, p)
    s_r1, s_w1 = sin_model.drag_sensitivities(r, q.omega0_rad_s, 1e-12, q)
    f = corotation_drag_factor(math.sqrt(MU / r), r, q.inclination_rad, q.omega_earth_rad_s)
    # polar: the published first-order factor is 1, the co-rotation adds M(beta^2) = 1.0011
    assert s_r1 / s_r0 == pytest.approx(f, rel=1e-12)
    assert f == pytest.approx(1.0011, abs=1e-4)
    assert s_w1 / s_w0 == pytest.approx(f * j2_drift_gradient_factor(r, q.inclination_rad), rel=1e-12)
    assert q.omega0_rad_s == pytest.approx(j2_arglat_rate_rad_s(r, q.inclination_rad), rel=1e-14)


def test_sin2017_constant_density_option():
    p = sin_model.Sin2017Params(n_sat=2, density_constant_kg_m3=5.9616e-13)
    np.testing.assert_array_equal(p.density_kg_m3(np.array([400e3, 475e3])), [5.9616e-13] * 2)
    assert sin_model.Sin2017Params().density_kg_m3(475e3) == pytest.approx(5.9616e-13, rel=1e-5)


def test_sin2017_lp_with_corrections_meets_its_ring_in_its_own_model():
    p = sin_model.Sin2017Params().with_edges(
        n_sat=5, duration_days=71, altitude0_m=6846e3 - 6371e3, corotating_atmosphere=True,
        j2_drift=True, density_constant_kg_m3=5.9616e-13)
    lp = plan_open_loop(p)
    assert np.max(np.abs(lp.spacing_error_rad)) <= p.eps_theta_rad * 1.01
    # in constant density the frozen sensitivities miss only their r-dependence (S^W ~ r^-2 moves
    # by ~0.2 % over the 8 km spent): 0.22 deg in the nonlinear model, not the 6-20 deg of the
    # Harris-Priester gradient (reports/planning_model.md)
    sim = sin_model.propagate(sin_model.initial_state(p), lp.u_m2, p)
    err = sin_model.spacing_error_rad(sim.dtheta_rad[:, -1])
    assert np.degrees(np.max(np.abs(err))) < 0.3


def test_sbb_with_corrections_meets_the_target_in_its_own_model():
    problem = PhasingProblem(corotating_atmosphere=True, j2_drift=True, initial_altitude_m=394e3)
    t1 = 3.25 * 86400.0
    times = solve_times(problem, t1)
    traj = plan_from_times(times, problem, "hbt").trajectory(problem)
    np.testing.assert_allclose(np.degrees(traj.separations_rad[:, -1]), 20.0, atol=1e-5)
    assert np.ptp(traj.speed_m_s[:, -1]) < 1e-6
    # the same plan in the paper's model overshoots by 1 / (F G): the compensation the replay needs
    paper = PhasingProblem(initial_altitude_m=394e3)
    v0 = paper.initial_speed_m_s
    fg = (corotation_drag_factor(v0, MU / v0**2, paper.inclination_rad)
          * j2_drift_gradient_factor(MU / v0**2, paper.inclination_rad))
    over = plan_from_times(times, problem, "hbt").trajectory(paper).separations_rad[:, -1]
    np.testing.assert_allclose(np.degrees(over), 20.0 / fg, rtol=2e-3)


def test_exact_solutions_with_corrections_follow_the_optimal_control_model():
    """What planned_states integrates between optimal-control nodes (Eq 4 with rho F(v0), the
    J2 phase integral) against an RK4 of the corrected CasADi dynamics over two days."""
    import casadi as ca

    from validation.planners.li_mason.optimal_control import (
        SPEED_SCALE_M_S,
        TIME_SCALE_S,
        _rk4_interval,
    )
    from validation.planners.li_mason.taylor import eq4_phase

    problem = PhasingProblem(n_sat=2, corotating_atmosphere=True, j2_drift=True)
    step = _rk4_interval(_dynamics(problem, HyperbolicTangentUtility()), 64)
    dt = 2 * 86400.0
    x1 = np.asarray(step(ca.DM.zeros(4), ca.DM([1.0, 0.0]), dt / TIME_SCALE_S)).ravel()
    sc, v0 = problem.spacecraft, problem.initial_speed_m_s
    areas = np.array([sc.area_max_m2, sc.area_min_m2])
    model = (2.5e-12 * problem.drag_factor(v0), sc.drag_coefficient, sc.mass_kg)
    speeds = eq4_speed(v0, dt, areas, *model)
    phases = eq4_phase(v0, dt, areas, *model) + eq4_phase_j2(v0, dt, areas, *model,
                                                              problem.inclination_rad)
    # F is held at v0 over the interval (it moves by ~4e-5 of itself in two days at maximum area)
    np.testing.assert_allclose(speeds - v0, SPEED_SCALE_M_S * x1[:2], rtol=1e-4)
    assert np.degrees(phases[0] - phases[1]) == pytest.approx(x1[2], rel=1e-4)


def test_adapters_pass_the_options_and_the_mean_start():
    from validation import load_scenario
    from validation.planners.adapters import li_mason_problem
    from validation.planners.sin2017.adapter import sin2017_params

    scenarios = Path(__file__).resolve().parents[2] / "scenarios"
    paper, _ = li_mason_problem(load_scenario(scenarios / "li_mason_2014_sbb_hbt.yaml")[0])
    landing, _ = li_mason_problem(load_scenario(scenarios / "li_mason_2014_sbb_hbt_landing.yaml")[0])
    assert (paper.corotating_atmosphere, paper.j2_drift, paper.initial_altitude_m) == (False, False, 400e3)
    assert landing.corotating_atmosphere and landing.j2_drift
    assert paper.initial_altitude_m - landing.initial_altitude_m == pytest.approx(5986.0, abs=1.0)
    p, _ = sin2017_params(load_scenario(scenarios / "sin_2017_n5_lp.yaml")[0])
    q, _ = sin2017_params(load_scenario(scenarios / "sin_2017_n5_lp_landing.yaml")[0])
    assert p.density_constant_kg_m3 is None and not (p.corotating_atmosphere or p.j2_drift)
    assert q.density_constant_kg_m3 == 5.9616e-13 and q.corotating_atmosphere and q.j2_drift
    assert p.r0_m - q.r0_m == pytest.approx(9649.85, abs=0.01)
