"""Monte-Carlo ensembles (issue 19): sampling from the seed, dispersions as flown, and the
ensemble run: zero dispersion is the plain replay, thread count changes no bit, a killed
ensemble resumes with only its unfinished members."""

import copy
import json
import math
from datetime import datetime, timezone

import numpy as np
import pandas as pd
import pytest
from conftest import BASE_SCENARIO

from validation.config.scenario import MonteCarlo, parse_scenario
from validation.config.schedule import AreaProfile, dispersed_profile
from validation.ensemble.dispersions import gauss_markov_log, sample_member

BLOCK = {"members": 3, "seed": 19,
         "density": {"scale_log_sigma": 0.3, "markov_log_sigma": 0.2, "markov_correlation_days": 3},
         "drag_coefficient_scale_range": [0.9, 1.1], "high_drag_area_scale_range": [0.4, 1.0],
         "initial_state_sigma": {"radial_m": 100, "along_track_m": 1000, "cross_track_m": 100}}


def _block(**changes) -> MonteCarlo:
    return MonteCarlo.model_validate({**BLOCK, **changes})


# --- sampling (pure numpy) ---------------------------------------------------------------------

def test_a_members_draws_come_from_the_seed_alone():
    block = _block()
    a = [sample_member(block, m, 5, 71) for m in range(3)]
    assert [sample_member(block, m, 5, 71) for m in reversed(range(3))][::-1] == a  # any order
    # member m's values do not depend on how many members there are
    assert sample_member(_block(members=100), 2, 5, 71) == a[2]
    # nor one satellite's on the fleet size, nor the scale on the run length
    assert sample_member(block, 1, 7, 71).satellites[:5] == a[1].satellites
    assert sample_member(block, 1, 5, 10).density_scale == a[1].density_scale
    assert sample_member(_block(seed=20), 0, 5, 71) != a[0]
    assert len({d.density_scale for d in a}) == 3
    assert len(a[0].density_multipliers) == 71


def test_switching_one_dispersion_off_leaves_the_others_draws():
    on = sample_member(_block(), 1, 3, 5)
    off = sample_member(_block(drag_coefficient_scale_range=[1.0, 1.0]), 1, 3, 5)
    assert [s.drag_coefficient_scale for s in off.satellites] == [1.0] * 3
    assert [s.high_drag_area_scale for s in off.satellites] == \
        [s.high_drag_area_scale for s in on.satellites]
    assert off.density_multipliers == on.density_multipliers


def test_zero_dispersion_draws_exact_ones_and_zeros():
    draw = sample_member(MonteCarlo(members=1, seed=3), 0, 4, 2.5)
    assert draw.density_scale == 1.0 and set(draw.density_multipliers) == {1.0}
    assert all(s.drag_coefficient_scale == 1.0 and s.high_drag_area_scale == 1.0
               and s.offset_rtn_m == (0.0, 0.0, 0.0) and not s.moves_state
               for s in draw.satellites)


def test_gauss_markov_has_its_stationary_sigma_and_correlation():
    w = np.random.default_rng(5).standard_normal(200_000)
    phi = math.exp(-1 / 3)
    x = gauss_markov_log(w, 0.5, phi)
    assert np.std(x) == pytest.approx(0.5, rel=0.01)
    assert np.corrcoef(x[:-1], x[1:])[0, 1] == pytest.approx(phi, abs=0.01)
    assert np.corrcoef(x[:-3], x[3:])[0, 1] == pytest.approx(phi**3, abs=0.01)


def test_density_scale_is_log_normal_with_median_one():
    block = _block(members=4000)
    scales = np.array([sample_member(block, m, 1, 1).density_scale for m in range(4000)])
    assert np.median(scales) == pytest.approx(1.0, abs=0.02)
    assert np.std(np.log(scales)) == pytest.approx(0.3, rel=0.04)
    offsets = np.array([sample_member(block, m, 1, 1).satellites[0].offset_rtn_m
                        for m in range(4000)])
    assert np.std(offsets, axis=0) == pytest.approx([100, 1000, 100], rel=0.04)


# --- the area profile as flown ------------------------------------------------------------------

PROFILE = AreaProfile(0.0371, (3600.0, 7200.0), (0.225, 0.0371))


