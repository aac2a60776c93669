"""Rerun view of a run: the saved .rrd read back with Rerun's own reader (chunks and DataFusion).

One small real run (2 satellites, 1 day, 300 s, two density cases; sat0 flies maximum area from
03:00 to 09:00) is replayed once, streamed to Rerun while it runs, and viewed afterwards.
"""

import argparse
import copy
import os
import shutil
import socket
import threading
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml
from conftest import BASE_SCENARIO

from validation import load_run, metrics
from validation.config.errors import InputError
from validation.config.scenario import parse_scenario
from validation.runs.replay import replay
from validation.view import (
    Streamer,
    add_run_options,
    earth,
    log_run,
    open_stream,
    paths,
    recording,
    register,
    session,
    streamer_from_args,
    style,
    view,
)
from validation.view import fleet as fleet_mod

rr = pytest.importorskip("rerun")
from rerun.chunk import RrdReader  # noqa: E402

CASES = ["constant", "harris-priester"]
N_SAMPLES = 86400 // 300 + 1
SWITCH_ON = pd.Timestamp("2014-02-11T03:00:00Z")
SWITCH_OFF = pd.Timestamp("2014-02-11T09:00:00Z")


@pytest.fixture(scope="module")
def tiny(tmp_path_factory, orekit):
    """The run folder, and the recording streamed while it was replayed, wired as cli.py does
    for `dragval run --rerun` on a machine without a display."""
    doc = copy.deepcopy(BASE_SCENARIO)
    doc["truth"] = {"density": [{"mode": "constant"}, {"mode": "variable", "model": "harris-priester"}]}
    scenario = parse_scenario(doc)
    tmp = tmp_path_factory.mktemp("view")
    parser = argparse.ArgumentParser()
    add_run_options(parser)
    args = parser.parse_args(["--rerun"])
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(session, "spawn_unavailable_reason", lambda: "no display (test)")
        streamer = streamer_from_args(args, scenario, tmp / "tiny")
    assert streamer is not None and streamer_from_args(parser.parse_args([]), scenario, tmp) is None
    run_dir = replay(scenario, Path("."), tmp / "tiny", on_piece=streamer.on_piece)
    streamer.close(run_dir)
    # saved beside the run while it was assembled, then moved in
    assert not (tmp / "tiny.view.rrd").exists()
    streamed = tmp / "streamed.rrd"
    shutil.move(run_dir / "view.rrd", streamed)
    return load_run(run_dir), streamed


@pytest.fixture(scope="module")
def saved(tiny, tmp_path_factory):
    run, _ = tiny
    path = tmp_path_factory.mktemp("saved") / "tiny.rrd"
    assert view(run.path, save=path) == path
    return path


def _store(path):
    return RrdReader(path).stream().collect()


def _table(store, entity, index=paths.UTC, **options):
    return store.reader(index=index, contents=entity, **options).to_arrow_table()


def _entities(path):
    return {str(ch.entity_path) for ch in RrdReader(path).stream()}


def _column_rows(path, entity, component):
    """(time_utc, values) of every row of one component, from the chunks themselves."""
    times, values = [], []
    for ch in RrdReader(path).stream():
        if str(ch.entity_path) != entity or ch.is_static:
            continue
        batch = ch.to_record_batch()
        name = next((c for c in batch.schema.names if c.endswith(component)), None)
        if name is None:
            continue
        times += batch.column("utc").to_pylist()
        values += batch.column(name).to_pylist()
    order = np.argsort(np.array(times, dtype="datetime64[ns]"))
    return [pd.Timestamp(times[k]).tz_localize("UTC") for k in order], [values[k] for k in order]


