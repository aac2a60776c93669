"""Atomic files: written under a temporary name in the same folder, renamed into place.

A reader (or a crash) never sees half a file; what a SIGKILL can leave is a `.<name>.*.tmp`
beside it, which the run-folder code recognises as its own (folder.is_tmp_of).
"""

from __future__ import annotations

import json
import os
import re
import tempfile
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, Callable

import yaml

if TYPE_CHECKING:  # pandas is imported by those who hand us frames; the run-folder check needs none
    import pandas as pd

# the temporary names below: `.<name>.<random>.tmp`
TMP_NAME = re.compile(r"^\.(?P<name>[^/]+)\.[^./]+\.tmp$")


def _umask_mode() -> int:
    # mkstemp creates 0600 files; results should get the mode any other file would.
    mask = os.umask(0)
    os.umask(mask)
    return 0o666 & ~mask


_FILE_MODE = _umask_mode()


@contextmanager
def _temporary_beside(path: Path):
    """(open descriptor, name) of a new `.<name>.<random>.tmp` beside `path`; once the body has
    written it, it gets the umask's mode and is renamed to `path`; if the body raises, it is
    removed. The body owns the descriptor (closes it)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        yield fd, tmp
        os.chmod(tmp, _FILE_MODE)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_bytes_atomic(path: Path, data: bytes) -> None:
    with _temporary_beside(path) as (fd, _), os.fdopen(fd, "wb") as fh:
        fh.write(data)
        fh.flush()
        os.fsync(fh.fileno())


def write_text_atomic(path: Path, text: str) -> None:
    write_bytes_atomic(path, text.encode())


def write_json_atomic(path: Path, obj) -> None:
    write_text_atomic(path, json.dumps(obj, indent=2, sort_keys=True, default=str) + "\n")


def write_yaml_atomic(path: Path, obj) -> None:
    write_text_atomic(path, yaml.safe_dump(obj, sort_keys=False))


def write_parquet_atomic(path: Path, frame: pd.DataFrame) -> None:
    _write_table_atomic(path, _arrow(frame))


def write_parquet_atomic_behind(path: Path, frame: pd.DataFrame) -> Callable[[], None]:
    """write_parquet_atomic on a thread of its own; returns the function that waits for it and
    raises what it raised. The frame is converted here (the conversion needs the GIL); the
    encoding and the write, most of the time for a large frame, release it, so the caller's
    Python work goes on meanwhile. The frame must not change until the wait."""
    import threading

    table, failed = _arrow(frame), []

    def write() -> None:
        try:
            _write_table_atomic(path, table)
        except BaseException as exc:  # handed to the waiting thread
            failed.append(exc)

    writer = threading.Thread(target=write, name=f"dragval-write-{path.name}", daemon=True)
    writer.start()

    def wait() -> None:
        writer.join()
        if failed:
            raise failed[0]

    return wait


def read_parquet_pieces(paths: list[Path]) -> pd.DataFrame:
    """The files' rows in the order given, as one frame (pd.concat of pd.read_parquet, with
    ignore_index): concatenated as Arrow tables and converted once, not once per file."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    return pa.concat_tables([pq.read_table(p) for p in paths]).to_pandas()


def _arrow(frame: pd.DataFrame):
    # what frame.to_parquet(index=False) writes, the same bytes (tests/test_storage.py)
    import pyarrow as pa

    return pa.Table.from_pandas(frame, preserve_index=False)


def _write_table_atomic(path: Path, table) -> None:
    import pyarrow.parquet as pq

    with _temporary_beside(path) as (fd, tmp):
        os.close(fd)  # pyarrow writes by name
        pq.write_table(table, tmp)