def test_a_zero_dispersion_keeps_the_profile_and_adds_no_switch():
    assert dispersed_profile(PROFILE, multipliers=(1.0, 1.0, 1.0), step_s=3000.0) == PROFILE


def test_drag_dispersions_scale_the_area_and_the_authority_above_nominal():
    flown = dispersed_profile(PROFILE, factor=2.0, high_drag_scale=0.5,
                              multipliers=(1.0, 1.0, 1.5, 1.5), step_s=3000.0, end_s=8000.0)
    a_nom, a_max = 0.0371, 0.225
    high = a_nom + 0.5 * (a_max - a_nom)
    # a switch where the multiplier changes (6000 s) but none where it does not (3000 s) nor
    # at or after the end (9000 s)
    assert flown.switch_s == (3600.0, 6000.0, 7200.0)
    np.testing.assert_allclose(flown.areas_m2, [2 * high, 3 * high, 3 * a_nom], rtol=1e-15)
    assert flown.nominal_m2 == pytest.approx(2 * a_nom, rel=1e-15)
    np.testing.assert_allclose(flown.area_at(np.array([0.0, 3599.0, 3600.0, 6500.0, 9999.0])),
                               [2 * a_nom, 2 * a_nom, 2 * high, 3 * high, 3 * a_nom], rtol=1e-15)


# --- the initial-state error in the local orbital frame --------------------------------------

def test_a_position_error_moves_the_state_along_its_local_orbital_axes(orekit):
    from validation.config.timeutil import to_absolute_date
    from validation.orekit.forces import environment
    from validation.orekit.spec import OrbitSpec
    from validation.orekit.state_offsets import offset_state

    env = environment()
    date = to_absolute_date(datetime(2014, 2, 11, tzinfo=timezone.utc))
    r = 6778137.0
    orbit = OrbitSpec(r, 0.0, 0.0, 0.0, 0.0, 0.0)  # circular, equatorial, at +x
    v = math.sqrt(env.mu_m3_s2 / r)
    base = offset_state(orbit, date, env, (0.0, 0.0, 0.0))
    np.testing.assert_allclose(base.position_m, [r, 0, 0], atol=1e-6)
    np.testing.assert_allclose(base.velocity_m_s, [0, v, 0], atol=1e-6)
    for offset, expected in [((100.0, 0.0, 0.0), [r + 100, 0, 0]),
                             ((0.0, 0.0, -50.0), [r, 0, -50])]:
        moved = offset_state(orbit, date, env, offset)
        np.testing.assert_allclose(moved.position_m, expected, atol=1e-6)
        assert moved.velocity_m_s == base.velocity_m_s
    # along track: 1 km further along the same circle, the velocity turned with it
    u = 1000.0 / r
    moved = offset_state(orbit, date, env, (0.0, 1000.0, 0.0))
    np.testing.assert_allclose(moved.position_m, [r * math.cos(u), r * math.sin(u), 0], atol=1e-6)
    np.testing.assert_allclose(moved.velocity_m_s, [-v * math.sin(u), v * math.cos(u), 0], atol=1e-9)


def test_an_along_track_error_keeps_the_orbit_and_moves_along_it(orekit):
    """Against Orekit's own elements: a 1 km along-track error of an eccentric, inclined orbit
    leaves a, e, i, RAAN and the argument of perigee as they were, and the chord between the
    two positions is 1 km to the arc's curvature (d^3 / 24 r^2, 1e-6 m)."""
    from org.hipparchus.geometry.euclidean.threed import Vector3D
    from org.orekit.orbits import CartesianOrbit, KeplerianOrbit
    from org.orekit.utils import PVCoordinates

    from validation.config.timeutil import to_absolute_date
    from validation.orekit.forces import environment
    from validation.orekit.spec import OrbitSpec
    from validation.orekit.state_offsets import offset_state

    env = environment()
    date = to_absolute_date(datetime(2014, 2, 11, tzinfo=timezone.utc))
    orbit = OrbitSpec(6778137.0, 0.01, math.radians(51.6), math.radians(30.0), math.radians(40.0),
                      math.radians(75.0))

    def kepler(state):
        pv = PVCoordinates(Vector3D(*state.position_m), Vector3D(*state.velocity_m_s))
        k = KeplerianOrbit(CartesianOrbit(pv, env.inertial, date, env.mu_m3_s2))
        return np.array([k.getA(), k.getE(), k.getI(), k.getRightAscensionOfAscendingNode(),
                         k.getPerigeeArgument(), k.getTrueAnomaly()])

    base, moved = (offset_state(orbit, date, env, (0.0, d, 0.0)) for d in (0.0, 1000.0))
    k0, k1 = kepler(base), kepler(moved)
    assert k1[0] == pytest.approx(k0[0], rel=1e-12)
    np.testing.assert_allclose(k1[1:5], k0[1:5], atol=1e-11)
    assert k1[5] > k0[5]  # forwards, the way the satellite flies
    chord = np.linalg.norm(np.subtract(moved.position_m, base.position_m))
    assert chord == pytest.approx(1000.0, abs=0.01)


