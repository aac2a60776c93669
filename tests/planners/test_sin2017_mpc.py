"""Shrinking-horizon MPC: relaxations recorded, feasibility judged on the plant's final state."""

import math
from dataclasses import replace

import numpy as np
import pytest

from validation.planners.sin2017.model import (
    FleetState,
    Sin2017Params,
    initial_state,
    plant_step,
    propagate,
)
from validation.planners.sin2017.mpc import discrete_plant, run_mpc

P5 = Sin2017Params(n_sat=5)


def _meets(p, dtheta, domega):
    """Independent check of the terminal constraints (np.roll, not the package's D)."""
    n = p.n_sat
    spacing = (dtheta - np.roll(dtheta, -1)) - np.append(np.full(n - 1, 2 * math.pi / n),
                                                         -2 * math.pi * (n - 1) / n)
    rate = domega - np.roll(domega, -1)
    return (np.max(np.abs(spacing)) <= p.eps_theta_rad * 1.01
            and np.max(np.abs(rate)) <= p.eps_omega_rad_s * 1.01 + 1e-21)


@pytest.fixture(scope="module")
def mpc5():
    return run_mpc(P5)


def test_mpc_n5_meets_the_hard_constraints(mpc5):
    assert mpc5.feasible
    assert _meets(P5, mpc5.dtheta_rad[:, -1], mpc5.domega_rad_s[:, -1])
    assert mpc5.u_m2.min() >= P5.area_min_m2 and mpc5.u_m2.max() <= P5.area_max_m2
    assert [d.horizon for d in mpc5.days] == list(range(71, 0, -1))


def test_mpc_n5_drop_near_published_8_06_km(mpc5):
    # Andenmatten 2018: 8.06 km. Dual simplex gives 8.12 km: the daily LPs have many optimal
    # solutions and the closed loop depends on which one is applied (see the IPM test).
    assert mpc5.final_drop_m / 1e3 == pytest.approx(8.06, abs=0.1)
    assert mpc5.final_drop_m > 7.94e3  # closed loop pays for correcting the model error


def test_mpc_n5_interior_point_reproduces_8_06_km():
    res = run_mpc(P5, lp_method="highs-ipm")
    assert res.feasible
    assert res.final_drop_m / 1e3 == pytest.approx(8.06, abs=0.01)


def test_mpc_records_relaxed_days_and_reports_infeasible():
    p = P5.with_edges(duration_days=10)  # 288 deg of spread cannot happen in 10 days
    res = run_mpc(p)
    assert res.relaxed_days == list(range(10))
    assert all(d.max_slack_spacing_deg > 100 for d in res.days[:1])
    assert not res.feasible
    assert not _meets(p, res.dtheta_rad[:, -1], res.domega_rad_s[:, -1])


def test_a_plant_that_breaks_the_constraints_is_not_reported_feasible():
    # every daily LP is solvable, but the plant misbehaves after the last command
    calls = []

    def kicked_plant(state, u, p, day):
        calls.append(day)
        new = plant_step(state, u, p)
        if day == p.n_steps - 1:
            new = replace(new, dtheta_rad=new.dtheta_rad + np.array([1e-3, 0, 0, 0, 0]))
        return new

    res = run_mpc(P5, plant=kicked_plant)
    assert calls == list(range(71))
    assert not res.feasible
    assert not _meets(P5, res.dtheta_rad[:, -1], res.domega_rad_s[:, -1])


def test_recorded_history_is_the_plant_trajectory(mpc5):
    sim = propagate(initial_state(P5), mpc5.u_m2, P5)
    np.testing.assert_allclose(mpc5.dr_m, sim.dr_m, rtol=0, atol=1e-6)
    np.testing.assert_allclose(mpc5.dtheta_rad, sim.dtheta_rad, rtol=0, atol=1e-12)


def test_a_plant_reporting_absolute_states_works_like_the_default(mpc5):
    # an Orekit replay will hand back absolute r, w, theta; the loop must rebase them correctly
    def absolute_plant(state, u, p, day):
        new = discrete_plant(state, u, p, day)
        return FleetState.from_absolute(new.r_m, new.omega_rad_s, new.theta_rad, new.elapsed_s)

    res = run_mpc(P5, plant=absolute_plant)
    assert res.final_drop_m == pytest.approx(mpc5.final_drop_m, abs=1.0)
    np.testing.assert_allclose(res.final_spacing_error_rad, mpc5.final_spacing_error_rad,
                               atol=1e-6)


@pytest.mark.nightly
def test_mpc_n105_relaxes_the_first_days_then_meets_the_constraints():
    p = Sin2017Params()
    res = run_mpc(p)
    first = res.days[0]
    assert first.relaxed and first.max_slack_spacing_deg > 0.5  # the open-loop LP is infeasible
    assert res.feasible == _meets(p, res.dtheta_rad[:, -1], res.domega_rad_s[:, -1])
    assert res.feasible
    # recreation: 11.16 km; Sin 2017: 10.71 km
    assert res.final_drop_m / 1e3 == pytest.approx(11.16, abs=0.1)
