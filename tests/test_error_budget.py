"""The truth ladder (issue #17 item 1): each rung adds exactly one term to the one before, and
rung 0 (point mass, the planner's density, still air) reproduces the planner's prediction.

The bound of rung 0. The Taylor model steps Eqs 5-7 (first order in the speed per step); the
continuous propagation of the same model is Eq 4 solved exactly on each step (`taylor.
eq4_speed`, `taylor.eq4_phase`, the step's constant area). Their difference B is the planner's
discretisation error. Rung 0 is a continuous propagation of that physics (point mass, drag on
the inertial v, one density everywhere), so it must sit within B of the plan, and much closer
than B to the continuous model: within B / 10 (measured 4e-6 deg against B = 6.2e-5 deg on
the plan below), where rung 1 (co-rotating air) shrinks the separations by ~8 %.
"""

import copy
from pathlib import Path

import numpy as np
import pytest

from validation.config.scenario import Gravity, Srp, ThirdBodies, load_scenario, parse_scenario
from validation.reports import error_budget as eb

ROOT = Path(__file__).resolve().parents[1]
PAPER = [ROOT / "scenarios" / f for f in (*eb.N5_PLANS.values(), *eb.N105_PLANS.values())]

# the groups of truth fields one rung may change: "+ SRP, Sun and Moon" is one term
TERMS = {"gravity": ("gravity",), "srp, sun, moon": ("srp", "third_bodies")}


def _terms_changed(a, b) -> set[str]:
    da, db = a.model_dump(), b.model_dump()
    changed = {term for term, fields in TERMS.items() if any(da[f] != db[f] for f in fields)}
    (ca,), (cb,) = da["density"], db["density"]
    if {k: v for k, v in ca.items() if k != "co_rotating"} != \
            {k: v for k, v in cb.items() if k != "co_rotating"}:
        changed.add("density law")
    elif ca.get("co_rotating", True) != cb.get("co_rotating", True):
        changed.add("co-rotation")
    other = {k for k in da if k not in ("density", "gravity", "srp", "third_bodies") and da[k] != db[k]}
    return changed | other


@pytest.mark.parametrize("path", PAPER, ids=lambda p: p.stem)
def test_each_rung_adds_one_term(path):
    scenario, _ = load_scenario(path)
    rungs = {r.key: r for r in eb.ladder(scenario)}
    sin = scenario.planner.method.startswith("sin2017")
    assert list(rungs) == ["0", "1", "2", "3", "4", "5"] + (list(eb.BRANCHES) if sin else [])
    for rung in rungs.values():
        (case,) = rung.truth.density
        if rung.base is not None:
            assert len(_terms_changed(rungs[rung.base].truth, rung.truth)) == 1, rung.key
        variant = eb.rung_scenario(scenario, rung)
        assert variant.name == f"{scenario.name}.r{rung.key}"
        # only the truth differs from the paper scenario: the same plan flies every rung
        assert variant.model_copy(update={"name": scenario.name, "truth": scenario.truth}) == scenario
    zero = rungs["0"].truth
    assert (zero.gravity, zero.srp, zero.third_bodies) == (
        Gravity(degree=0, order=0), Srp(enabled=False), ThirdBodies(sun=False, moon=False))
    (law,) = zero.density
    assert law.co_rotating is False
    assert law.mode == ("harris-priester-min" if sin else "constant")
    if not sin:  # the planner's own constant density
        assert law.rho_kg_m3 == scenario.planner.density_kg_m3
    # the top rung is the scenario's truth in its variable case, the branch in its constant one
    constant, variable = eb._full_cases(scenario.truth)
    assert rungs["5"].truth == scenario.truth.model_copy(update={"density": [variable]})
    if sin:
        assert rungs["4c"].truth == scenario.truth.model_copy(update={"density": [constant]})
        for key, of in eb.BRANCHES.items():
            assert rungs[key].base == of
            assert _terms_changed(rungs[of].truth, rungs[key].truth) == {"density law"}


def test_a_sin_plan_in_constant_density_starts_from_it():
    scenario, _ = load_scenario(ROOT / "scenarios" / "sin_2017_n5_mpc.yaml")
    planner = scenario.planner.model_copy(update={"density_kg_m3": 5.9616e-13})
    rungs = eb.ladder(scenario.model_copy(update={"planner": planner}))
    (law,) = rungs[0].truth.density
    assert (law.mode, law.rho_kg_m3, law.co_rotating) == ("constant", 5.9616e-13, False)
    # the scenario's constant case is then the planner's law: no branch to swap it in
    assert [r.key for r in rungs] == ["0", "1", "2", "3", "4", "5"]


SHORT = {"name": "lm_short", "epoch": "2014-02-11T00:00:00Z", "duration_days": 10,
         # the Taylor step: Orekit's samples fall on the plan's regular nodes
         "sample_step_s": 5550,
         "fleet": {"count": 3, "orbit": {"altitude_km": 400, "inclination_deg": 51.6}},
         "schedule": {"kind": "planner"},
         "planner": {"method": "li-mason-sbb", "theta_target_deg": 5, "horizon_days": 10,
                     "density_kg_m3": 2.5e-12},
         "truth": {"density": {"mode": "constant"}}}


