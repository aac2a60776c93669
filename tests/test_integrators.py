"""The integrator types beyond the default: each is the Hipparchus integrator it names, agrees
with a tight DormandPrince853 run within a bound derived from its own steps and tolerance, is
refused when unknown, and is part of what names a result (the digest and the run key)."""

import copy
import math
from pathlib import Path

import numpy as np
import pytest
import yaml
from conftest import BASE_SCENARIO

from validation.cli import main
from validation.config.scenario import parse_scenario
from validation.config.schedule import resolve_profiles
from validation.orekit.atmosphere import build_atmosphere
from validation.orekit.forces import environment
from validation.orekit.sampling import COLUMNS
from validation.runs.replay import propagate_satellite, run_key
from validation.runs.specs import density_specs

POSITION = [COLUMNS.index(c) for c in ("x_m", "y_m", "z_m")]
# DormandPrince853 in Cartesian state at 1e-8 m, 30 s steps at most: it ends within 5 mm of
# DormandPrince853 equinoctial at 1e-8 m / 10 s and of Gragg-Bulirsch-Stoer at 1e-8 m after the
# day of this case (measured), so the reference's own error is below REFERENCE_ERROR_M.
REFERENCE = {"orbit_type": "cartesian", "position_tolerance_m": 1e-8, "max_step_s": 30,
             "min_step_s": 1e-7}
REFERENCE_ERROR_M = 0.01
NAMES = {"dormand_prince_54": "Dormand-Prince 5 (4)", "higham_hall_54": "Higham-Hall 5(4)"}


def _doc(integrator: dict) -> dict:
    """One satellite, one day, the full truth model of the scenarios (10 x 10 gravity, SRP,
    Sun, Moon, constant density) and a six-hour high-drag span: two switches to step over."""
    doc = copy.deepcopy(BASE_SCENARIO)
    doc.update(fleet={"count": 1, "orbit": {"altitude_km": 400, "inclination_deg": 51.6}},
               sample_step_s=600)
    doc["truth"]["integrator"] = integrator
    return doc


class _StepCounter:
    """Counts the accepted integrator steps (an OrekitStepHandler)."""

    def __new__(cls):
        from jpype import JImplements, JOverride
        from org.orekit.propagation.sampling import OrekitStepHandler

        @JImplements(OrekitStepHandler)
        class Counter:
            steps = 0

            @JOverride
            def init(self, s0, t):
                pass

            @JOverride
            def handleStep(self, interpolator):
                self.steps += 1

            @JOverride
            def finish(self, state):
                pass

        return Counter()


def _propagate(integrator: dict):
    """(positions over the day, accepted steps, the scenario)."""
    sc = parse_scenario(_doc(integrator))
    env = environment()
    (profile,) = resolve_profiles(sc, Path("."))
    atmosphere = build_atmosphere(density_specs(sc)[0], env.earth)
    counter = _StepCounter()
    rows = propagate_satellite(sc, 0, profile, atmosphere, env, step_handlers=[counter])
    return rows[:, POSITION], counter.steps, sc


@pytest.fixture(scope="module")
def reference(orekit):
    return _propagate(REFERENCE)[0]


@pytest.mark.parametrize("integrator", [
    {"type": "dormand_prince_54"},
    {"type": "dormand_prince_54", "position_tolerance_m": 1e-5},  # the accuracy-matched setting
    {"type": "higham_hall_54"},
    {"type": "higham_hall_54", "orbit_type": "cartesian", "position_tolerance_m": 1e-5},
], ids=["dp54", "dp54-1e-5", "hh54", "hh54-cartesian-1e-5"])
def test_new_integrator_agrees_with_a_tight_dp853_run(orekit, reference, integrator):
    """The bound: each accepted step commits a local error of at most about the position
    tolerance (the step-size control keeps the scaled error estimate <= 1, and the propagated
    5th-order solution is more accurate than the estimate's 4th-order one). An error ε in
    position or the matching velocity changes the semi-major axis by at most ~2ε, which drifts
    along track by (3/2) n · 2ε · t; summed over N steps with no cancellation, after T:
    N · tol · (1 + 3 n T), with n T = 97.8 rad in a day at 400 km; plus the reference's own
    error. That is 24.8 m for DormandPrince54 at 1e-4 m (841 steps), 3.7 m at 1e-5 m (1,269),
    41 m and 19 m for the Higham-Hall cases; they end 2.3 m, 0.93 m, 0.34 m and 5 mm away
    (measured). Tolerances 100 times looser than configured (a mis-wiring) end 116 m away
    against a 12 m bound: the check fails."""
    from validation.config.timeutil import to_absolute_date
    from validation.orekit.propagation import initial_orbit
    from validation.orekit.propagation import integrator as make_integrator
    from validation.runs.specs import force_model_spec, member_orbit

    positions, steps, sc = _propagate(integrator)
    env = environment()
    built = make_integrator(force_model_spec(sc.truth).integrator, initial_orbit(
        member_orbit(sc, 0), to_absolute_date(sc.epoch_utc), env))
    assert built.getName() == NAMES[integrator["type"]]

    settings = sc.truth.integrator
    a = np.linalg.norm(positions[0])
    n_t = math.sqrt(env.mu_m3_s2 / a ** 3) * sc.duration_days * 86400
    bound = steps * settings.position_tolerance_m * (1 + 3 * n_t) + REFERENCE_ERROR_M
    error = np.linalg.norm(positions - reference, axis=1).max()
    assert positions.shape == reference.shape
    assert steps > 24 * 3600 / settings.max_step_s  # it stepped, more often than the cap forces
    assert error < bound, f"{error:.3f} m after a day, bound {bound:.3f} m ({steps} steps)"


def test_an_unknown_integrator_type_exits_2_naming_the_field(tmp_path, capsys):
    doc = _doc({"type": "runge_kutta_45"})
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(doc))
    for command in (["validate", str(path)], ["run", str(path), "--out", str(tmp_path / "out")]):
        assert main(command) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and err[0].startswith("dragval: error: truth.integrator.type"), err
        assert "dormand_prince_54" in err[0]  # the message lists the types there are
    assert not (tmp_path / "out").exists()


def test_the_integrator_type_changes_the_digest_and_the_run_key(orekit, tmp_path):
    kinds = ["dormand_prince_853", "dormand_prince_54", "higham_hall_54", "adams_moulton",
             "gragg_bulirsch_stoer"]
    scenarios = [parse_scenario(_doc({"type": k})) for k in kinds]
    assert len({s.digest() for s in scenarios}) == len(kinds)
    assert len({run_key(s, tmp_path).text() for s in scenarios}) == len(kinds)
    # the default spelled out is the default: naming it changes nothing
    assert scenarios[0].digest() == parse_scenario(_doc({})).digest()