def test_entity_paths_one_points_entity_per_case(saved):
    entities = _entities(saved)
    expected = {paths.EARTH, paths.GRATICULE}
    for case in CASES:
        expected |= {paths.sats(case), paths.trails(case), paths.plot(paths.MEAN_ALTITUDE, case),
                     paths.plot(paths.AREA, case), paths.plot(paths.DENSITY, case),
                     paths.plot(paths.SEPARATION, case, "achieved")}
    assert expected <= entities
    # no planned data, no utility: no ghosts, no planned curves
    assert not any("planned" in e or "utility" in e for e in entities)
    # the satellites are instances of the case entity, not entities of their own
    assert not any(e.startswith(paths.sats(CASES[0]) + "/") for e in entities)


def test_row_counts_per_timeline(tiny, saved):
    run, _ = tiny
    store = _store(saved)
    for case in CASES:
        for index in (paths.UTC, paths.ELAPSED):
            table = _table(store, paths.sats(case), index)
            assert table.num_rows == N_SAMPLES
            positions = table.column(f"{paths.sats(case)}:Points3D:positions").to_pylist()
            assert all(len(row) == 2 for row in positions)   # both satellites in every row
        altitude = _scalars(store, paths.plot(paths.MEAN_ALTITUDE, case), columns=2)
        density = _scalars(store, paths.plot(paths.DENSITY, case), columns=2)
        traj = run.case(case).sort_values(["elapsed_s", "sat_index"])
        assert altitude.shape == density.shape == (N_SAMPLES, 2)
        # scalars are float64: exact, in km and g/km³ (1e-12 kg/m³)
        assert np.array_equal(altitude, traj["sma_mean_km"].to_numpy().reshape(-1, 2) - 6378.137)
        assert np.allclose(density, traj["density_kg_m3"].to_numpy().reshape(-1, 2) * 1e12, rtol=1e-15)
        assert 1.0 < density.min() and density.max() < 30.0
        # separations: one pair, one column per row
        seps = _table(store, paths.plot(paths.SEPARATION, case, "achieved"))
        assert seps.num_rows == N_SAMPLES
    elapsed = _table(store, paths.sats(CASES[0]), paths.ELAPSED).column("elapsed").to_pylist()
    assert pd.Timedelta(elapsed[-1]) == pd.Timedelta(days=1)


def test_positions_round_trip_in_km_within_float32(tiny, saved):
    run, _ = tiny
    store = _store(saved)
    for case in CASES:
        table = _table(store, paths.sats(case))
        got = np.array(table.column(f"{paths.sats(case)}:Points3D:positions").to_pylist())  # (T, 2, 3)
        traj = run.case(case).sort_values(["elapsed_s", "sat_index"])
        want = traj[["x_m", "y_m", "z_m"]].to_numpy().reshape(N_SAMPLES, 2, 3) / 1e3
        assert np.all(np.abs(got - want) <= np.abs(want) * 2.0 ** -24 + 1e-9)
        assert np.abs(got - want).max() < 1e-3          # km, so under a metre
        assert 6600 < np.linalg.norm(got, axis=-1).min() < 6800   # in km, not metres


def test_blueprint_present_with_3d_beside_time_series(saved):
    reader = RrdReader(saved)
    assert len(reader.blueprints()) == 1
    kinds, names, ranges = [], [], []
    for ch in reader.stream(store=reader.blueprints()[0]):
        batch = ch.to_record_batch()
        if "ViewBlueprint:class_identifier" in batch.schema.names:
            kinds += [v[0] for v in batch.column("ViewBlueprint:class_identifier").to_pylist()]
            names += [v[0] for v in batch.column("ViewBlueprint:display_name").to_pylist()]
        if "VisibleTimeRanges:ranges" in batch.schema.names:
            ranges.append(str(ch.entity_path))
    assert kinds.count("3D") == len(CASES)
    assert kinds.count("TimeSeries") == 4
    assert any("separation" in n for n in names)
    # the trails are joined into the last orbit by a visible time range on each trail entity
    assert sorted(r.split("/overrides")[1].removesuffix("/visualizers") for r in ranges) == \
        sorted(paths.trails(c) for c in CASES)


