"""Closed-loop Monte-Carlo ensembles (issue #20 item 4): a member with no dispersion and the
single loop's navigation is the single closed loop bit for bit, a member's truth flies its
dispersions, thread count changes no bit, an interrupted ensemble resumes with only its
unfinished members."""

import copy
import json

import numpy as np
import pandas as pd
import pytest

from validation.config.scenario import parse_scenario
from validation.ensemble.dispersions import draw_columns, sample_member

DAY = 86400.0

# Two Doves, 3 days, a 1 deg target in 2 days: Li & Mason's optimal control on 20 intervals
# replans in ~2 s; the cheapest Orekit truth that still has mean elements (J2 only, constant
# air). The 1-day replan cadence gives three replans, one of them an infeasible verdict that
# moves the target date to day 3 (the loop's every path).
TINY = {
    "name": "cl_tiny", "epoch": "2014-02-11T00:00:00Z", "duration_days": 3, "sample_step_s": 600,
    "spacecraft": {"mass_kg": 4.9, "drag_coefficient": 2.2, "area_nominal_m2": 0.0371,
                   "area_max_m2": 0.225, "srp_area_m2": 0.0371},
    "fleet": {"count": 2, "orbit": {"altitude_km": 400, "inclination_deg": 51.6}},
    "schedule": {"kind": "planner"},
    "planner": {"method": "li-mason-optimal", "theta_target_deg": 1.0, "horizon_days": 2,
                "density_kg_m3": 2.5e-12, "options": {"n_intervals": 20}},
    "utility": {"kind": "hbt", "params": {"steepness": 10.0, "centre_fraction": 0.75}},
    "truth": {"gravity": {"degree": 2, "order": 0}, "srp": {"enabled": False},
              "third_bodies": {"sun": False, "moon": False},
              "density": {"mode": "constant", "rho_kg_m3": 2.5e-12}},
    "operations": {"replan_every_days": 1, "navigation": {"along_track_sigma_m": 100, "seed": 3},
                   "density": {"kind": "estimated", "window_days": 2, "minimum_days": 1}},
}
BLOCK = {"members": 3, "seed": 19,
         "density": {"scale_log_sigma": 0.3, "markov_log_sigma": 0.2, "markov_correlation_days": 3},
         "drag_coefficient_scale_range": [0.9, 1.1], "high_drag_area_scale_range": [0.4, 1.0],
         "initial_state_sigma": {"radial_m": 0, "along_track_m": 1000, "cross_track_m": 0}}


def tiny(monte_carlo=None, **changes):
    doc = copy.deepcopy(TINY)
    doc.update(changes)
    if monte_carlo is not None:
        doc["monte_carlo"] = copy.deepcopy(monte_carlo)
    return parse_scenario(doc)


def _numbers(frame):
    return frame[[c for c in frame.columns if frame[c].dtype.kind == "f"]].to_numpy()


def test_member_navigation_seeds_come_from_the_seed_and_the_member_alone():
    from validation.operations.ensemble import member_navigation_seed

    seeds = [member_navigation_seed(3, m) for m in range(50)]
    assert len(set(seeds)) == 50 and all(0 <= s < 2**63 for s in seeds)
    assert member_navigation_seed(3, 7) == seeds[7] and member_navigation_seed(4, 7) != seeds[7]


def test_a_zero_dispersion_member_with_the_single_navigation_is_the_single_loop(orekit, tmp_path):
    from validation.operations.ensemble import member_loop
    from validation.operations.loop import run_closed_loop

    scenario = tiny({"members": 1, "seed": 5})
    single = run_closed_loop(scenario, tmp_path, scenario.operations, threads=1)
    draw = sample_member(scenario.monte_carlo, 0, 2, 3)
    member = member_loop(scenario, tmp_path, "constant", draw,
                         navigation_seed=scenario.operations.navigation.seed)
    assert np.array_equal(_numbers(member.trajectory), _numbers(single.trajectory))
    timing = ["solve_time_s"]
    pd.testing.assert_frame_equal(member.replans.drop(columns=timing),
                                  single.replans.drop(columns=timing), check_exact=True)
    assert (single.replans["status"] == "infeasible").any()  # the verdict path was flown too


