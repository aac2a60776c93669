"""The run folder's figures (runs/figures.py) on synthetic runs: no Orekit, a few seconds."""

import matplotlib
import numpy as np
import pandas as pd
import pytest

from validation.config.constants import WGS84_EQUATORIAL_RADIUS_M
from validation.planners.plan import trajectory_frame
from validation.runs import figures
from validation.runs.comparison import Scoring, compare
from validation.runs.figures import (
    MAX_POINTS,
    altitude_figure,
    area_figure,
    case_stems,
    every,
    figure_names,
    is_figure_name,
    separations_figure,
    write_figures,
)

EPOCH = "2014-02-11T00:00:00Z"
PNG = b"\x89PNG\r\n\x1a\n"
DAY = 86400.0


def _run(n=3, days=5.0, step_s=120.0, plan_step_s=5400.0, cases=("constant", "nrlmsise00")):
    """A run and its plan: the fleet spreads towards 20 deg (planned) and misses it by a
    case-dependent factor (achieved); area switches from max to nominal at a satellite's time."""
    names = [f"sat{k}" for k in range(n)]
    k = np.arange(n)[:, None]
    tp = np.arange(0.0, days * DAY + 1.0, plan_step_s)
    switch_s = (0.2 + 0.5 * k / n) * days * DAY

    def ramp(t):
        return np.clip(t / (0.7 * days * DAY), 0.0, 1.0)[None, :]

    def area(t):
        return np.where((t[None, :] < switch_s) & (k > 0), 0.225, 0.0371)

    plan = trajectory_frame(EPOCH, names, tp, 250.0 - 20.0 * k * ramp(tp),
                            6778.0 - 1e-6 * tp[None, :] * (1 + k), area(tp))
    t = np.arange(0.0, days * DAY + 1.0, step_s)
    frames = []
    for c, case in enumerate(cases):
        u = 250.0 - 20.0 * k * (1 + 0.1 * (c + 1)) * ramp(t) + 0.3 * np.sin(t / 5e4)[None, :]
        one = trajectory_frame(EPOCH, names, t, u, 6778.0 - 1.2e-6 * t[None, :] * (1 + k + c),
                               area(t))
        one = one.rename(columns={"arglat_deg": "arglat_mean_deg", "sma_km": "sma_mean_km"})
        one.insert(2, "case", case)
        frames.append(one.assign(raan_deg=10.0))
    return pd.concat(frames, ignore_index=True), plan


def _line(fig, gid):
    found = [ln for ax in fig.axes for ln in ax.get_lines() if ln.get_gid() == gid]
    assert len(found) == 1, gid
    return found[0]


@pytest.fixture(scope="module")
def small():
    traj, plan = _run()
    return traj, plan, compare(traj, plan, Scoring(20.0))


def _png_files(directory):
    return sorted(p.name for p in directory.iterdir())


def test_with_a_plan_every_figure_is_a_png(tmp_path, small):
    traj, plan, comparison = small
    out = tmp_path / "run" / "figures"  # created, parents too
    paths = write_figures(out, comparison, traj, plan)
    names = ["altitude_constant.png", "altitude_nrlmsise00.png", "area.png",
             "separations_constant.png", "separations_nrlmsise00.png"]
    assert [p.name for p in paths] == names == figure_names(["constant", "nrlmsise00"])
    assert paths == sorted(paths) and all(p.parent == out for p in paths)
    assert _png_files(out) == names  # no temporary file left behind
    assert all(p.read_bytes()[:8] == PNG and is_figure_name(p.name) for p in paths)
    fig = separations_figure(comparison, "constant")
    assert _line(fig, "planned:sat0-sat1").get_linestyle() == "--"
    assert _line(fig, "achieved:sat0-sat1").get_linestyle() == "-"
    assert "planned (dashed) vs achieved (solid)" in fig.axes[0].get_title()
    assert "constant" in fig.axes[0].get_title()
    assert fig.axes[0].get_xlabel() == "time since epoch (days)"


def test_without_a_plan_the_achieved_figures(tmp_path, small):
    traj, _, _ = small
    comparison = compare(traj, None, Scoring(20.0))
    paths = write_figures(tmp_path, comparison, traj)
    assert [p.name for p in paths] == figure_names(["constant", "nrlmsise00"])
    assert all(p.read_bytes()[:8] == PNG for p in paths)
    for fig in (separations_figure(comparison, "nrlmsise00"),
                altitude_figure(traj[traj["case"] == "nrlmsise00"], "nrlmsise00", None),
                area_figure(traj[traj["case"] == "constant"], None)):
        gids = [ln.get_gid() or "" for ax in fig.axes for ln in ax.get_lines()]
        assert gids and not any(g.startswith("planned:") for g in gids)
    assert "no plan" in separations_figure(comparison, "constant").axes[0].get_title()


def test_the_same_inputs_give_the_same_bytes(tmp_path, small):
    traj, plan, _ = small
    traj = traj[traj["case"] == "nrlmsise00"]  # one case: every kind of figure, fewer to draw
    comparison = compare(traj, plan, Scoring(20.0))
    first = write_figures(tmp_path / "a", comparison, traj, plan)
    # a user's matplotlib settings must not change the files dragval compare rebuilds
    with matplotlib.rc_context({"lines.linewidth": 7.0, "font.size": 20, "axes.grid": False}):
        second = write_figures(tmp_path / "b", comparison, traj, plan)
    assert [p.name for p in first] == [p.name for p in second]
    for a, b in zip(first, second):
        assert a.read_bytes() == b.read_bytes(), a.name


