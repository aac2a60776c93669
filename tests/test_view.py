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
from validation.planners.plan import check_planned_trajectory, trajectory_frame
from validation.runs.folder import PLANNED_TRAJECTORY
from validation.runs.replay import replay
from validation.view import (
    Streamer,
    add_run_options,
    blueprint,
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
import rerun.blueprint as rrb  # noqa: E402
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


PLAN_STEP_S = 5400.0             # Li & Mason's step, about an orbit: angles alone do not unwrap
PLAN_END_S = 43200.0             # the plan covers half the day
PLAN_LEAD_DEG = 1.0              # sat1 planned this far ahead of where it flew
PLAN_DRIFT_DEG_PER_S = 3.0 / 86400   # a Keplerian model's common drift from the replay (J2)
PLAN_RAISE_KM = 10.0             # planned radius above the achieved mean semi-major axis


@pytest.fixture(scope="module")
def planned_dir(tiny, tmp_path_factory):
    """The tiny run folder with a plan beside it, as a planner scenario's run has: the achieved
    mean phases on a coarse grid, sat1 PLAN_LEAD_DEG ahead, both drifting by a common rate, the
    radius PLAN_RAISE_KM above the achieved one."""
    run, _ = tiny
    folder = tmp_path_factory.mktemp("planned") / "tiny"
    shutil.copytree(run.path, folder, ignore=shutil.ignore_patterns("*.rrd"))
    t = np.arange(0.0, PLAN_END_S + 1, PLAN_STEP_S)
    traj = run.case("constant").sort_values(["sat_index", "elapsed_s"])
    u = traj["arglat_mean_deg"].to_numpy().reshape(2, -1)
    a = traj["sma_mean_km"].to_numpy().reshape(2, -1)
    grid = traj["elapsed_s"].to_numpy()[:N_SAMPLES]
    at = np.searchsorted(grid, t)
    assert np.array_equal(grid[at], t)                        # plan steps are run samples
    arglat = u[:, at] + PLAN_DRIFT_DEG_PER_S * t + np.array([[0.0], [PLAN_LEAD_DEG]])
    plan = trajectory_frame(run.scenario["epoch"], ["sat0", "sat1"], t, arglat,
                            a[:, at] + PLAN_RAISE_KM, np.full((2, len(t)), 0.0371))
    check_planned_trajectory(plan, ["sat0", "sat1"])
    plan.to_parquet(folder / PLANNED_TRAJECTORY)
    return folder


@pytest.fixture(scope="module")
def planned_saved(planned_dir, tmp_path_factory):
    path = tmp_path_factory.mktemp("planned_view") / "planned.rrd"
    assert view(planned_dir, save=path) == path           # no plan argument: the folder's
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


def _blueprint(path, sent=1, which=-1):
    """Blueprint `which` of the `sent` default blueprints saved (the file lists them in no
    fixed order): views {id: {kind, name, origin, corner, legend, y_range}}, containers
    {id: {kind, name, contents}} (ids 'view/…', 'container/…') and the entities with a visible
    time range."""
    reader = RrdReader(path)
    assert len(reader.blueprints()) == sent
    views, containers, ranges = {}, {}, []
    columns = {"ViewBlueprint:class_identifier": "kind", "ViewBlueprint:display_name": "name",
               "ViewBlueprint:space_origin": "origin", "PlotLegend:corner": "corner",
               "PlotLegend:visible": "legend", "ScalarAxis:range": "y_range",
               "ContainerBlueprint:display_name": "name",
               "ContainerBlueprint:container_kind": "kind",
               "ContainerBlueprint:contents": "contents"}
    for ch in reader.stream(store=reader.blueprints()[which]):
        batch = ch.to_record_batch()
        entity = str(ch.entity_path).strip("/")
        if "VisibleTimeRanges:ranges" in batch.schema.names:
            ranges.append(entity)
        parts = entity.split("/")
        if parts[0] not in ("view", "container"):
            continue
        into = views if parts[0] == "view" else containers
        item = into.setdefault("/".join(parts[:2]), {})
        for column, key in columns.items():
            if column in batch.schema.names:
                value = batch.column(column).to_pylist()[-1]
                item[key] = value if key == "contents" else value[0]
    return views, containers, ranges


def _views_under(containers, views, item):
    if item.startswith("view/"):
        return [item]
    return [v for child in containers[item].get("contents", []) for v in
            _views_under(containers, views, child)]


def _tabs(path, sent=1, which=-1):
    """{tab name: [views inside]} of the one Tabs container."""
    views, containers, _ = _blueprint(path, sent, which)
    tabs = [c for c in containers.values() if c["kind"] == 1]           # ContainerKind.Tabs
    assert len(tabs) == 1
    return {containers[c]["name"]: [views[v] for v in _views_under(containers, views, c)]
            for c in tabs[0]["contents"]}, views


def test_blueprint_one_tab_per_case_each_with_its_own_plots(saved):
    tabs, views = _tabs(saved)
    assert sorted(tabs) == sorted(CASES)
    quantities = [q for q, _, _ in blueprint.QUANTITIES]
    for case, inside in tabs.items():
        assert [v["kind"] for v in inside].count("3D") == 1
        series = [v for v in inside if v["kind"] == "TimeSeries"]
        # one plot per quantity, holding this case's entities only, and saying so in its title
        assert sorted(v["origin"] for v in series) == \
            sorted(paths.plot(q, case) for q in quantities)
        assert all(case in v["name"] and "planned" not in v["name"] for v in series)
    assert sum(v["kind"] == "TimeSeries" for v in views.values()) == 4 * len(CASES)
    # the trails are joined into the last orbit by a visible time range on each trail entity
    _, _, ranges = _blueprint(saved)
    assert sorted(r.split("/overrides")[1].removesuffix("/visualizers") for r in ranges) == \
        sorted(paths.trails(c) for c in CASES)


def _series_points(store, entities, origin):
    """(elapsed_s, value) of every logged scalar under a plot's origin, one row per point."""
    points = []
    for entity in sorted(e for e in entities if e == origin or e.startswith(origin + "/")):
        table = _table(store, entity, paths.ELAPSED)
        t = np.array([pd.Timedelta(x).total_seconds() for x in table.column("elapsed").to_pylist()])
        values = table.column(f"{entity}:Scalars:scalars").to_pylist()
        points += [(ti, v) for ti, row in zip(t, values) if row is not None for v in row]
    return np.array(points)


def _check_legends(path, cases, names_per_plot):
    """Every plot's legend is visible and covers no data: either its corner is empty at the
    automatic range (the data's), or the y range keeps every point below the legend's band.
    Returns the corners used, by plot origin."""
    tabs, _ = _tabs(path)
    store = _store(path)
    entities = _entities(path)
    corners = {}
    for case in cases:
        for v in (v for v in tabs[case] if v["kind"] == "TimeSeries"):
            origin = v["origin"]
            assert v["legend"] is True, v["name"]
            points = _series_points(store, entities, origin)
            t, y = points[:, 0], points[:, 1]
            names = names_per_plot[origin.split("/")[2]]
            height = blueprint.legend_fraction(len(names))
            if "y_range" in v:
                bottom, top = v["y_range"]
                assert v["corner"] == rrb.Corner2D.LeftTop.value
                assert bottom <= y.min() and y.max() <= top - height * (top - bottom), v["name"]
            else:
                width = blueprint.legend_width_fraction(tuple(names))
                corner = rrb.Corner2D(v["corner"]).name
                x = (t - t.min()) / (t.max() - t.min())
                yn = (y - y.min()) / max(y.max() - y.min(), 1e-300)
                in_x = x <= width if corner.startswith("Left") else x >= 1 - width
                in_y = yn >= 1 - height if corner.endswith("Top") else yn <= height
                assert not np.any(in_x & in_y), v["name"]
            corners[origin] = v["corner"]
    return corners


def test_every_legend_shown_where_it_covers_no_data(saved):
    names = {"separation_deg": ["sat0-sat1"], "mean_altitude_km": ["sat0", "sat1"],
             "area_m2": ["sat0", "sat1"], "density_g_km3": ["sat0", "sat1"]}
    corners = _check_legends(saved, CASES, names)
    # the altitude decays from the top left: its legend finds an empty corner (no range set)
    assert corners[paths.plot(paths.MEAN_ALTITUDE, "constant")] != rrb.Corner2D.LeftTop.value


def test_legend_placement_free_corner_headroom_or_hidden():
    span = (0.0, 100.0)
    t = np.linspace(0.0, 100.0, 50)
    names = ["sat0", "sat1"]
    rising = blueprint.Extent.of(span, t, np.stack([t, t / 2], axis=1), names)
    # a rising line leaves the top left empty: legend there, automatic range
    assert blueprint.legend_placement(rising) == blueprint.LegendPlacement(
        True, rrb.Corner2D.LeftTop, None)
    falling = blueprint.Extent.of(span, t, np.stack([100 - t, 90 - t], axis=1), names)
    assert blueprint.legend_placement(falling).corner == rrb.Corner2D.RightTop
    # lines across the whole plot: no free corner; the range makes room above the data
    full = blueprint.Extent.of(span, t, np.stack([np.full_like(t, 1.0), np.full_like(t, 5.0)],
                                                 axis=1), names)
    assert blueprint.free_corner(full) is None
    placed = blueprint.legend_placement(full)
    bottom, top = placed.y_range
    assert placed.visible and placed.corner == rrb.Corner2D.LeftTop
    assert bottom < 1.0 and 5.0 < top - blueprint.legend_fraction(2) * (top - bottom)
    # steps hold their value to the next change (and the last to the end): two step series
    # swapping levels halfway fill every corner; drawn as lines they would stop halfway
    swap = (np.array([0.0, 50.0]), np.array([[5.0, 1.0], [1.0, 5.0]]), names)
    assert blueprint.free_corner(blueprint.Extent.of(span, *swap, steps=True)) is None
    assert blueprint.free_corner(blueprint.Extent.of(span, *swap)) == rrb.Corner2D.RightTop
    # ten satellites: shown in a free corner, hidden rather than squeeze the data below it
    ten = [f"sat{k}" for k in range(10)]
    assert blueprint.legend_placement(blueprint.Extent.of(span, t, np.tile(t[:, None], 10), ten)) \
        == blueprint.LegendPlacement(True, rrb.Corner2D.LeftTop, None)
    flat = blueprint.Extent.of(span, t, np.tile(np.linspace(0, 1, 10), (len(t), 1)), ten)
    assert blueprint.free_corner(flat) is None
    assert not blueprint.legend_placement(flat).visible
    # a legend taller than the plot (a large fleet) is hidden, the range left automatic
    many = blueprint.Extent.of(span, t, np.tile(t[:, None], 40), [f"sat{k}" for k in range(40)])
    assert blueprint.legend_placement(many) == blueprint.LegendPlacement(
        False, rrb.Corner2D.LeftTop, None)
    # series of one name share an entry, as in the viewer
    assert (rising + rising).entries == 2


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
                assert case not in streamer.extents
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
    got, pairs = fleet_mod.successive_separations_deg(fleet.arglat_mean_deg, fleet.names)
    assert np.abs(got - want.to_numpy()).max() < 1e-9
    assert np.abs(want.to_numpy()).max() > 0.01             # the pair did drift apart
    assert pairs == list(want.columns)
    # on a decimated grid too (single angles would no longer unwrap there)
    every_hour = fleet_mod.decimation_rows(fleet.n_times, 12)
    coarse, _ = fleet_mod.successive_separations_deg(fleet.arglat_mean_deg[every_hour], fleet.names)
    assert np.abs(coarse - want.to_numpy()[every_hour]).max() < 1e-9
    # a shuffled table reshapes to the same arrays
    shuffled = fleet_mod.fleet_from_table(traj.sample(frac=1.0, random_state=1))
    np.testing.assert_array_equal(shuffled.xyz_km, fleet.xyz_km)


def _static_names(path, entity):
    for ch in RrdReader(path).stream():
        if str(ch.entity_path) == entity and ch.is_static:
            batch = ch.to_record_batch()
            for column in batch.schema.names:
                if column.endswith(":names") or column.endswith(":labels"):
                    return batch.column(column).to_pylist()[-1]
    return None


def _ghosts(store, case):
    entity = paths.planned(case)
    return np.array(_table(store, entity).column(f"{entity}:Points3D:positions").to_pylist())


def test_planned_run_shows_ghosts_and_planned_separations_for_each_case(tiny, planned_saved):
    """`view RUN_DIR` of a planned run: ghosts and planned separations in every case, from the
    folder's coarse plan. The ghosts keep the planned formation about the achieved one (the
    common drift gone): sat0's 0.5° behind sat0, sat1's 0.5° ahead of sat1, at the planned
    radius; planned separations are the achieved ones less the lead, under the same names."""
    run, _ = tiny
    store = _store(planned_saved)
    entities = _entities(planned_saved)
    plan_rows = int(PLAN_END_S // 300) + 1
    for case in CASES:
        assert {paths.planned(case), paths.plot(paths.SEPARATION, case, "planned")} <= entities
        assert _ghosts(store, case).shape == (plan_rows, 2, 3)
        assert _static_names(planned_saved, paths.planned(case)) == ["sat0 planned", "sat1 planned"]
        planned_sep = _scalars(store, paths.plot(paths.SEPARATION, case, "planned"))
        assert len(planned_sep) == plan_rows
        assert _static_names(planned_saved, paths.plot(paths.SEPARATION, case, "planned")) == \
            _static_names(planned_saved, paths.plot(paths.SEPARATION, case, "achieved")) == \
            ["sat0-sat1"]

    fleet = fleet_mod.fleet_from_table(run.case("constant"), velocities=True)
    achieved_sep = _scalars(store, paths.plot(paths.SEPARATION, "constant", "achieved"))
    knots = np.arange(0, plan_rows, int(PLAN_STEP_S // 300))
    for case in CASES:          # one plan for every density case
        planned_sep = _scalars(store, paths.plot(paths.SEPARATION, case, "planned"))
        assert np.allclose(planned_sep[knots], achieved_sep[knots] - PLAN_LEAD_DEG, atol=1e-9)
        assert np.allclose(planned_sep, achieved_sep[:plan_rows] - PLAN_LEAD_DEG, atol=0.01)

    ghosts = _ghosts(store, "constant")
    achieved = fleet.xyz_km[:plan_rows]
    cos = np.sum(ghosts * achieved, axis=-1) / (np.linalg.norm(ghosts, axis=-1)
                                                * np.linalg.norm(achieved, axis=-1))
    angle_deg = np.degrees(np.arccos(np.clip(cos, -1, 1)))
    assert np.allclose(angle_deg, PLAN_LEAD_DEG / 2, atol=0.02)
    along = np.sum((ghosts - achieved) * fleet.vxyz_km_s[:plan_rows], axis=-1)
    assert np.all(along[:, 0] < 0) and np.all(along[:, 1] > 0)      # behind, ahead
    radius_km = np.linalg.norm(ghosts, axis=-1)
    want_km = fleet.sma_mean_km[:plan_rows] + PLAN_RAISE_KM
    assert np.abs(radius_km[knots] - want_km[knots]).max() < 2e-3      # float32 positions
    # between the plan's steps: interpolated; the achieved mean a swings ~0.2 km within one
    assert np.abs(radius_km - want_km).max() < 0.5


def test_run_without_a_plan_has_no_planned_entities(saved):
    entities = _entities(saved)
    assert not any("planned" in e for e in entities)
    tabs, _ = _tabs(saved)
    assert not any("planned" in v["name"] for inside in tabs.values() for v in inside)


def test_planned_run_blueprint_and_legends(planned_saved):
    tabs, _ = _tabs(planned_saved)
    assert sorted(tabs) == sorted(CASES)
    for case, inside in tabs.items():
        names = {v["origin"]: v["name"] for v in inside}
        assert "planned" in names[paths.plot(paths.SEPARATION, case)]
        assert "planned" in names["/"]                                    # the 3D view
    # planned and achieved lines of a pair share the pair's one legend entry
    names = {"separation_deg": ["sat0-sat1"], "mean_altitude_km": ["sat0", "sat1"],
             "area_m2": ["sat0", "sat1"], "density_g_km3": ["sat0", "sat1"]}
    _check_legends(planned_saved, CASES, names)


def test_planned_utility_hook(planned_dir, tmp_path):
    """The utility hook's output is logged as given, for the achieved and the planned side."""
    def utility(times_s, separations_rad):
        """Trapezoid integral of the summed separations, the shape planners' utilities take."""
        f = separations_rad.sum(axis=0)
        return np.concatenate([[0.0], np.cumsum(0.5 * (f[1:] + f[:-1]) * np.diff(times_s))])

    run = load_run(planned_dir)
    path = tmp_path / "utility.rrd"
    rec = rr.RecordingStream("dragval-test")
    rec.save(path)
    log_run(run, rec, cases=["constant"], utility=utility)
    rec.flush()
    rec.disconnect()
    store = _store(path)
    fleet = fleet_mod.fleet_from_table(run.case("constant"))
    separations, _ = fleet_mod.successive_separations_deg(fleet.arglat_mean_deg, fleet.names)
    logged = _scalars(store, paths.plot(paths.UTILITY, "constant", "achieved"))
    assert np.array_equal(logged, utility(fleet.elapsed_s, np.radians(separations.T)))
    assert logged[-1] > 0
    planned_sep = _scalars(store, paths.plot(paths.SEPARATION, "constant", "planned"))
    planned = _scalars(store, paths.plot(paths.UTILITY, "constant", "planned"))
    rows = fleet.elapsed_s <= PLAN_END_S
    assert np.allclose(planned, utility(fleet.elapsed_s[rows], np.radians(planned_sep[None, :])))
    tabs, _ = _tabs(path)
    assert paths.plot(paths.UTILITY, "constant") in [v["origin"] for v in tabs["constant"]]


def test_streamed_planned_run_gets_its_plan_at_close(tiny, planned_dir, tmp_path):
    """Streaming cannot know the plan of a run not yet written; close(run_dir) logs it from the
    finished folder, and re-sends the layout sized to the data."""
    run, _ = tiny
    path = tmp_path / "streamed_planned.rrd"
    rec, _ = open_stream("planned", save=path, connect=None, spawn=False, fallback=path)
    streamer = Streamer.from_scenario(parse_scenario(run.scenario), rec, decimate=2)
    for case in CASES:
        for k in (0, 1):
            streamer.on_piece(run.case(case).query(f"sat_index == {k}"))
    streamer.close(planned_dir)
    store = _store(path)
    for case in CASES:
        assert _ghosts(store, case).shape == (len(range(0, int(PLAN_END_S // 300) + 1, 2)), 2, 3)
    # the layout sent first (before any data) and the one sent at close, which the viewer shows
    # (the rrd lists the two in no fixed order: the one naming the plan is the one from close)
    layouts = [_tabs(path, sent=2, which=k)[0] for k in (0, 1)]
    with_plan = [all(any("planned" in v["name"] for v in inside) for inside in t.values())
                 for t in layouts]
    assert sorted(with_plan) == [False, True]
    tabs = layouts[with_plan.index(True)]
    # ... laid out as `dragval view` lays out the same data
    viewed = tmp_path / "viewed.rrd"
    view(planned_dir, save=viewed, decimate=2)
    want, _ = _tabs(viewed)
    legend = ("name", "origin", "corner", "legend", "y_range")
    assert {c: [{k: v.get(k) for k in legend} for v in inside] for c, inside in tabs.items()} == \
        {c: [{k: v.get(k) for k in legend} for v in inside] for c, inside in want.items()}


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