def test_a_members_truth_flies_its_dispersions(orekit, tmp_path):
    """The member's trajectory is the replay of its commanded schedule through its dispersions
    (`flown_profile`) from its moved initial states, up to the integrator restarts at each
    replan; the undispersed replay of the same schedule is far from it."""
    from validation.ensemble.run import flown_profile, member_state
    from validation.operations.ensemble import member_loop
    from validation.runs.replay import satellite_table
    from validation.runs.specs import density_specs

    scenario = tiny(BLOCK)
    draw = sample_member(scenario.monte_carlo, 0, 2, 3)  # drag factor ~1.6
    res = member_loop(scenario, tmp_path, "constant", draw, navigation_seed=11)
    density = density_specs(scenario, tmp_path)[0]
    for k, commanded in enumerate(res.profiles):
        ours = res.trajectory[res.trajectory["sat_index"] == k].reset_index(drop=True)
        flown = satellite_table(scenario, tmp_path, density, k,
                                flown_profile(draw, scenario, k, commanded),
                                initial_state=member_state(draw, scenario, k, tmp_path))
        plain = satellite_table(scenario, tmp_path, density, k, commanded)
        alt = lambda t: t["sma_mean_km"].to_numpy() * 1e3  # noqa: E731
        # the restarts' integrator-level differences (a zero-dispersion member is as far from
        # the uninterrupted replay): decimetres, tens of metres along track after 3 days
        arglat = lambda t: t["arglat_mean_deg"].to_numpy()  # noqa: E731
        assert np.max(np.abs(alt(ours) - alt(flown))) < 0.5  # m
        assert np.max(np.abs(arglat(ours) - arglat(flown))) < 1e-3  # deg
        assert abs(arglat(ours)[-1] - arglat(plain)[-1]) > 1e-2
        # the undispersed truth: hundreds of metres of decay apart, and the initial offset: d
        # along the satellite's own orbit moves its mean argument of latitude by d / a
        assert np.max(np.abs(alt(ours) - alt(plain))) > 100.0
        gap = ours["arglat_mean_deg"].iloc[0] - plain["arglat_mean_deg"].iloc[0]
        offset = np.radians((gap + 180.0) % 360.0 - 180.0)  # across 0/360
        assert offset * 6778e3 == pytest.approx(draw.satellites[k].offset_rtn_m[1], abs=30.0)


@pytest.fixture(scope="module")
def reference(tmp_path_factory, orekit):
    """The 3-member closed-loop ensemble, run once on 2 threads."""
    from validation.operations.ensemble import run_closed_loop_ensemble

    out = tmp_path_factory.mktemp("clens") / "cl_tiny"
    run_closed_loop_ensemble(tiny(BLOCK), out.parent, out, threads=2)
    return out


def test_a_closed_loop_ensemble_records_draws_scores_and_replans(reference):
    from validation.ensemble.outputs import wilson_interval
    from validation.operations.ensemble import member_navigation_seed
    from validation.operations.metrics import DRIFT_LIMIT_DEG_DAY

    scenario = tiny(BLOCK)
    table = pd.read_parquet(reference / "ensemble.parquet")
    replans = pd.read_parquet(reference / "replans.parquet")
    assert list(table["member"]) == [0, 1, 2] and set(table["case"]) == {"constant"}
    for row in table.to_dict("records"):
        m = int(row["member"])
        draw = sample_member(scenario.monte_carlo, m, 2, 3)
        assert row["density_scale"] == draw.density_scale
        assert list(row["drag_coefficient_scale"]) == [draw_columns(draw, k)["drag_coefficient_scale"]
                                                       for k in range(2)]
        assert list(row["along_track_error_m"]) == [s.offset_rtn_m[1] for s in draw.satellites]
        assert row["navigation_seed"] == member_navigation_seed(3, m)
        mine = replans[replans["member"] == m]
        assert row["replans"] == len(mine) >= 2  # daily to the (possibly moved) horizon end
        assert row["infeasible_verdicts"] == int((mine["status"] != "planned").sum())
        assert row["final_density_scale"] == mine["density_scale"].iloc[-1]
        assert row["on_target"] == (row["max_error_deg"] <= 0.5
                                    and row["max_drift_deg_day"] < DRIFT_LIMIT_DEG_DAY)
    # members' fixes and truths differ: their estimates and scores do
    assert table["final_density_scale"].nunique() == 3
    k = int(table["on_target"].sum())
    low, high = wilson_interval(k, 3)
    text = (reference / "ensemble.md").read_text()
    assert f"= {k}/3 = {k / 3:.2f} (95 % Wilson interval {low:.2f} ... {high:.2f})" in text
    assert "drifting by less than 0.05 deg/day" in text
    assert sorted(p.name for p in (reference / "figures").iterdir()) == [
        "fan_altitude_constant.png", "fan_separations_constant.png",
        "hist_final_error_constant.png"]
    manifest = json.loads((reference / "manifest.json").read_text())
    assert manifest["kind"] == "closed_loop_ensemble" and manifest["members_computed"] == 3


