"""What several reports share: which run case a paper's density names, which run folders a
report was built from, and the RAAN spread a plan predicts. It imports no other report, so the
reports import it and never each other in a circle."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd

from ..planners.li_mason.taylor import j2_nodal_rate
from ..planners.plan import wide
from ..runs.folder import Run
from ..runs.storage import write_json_atomic


def case_label(run: Run, density: str) -> str:
    """The run's case for the planners' 'constant' / 'variable' density."""
    cases = run.manifest["cases"]
    wanted = [c for c in cases if (c == "constant") == (density == "constant")]
    if not wanted:
        raise KeyError(f"run {run.path} has no {density} density case")
    return wanted[0]


def replay_manifest(out: Path, runs: dict[str, Run], name: str = "runs.json") -> None:
    """Which run folders (and cache keys) a report was built from."""
    write_json_atomic(out / name, {
        m: {"run": str(r.path), "cache_key": r.manifest["cache_key"], "cases": r.manifest["cases"],
            "wall_s": r.manifest["wall_s"]} for m, r in runs.items()})


def planned_raan_spread_deg(planned: pd.DataFrame, inclination_deg: float, at_s: float) -> float:
    """RAAN spread the plan predicts at `at_s`: the J2 secular nodal rate on each satellite's
    planned radius (`sma_km`), integrated by the trapezoid rule (not a paper model)."""
    sma_km = wide(planned, "sma_km")
    t = sma_km.index.to_numpy(float)
    rate = j2_nodal_rate(sma_km.to_numpy(float).T * 1e3, math.radians(inclination_deg))
    raan = np.hstack([np.zeros((rate.shape[0], 1)),
                      np.cumsum(0.5 * (rate[:, 1:] + rate[:, :-1]) * np.diff(t), axis=1)])
    return float(np.degrees(np.ptp([np.interp(min(at_s, t[-1]), t, r) for r in raan])))