def test_unsafe_case_labels_get_safe_unique_names(tmp_path):
    cases = ("NRLMSISE-00 / F10.7=150", "nrlmsise-00 _ f10.7=150", "../$x$")
    stems = case_stems(cases + ("ÿ" * 3, "x" * 80))
    assert list(stems.values()) == ["nrlmsise-00_f10_7_150", "nrlmsise-00_f10_7_150-2", "x",
                                    "case", "x" * 50]
    traj, plan = _run(n=2, days=1.0, step_s=600.0, cases=cases)
    comparison = compare(traj, plan, Scoring(20.0))
    out = tmp_path / "figures"
    paths = write_figures(out, comparison, traj, plan)
    assert len(paths) == 2 * len(cases) + 1 == len(set(paths))
    assert _png_files(out) == [p.name for p in paths] == figure_names(cases)
    assert all(is_figure_name(p.name) for p in paths)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["figures"]  # nothing outside it


def test_a_105_satellite_fleet_has_a_colorbar_not_a_104_entry_legend():
    traj, plan = _run(n=105, days=8.0, step_s=600.0, plan_step_s=DAY, cases=("constant",))
    comparison = compare(traj, plan, Scoring(360.0 / 105))
    drawn = (separations_figure(comparison, "constant"),
             altitude_figure(traj, "constant", plan), area_figure(traj, plan))
    for fig in drawn:
        entries = [t for legend in fig.legends for t in legend.get_texts()]
        assert len(entries) <= 1  # at most the target's
        assert any(ax.get_label() == "<colorbar>" for ax in fig.axes)  # a colorbar's axes
        assert figures.png_bytes(fig)[:8] == PNG
    assert len(drawn[0].axes[0].get_lines()) == 2 * 104 + 1  # achieved, planned per pair; target


def test_the_plotted_lines_are_the_data(small):
    """Downsampled (every k-th sample, the last kept) but exactly the input values."""
    traj, plan, comparison = small
    rows = comparison.separations
    rows = rows[(rows["case"] == "nrlmsise00") & (rows["pair"] == "sat1-sat2")]
    assert len(rows) > MAX_POINTS  # the test exercises the downsampling
    keep = every(len(rows))
    assert keep[0] == 0 and keep[-1] == len(rows) - 1 and keep.size <= MAX_POINTS + 1
    fig = separations_figure(comparison, "nrlmsise00")
    achieved, planned = _line(fig, "achieved:sat1-sat2"), _line(fig, "planned:sat1-sat2")
    assert achieved.get_ydata() == pytest.approx(rows["achieved_sep_deg"].to_numpy()[keep])
    assert achieved.get_xdata() == pytest.approx(rows["elapsed_s"].to_numpy()[keep] / DAY)
    assert planned.get_ydata() == pytest.approx(rows["planned_sep_deg"].to_numpy()[keep])
    target = [ln for ln in fig.axes[0].get_lines() if ln.get_label().startswith("target")]
    assert target and target[0].get_ydata()[0] == 20.0

    case = traj[(traj["case"] == "nrlmsise00")]
    sat = case[case["satellite"] == "sat2"]
    fig = altitude_figure(case, "nrlmsise00", plan)
    alt = _line(fig, "achieved:sat2").get_ydata()
    r_km = WGS84_EQUATORIAL_RADIUS_M / 1e3
    assert alt == pytest.approx(sat["sma_mean_km"].to_numpy()[every(len(sat))] - r_km)
    sat_plan = plan[plan["satellite"] == "sat2"]
    assert _line(fig, "planned:sat2").get_ydata() == pytest.approx(sat_plan["sma_km"] - r_km)


def test_the_area_steps_are_exact(small):
    traj, plan, _ = small
    fig = area_figure(traj[traj["case"] == "constant"], plan)
    sat = traj[(traj["case"] == "constant") & (traj["satellite"] == "sat1")]
    flown = _line(fig, "flown:sat1")
    t_days, area = flown.get_xdata(), flown.get_ydata()
    # replaying the step plot (where='post') at every sample gives the flown area back
    at = np.searchsorted(t_days, sat["elapsed_s"].to_numpy() / DAY + 1e-12, side="right") - 1
    assert area[at] == pytest.approx(sat["area_m2"].to_numpy())
    assert t_days.size <= 4  # start, switch, end
    planned = _line(fig, "planned:sat1")
    assert planned.get_xdata()[-1] == pytest.approx(sat["elapsed_s"].max() / DAY)
    assert set(planned.get_ydata()) == {0.225, 0.0371}


def test_prune_removes_only_stale_figures(tmp_path):
    traj, plan = _run(n=2, days=1.0, step_s=600.0, cases=("constant",))
    comparison = compare(traj, plan, Scoring(20.0))
    (tmp_path / "separations_old-case.png").write_bytes(PNG)
    (tmp_path / "notes.txt").write_text("not ours")
    write_figures(tmp_path, comparison, traj, plan)
    assert (tmp_path / "separations_old-case.png").exists()  # kept unless asked
    write_figures(tmp_path, comparison, traj, plan, prune=True)
    assert _png_files(tmp_path) == sorted(figure_names(["constant"]) + ["notes.txt"])


def test_figure_names_are_recognised():
    assert figures.FIGURES_DIR == "figures"
    for good in ("area.png", "separations_constant.png", "altitude_nrlmsise00-2.png"):
        assert is_figure_name(good)
    for bad in ("area.PNG", "separations_.png", "altitude_a.b.png", ".area.png.x1.tmp",
                "separations_../x.png", "view.rrd"):
        assert not is_figure_name(bad)
    assert is_figure_name(".area.png.k2_x9.tmp", temporary=True)
    assert is_figure_name("area.png", temporary=True)
    assert not is_figure_name(".view.rrd.k2_x9.tmp", temporary=True)
    assert not is_figure_name(".area.png.tmp", temporary=True)