def test_one_or_two_threads_give_the_same_closed_loop_ensemble_bytes(reference, tmp_path):
    from validation.operations.ensemble import run_closed_loop_ensemble

    out = run_closed_loop_ensemble(tiny(BLOCK), tmp_path, tmp_path / "cl_tiny", threads=1)
    for name in ("ensemble.parquet", "ensemble_series.parquet", "ensemble.md"):
        assert (out / name).read_bytes() == (reference / name).read_bytes(), name


def test_a_member_flown_again_is_its_ensemble_row(reference, tmp_path):
    """`rerun_members` gives member 2 the draws and navigation seed it had in the ensemble:
    with the same operations its scores are the ensemble's to the bit (what
    benchmarks/closed_loop_oracle.py relies on when it changes only the operations)."""
    from validation.operations.ensemble import rerun_members

    again = rerun_members(tiny(BLOCK), tmp_path, [2], threads=1)
    row = pd.read_parquet(reference / "ensemble.parquet").set_index("member").loc[2]
    assert list(again["member"]) == [2]
    for column in ("max_error_deg", "max_drift_deg_day", "mean_altitude_spent_km",
                   "final_density_scale", "horizon_end_days", "on_target"):
        assert again[column].iloc[0] == row[column], column


def test_an_interrupted_closed_loop_ensemble_resumes_with_only_its_unfinished_members(
        reference, tmp_path, capsys):
    from validation.operations.ensemble import run_closed_loop_ensemble

    out = tmp_path / "cl_tiny"

    def stop_after_second(member):
        if member == 1:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_closed_loop_ensemble(tiny(BLOCK), tmp_path, out, threads=1, on_member=stop_after_second)
    pieces = tmp_path / "cl_tiny.partial" / "pieces"
    assert sorted(p.name for p in pieces.iterdir()) == [
        f"member_0000{m}{s}.parquet" for m in (0, 1) for s in ("", "_replans", "_series")]
    (pieces / "member_00000.parquet").write_bytes(b"not parquet")  # damaged: recomputed
    run_closed_loop_ensemble(tiny(BLOCK), tmp_path, out, threads=2)
    assert "1 damaged member(s)" in capsys.readouterr().err
    manifest = json.loads((out / "manifest.json").read_text())
    assert (manifest["members_computed"], manifest["members_resumed"]) == (2, 1)
    assert (out / "ensemble.parquet").read_bytes() == (reference / "ensemble.parquet").read_bytes()
    assert not (tmp_path / "cl_tiny.partial").exists()


def test_a_truth_that_stops_a_day_after_its_horizon_keeps_the_scores(orekit, tmp_path):
    """`operations.truth_after_horizon_days: 1`: each member's truth ends the free day after its
    own (possibly moved) horizon end instead of at duration_days, and the scores, which read
    nothing later, are those of the truth flown to the end."""
    from validation.config.errors import InputError
    from validation.operations.ensemble import SCORES, run_closed_loop_ensemble

    block = {**BLOCK, "members": 2}
    long = tiny(block, duration_days=6)
    ops = {**TINY["operations"], "truth_after_horizon_days": 1}
    short = tiny(block, duration_days=6, operations=ops)
    full = pd.read_parquet(run_closed_loop_ensemble(long, tmp_path, tmp_path / "a", threads=2)
                           / "ensemble.parquet")
    cut_dir = run_closed_loop_ensemble(short, tmp_path, tmp_path / "b", threads=2)
    cut = pd.read_parquet(cut_dir / "ensemble.parquet")
    assert list(full["truth_days"]) == [6.0, 6.0]
    assert list(cut["truth_days"]) == list(cut["horizon_end_days"] + 1) and max(cut["truth_days"]) < 6
    # the samples before the truth's last integration step are the same bits; the free day's
    # last one is interpolated in a step the longer truth does not end there
    for column in ("max_error_deg", "mean_altitude_spent_km", "horizon_end_days", "replans"):
        assert list(cut[column]) == list(full[column]), column
    for column, _ in SCORES:
        np.testing.assert_allclose(cut[column], full[column], rtol=1e-9, atol=1e-9, err_msg=column)
    manifest = json.loads((cut_dir / "manifest.json").read_text())
    assert manifest["sat_days_computed"] == 2 * float(cut["truth_days"].sum())
    with pytest.raises(InputError, match="operations.truth_after_horizon_days: is 1.001 d"):
        tiny(operations={**ops, "truth_after_horizon_days": 1.001})


