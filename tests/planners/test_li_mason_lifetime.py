"""Lifetime model L(v) = c1 exp(c2 v) (Li & Mason Figure 1)."""


import numpy as np
import pytest

from validation.planners.li_mason.lifetime import (
    LifetimeModel,
    analytic_lifetime_samples,
    fit_lifetime,
)
from validation.planners.li_mason.taylor import PhasingProblem, speed_rate
from validation.reports.li_mason_2014 import plot_lifetime_figure


def test_fit_recovers_synthetic_constants():
    v = np.linspace(7640, 7700, 7)
    c1, c2 = 3.0e110, -0.0333
    got1, got2 = fit_lifetime(v, c1 * np.exp(c2 * v))
    assert got2 == pytest.approx(c2, rel=1e-9)
    assert got1 == pytest.approx(c1, rel=1e-6)


def test_default_constants_are_the_fit_to_the_analytic_model():
    model = LifetimeModel.from_samples(*analytic_lifetime_samples())
    assert LifetimeModel().c2_s_per_m == pytest.approx(model.c2_s_per_m, rel=1e-9)
    assert LifetimeModel().c1_s == pytest.approx(model.c1_s, rel=1e-6)


def test_lifetime_is_consistent_with_the_planner_dynamics():
    """Flying nominal area for a day should use up about a day of lifetime (dL/dt = -1)."""
    problem = PhasingProblem()
    sc = problem.spacecraft
    model = LifetimeModel()
    v0 = problem.initial_speed_m_s
    dv_dt = speed_rate(v0, sc.area_min_m2, 2.5e-12, sc.drag_coefficient, sc.mass_kg)
    assert model.c2_s_per_m * model(v0) * dv_dt == pytest.approx(-1.0, abs=0.02)
    assert 200 < model(v0) / 86400 < 400  # a 3U CubeSat at 400 km lives about a year


def test_figure_is_written(tmp_path):
    v, life = analytic_lifetime_samples()
    path = plot_lifetime_figure(v, life, LifetimeModel(), tmp_path / "fig1.png")
    assert path.stat().st_size > 10_000
