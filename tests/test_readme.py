"""The README's notebook snippet runs as printed (issue #15: the documented library API)."""

from __future__ import annotations

import re

import pandas as pd
import pytest
import yaml
from conftest import ROOT


def _python_blocks(text: str) -> list[str]:
    return re.findall(r"```python\n(.*?)```", text, flags=re.S)


def test_the_readme_notebook_snippet_plans_replays_and_scores(tmp_path, monkeypatch, orekit):
    (snippet,) = _python_blocks((ROOT / "README.md").read_text())
    # the demo as shipped, shortened so the default suite stays quick; the code is the README's
    demo = yaml.safe_load((ROOT / "scenarios" / "demo.yaml").read_text())
    demo.update(duration_days=2, sample_step_s=1800)  # its intervals end at 2 d
    (tmp_path / "scenarios").mkdir()
    (tmp_path / "scenarios" / "demo.yaml").write_text(yaml.safe_dump(demo))
    monkeypatch.chdir(tmp_path)

    namespace: dict = {}
    exec(compile(snippet, "README.md", "exec"), namespace)

    run = namespace["run"]
    assert run.path.resolve() == (tmp_path / "runs" / "demo").resolve()
    separations = namespace["metrics"].successive_separations_deg(run.case("nrlmsise00"))
    assert len(separations) == 2 * 86400 / 1800 + 1 and separations.shape[1] == 4
    # the snippet's last line: the same scores as comparison.csv, target from the demo's block
    achieved = run.metrics["nrlmsise00"]["comparison"]["achieved"]
    table = pd.read_csv(run.path / "comparison.csv").set_index("case").loc["nrlmsise00"]
    assert table["target_deg"] == demo["comparison"]["target_deg"]
    assert achieved["final_error_max_deg"] == pytest.approx(table["achieved_final_error_max_deg"],
                                                            rel=1e-12)
    assert achieved["final_error_max_deg"] == pytest.approx(
        (separations.iloc[-1] - demo["comparison"]["target_deg"]).abs().max(), rel=1e-9)