def test_the_closed_loop_report_adds_each_studys_ensemble_rows(orekit, tmp_path, monkeypatch):
    """`dragval tables closed-loop --members N`'s code path on the tiny study: its ensemble's
    row beside the open and closed loops (and the closed loop with a 6 h command latency),
    P(criterion) as the ensemble's members have it."""
    import yaml

    from validation.reports import closed_loop
    from validation.reports.closed_loop import write_closed_loop_report

    monkeypatch.setattr(closed_loop, "LATENCY_H", {"cl_tiny": 6.0})

    scenarios = tmp_path / "scenarios"
    scenarios.mkdir()
    (scenarios / "cl_tiny.yaml").write_text(yaml.safe_dump(TINY))
    (scenarios / "cl_tiny_ensemble.yaml").write_text(yaml.safe_dump(
        {**TINY, "name": "cl_tiny_ensemble", "monte_carlo": BLOCK}))
    table = write_closed_loop_report(scenarios, tmp_path / "report", threads=2,
                                     studies=("cl_tiny",), members=2, runs=tmp_path / "runs")
    assert list(table["run"]) == ["open loop", "closed loop", "closed loop, latency 6 h",
                                  "closed loop, latency 6 h, predicted", "closed loop, 2 members"]
    prompt, late, ahead = table.iloc[1], table.iloc[2], table.iloc[3]
    assert late["replans"] == prompt["replans"] and late["max_error_deg"] != prompt["max_error_deg"]
    assert ahead["max_error_deg"] not in (late["max_error_deg"], prompt["max_error_deg"])
    members = pd.read_parquet(tmp_path / "runs" / "closed_loop" / "cl_tiny_ensemble" /
                              "ensemble.parquet")
    row = table.iloc[4]
    assert row["members"] == 2 and row["p_on_target"] == members["on_target"].mean()
    assert row["max_error_deg"] == np.percentile(members["max_error_deg"], 50,
                                                 method="inverted_cdf")
    assert "closed loop, 2 members" in (tmp_path / "report" / "README.md").read_text()
    assert len(pd.read_csv(tmp_path / "report" / "results.csv")) == 5


def test_a_member_whose_truth_fails_is_kept_off_target_and_the_ensemble_goes_on(
        reference, tmp_path, monkeypatch):
    """Member 1's truth raises a Java exception (as NRLMSISE-00 does for a satellite decayed out
    of its range) after its first replan: the ensemble finishes, keeps member 1 off target with
    the error and the replan it made, and members 0 and 2 are the reference's to the bit."""
    import jpype

    from validation.operations import ensemble as ens

    real = ens.member_loop

    def member_loop(scenario, base, case, draw, **kw):
        if draw.member != 1:
            return real(scenario, base, case, draw, **kw)
        kw["on_replan"]({c: None for c in ens.REPLAN_COLUMNS} | {"replan": 0, "status": "planned"})
        raise jpype.JClass("java.lang.IllegalStateException")("Infinite value appears (test)")

    monkeypatch.setattr(ens, "member_loop", member_loop)
    out = ens.run_closed_loop_ensemble(tiny(BLOCK), tmp_path, tmp_path / "cl_tiny", threads=1)
    table = pd.read_parquet(out / "ensemble.parquet")
    ref = pd.read_parquet(reference / "ensemble.parquet")
    failed = table[table["member"] == 1].iloc[0]
    assert not failed["on_target"] and "Infinite value appears (test)" in failed["failure"]
    assert np.isnan(failed["max_error_deg"])
    # the reference's numbers (the failed member's NaN row makes its integer columns floats)
    numeric = [c for c in ref.columns if ref[c].dtype.kind in "fiub"]
    for m in (0, 2):
        ours, theirs = table[table["member"] == m], ref[ref["member"] == m]
        assert np.array_equal(ours[numeric].to_numpy(float), theirs[numeric].to_numpy(float),
                              equal_nan=True)
    replans = pd.read_parquet(out / "replans.parquet")
    assert len(replans[replans["member"] == 1]) == 1
    assert "Members whose truth failed (1" in (out / "ensemble.md").read_text()


