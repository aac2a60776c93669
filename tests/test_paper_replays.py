"""Long replays of the papers' plans (nightly): the published Orekit behaviour must hold."""

from pathlib import Path

import pytest

from validation import load_run
from validation.config.scenario import ConstantDensity, load_scenario
from validation.runs.pipeline import run_scenario

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.nightly
def test_li_mason_sbb_replay_settles_short_of_target(tmp_path):
    """Li & Mason 2014: replayed with 10x10 + SRP in constant density, the successive separations
    'converge to roughly 18°' of the 20° planned (ours: 18.51° on 2026-12-12)."""
    scenario, base = load_scenario(ROOT / "scenarios" / "li_mason_2014_sbb_hbt.yaml")
    truth = scenario.truth.model_copy(update={"density": [ConstantDensity(mode="constant")]})
    scenario = scenario.model_copy(update={"truth": truth})
    run = load_run(run_scenario(scenario, base, tmp_path / "sbb"))
    final = run.metrics["constant"]["final_successive_separation_deg"]
    assert len(final) == 4
    assert all(17.5 < v < 19.5 for v in final.values()), final
    assert max(final.values()) - min(final.values()) < 0.1  # all pairs alike, as in the paper
    assert run.metrics["constant"]["final_raan_spread_deg"] < 1.0
