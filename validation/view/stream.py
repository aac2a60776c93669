"""Stream a replay to Rerun while it runs: `replay(..., on_piece=streamer.on_piece)`.

Satellites arrive one at a time (from worker threads) but a case is one Points3D entity with every
satellite in each row, so each arrival re-sends the case's positions with the satellites
finished so far, on a coarse preview grid capped at `preview_budget` samples (a 105-satellite
71-day case re-sent whole at each arrival would be ~50× the final data). The latest row at a
time wins in the viewer, so every preview replaces the previous one; when the last satellite of a
case arrives the case is logged in full, as `dragval view` logs it, on a grid that contains the
preview grid so no preview row outlives it. The colours, logged only where the drag area changes,
also get a row at every preview time for the same reason.

The layout is sent first with automatic plot ranges (the data are not known yet) and again at
`close`, sized to what was logged, as `dragval view` sends it; a planned run's ghosts and planned
separations are logged at `close`, from the finished run folder's plan.
"""

from __future__ import annotations

import math
import sys
import threading
from pathlib import Path

import numpy as np
import pandas as pd

from .blueprint import default_blueprint
from .facts import ViewFacts
from .fleet import case_rows, decimation_rows, fleet_from_table
from .recording import (
    Extents,
    add_extent,
    decimated,
    log_case,
    log_earth,
    log_planned,
    log_sats,
    log_scene_frame,
)
from .session import VIEW_FILE, Recording, ViewerLost

PREVIEW_BUDGET = 400_000      # satellite-samples per preview


def preview_stride(n_sats: int, n_times: int, decimate: int, budget: int = PREVIEW_BUDGET) -> int:
    """A multiple of `decimate`, so the final grid holds every preview row."""
    coarse = max(1, math.ceil(n_sats * n_times / budget))
    return decimate * math.ceil(coarse / decimate)


def _fleet_order(pieces: dict[int, pd.DataFrame]) -> pd.DataFrame:
    return pd.concat([pieces[k] for k in sorted(pieces)], ignore_index=True)


class Streamer:
    def __init__(self, rec: Recording, facts: ViewFacts, *, decimate: int = 1,
                 rotate_earth: bool = True, into_run: bool = False,
                 preview_budget: int = PREVIEW_BUDGET):
        self.rec = rec
        self.facts = facts
        self.decimate = decimate
        self.rotate_earth = rotate_earth
        self.into_run = into_run
        self.preview_budget = preview_budget
        self.pieces: dict[str, dict[int, pd.DataFrame]] = {case: {} for case in facts.cases}
        self.preview_pieces: dict[str, dict[int, pd.DataFrame]] = {case: {} for case in facts.cases}
        self.previewed: dict[str, np.ndarray] = {}
        self.extents: dict[str, Extents] = {}     # per logged case, for the final layout
        self.started = False
        self.lock = threading.Lock()
        rec.send_blueprint(default_blueprint(facts.cases, facts.period_s, names=facts.names))
        log_scene_frame(rec)

    @classmethod
    def from_scenario(cls, scenario, rec: Recording, **options) -> "Streamer":
        return cls(rec, ViewFacts.from_scenario(scenario), **options)

    def on_piece(self, frame: pd.DataFrame) -> None:
        """One satellite's finished trajectory table (any density case)."""
        case = str(frame["case"].iloc[0])
        sat = int(frame["sat_index"].iloc[0])
        with self.lock:
            arrived = self.pieces[case]
            arrived[sat] = frame
            if not self.started:
                self._ensure_earth(fleet_from_table(frame))
            if len(arrived) == len(self.facts.names):
                self._log_complete(case, fleet_from_table(_fleet_order(arrived)))
                return
            # previews only need their own rows: keep those per satellite rather than
            # re-assembling the whole case at every arrival
            rows = decimation_rows(len(frame), preview_stride(len(self.facts.names), len(frame),
                                                              self.decimate, self.preview_budget))
            self.preview_pieces[case][sat] = frame.iloc[rows]
            preview = fleet_from_table(_fleet_order(self.preview_pieces[case]))
            log_sats(self.rec, preview, preview, np.arange(len(rows)), self.facts)
            self.previewed[case] = rows

    def _ensure_earth(self, fleet) -> None:
        # the Earth turns on the run's time grid, known once the first satellite is in
        if not self.started:
            self.started = True
            log_earth(self.rec, fleet if self.rotate_earth else None,
                      decimation_rows(fleet.n_times, self.decimate))

    def _log_complete(self, case: str, fleet, planned: pd.DataFrame | None = None) -> None:
        self.extents[case] = log_case(self.rec, fleet, self.facts, decimate=self.decimate,
                                      planned=planned, extra_colour_rows=self.previewed.get(case))
        self.pieces[case] = {}          # the table is in the run folder now; free the memory
        self.preview_pieces[case] = {}

    def close(self, run_dir: Path | None = None) -> None:
        """Finish the recording. With the finished `run_dir`, cases whose satellites were resumed
        from an earlier run (and so never passed through on_piece) are logged from it, so is the
        run's plan when it has one, and a recording saved beside the run (`into_run`: the run
        folder did not exist when streaming began) goes into it as view.rrd. A viewer lost on the
        way is one warning: the run's result does not depend on it."""
        from ..runs.folder import load_planned, load_run

        with self.lock:
            if run_dir is None and (self.into_run or not self.started):
                # The run failed. A recording meant for the run folder has no folder to go to, and
                # a run writes nothing outside its own folders; an empty one is no use to anyone.
                self.rec.discard()
                return
            planned = None
            if run_dir is not None:
                planned = load_planned(run_dir)
                missing = [c for c in self.facts.cases if c not in self.extents]
                if missing or planned is not None:
                    self._log_from_folder(load_run(run_dir), missing, planned)
            if self.extents:
                self.rec.send_blueprint(default_blueprint(
                    self.facts.cases, self.facts.period_s, planned=planned is not None,
                    extents=self.extents, names=self.facts.names))
            into = Path(run_dir) / VIEW_FILE if run_dir is not None and self.into_run else None
            try:
                written = self.rec.close(into)
            except ViewerLost as exc:
                done = f"; the run itself is complete in {run_dir}" if run_dir is not None else ""
                lost = ViewerLost(exc.field, exc.problem + done, exc.fix)
                print(f"dragval: warning: {lost.one_line()}", file=sys.stderr)
                return
        if into is not None and written is not None:
            print(f"dragval: Rerun recording saved as {written}", file=sys.stderr)

    def _log_from_folder(self, run, missing: list[str], planned: pd.DataFrame | None) -> None:
        """The `missing` cases in full, and the plan beside the cases streamed without it."""
        for case in self.facts.cases:
            if case not in missing and planned is None:
                continue
            fleet = fleet_from_table(case_rows(run.trajectories, case),
                                     velocities=planned is not None)
            if case in missing:
                self._ensure_earth(fleet)
                self._log_complete(case, fleet, planned)
                continue
            for quantity, extent in log_planned(self.rec, decimated(fleet, self.decimate),
                                                planned).items():
                add_extent(self.extents[case], quantity, extent)