# --- the ensemble run --------------------------------------------------------------------------

def _scenario(block=BLOCK, name="ens_tiny"):
    doc = copy.deepcopy(BASE_SCENARIO)
    doc.update(name=name, sample_step_s=600, monte_carlo=block, comparison={"target_deg": 1.0})
    return parse_scenario(doc)


@pytest.fixture(scope="module")
def reference(tmp_path_factory, orekit):
    """The 3-member x 2-satellite x 1-day ensemble, run once on 2 threads."""
    from validation.ensemble.run import run_ensemble

    out = tmp_path_factory.mktemp("ens") / "ens_tiny"
    run_ensemble(_scenario(), out.parent, out, threads=2)
    return out


def test_a_small_ensemble_records_its_draws_and_its_physics(reference):
    from validation.ensemble.dispersions import draw_columns

    scenario = _scenario()
    table = pd.read_parquet(reference / "ensemble.parquet")
    assert len(table) == 3 * 2 and list(table["member"].unique()) == [0, 1, 2]
    for row in table.to_dict("records"):
        drawn = draw_columns(sample_member(scenario.monte_carlo, row["member"], 2, 1),
                             row["sat_index"])
        assert {k: row[k] for k in drawn if k != "density_multipliers"} == \
            {k: v for k, v in drawn.items() if k != "density_multipliers"}
        assert list(row["density_multipliers"]) == drawn["density_multipliers"]
    # In a constant density, da/dt is proportional to rho C_D A / m: sat1 flies the nominal area
    # all day, so its altitude spent over the effective factor (density scale x C_D scale x the
    # one daily multiplier) is the same for every member, while the factors differ by tens of %.
    # The floor is the mean semi-major axis' residual short-period wobble, ~10 m of a ~190 m
    # drop in one day, sampled at each member's own final phase.
    sat1 = table[table["sat_index"] == 1]
    factor = (sat1["density_scale"] * sat1["drag_coefficient_scale"]
              * sat1["density_multiplier_mean"]).to_numpy()
    per_factor = sat1["achieved_drop_km"].to_numpy() / factor
    spread = np.ptp(factor) / factor.mean()
    assert spread > 0.2
    assert np.ptp(per_factor) / per_factor.mean() < min(0.07, spread / 4)
    # sat0 adds 6 h at A_nom + h (A_max - A_nom): its drop over sat1's follows the areas
    sat0 = table[table["sat_index"] == 0]
    f0 = (sat0["density_scale"] * sat0["drag_coefficient_scale"]
          * sat0["density_multiplier_mean"]).to_numpy()
    a_nom, a_max = scenario.spacecraft.area_nominal_m2, scenario.spacecraft.area_max_m2
    area_days = (a_nom * 0.75 + (a_nom + sat0["high_drag_area_scale"].to_numpy()
                                 * (a_max - a_nom)) * 0.25)
    expected = f0 * area_days / (factor * a_nom)
    np.testing.assert_allclose(sat0["achieved_drop_km"].to_numpy() / sat1["achieved_drop_km"].to_numpy(),
                               expected, rtol=0.07)
    text = (reference / "ensemble.md").read_text()
    assert "3 members (seed 19)" in text and "P(final worst spacing error" in text
    assert sorted(p.name for p in (reference / "figures").iterdir()) == [
        "fan_altitude_constant.png", "fan_separations_constant.png",
        "hist_final_error_constant.png"]