def test_colour_changes_at_scheduled_drag_switch(saved):
    times, colours = _column_rows(saved, paths.sats("constant"), "Points3D:colors")
    # colours are logged where the area changes: the start and the two switches of sat0
    assert times == [pd.Timestamp("2014-02-11T00:00:00Z"), SWITCH_ON, SWITCH_OFF]
    unpack = [[style_rgba(c) for c in row] for row in colours]
    assert unpack[0] == [tuple(style.NOMINAL_RGBA)] * 2
    assert unpack[1] == [tuple(style.MAXIMUM_RGBA), tuple(style.NOMINAL_RGBA)]
    assert unpack[2] == [tuple(style.NOMINAL_RGBA)] * 2


def test_colour_filled_latest_at_matches_area_column(tiny, saved):
    """At every sample the viewer's latest-at colour is the drag mode the table says."""
    run, _ = tiny
    table = _table(_store(saved), paths.sats("constant"), fill_latest_at=True)
    packed = table.column(f"{paths.sats('constant')}:Points3D:colors").to_pylist()
    colours = np.array([[style_rgba(c) for c in row] for row in packed])
    sat0 = run.case("constant").query("sat_index == 0").sort_values("elapsed_s")
    high = sat0["area_m2"].to_numpy() == 0.225
    assert high.sum() == 72                          # 6 h of 300 s samples
    assert np.all(colours[high, 0] == style.MAXIMUM_RGBA)
    assert np.all(colours[~high, 0] == style.NOMINAL_RGBA)
    assert np.all(colours[:, 1] == style.NOMINAL_RGBA)


def style_rgba(packed: int) -> tuple:
    """Rerun packs RGBA as one u32, 0xRRGGBBAA."""
    return tuple(int(packed) >> s & 0xFF for s in (24, 16, 8, 0))


def test_streamed_recording_ends_with_the_full_case(tiny, saved):
    """While streaming, sat arrivals give previews; the full case then covers every sample and
    the latest row at each time holds both satellites, exactly as `view` logs them."""
    run, streamed = tiny
    store = _store(streamed)
    for case in CASES:
        entity = paths.sats(case)
        table = _table(store, entity)
        assert table.num_rows == N_SAMPLES
        got = table.column(f"{entity}:Points3D:positions").to_pylist()
        want = _table(_store(saved), entity).column(f"{entity}:Points3D:positions").to_pylist()
        assert got == want
    # the preview (the first satellite to finish, alone) was sent before the case was complete;
    # a 2 x 289 case is far under the preview budget, so on every sample
    for case in CASES:
        assert _single_point_rows(streamed, paths.sats(case)) == N_SAMPLES
    assert paths.plot(paths.MEAN_ALTITUDE, CASES[1]) in _entities(streamed)
    assert not list(run.path.parent.glob("*.partial"))


def test_streamed_previews_never_outlive_the_final_case(tiny, tmp_path):
    """Satellites arriving out of order, coarse previews (small budget) and a decimated final
    grid: at every instant the viewer's latest-at row holds every satellite with its own colour."""
    run, _ = tiny
    path = tmp_path / "previews.rrd"
    rec, _ = open_stream("previews", save=path, connect=None, spawn=False, fallback=path)
    scenario = parse_scenario(run.scenario)
    streamer = Streamer.from_scenario(scenario, rec, decimate=2, preview_budget=100)
    for case in CASES:
        for k in (1, 0):
            streamer.on_piece(run.case(case).query(f"sat_index == {k}"))
            if k == 1:
                assert case not in streamer.logged
    streamer.close()
    entity = paths.sats("constant")
    # previews on every 6th sample (2 x 289 / 100 -> 6, a multiple of the decimation); 288 = 48 x 6,
    # so the grid ends on the last sample
    assert _single_point_rows(path, entity) == len(range(0, N_SAMPLES, 6))
    table = _table(_store(path), entity, fill_latest_at=True)
    positions = table.column(f"{entity}:Points3D:positions").to_pylist()
    colours = table.column(f"{entity}:Points3D:colors").to_pylist()
    assert all(len(p) == 2 and len(c) == 2 for p, c in zip(positions, colours))
    utc = table.column("utc").to_pandas().dt.tz_localize("UTC")
    high = utc.between(SWITCH_ON, SWITCH_OFF, inclusive="left").to_numpy()
    sat0 = np.array([style_rgba(c[0]) for c in colours])
    assert np.all(sat0[high] == style.MAXIMUM_RGBA) and np.all(sat0[~high] == style.NOMINAL_RGBA)
    traj = run.case("constant").sort_values(["elapsed_s", "sat_index"])
    final_km = traj[["x_m", "y_m", "z_m"]].to_numpy()[-2:] / 1e3
    assert np.abs(np.array(positions[-1]) - final_km).max() < 1e-3


