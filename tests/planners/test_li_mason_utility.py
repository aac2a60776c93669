"""Utilities (Li & Mason Eq 13, Figure 3) and total utility (Eq 12)."""

import math

import casadi as ca
import numpy as np
import pytest

from validation.planners.li_mason.utility import (
    RAD_S_TO_DEG_DAYS,
    HyperbolicTangentUtility,
    InverseParabolicUtility,
    LinearUtility,
    total_utility,
)

T = math.radians(20.0)
ALL = [HyperbolicTangentUtility(), LinearUtility(), InverseParabolicUtility()]


@pytest.mark.parametrize("f", ALL, ids=lambda f: f.name)
def test_eq13_endpoints(f):
    assert abs(f(0.0, T)) <= 0.01 * T
    assert f(T, T) == pytest.approx(T, rel=1e-12)


@pytest.mark.parametrize("f", ALL, ids=lambda f: f.name)
def test_increasing_up_to_target(f):
    theta = np.linspace(0, T, 201)
    assert np.all(np.diff(f(theta, T)) > 0)


def test_hbt_does_not_penalise_overshoot_and_saturates():
    f = HyperbolicTangentUtility()
    beyond = np.linspace(T, 3 * T, 50)
    assert np.all(np.diff(f(beyond, T)) >= 0)
    assert f(3 * T, T) <= f.f_max(T) and f(3 * T, T) == pytest.approx(f.f_max(T), rel=1e-6)
    assert f(0.5 * T, T) < 0.05 * T  # small separations have very little value
    assert f(0.9 * T, T) > 0.9 * T  # near the target, about the target's value


@pytest.mark.parametrize("f", [LinearUtility(), InverseParabolicUtility()], ids=lambda f: f.name)
def test_linear_and_parabola_penalise_overshoot(f):
    assert f(1.2 * T, T) < f(T, T)
    assert f.f_max(T) == T


def test_numpy_and_casadi_agree():
    x = ca.SX.sym("x")
    for f in ALL:
        fun = ca.Function("f", [x], [f(x, T, xp=ca)])
        for theta in (0.0, 0.3 * T, T, 1.4 * T):
            assert float(fun(theta)) == pytest.approx(float(f(np.array(theta), T)), rel=1e-12, abs=1e-15)


def test_total_utility_of_a_hand_computable_profile():
    """Linear utility (sharp corner), separations ramp 0 -> target over 10 days, hold to day 60,
    constant lifetime 300 days: per pair T*10/2 + T*50 and lifetime T*300, 4 pairs."""
    f = LinearUtility(corner_fraction=0.0)
    days = np.array([0.0, 2.5, 10.0, 35.0, 60.0])
    sep = np.tile(np.minimum(days / 10.0, 1.0) * T, (4, 1))
    result = total_utility(days * 86400, sep, 7668.0, f, T, lambda v: 300 * 86400.0)
    assert result.acquisition_deg_days == pytest.approx(4 * 20.0 * (5 + 50), rel=1e-12)
    assert result.lifetime_deg_days == pytest.approx(4 * 20.0 * 300, rel=1e-12)
    assert result.total_deg_days == pytest.approx(4 * 20.0 * 355, rel=1e-12)
    assert RAD_S_TO_DEG_DAYS == pytest.approx(180 / math.pi / 86400)
