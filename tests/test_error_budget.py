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