def _continuous_separations_deg(plan, problem) -> tuple[np.ndarray, np.ndarray]:
    """The plan's Taylor nodes and successive separations there when the same model is
    propagated exactly (Eq 4) on each step instead of by Eqs 5-7."""
    from validation.planners.li_mason import taylor

    traj = plan.plan.trajectory(problem)
    sc, rho = problem.spacecraft, problem.density
    v = np.empty_like(traj.speed_m_s)
    phi = np.empty_like(v)
    v[:, 0], phi[:, 0] = problem.initial_speed_m_s, 0.0
    for k, dt in enumerate(np.diff(traj.times_s)):
        args = (traj.areas_m2[:, k], rho(taylor.altitude_from_speed(v[:, k]), traj.times_s[k]),
                sc.drag_coefficient, sc.mass_kg)
        phi[:, k + 1] = phi[:, k] + taylor.eq4_phase(v[:, k], dt, *args)
        v[:, k + 1] = taylor.eq4_speed(v[:, k], dt, *args)
    return traj.times_s, np.degrees(phi[:-1] - phi[1:])


def test_rung_zero_reproduces_the_plan(orekit, tmp_path):
    from validation.planners.adapters import li_mason_problem, plan_scenario
    from validation.runs.comparison import separation_series
    from validation.runs.folder import load_run
    from validation.runs.pipeline import run_scenario

    scenario = parse_scenario(copy.deepcopy(SHORT))
    plan = plan_scenario(scenario)
    problem, _ = li_mason_problem(scenario)
    times_s, continuous = _continuous_separations_deg(plan, problem)
    planned_traj = plan.plan.trajectory(problem)
    planned = np.degrees(planned_traj.phase_rad[:-1] - planned_traj.phase_rad[1:])
    bound = float(np.max(np.abs(planned - continuous)))  # B, the planner's discretisation error
    assert 1e-6 < bound < 1e-3  # a bound, neither vacuous nor loose

    rungs = eb.ladder(scenario)
    (zero,) = [r for r in rungs if r.key == "0"]
    variant = eb.rung_scenario(scenario, zero)
    run = load_run(run_scenario(variant, tmp_path, tmp_path / variant.name, plan=plan))
    seps = separation_series(run.trajectories, plan.trajectory)  # mean elements, as the budget
    achieved = seps.pivot(index="elapsed_s", columns="pair", values="achieved_sep_deg")
    nodes = np.intersect1d(achieved.index.to_numpy(float), times_s)
    assert len(nodes) > 100  # the regular nodes, ~155 over 10 days
    at = np.searchsorted(times_s, nodes)
    orekit = achieved.loc[nodes].to_numpy().T  # pairs in fleet order, as the plan's
    assert np.max(np.abs(orekit - planned[:, at])) <= bound
    assert np.max(np.abs(orekit - continuous[:, at])) <= bound / 10
    # the separations are degrees, not noise: the test would see a wrong term
    assert np.all(np.abs(planned[:, -1] - 5.0) < 1e-3)


# --- rung 0 of the Sin 2017 plans ----------------------------------------------------------------
#
# The bound. The Sin 2017 model steps one day explicitly: S^R, S^W (and so the density) are held
# at the day's starting radius, a zero-order hold. The continuous propagation of the same model
# integrates dr/dt = S^R u, dw/dt = S^W u, dtheta/dt = w through the day (the same functions,
# the day's area held), so the air thickens as the satellite sinks. Their difference B is the
# planner's discretisation error. Its size: a day at maximum area lowers a satellite by
# |S^R| u dt ~ 270 m at 475 km, ~0.45 % of a density scale height H ~ 60 km, so the held
# density is low by about half that on average, and the accumulated drift with it: ~0.2 % of
# the ~240 deg the last of three satellites drifts, i.e. ~0.5 deg (measured: B = 0.60 deg).
# Rung 0 (point mass, the planner's Harris-Priester law, air at rest; at 90 deg inclination
# the planner's v_rel = r (w - w_E cos i) is the inertial speed) is a continuous propagation of
# that physics, so it must sit within B of the plan and within B / 100 of the continuous model
# (measured 3e-5 deg). The LP predicts with sensitivities frozen on a reference, whose error is
# a linearisation (21 deg at N = 5, reports/error_budget), not a discretisation: its
# prediction is not what rung 0 reproduces, and it is not tested here.

SIN_SHORT = {"name": "sin_short", "epoch": "2018-01-01T00:00:00Z", "duration_days": 71,
             "sample_step_s": 3600,  # the plan's daily nodes are samples
             "spacecraft": {"mass_kg": 4.9, "drag_coefficient": 2.2, "area_nominal_m2": 0.0371,
                            "area_max_m2": 0.225},
             "fleet": {"count": 3, "orbit": {"semi_major_axis_km": 6846.0, "inclination_deg": 90.0}},
             "schedule": {"kind": "planner"},
             "planner": {"method": "sin2017-nlp", "horizon_days": 71,
                         "options": {"eps_theta_deg": 0.1, "eps_omega_rad_s": 1.0e-18}},
             "truth": {"density": {"mode": "constant", "rho_kg_m3": 5.9616e-13}}}


