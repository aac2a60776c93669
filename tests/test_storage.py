"""The run folder's parquet files: written through Arrow with pandas' own bytes, read back as
pandas would, and the background writer's waits and failures."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from validation.runs.storage import (
    TMP_NAME,
    read_parquet_pieces,
    write_parquet_atomic,
    write_parquet_atomic_behind,
)


def _piece(k: int, n: int = 500) -> pd.DataFrame:
    """A frame with a trajectory piece's kinds of columns (replay._table)."""
    rng = np.random.default_rng(k)
    elapsed = np.arange(n) * 60.0
    return pd.DataFrame({
        "time_utc": pd.to_datetime(1.39e18 + elapsed * 1e9).tz_localize("UTC"),
        "elapsed_s": elapsed,
        "case": "nrlmsise00",
        "satellite": f"sat-{k}",
        "sat_index": np.int32(k),
        "x_m": rng.standard_normal(n) * 7e6,
        "area_m2": np.where(rng.random(n) < 0.3, 0.1, 0.03),
    })


def test_written_bytes_are_pandas_own(tmp_path):
    frame = _piece(3)
    frame.to_parquet(tmp_path / "pandas.parquet", index=False)
    write_parquet_atomic(tmp_path / "ours.parquet", frame)
    write_parquet_atomic_behind(tmp_path / "behind.parquet", frame)()
    want = (tmp_path / "pandas.parquet").read_bytes()
    assert (tmp_path / "ours.parquet").read_bytes() == want
    assert (tmp_path / "behind.parquet").read_bytes() == want


def test_pieces_read_back_as_pandas_concatenates_them(tmp_path):
    paths = []
    for k in (2, 0, 1):  # the order given, not the names' order
        paths.append(tmp_path / f"piece_{k}.parquet")
        write_parquet_atomic(paths[-1], _piece(k, n=100 + k))
    want = pd.concat([pd.read_parquet(p) for p in paths], ignore_index=True)
    got = read_parquet_pieces(paths)
    pd.testing.assert_frame_equal(got, want, check_exact=True)
    assert list(got["sat_index"].drop_duplicates()) == [2, 0, 1]


def test_a_failed_background_write_raises_on_wait_and_leaves_nothing(tmp_path, monkeypatch):
    import pyarrow.parquet as pq

    def broken(table, where, **kw):
        with open(where, "wb") as fh:
            fh.write(b"PAR1 half")
        raise OSError("disk full")

    monkeypatch.setattr(pq, "write_table", broken)
    wait = write_parquet_atomic_behind(tmp_path / "trajectories.parquet", _piece(1))
    with pytest.raises(OSError, match="disk full"):
        wait()
    assert not any(TMP_NAME.match(p.name) for p in tmp_path.iterdir())
    assert not (tmp_path / "trajectories.parquet").exists()