def _single_point_rows(path, entity):
    """Position rows holding one satellite: previews sent while the case was incomplete."""
    rows = 0
    for ch in RrdReader(path).stream():
        if str(ch.entity_path) != entity or ch.is_static:
            continue
        batch = ch.to_record_batch()
        if "Points3D:positions" in batch.schema.names:
            rows += sum(len(p) == 1 for p in batch.column("Points3D:positions").to_pylist())
    return rows


def test_close_logs_cases_that_were_resumed(tiny, tmp_path):
    """A resumed run never passes its finished satellites through on_piece: close(run_dir)
    logs them from the run folder."""
    run, _ = tiny
    path = tmp_path / "resumed.rrd"
    rec, _ = open_stream("resumed", save=path, connect=None, spawn=False, fallback=path)
    streamer = Streamer.from_scenario(parse_scenario(run.scenario), rec)
    streamer.on_piece(run.case("constant").query("sat_index == 0"))
    streamer.on_piece(run.case("constant").query("sat_index == 1"))
    streamer.close(run.path)
    store = _store(path)
    for case in CASES:
        assert _position_rows(store, paths.sats(case)) == N_SAMPLES
    assert len(_column_rows(path, paths.EARTH, "Transform3D:quaternion")[0]) == N_SAMPLES


def test_trails_are_strips_of_the_orbit_shown_for_one_period(tiny, saved):
    run, _ = tiny
    times, strips = _column_rows(saved, paths.trails("constant"), "LineStrips3D:strips")
    # 300 s samples: one 300 s segment per strip (spacing ~120 s rounds up to a sample, span ~6 min)
    assert len(times) == N_SAMPLES - 1
    fleet = fleet_mod.fleet_from_table(run.case("constant"))
    k = 40
    assert times[k] == pd.Timestamp(fleet.time_utc[k]).tz_localize("UTC")
    got = np.array(strips[k])                                           # (satellites, points, 3)
    assert got.shape == (2, 2, 3)
    assert np.abs(got - fleet.xyz_km[[k, k + 1]].transpose(1, 0, 2)).max() < 1e-3


def test_decimation_and_case_choice(tiny, tmp_path):
    run, _ = tiny
    path = tmp_path / "dec.rrd"
    view(run.path, save=path, decimate=10, cases=["harris-priester"])
    store = _store(path)
    entities = _entities(path)
    assert paths.sats("constant") not in entities
    assert _position_rows(store, paths.sats("harris-priester")) == len(range(0, N_SAMPLES, 10)) + 1
    with pytest.raises(InputError, match="--case"):
        view(run.path, save=path, cases=["jb2008"])


def _position_rows(store, entity):
    """Rows with positions (the colour rows at the exact switch instants add index rows)."""
    return _table(store, entity).column(f"{entity}:Points3D:positions").drop_null().__len__()