def _sin_continuous(plan, scenario):
    """The tidy trajectory of the Sin 2017 model propagated continuously (DOP853 through each
    day at the day's area) instead of by its daily explicit step, at the plan's daily nodes."""
    from scipy.integrate import solve_ivp

    from validation.planners.plan import trajectory_frame
    from validation.planners.sin2017.adapter import sin2017_params
    from validation.planners.sin2017.model import drag_sensitivities, initial_state

    p, _ = sin2017_params(scenario)
    u = np.asarray(plan.plan, dtype=float)
    n = u.shape[0]
    state = initial_state(p)

    def rhs(_t, y, area):
        r = state.r_base_m + y[:n]
        s_r, s_w = drag_sensitivities(r, state.omega_base_rad_s + y[n:2 * n],
                                      p.density_kg_m3(r - p.r_earth_m), p)
        return np.concatenate([s_r * area, s_w * area, y[n:2 * n]])

    atol = np.concatenate([np.full(n, 1e-6), np.full(n, 1e-17), np.full(n, 1e-13)])
    y = [np.zeros(3 * n)]
    for k in range(u.shape[1]):
        sol = solve_ivp(rhs, (0.0, p.dt_s), y[-1], args=(u[:, k],), method="DOP853",
                        rtol=1e-12, atol=atol)
        y.append(sol.y[:, -1])
    y = np.array(y).T
    t = np.arange(y.shape[1]) * p.dt_s
    return trajectory_frame(scenario.epoch, [m.name for m in scenario.fleet.members()], t,
                            scenario.fleet.orbit.arg_latitude_deg
                            + np.degrees(p.omega0_rad_s * t + y[2 * n:]),
                            (p.r0_m + y[:n]) / 1e3, np.hstack([u, np.full((n, 1), p.area_min_m2)]))


def _successive_deg(frame):
    """Successive separations of a tidy planned frame, at its nodes, the comparison's pairs."""
    from validation.runs.comparison import separation_series

    as_run = frame.rename(columns={"arglat_deg": "arglat_mean_deg", "sma_km": "sma_mean_km"})
    seps = separation_series(as_run.assign(case="model"))
    return seps.pivot(index="elapsed_s", columns="pair", values="achieved_sep_deg")


def _sin_rung_zero(doc, tmp_path):
    from validation.planners.adapters import plan_scenario
    from validation.runs.comparison import separation_series
    from validation.runs.folder import load_run
    from validation.runs.pipeline import run_scenario

    scenario = parse_scenario(copy.deepcopy(doc))
    plan = plan_scenario(scenario)
    planned = _successive_deg(plan.trajectory)
    continuous = _successive_deg(_sin_continuous(plan, scenario))
    bound = float(np.max(np.abs(planned.to_numpy() - continuous.to_numpy())))  # B

    (zero,) = [r for r in eb.ladder(scenario) if r.key == "0"]
    variant = eb.rung_scenario(scenario, zero)
    run = load_run(run_scenario(variant, tmp_path, tmp_path / variant.name, plan=plan))
    seps = separation_series(run.trajectories, plan.trajectory)
    achieved = seps.pivot(index="elapsed_s", columns="pair", values="achieved_sep_deg")
    nodes = planned.index.to_numpy(float)
    assert np.isin(nodes, achieved.index.to_numpy(float)).all()  # every daily node sampled
    orekit = achieved.loc[nodes, planned.columns].to_numpy()
    return scenario, planned, bound, orekit, continuous.to_numpy()


def _check_sin_rung_zero(scenario, planned, bound, orekit, continuous):
    n = scenario.fleet.count
    # the separations are the ring's, not noise: the test would see a wrong term
    assert np.all(np.abs(planned.iloc[-1].to_numpy() - 360.0 / n) <= 0.1 + 1e-9)
    assert 0.05 < bound < 3.0  # B: neither vacuous nor loose (estimate above ~0.5 deg)
    to_continuous = float(np.max(np.abs(orekit - continuous)))
    assert to_continuous <= bound / 100
    # |rung 0 - plan| <= |rung 0 - continuous| + B: within B up to rung 0's own 1 %
    assert np.max(np.abs(orekit - planned.to_numpy())) <= bound + to_continuous


def test_sin_rung_zero_reproduces_the_plan(orekit, tmp_path):
    _check_sin_rung_zero(*_sin_rung_zero(SIN_SHORT, tmp_path))


@pytest.mark.nightly
def test_sin_rung_zero_reproduces_the_n5_mpc_plan(orekit, tmp_path):
    doc = copy.deepcopy(SIN_SHORT)
    doc["fleet"]["count"] = 5
    doc["planner"]["method"] = "sin2017-mpc"
    _check_sin_rung_zero(*_sin_rung_zero(doc, tmp_path))