def test_one_or_two_threads_give_the_same_ensemble_bytes(reference, tmp_path):
    from validation.ensemble.run import run_ensemble

    out = run_ensemble(_scenario(), tmp_path, tmp_path / "ens_tiny", threads=1)
    for name in ("ensemble.parquet", "ensemble_series.parquet", "ensemble.md",
                 "figures/fan_separations_constant.png"):
        assert (out / name).read_bytes() == (reference / name).read_bytes(), name


def test_a_dask_cluster_gives_the_threads_ensemble_bytes(reference, tmp_path):
    # members x satellites as tasks on two worker processes, each with its own JVM: the
    # same seed must give the same bits as local threads, whichever worker flew what
    from validation.ensemble.run import run_ensemble
    from validation.ops.nightly import dask_client

    with dask_client("local") as client:
        out = run_ensemble(_scenario(), tmp_path, tmp_path / "ens_tiny", executor=client)
        workers = client.scheduler_info()["workers"]
    assert len(workers) == 2
    manifest = json.loads((out / "manifest.json").read_text())
    assert (manifest["executor"], manifest["threads"]) == ("Client", None)
    for name in ("ensemble.parquet", "ensemble_series.parquet", "ensemble.md"):
        assert (out / name).read_bytes() == (reference / name).read_bytes(), name


def test_a_member_whose_truth_fails_is_kept_off_target_and_the_ensemble_goes_on(
        reference, tmp_path, monkeypatch):
    """Member 1's satellite 0 raises a Java exception (as Orekit's integrator does when a
    satellite in a dense member's air re-enters: 'minimal step size reached'): the ensemble
    finishes, keeps member 1 off target with the error and NaN scores (out of the percentiles),
    members 0 and 2 are the reference's to the bit, and an ensemble interrupted after member 1
    resumes without flying it again."""
    import jpype

    from validation.ensemble import run as ens

    real_apply, real_table = ens.apply_draw, ens.satellite_table
    flown = []

    def apply_draw(draw, scenario, k, profile, base):
        flown.append(draw.member)
        moved = real_apply(draw, scenario, k, profile, base)
        return (moved[0], "fail") if (draw.member, k) == (1, 0) else moved

    def satellite_table(*args, initial_state=None, **kw):
        if isinstance(initial_state, str):
            raise jpype.JClass("java.lang.IllegalStateException")("minimal step size (test)")
        return real_table(*args, initial_state=initial_state, **kw)

    def stop_after_second(member):
        if member == 1:
            raise KeyboardInterrupt

    monkeypatch.setattr(ens, "apply_draw", apply_draw)
    monkeypatch.setattr(ens, "satellite_table", satellite_table)
    out = tmp_path / "ens_tiny"
    with pytest.raises(KeyboardInterrupt):
        ens.run_ensemble(_scenario(), tmp_path, out, threads=1, on_member=stop_after_second)
    assert flown[:4] == [0, 0, 1, 1]
    flown.clear()
    ens.run_ensemble(_scenario(), tmp_path, out, threads=2)
    assert flown == [2, 2]  # member 2's two satellites: member 1 was kept as failed
    table = pd.read_parquet(out / "ensemble.parquet")
    ref = pd.read_parquet(reference / "ensemble.parquet")
    failed = table[table["member"] == 1]
    assert len(failed) == 2 and not failed["on_target"].any()
    assert set(failed["failure"]) == {"satellite 0: java.lang.IllegalStateException: "
                                      "minimal step size (test)"}
    assert failed["achieved_final_error_max_deg"].isna().all()
    assert list(failed["density_scale"]) == list(ref[ref["member"] == 1]["density_scale"])
    for m in (0, 2):
        pd.testing.assert_frame_equal(
            table[table["member"] == m].drop(columns="failure").reset_index(drop=True),
            ref[ref["member"] == m].drop(columns="failure", errors="ignore").reset_index(drop=True))
    assert (table[table["member"] != 1]["failure"] == "").all()
    text = (out / "ensemble.md").read_text()
    assert "Members whose truth failed (1; kept, off target, out of the percentiles): 1 " in text
    # the median of the two flown members' worst errors (a member's value: the lower one)
    worst = ref[ref["member"] != 1].drop_duplicates("member")["achieved_final_error_max_deg"]
    assert f"| {worst.min():.4g} |" in text.split("final worst spacing error (deg)")[1].split("\n")[0]


