"""One scenario, end to end: plan (when the scenario names a planner), then replay.

`run_scenario` is what `dragval run` and the nightly runner call for every scenario.
"""

from __future__ import annotations

from pathlib import Path
from typing import Callable

from .replay import replay
from .scenario import Scenario


def run_scenario(scenario: Scenario, base: Path, out: Path, *,
                 progress: Callable[[float, float], None] | None = None,
                 on_piece=None, threads: int | None = None, executor=None) -> Path:
    """Plan (if asked) and replay `scenario` into the run folder `out`; returns `out`."""
    return replay(scenario, base, out, progress=progress, on_piece=on_piece, threads=threads,
                  executor=executor)
