"""Mean elements remove the short-period terms of the zonals the truth has, and no others
(issue #13 item 12): the altitude-drop metric is the drop of the mean semi-major axis."""

import copy
import importlib
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from conftest import BASE_SCENARIO

from validation import load_run, metrics
from validation.config.scenario import parse_scenario
from validation.orekit.sampling import COLUMNS, make_sampler
from validation.runs.specs import density_spec

replay_module = importlib.import_module("validation.runs.replay")


def _scenario(degree: int, days: float, step_s: float):
    doc = copy.deepcopy(BASE_SCENARIO)
    doc.update(duration_days=days, sample_step_s=step_s, schedule={"kind": "nominal"},
               fleet={"count": 1, "orbit": {"altitude_km": 400, "inclination_deg": 51.6}})
    doc["truth"] = {"gravity": {"degree": degree, "order": 0}, "srp": {"enabled": False},
                    "third_bodies": {"sun": False, "moon": False},
                    "density": {"mode": "constant", "rho_kg_m3": 2.5e-12}}
    return parse_scenario(doc)


def _propagate(scenario, with_drag: bool, monkeypatch, *, compiled=None, mean_degree=None):
    """propagate_satellite's rows, its sampler told the truth's gravity degree (or `mean_degree`)
    as replay.py's call site passes it."""
    from validation.config.schedule import resolve_profiles
    from validation.orekit.atmosphere import build_atmosphere
    from validation.orekit.forces import environment

    degree = scenario.truth.gravity.degree if mean_degree is None else mean_degree

    def sampler(is_compiled, epoch, frame, earth, atmosphere, utc, rows, *_):
        return make_sampler(is_compiled if compiled is None else compiled, epoch, frame, earth,
                            atmosphere, utc, rows, degree)

    monkeypatch.setattr(replay_module, "make_sampler", sampler)
    env = environment()
    atmosphere = build_atmosphere(density_spec(scenario.truth.density[0]), env.earth) if with_drag else None
    profile = resolve_profiles(scenario, Path("."))[0]
    return replay_module.propagate_satellite(scenario, 0, profile, atmosphere, env), env


def _column(values, name):
    return values[:, COLUMNS.index(name)]


def test_point_mass_drag_decay_is_reported_as_the_analytic_drop(orekit, monkeypatch):
    """Circular orbit, constant co-rotating density, point-mass gravity: per revolution
    da/dt = -rho B sqrt(mu a) (1 - w r cos i / v)^2, B = C_D A / m (the along-track drag of the
    wind relative to the rotating atmosphere, v . v_rel = v^2 (1 - w r cos i / v)). The cross
    term |w x r|^2 varies with latitude and is left out: it changes |v_rel|^2 by at most
    (w r / v)^2 = 0.4 %, which with the 5e-5 change of a over two days bounds the error."""
    scenario = _scenario(0, days=2, step_s=600)
    values, env = _propagate(scenario, True, monkeypatch)
    traj = pd.DataFrame({"elapsed_s": _column(values, "elapsed_s"), "satellite": "sat0",
                         "sat_index": 0, "sma_mean_km": _column(values, "sma_mean_m") / 1e3})
    reported_m = float(metrics.altitude_drop_km(traj).iloc[0]) * 1e3

    from org.orekit.utils import Constants

    sc, mu = scenario.spacecraft, env.mu_m3_s2
    a_m = _column(values, "sma_m")[0]
    v_m_s = math.sqrt(mu / a_m)
    wr_over_v = Constants.WGS84_EARTH_ANGULAR_VELOCITY * a_m / v_m_s
    corotation = (1.0 - wr_over_v * math.cos(math.radians(scenario.fleet.orbit.inclination_deg))) ** 2
    rate_m_s = (scenario.truth.density[0].rho_kg_m3 * sc.drag_coefficient * sc.area_nominal_m2
                / sc.mass_kg * math.sqrt(mu * a_m) * corotation)
    analytic_m = rate_m_s * scenario.duration_days * 86400.0
    assert reported_m > 0
    assert reported_m == pytest.approx(analytic_m, rel=wr_over_v ** 2)


def test_point_mass_mean_elements_are_the_osculating_ones(orekit, monkeypatch):
    scenario = _scenario(1, days=0.2, step_s=600)
    values, _ = _propagate(scenario, False, monkeypatch)
    np.testing.assert_allclose(_column(values, "sma_mean_m"), _column(values, "sma_m"), rtol=0, atol=1e-6)
    np.testing.assert_allclose(np.unwrap(_column(values, "arglat_mean_rad")),
                               np.unwrap(_column(values, "arglat_osc_rad")), rtol=0, atol=1e-9)


def test_j2_only_truth_mean_sma_scatters_less_with_only_j2_removed(orekit, monkeypatch):
    """Without drag a J2 field conserves the mean semi-major axis; what the mean a still swings
    by is the conversion's error. Eckstein-Hechler's own (second order in J2) is ~40 m peak to
    peak; also removing J3...J6 terms the truth does not have adds the J3 short-period term
    (~a J3 (R/a)^3 = 14 m amplitude): 68 m measured."""
    scenario = _scenario(2, days=1, step_s=120)
    matched, _ = _propagate(scenario, False, monkeypatch)
    j2_to_j6, _ = _propagate(scenario, False, monkeypatch, mean_degree=6)
    scatter_matched_m = np.ptp(_column(matched, "sma_mean_m"))
    scatter_j2_to_j6_m = np.ptp(_column(j2_to_j6, "sma_mean_m"))
    assert scatter_matched_m < 0.8 * scatter_j2_to_j6_m


@pytest.mark.parametrize("degree", [0, 2])
def test_java_and_python_samplers_agree_bit_for_bit_below_degree_6(orekit, monkeypatch, degree):
    if not orekit.compiled_helpers:
        pytest.skip("no javac: only the Python sampler exists here")
    scenario = _scenario(degree, days=0.2, step_s=300)
    java, _ = _propagate(scenario, True, monkeypatch, compiled=True)
    python, _ = _propagate(scenario, True, monkeypatch, compiled=False)
    np.testing.assert_array_equal(java, python)
    assert not np.isnan(_column(java, "sma_mean_m")).any()


def test_a_replay_hands_the_truths_degree_to_the_sampler(orekit, tmp_path):
    """End to end, without injecting the degree: replay.py's call site passes it on, so a
    point-mass run reports the drag decay (+0.345 km in two days), not -4.98 km."""
    scenario = _scenario(0, days=2, step_s=600)
    run = load_run(replay_module.replay(scenario, Path("."), tmp_path / "pm"))
    drop_km = run.metrics["constant"]["max_altitude_drop_km"]
    assert drop_km == pytest.approx(0.345, abs=0.002)
