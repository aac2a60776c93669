"""Per-satellite spacecraft parameters (issue 19, item 2): each satellite flies its own mass
and C_D, which is what an ensemble disperses against; the fleet's others are untouched."""

import copy

import pytest
from conftest import BASE_SCENARIO

from validation.config.scenario import parse_scenario


def test_own_mass_and_drag_coefficient_scale_the_decay_as_rho_cd_a_over_m(tmp_path, orekit):
    from validation.runs.folder import load_run
    from validation.runs.replay import replay

    doc = copy.deepcopy(BASE_SCENARIO)
    doc.update(name="own_spacecraft", sample_step_s=600, schedule={"kind": "nominal"})
    # point-mass gravity and no SRP: drag alone changes the semi-major axis
    doc["truth"] = {"density": {"mode": "constant"}, "gravity": {"degree": 0, "order": 0},
                    "srp": {"enabled": False}}
    doc["fleet"] = {"orbit": {"altitude_km": 400, "inclination_deg": 51.6}, "satellites": [
        {"name": "plain"}, {"name": "heavy", "spacecraft": {"mass_kg": 9.8}},
        {"name": "draggy", "spacecraft": {"drag_coefficient": 3.3}}]}
    run = load_run(replay(parse_scenario(doc), tmp_path, tmp_path / "run"))
    sma = run.trajectories.pivot(index="elapsed_s", columns="satellite", values="sma_km")
    drop = sma.iloc[0] - sma.iloc[-1]
    # da/dt = -rho C_D A / m sqrt(mu a): twice the mass halves it, 1.5 C_D raises it by half
    assert drop["heavy"] / drop["plain"] == pytest.approx(0.5, rel=2e-3)
    assert drop["draggy"] / drop["plain"] == pytest.approx(1.5, rel=2e-3)
