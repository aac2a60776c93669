"""A finished run's trajectories in the formats other tools read: CCSDS OEM (KVN, through
Orekit's writer) and CSV, one file per density case and satellite.

`trajectories.parquet` already holds every sample's GCRF state, so nothing is propagated.
Like a run (README, "Run folders"), an export never replaces a file it did not write: a name it
would write that holds anything but an earlier dragval export is refused before any work, other
files in the folder are left alone, and each file is written atomically.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from ..config.errors import InputError
from ..config.timeutil import parse_utc
from .folder import check_plain_name, load_run
from .storage import write_text_atomic

POSITION = ["x_m", "y_m", "z_m"]
VELOCITY = ["vx_m_s", "vy_m_s", "vz_m_s"]
CSV_COLUMNS = ["time_utc", "elapsed_s", *POSITION, *VELOCITY]
# How a file an export wrote begins: what tells it from a user's file of the same name.
_OEM_MARK = ("CCSDS_OEM_VERS", "ORIGINATOR           = dragval")
_CSV_MARK = "# dragval ephemeris"


def file_stem(case: str, satellite: str) -> str:
    return check_plain_name(f"{case}__{satellite}", "trajectories.parquet")


def _written_by_export(path: Path, suffix: str) -> bool:
    if not path.is_file() or path.is_symlink():
        return False
    with path.open("rb") as fh:
        head = fh.read(512).decode("utf-8", "replace")
    if suffix == ".oem":
        return head.startswith(_OEM_MARK[0]) and _OEM_MARK[1] in head
    return head.startswith(_CSV_MARK)


def _check_target(folder: Path, run_dir: Path, option: str, names: list[str]) -> None:
    """Refuse a target folder inside the run folder, a file in the way of the folder, and any
    file of a name the export writes that an export did not write."""
    resolved = folder.resolve()
    if resolved.is_relative_to(run_dir.resolve()):
        raise InputError(option, f"'{folder}' is inside the run folder '{run_dir}'",
                         "export to a folder outside the run folder (a run folder holds only "
                         "files `dragval run` writes)")
    if folder.exists() and not folder.is_dir():
        raise InputError(option, f"'{folder}' exists and is not a folder", "give a folder")
    for name in names:
        path = folder / name
        if (path.exists() or path.is_symlink()) and not _written_by_export(path, path.suffix):
            raise InputError(option, f"'{path}' exists and was not written by `dragval export`",
                             "move it away or export to another folder")


def _csv_text(run_name: str, case: str, satellite: str, group: pd.DataFrame) -> str:
    table = pd.DataFrame({"time_utc": group["time_utc"].dt.strftime("%Y-%m-%dT%H:%M:%S.%fZ"),
                          **{c: group[c] for c in CSV_COLUMNS[1:]}})
    header = (f"{_CSV_MARK}: run {run_name}, case {case}, satellite {satellite}; GCRF, SI units, "
              "time_utc is the UTC instant of elapsed_s (physical seconds from the epoch)\n")
    return header + table.to_csv(index=False, float_format="%.17g")


def export_run(run_dir: str | Path, oem_dir: str | Path | None = None,
               csv_dir: str | Path | None = None) -> list[Path]:
    """Write `<case>__<satellite>.oem` (KVN, GCRF, UTC) into `oem_dir` and `.csv` into
    `csv_dir` for every case and satellite of the run folder `run_dir`; returns the files."""
    from ..orekit import runtime
    from ..orekit.oem import oem_text

    if oem_dir is None and csv_dir is None:
        raise InputError("export", "names no output", "give --oem DIR, --csv DIR or both")
    run = load_run(run_dir)
    run_name = str(run.scenario.get("name", run.path.name))
    epoch = parse_utc(str(run.scenario["epoch"]))
    created = parse_utc(str(run.manifest.get("finished_utc", run.scenario["epoch"])))
    groups = [(str(case), str(sat), g.sort_values("elapsed_s"))
              for (case, sat), g in run.trajectories.groupby(["case", "satellite"], sort=False)]
    stems = [file_stem(case, sat) for case, sat, _ in groups]
    targets = [(Path(d), suffix, option) for d, suffix, option in
               ((oem_dir, ".oem", "--oem"), (csv_dir, ".csv", "--csv")) if d is not None]
    for folder, suffix, option in targets:
        _check_target(folder, run.path, option, [s + suffix for s in stems])
    written = []
    if oem_dir is not None:
        runtime.start()
    for stem, (case, sat, group) in zip(stems, groups):
        for folder, suffix, _ in targets:
            path = folder / (stem + suffix)
            if suffix == ".oem":
                text = oem_text(epoch, group["elapsed_s"].to_numpy(), group[POSITION].to_numpy(),
                                group[VELOCITY].to_numpy(), object_name=sat,
                                object_id=f"{case}/{sat}", created_utc=created,
                                comments=(f"dragval run {run_name}, density case {case}",))
            else:
                text = _csv_text(run_name, case, sat, group)
            write_text_atomic(path, text)
            written.append(path)
    return written


__all__ = ["export_run", "file_stem"]