def test_the_report_counts_the_members_within_tolerance_and_those_proven_out_of_reach(tmp_path):
    """Four members: on target; within the tolerance but drifting; off, with a verdict that
    found no feasible horizon within the truth (out of reach, proven); off, every verdict
    with a horizon (a miss)."""
    from validation.operations.ensemble import SCORES
    from validation.reports.closed_loop import ensemble_report_rows

    error = [0.2, 0.5, 40.0, 3.0]
    members = pd.DataFrame({"member": range(4), "case": "c", "target_deg": 1.0,
                            "tolerance_deg": 1.0, "on_target": [True, False, False, False],
                            **{column: 0.0 for column, _ in SCORES}})
    members["max_error_deg"] = error
    members["horizon_end_days"] = 2.0
    replans = pd.DataFrame({"member": [0, 2, 2, 3], "case": "c",
                            "status": ["planned", "infeasible", "infeasible", "infeasible"],
                            "shortest_feasible_days": [np.nan, 30.0, np.nan, 12.0]})
    members.to_parquet(tmp_path / "ensemble.parquet")
    replans.to_parquet(tmp_path / "replans.parquet")
    (tmp_path / "manifest.json").write_text(json.dumps({"wall_s": 1.0, "cpu_s_main_process": 1.0}))
    (row,) = ensemble_report_rows(tmp_path, "study", parse_scenario(TINY))
    assert (row["members"], row["on_target_members"]) == (4, 1)
    assert row["within_tolerance_members"] == 2
    assert row["no_horizon_verdict_members"] == 1


def test_the_report_counts_the_members_any_loop_could_bring_to_the_ring(tmp_path):
    """With the air's scale a Sin 2017 ensemble's row says how many members reach the ring in
    the truth's days knowing their draws, and how many of those the loop brought there."""
    from validation.operations.ensemble import SCORES
    from validation.reports.closed_loop import ensemble_report_rows, member_shortest_horizons

    doc = {"name": "sin3", "epoch": "2018-01-01T00:00:00Z", "duration_days": 120,
           "sample_step_s": 600,
           "spacecraft": {"mass_kg": 4.9, "drag_coefficient": 2.2, "area_nominal_m2": 0.0371,
                          "area_max_m2": 0.225, "srp_area_m2": 0.0371},
           "fleet": {"count": 3, "orbit": {"semi_major_axis_km": 6846.0, "inclination_deg": 90.0}},
           "schedule": {"kind": "planner"},
           "planner": {"method": "sin2017-lp", "horizon_days": 71,
                       "options": {"eps_omega_rad_s": 1e-9}},
           "truth": {"density": {"mode": "constant", "rho_kg_m3": 5.9616e-13}},
           "monte_carlo": {"members": 3, "seed": 4, "density": {"scale_log_sigma": 0.3},
                           "high_drag_area_scale_range": [0.4, 1.0]}}
    scenario = parse_scenario(doc)
    days = member_shortest_horizons(scenario, 0.3)["shortest_days"].to_numpy()
    assert np.nanmin(days) <= 120 < np.nanmax(days)  # the seed gives both kinds
    members = pd.DataFrame({"member": range(3), "case": "c", "target_deg": 120.0,
                            "tolerance_deg": 1.0, "on_target": False,
                            **{column: 0.0 for column, _ in SCORES}})
    members["max_error_deg"] = 0.5  # every member within the tolerance
    members.to_parquet(tmp_path / "ensemble.parquet")
    pd.DataFrame({"member": [0], "case": "c", "status": ["planned"],
                  "shortest_feasible_days": [np.nan]}).to_parquet(tmp_path / "replans.parquet")
    (tmp_path / "manifest.json").write_text(json.dumps({"wall_s": 1.0, "cpu_s_main_process": 1.0}))
    (row,) = ensemble_report_rows(tmp_path, "sin3", scenario, 0.3)
    reachable = int(np.sum(days <= 120))
    assert row["reachable_in_truth_members"] == row["within_of_reachable_members"] == reachable
    assert "reachable_in_truth_members" not in ensemble_report_rows(tmp_path, "sin3", scenario)[0]


def test_the_report_says_when_an_ensemble_ran_fewer_members_than_its_scenario(tmp_path):
    """A Sin 2017 ensemble row of 4 members under a scenario of 100: the target line says it is
    the first 4 of 100; with the scenario's own count it says nothing of the kind."""
    from validation.reports.closed_loop import _sin_ensemble_lines

    row = {"study": "sin3", "run": "closed loop, 4 members", "members": 4,
           "within_tolerance_members": 3, "no_horizon_verdict_members": 1, "tolerance_deg": 1.0,
           "on_target_members": 3, "p_on_target": 0.75, "p_on_target_low": 0.3,
           "p_on_target_high": 0.95}
    for declared, said in ((100, True), (4, False)):
        (tmp_path / "sin3_ensemble.yaml").write_text(f"monte_carlo: {{members: {declared}}}\n")
        (line,) = _sin_ensemble_lines([row], "sin3", tmp_path)
        assert ("the first 4 of the scenario's 100 members" in line) is said
        assert line.startswith("  Ensemble") and "3 of 4 members end within 1 deg" in line
    assert _sin_ensemble_lines([row], "other", tmp_path) == []
