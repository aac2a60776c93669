"""`dragval export`: CCSDS OEM (Orekit's writer) and CSV ephemerides of a finished run, read back
with Orekit's own OEM parser; the export folder's safety rules."""

import copy
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from validation.cli import main
from validation.config.timeutil import parse_utc
from validation.runs.replay import replay


@pytest.fixture(scope="module")
def small_run(tmp_path_factory, orekit):
    from conftest import BASE_SCENARIO

    from validation.config.scenario import parse_scenario

    doc = copy.deepcopy(BASE_SCENARIO)
    doc.update(duration_days=0.5, sample_step_s=600)
    doc["truth"] = {"density": [{"mode": "constant"}, {"mode": "variable", "model": "harris-priester"}]}
    out = tmp_path_factory.mktemp("runs") / "tiny"
    replay(parse_scenario(doc), Path("."), out)
    return out


def _parse_with_orekit(path: Path):
    """The file through Orekit's OemParser directly (not our reader): dates, GCRF states."""
    from org.orekit.data import DataSource
    from org.orekit.files.ccsds.ndm import ParserBuilder

    oem = ParserBuilder().buildOemParser().parseMessage(DataSource(str(path)))
    (segment,) = list(oem.getSegments())
    return oem, segment


def test_oem_round_trip_matches_trajectories_within_a_millimetre(small_run, tmp_path, capsys):
    from org.orekit.time import AbsoluteDate, TimeScalesFactory

    assert main(["export", str(small_run), "--oem", str(tmp_path / "oem"),
                 "--csv", str(tmp_path / "csv")]) == 0
    assert "8 file(s)" in capsys.readouterr().out
    traj = pd.read_parquet(small_run / "trajectories.parquet")
    utc = TimeScalesFactory.getUTC()
    epoch = AbsoluteDate("2014-02-11T00:00:00Z", utc)
    for (case, sat), group in traj.groupby(["case", "satellite"]):
        oem, segment = _parse_with_orekit(tmp_path / "oem" / f"{case}__{sat}.oem")
        meta = segment.getMetadata()
        assert str(meta.getObjectName()).lower() == sat and str(meta.getObjectID()).lower() == f"{case}/{sat}"
        assert str(meta.getCenter().getName()) == "EARTH"
        assert str(meta.getReferenceFrame().getName()) == "GCRF"
        assert str(meta.getTimeSystem()) == "UTC"
        assert str(oem.getHeader().getOriginator()) == "dragval"
        coords = list(segment.getCoordinates())
        assert len(coords) == len(group)
        t = np.array([c.getDate().durationFrom(epoch) for c in coords])
        p = np.array([[c.getPosition().getX(), c.getPosition().getY(), c.getPosition().getZ()]
                      for c in coords])
        v = np.array([[c.getVelocity().getX(), c.getVelocity().getY(), c.getVelocity().getZ()]
                      for c in coords])
        assert np.abs(t - group["elapsed_s"].to_numpy()).max() < 1e-9
        assert np.linalg.norm(p - group[["x_m", "y_m", "z_m"]].to_numpy(), axis=1).max() < 1e-3
        assert np.linalg.norm(v - group[["vx_m_s", "vy_m_s", "vz_m_s"]].to_numpy(), axis=1).max() < 1e-6
        # the UTC dates Orekit reads are the run's time_utc column
        iso = [str(c.getDate().toString(utc))[:23] for c in coords[:3]]
        assert iso == [s[:23] for s in group["time_utc"].dt.strftime("%Y-%m-%dT%H:%M:%S.%f")[:3]]

        csv = pd.read_csv(tmp_path / "csv" / f"{case}__{sat}.csv", comment="#")
        assert list(csv.columns)[:2] == ["time_utc", "elapsed_s"]
        for c in ("elapsed_s", "x_m", "y_m", "z_m", "vx_m_s", "vy_m_s", "vz_m_s"):
            assert np.array_equal(csv[c].to_numpy(), group[c].to_numpy()), c  # exact decimals
        assert parse_utc(csv["time_utc"][1]) == group["time_utc"].iloc[1].to_pydatetime()


def test_export_again_replaces_its_own_files_only(small_run, tmp_path, capsys):
    target = tmp_path / "oem"
    assert main(["export", str(small_run), "--oem", str(target)]) == 0
    mine = target / "constant__sat0.oem"
    before = mine.read_text()
    (target / "notes.txt").write_text("mine")
    assert main(["export", str(small_run), "--oem", str(target)]) == 0
    assert mine.read_text() == before  # the same bytes: the creation date is the run's
    assert (target / "notes.txt").read_text() == "mine"
    capsys.readouterr()


@pytest.mark.parametrize("what", ["user file", "symlink", "folder"])
def test_export_refuses_to_replace_what_it_did_not_write(small_run, tmp_path, capsys, what):
    target = tmp_path / "oem"
    target.mkdir()
    victim = target / "constant__sat1.oem"
    if what == "user file":
        victim.write_text("CCSDS_OEM_VERS = 3.0\nORIGINATOR = someone else\n")
    elif what == "symlink":
        (tmp_path / "elsewhere").write_text("keep")
        victim.symlink_to(tmp_path / "elsewhere")
    else:
        victim.mkdir()
    assert main(["export", str(small_run), "--oem", str(target)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--oem" in err[0] and "constant__sat1.oem" in err[0]
    assert sorted(p.name for p in target.iterdir()) == ["constant__sat1.oem"]  # nothing written
    if what == "symlink":
        assert (tmp_path / "elsewhere").read_text() == "keep"


def test_export_refuses_the_run_folder_itself_and_no_output(small_run, capsys):
    assert main(["export", str(small_run), "--csv", str(small_run / "csv")]) == 2
    assert "--csv" in capsys.readouterr().err
    assert not (small_run / "csv").exists()
    assert main(["export", str(small_run)]) == 2
    assert "--oem" in capsys.readouterr().err