def test_a_zero_dispersion_member_is_the_plain_replay_bit_for_bit(tmp_path, orekit):
    from validation.ensemble.run import KEPT_COLUMNS, member_piece, run_ensemble
    from validation.runs.comparison import compare, scoring_for
    from validation.runs.folder import load_run
    from validation.runs.replay import replay

    plain = _scenario(block=None, name="zero")
    zero = _scenario(block={"members": 1, "seed": 5}, name="zero")
    run = load_run(replay(plain, tmp_path, tmp_path / "plain"))
    draw = sample_member(zero.monte_carlo, 0, 2, 1)
    for k in range(2):
        piece = member_piece(zero.resolved_dict(), str(tmp_path), "constant", k, None, draw)
        flown = run.trajectories[run.trajectories["sat_index"] == k][KEPT_COLUMNS]
        pd.testing.assert_frame_equal(piece.reset_index(drop=True), flown.reset_index(drop=True),
                                      check_exact=True)
    out = run_ensemble(zero, tmp_path, tmp_path / "zero_ens", threads=2)
    row = pd.read_parquet(out / "ensemble.parquet").iloc[0]
    expected = compare(run.trajectories, None, scoring_for(plain)).summary.iloc[0]
    for column in ("achieved_final_error_max_deg", "achieved_utility_deg_days",
                   "achieved_altitude_spent_km", "final_raan_spread_deg"):
        assert row[column] == expected[column], column


def test_a_killed_ensemble_resumes_with_only_its_unfinished_members(reference, tmp_path, capsys):
    from validation.ensemble.run import run_ensemble

    out = tmp_path / "ens_tiny"

    def kill_after_second(member):
        if member == 1:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_ensemble(_scenario(), tmp_path, out, threads=1, on_member=kill_after_second)
    pieces = tmp_path / "ens_tiny.partial" / "pieces"
    assert sorted(p.name for p in pieces.iterdir()) == [
        "member_00000.parquet", "member_00000_series.parquet",
        "member_00001.parquet", "member_00001_series.parquet"]
    (pieces / "member_00000.parquet").write_bytes(b"not parquet")  # damaged: recomputed
    counts = []
    run_ensemble(_scenario(), tmp_path, out, threads=2,
                 members_done=lambda done, members: counts.append((done, members)))
    assert "1 damaged member(s)" in capsys.readouterr().err
    assert counts == [(1, 3), (2, 3), (3, 3)]  # member 1 resumed, then one line per member
    manifest = json.loads((out / "manifest.json").read_text())
    assert (manifest["members_computed"], manifest["members_resumed"]) == (2, 1)
    assert (out / "ensemble.parquet").read_bytes() == (reference / "ensemble.parquet").read_bytes()
    assert not (tmp_path / "ens_tiny.partial").exists()


def test_a_larger_ensemble_takes_over_a_smaller_ones_members(reference, tmp_path):
    from validation.ensemble.run import run_ensemble, with_members

    out = tmp_path / "ens_tiny"
    run_ensemble(with_members(_scenario(), 2), tmp_path, out, threads=2)
    run_ensemble(_scenario(), tmp_path, out, threads=2)
    manifest = json.loads((out / "manifest.json").read_text())
    assert (manifest["members"], manifest["members_computed"], manifest["members_resumed"]) == (3, 1, 2)
    assert (out / "ensemble.parquet").read_bytes() == (reference / "ensemble.parquet").read_bytes()


def test_an_ensemble_without_a_monte_carlo_block_names_the_field_and_the_single_run(tmp_path):
    from test_closed_loop_ensemble import TINY

    from validation.config.errors import InputError
    from validation.ensemble.run import run_ensemble
    from validation.operations.ensemble import run_closed_loop_ensemble

    for run, scenario, single in [
            (run_ensemble, _scenario(block=None), "runs.pipeline.run_scenario"),
            (run_closed_loop_ensemble, parse_scenario(copy.deepcopy(TINY)),
             "operations.runfolder.run_closed_loop_folder")]:
        with pytest.raises(InputError, match=f"monte_carlo.*{single}"):
            run(scenario, tmp_path, tmp_path / "out")
    assert list(tmp_path.iterdir()) == []  # nothing written