def test_separations_from_arrays_equal_metrics(tiny):
    run, _ = tiny
    traj = run.case("constant")
    fleet = fleet_mod.fleet_from_table(traj)
    want = metrics.successive_separations_deg(traj)
    got = fleet_mod.successive_separations_deg(fleet.arglat_mean_deg)
    assert np.abs(got - want.to_numpy()).max() < 1e-9
    assert np.abs(want.to_numpy()).max() > 0.01             # the pair did drift apart
    # on a decimated grid too (single angles would no longer unwrap there)
    every_hour = fleet_mod.decimation_rows(fleet.n_times, 12)
    coarse = fleet_mod.successive_separations_deg(fleet.arglat_mean_deg[every_hour])
    assert np.abs(coarse - want.to_numpy()[every_hour]).max() < 1e-9
    assert fleet_mod.pair_names(fleet.names) == list(want.columns)
    # a shuffled table reshapes to the same arrays
    shuffled = fleet_mod.fleet_from_table(traj.sample(frac=1.0, random_state=1))
    np.testing.assert_array_equal(shuffled.xyz_km, fleet.xyz_km)


def test_planned_ghosts_and_utility(tiny, tmp_path):
    """A plan 1° ahead of sat1's achieved phase: its ghost sits 1° along sat1's orbit, the
    planned separation is 1° smaller, and the utility hook's output is logged as given."""
    run, _ = tiny
    traj = run.case("constant")
    lead_deg = np.where(traj["satellite"] == "sat1", 1.0, 0.0)
    planned = traj[["elapsed_s", "satellite"]].assign(
        arglat_deg=np.mod(traj["arglat_mean_deg"] + lead_deg, 360))
    planned = planned[planned["elapsed_s"] <= 43200]                 # the plan covers half a day

    def utility(times_s, separations_rad):
        """Trapezoid integral of the summed separations, the shape planners' utilities take."""
        f = separations_rad.sum(axis=0)
        return np.concatenate([[0.0], np.cumsum(0.5 * (f[1:] + f[:-1]) * np.diff(times_s))])

    path = tmp_path / "planned.rrd"
    rec = rr.RecordingStream("dragval-test")
    rec.save(path)
    log_run(run, rec, cases=["constant"], planned=planned, utility=utility)
    rec.flush()
    rec.disconnect()
    store = _store(path)

    ghosts = np.array(_table(store, paths.planned("constant"))
                      .column(f"{paths.planned('constant')}:Points3D:positions").to_pylist())
    assert ghosts.shape == (43200 // 300 + 1, 2, 3)
    fleet = fleet_mod.fleet_from_table(traj, velocities=True)
    achieved = fleet.xyz_km[: len(ghosts)]
    norms = np.linalg.norm(ghosts, axis=-1) * np.linalg.norm(achieved, axis=-1)
    cos = np.sum(ghosts * achieved, axis=-1) / norms
    angle = np.degrees(np.arccos(np.clip(cos, -1, 1)))
    assert np.allclose(angle[:, 0], 0.0, atol=0.02)
    assert np.allclose(angle[:, 1], 1.0, atol=0.02)
    # ahead means along the velocity
    velocity = fleet.vxyz_km_s[: len(ghosts), 1]
    assert np.all(np.sum((ghosts[:, 1] - achieved[:, 1]) * velocity, axis=-1) > 0)

    achieved_sep = _scalars(store, paths.plot(paths.SEPARATION, "constant", "achieved"))
    planned_sep = _scalars(store, paths.plot(paths.SEPARATION, "constant", "planned"))
    assert len(planned_sep) == len(ghosts)
    assert np.allclose(planned_sep, achieved_sep[: len(ghosts)] - 1.0, atol=1e-9)

    logged = _scalars(store, paths.plot(paths.UTILITY, "constant", "achieved"))
    separations_rad = np.radians(fleet_mod.successive_separations_deg(fleet.arglat_mean_deg).T)
    assert np.array_equal(logged, utility(fleet.elapsed_s, separations_rad))
    assert logged[-1] > 0


def _scalars(store, entity, columns=1):
    """(rows, columns) of a Scalars entity; one column comes back flat."""
    rows = _table(store, entity).column(f"{entity}:Scalars:scalars").to_pylist()
    values = np.array(rows, dtype=float)
    assert values.shape[1] == columns
    return values[:, 0] if columns == 1 else values


def test_gmst_reference_values():
    # IAU 1982 at J2000.0 and Vallado's Example 3-5 (1992-08-20 12:14 UT1: 152.578787810°)
    assert np.degrees(earth.gmst_rad(np.array(["2000-01-01T12:00"], "datetime64[ns]")))[0] == \
        pytest.approx(280.46061837, abs=1e-8)
    assert np.degrees(earth.gmst_rad(np.array(["1992-08-20T12:14"], "datetime64[ns]")))[0] == \
        pytest.approx(152.578787810, abs=1e-6)


def test_earth_turns_with_gmst(tiny, saved):
    run, _ = tiny
    times, quats = _column_rows(saved, paths.EARTH, "Transform3D:quaternion")
    assert len(times) == N_SAMPLES
    q = np.array(quats[36][0])                                      # 03:00 UTC
    angle = np.degrees(2 * np.arctan2(q[2], q[3])) % 360
    want = np.degrees(earth.gmst_rad(np.array([times[36].tz_localize(None)], "datetime64[ns]")))[0]
    assert angle == pytest.approx(want, abs=1e-4)
    assert q[0] == q[1] == 0                                         # about GCRF z only


def test_drag_colours_blend_between_modes():
    c = style.drag_colours(np.array([0.0371, 0.225, 0.13105, 1.0]), 0.0371, 0.225)
    assert tuple(c[0]) == tuple(style.NOMINAL_RGBA) and tuple(c[1]) == tuple(style.MAXIMUM_RGBA)
    assert tuple(c[2]) == tuple(np.round((style.NOMINAL_RGBA.astype(float) + style.MAXIMUM_RGBA) / 2))
    assert tuple(c[3]) == tuple(style.MAXIMUM_RGBA)                   # clipped


def _cli_main(monkeypatch, argv):
    """cli.main with `view` registered the way the lead wires it (if not already wired)."""
    from validation import cli

    build = cli.build_parser

    def build_with_view():
        parser = build()
        sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
        if "view" not in sub.choices:
            register(sub)
        return parser

    monkeypatch.setattr(cli, "build_parser", build_with_view)
    return cli.main(argv)


def test_missing_or_incomplete_run_folder_exits_2(tmp_path, monkeypatch, capsys):
    with pytest.raises(InputError, match="RUN_DIR"):
        view(tmp_path / "nope", save=tmp_path / "x.rrd")
    assert _cli_main(monkeypatch, ["view", str(tmp_path / "nope")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "not a folder" in err[0]
    incomplete = tmp_path / "half"
    incomplete.mkdir()
    (incomplete / "manifest.json").write_text("{}")
    assert _cli_main(monkeypatch, ["view", str(incomplete), "--save", str(tmp_path / "y.rrd")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "incomplete" in err[0] and "trajectories.parquet" in err[0]
    assert not (tmp_path / "y.rrd").exists() and not (incomplete / "view.rrd").exists()


def test_spawn_needs_a_viewer_binary_and_a_display(monkeypatch):
    monkeypatch.setattr(session.shutil, "which", lambda name: None)
    assert "binary" in session.spawn_unavailable_reason()
    monkeypatch.setattr(session.shutil, "which", lambda name: "/usr/bin/rerun")
    monkeypatch.setattr(session.sys, "platform", "linux")
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    assert "display" in session.spawn_unavailable_reason()
    monkeypatch.setenv("DISPLAY", ":0")
    assert session.spawn_unavailable_reason() is None
    assert session.grpc_url("10.0.0.2:9877") == "rerun+http://10.0.0.2:9877/proxy"
    assert session.grpc_url("9877") == "rerun+http://127.0.0.1:9877/proxy"
    assert session.grpc_url("rerun+https://h/proxy") == "rerun+https://h/proxy"


def test_cli_without_display_saves_into_run_folder(tiny, monkeypatch, capsys):
    run, _ = tiny
    monkeypatch.setattr(session, "spawn_unavailable_reason", lambda: "no display (test)")
    target = run.path / "view.rrd"
    target.unlink(missing_ok=True)
    assert _cli_main(monkeypatch, ["view", str(run.path), "--decimate", "20"]) == 0
    assert "cannot spawn a Rerun viewer" in capsys.readouterr().err
    assert _position_rows(_store(target), paths.sats("constant")) == len(range(0, N_SAMPLES, 20)) + 1
    target.unlink()


def _closed_port() -> int:
    """A local port nothing listens on: the OS hands out a free one, which is then released."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _one_stderr_line(capsys, *words) -> str:
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1, err
    assert all(w in err[0] for w in words), err[0]
    return err[0]


def _scenario_file(folder: Path) -> Path:
    path = folder / "tiny.yaml"
    path.write_text(yaml.safe_dump(BASE_SCENARIO))
    return path


def test_save_must_be_an_rrd_file_in_an_existing_folder(tiny, tmp_path, monkeypatch, capsys):
    """A folder, a file in a missing folder, or a name not ending in .rrd: exit 2 on one line
    naming --save, and nothing is created (not even the missing folder)."""
    run, _ = tiny
    before = sorted(os.listdir(run.path))
    folder = tmp_path / "existing"
    folder.mkdir()
    for save, problem in [(folder, "is a folder"),
                          (tmp_path / "missing" / "x.rrd", "does not exist"),
                          (tmp_path / "x.txt", "does not end in .rrd")]:
        assert _cli_main(monkeypatch, ["view", str(run.path), "--save", str(save)]) == 2
        _one_stderr_line(capsys, "dragval: error: --save:", problem)
    assert [p.name for p in tmp_path.iterdir()] == ["existing"] and not any(folder.iterdir())
    assert sorted(os.listdir(run.path)) == before


def test_connect_to_a_closed_port_or_a_bad_address_exits_2_naming_connect(tiny, tmp_path,
                                                                        monkeypatch, capsys):
    run, _ = tiny
    before = sorted(os.listdir(run.path))
    save = tmp_path / "x.rrd"
    closed = f"127.0.0.1:{_closed_port()}"
    argv = ["view", str(run.path), "--connect", closed, "--save", str(save)]
    assert _cli_main(monkeypatch, argv) == 2
    _one_stderr_line(capsys, "dragval: error: --connect:", closed, "rerun --serve-web")
    assert _cli_main(monkeypatch, ["view", str(run.path), "--connect", "127.0.0.1:http"]) == 2
    _one_stderr_line(capsys, "dragval: error: --connect:", "not a viewer address")
    assert not any(tmp_path.iterdir()) and sorted(os.listdir(run.path)) == before


def test_run_rerun_to_a_closed_port_exits_2_before_anything_is_written(tmp_path, monkeypatch,
                                                                     capsys, orekit):
    scenario = _scenario_file(tmp_path)
    closed = f"127.0.0.1:{_closed_port()}"
    argv = ["run", str(scenario), "--out", str(tmp_path / "tiny"), "--rerun", closed]
    assert _cli_main(monkeypatch, argv) == 2
    _one_stderr_line(capsys, "dragval: error: --rerun:", closed, "rerun --serve-web")
    assert [p.name for p in tmp_path.iterdir()] == ["tiny.yaml"]


def test_run_rerun_viewer_gone_during_the_run_warns_once_and_the_run_succeeds(tmp_path, monkeypatch,
                                                                            capfd, orekit):
    """The address answers when the run starts (the up-front check), then nobody listens: the run
    commits, exits 0, and stderr holds one warning line (Rerun's own gRPC chatter silenced)."""
    scenario = _scenario_file(tmp_path)
    listener = socket.create_server(("127.0.0.1", 0))
    listener.settimeout(60)
    port = listener.getsockname()[1]

    def answer_once_then_go_away():
        try:
            listener.accept()[0].close()
        finally:
            listener.close()

    viewer = threading.Thread(target=answer_once_then_go_away)
    viewer.start()
    argv = ["run", str(scenario), "--out", str(tmp_path / "tiny"), "--rerun", f"127.0.0.1:{port}"]
    try:
        assert _cli_main(monkeypatch, argv) == 0
    finally:
        viewer.join()
    err = capfd.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("dragval: warning: --rerun:"), err
    assert "the run itself is complete" in err[0]
    assert len(load_run(tmp_path / "tiny").trajectories) == 2 * N_SAMPLES
    assert sorted(p.name for p in tmp_path.iterdir()) == ["tiny", "tiny.yaml"]


def test_unknown_case_exits_2_before_any_recording_is_made(tiny, monkeypatch, capsys):
    run, _ = tiny
    monkeypatch.setattr(session, "spawn_unavailable_reason", lambda: "no display (test)")
    before = sorted(os.listdir(run.path))
    argv = ["view", str(run.path), "--case", "constant", "--case", "nonexistent"]
    assert _cli_main(monkeypatch, argv) == 2
    _one_stderr_line(capsys, "dragval: error: --case:", "'nonexistent'", "constant, harris-priester")
    assert sorted(os.listdir(run.path)) == before


def test_interrupted_view_leaves_the_previous_view_rrd_whole(tiny, monkeypatch):
    """The fallback RUN_DIR/view.rrd is written under a temporary name and renamed once complete:
    while the recording is written, and after the view is interrupted, the old file is intact
    and no temporary file is left."""
    run, _ = tiny
    monkeypatch.setattr(session, "spawn_unavailable_reason", lambda: "no display (test)")
    target = run.path / session.VIEW_FILE
    target.write_bytes(b"previous")
    before = sorted(os.listdir(run.path))
    seen = []
    send_whole_run = recording.log_run

    def send_then_interrupt(run_, rec, *args, **kwargs):
        send_whole_run(run_, rec, *args, **kwargs)
        rec.flush()
        seen.append(target.read_bytes())
        raise KeyboardInterrupt

    monkeypatch.setattr(recording, "log_run", send_then_interrupt)
    try:
        with pytest.raises(KeyboardInterrupt):
            view(run.path, spawn=True)
        assert seen == [b"previous"] and target.read_bytes() == b"previous"
        assert sorted(os.listdir(run.path)) == before
    finally:
        target.unlink()


def test_run_rerun_failing_before_its_first_satellite_leaves_no_recording(tmp_path, monkeypatch):
    """Bad input found inside the run (before any satellite finished) must not leave an empty
    <out>.view.rrd beside the run folder."""
    parser = argparse.ArgumentParser()
    add_run_options(parser)
    monkeypatch.setattr(session, "spawn_unavailable_reason", lambda: "no display (test)")
    scenario = parse_scenario(copy.deepcopy(BASE_SCENARIO))
    streamer = streamer_from_args(parser.parse_args(["--rerun"]), scenario, tmp_path / "tiny")
    streamer.close()
    assert not any(tmp_path.iterdir())


def test_run_rerun_failing_after_a_satellite_leaves_no_recording_beside_the_run(tiny, tmp_path,
                                                                               monkeypatch):
    """A run writes nothing outside its own folders: a recording meant for <out>/view.rrd has
    nowhere to go when the run fails, so it is discarded, not left as <out>.view.rrd."""
    run, _ = tiny
    parser = argparse.ArgumentParser()
    add_run_options(parser)
    monkeypatch.setattr(session, "spawn_unavailable_reason", lambda: "no display (test)")
    scenario = parse_scenario(copy.deepcopy(BASE_SCENARIO))
    streamer = streamer_from_args(parser.parse_args(["--rerun"]), scenario, tmp_path / "tiny")
    first = run.trajectories[(run.trajectories["case"] == "constant")
                             & (run.trajectories["sat_index"] == 0)]
    streamer.on_piece(first.reset_index(drop=True))
    streamer.close()
    assert not any(tmp_path.iterdir())
