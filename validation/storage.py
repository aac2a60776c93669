"""Atomic files and run folders.

A run is assembled in `<out>.partial/` and renamed to `<out>/` only when complete, so a folder
named like a result is always a whole result. Finished pieces inside the partial folder survive
an interruption and are reused by the next run with the same key.
"""

from __future__ import annotations

import json
import os
import shutil
import tempfile
from pathlib import Path

import pandas as pd
import yaml

MANIFEST = "manifest.json"


def _umask_mode() -> int:
    # mkstemp creates 0600 files; results should get the mode any other file would.
    mask = os.umask(0)
    os.umask(mask)
    return 0o666 & ~mask


_FILE_MODE = _umask_mode()


def write_bytes_atomic(path: Path, data: bytes) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.chmod(tmp, _FILE_MODE)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_text_atomic(path: Path, text: str) -> None:
    write_bytes_atomic(path, text.encode())


def write_json_atomic(path: Path, obj) -> None:
    write_text_atomic(path, json.dumps(obj, indent=2, sort_keys=True, default=str) + "\n")


def write_yaml_atomic(path: Path, obj) -> None:
    write_text_atomic(path, yaml.safe_dump(obj, sort_keys=False))


def write_parquet_atomic(path: Path, frame: pd.DataFrame) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(fd)
    try:
        frame.to_parquet(tmp, index=False)
        os.chmod(tmp, _FILE_MODE)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


class PartialRun:
    """The staging folder of one run, keyed so that stale pieces are never reused."""

    def __init__(self, out: Path, key: str):
        self.out = out
        self.dir = out.with_name(out.name + ".partial")
        self.key = key
        key_file = self.dir / "key.txt"
        if self.dir.exists() and (not key_file.exists() or key_file.read_text() != key):
            shutil.rmtree(self.dir)
        self.dir.mkdir(parents=True, exist_ok=True)
        if not key_file.exists():
            write_text_atomic(key_file, key)

    def piece(self, name: str) -> Path:
        return self.dir / "pieces" / f"{name}.parquet"

    def finished_pieces(self) -> set[str]:
        folder = self.dir / "pieces"
        return {p.stem for p in folder.glob("*.parquet")} if folder.exists() else set()

    def commit(self) -> Path:
        """Move the completed run into place, replacing an older result in one rename."""
        shutil.rmtree(self.dir / "pieces", ignore_errors=True)
        (self.dir / "key.txt").unlink(missing_ok=True)
        old = None
        if self.out.exists():
            old = self.out.with_name(self.out.name + ".old")
            shutil.rmtree(old, ignore_errors=True)
            os.replace(self.out, old)
        os.replace(self.dir, self.out)
        if old is not None:
            shutil.rmtree(old, ignore_errors=True)
        return self.out
