"""The truth ladder and error budget (issue #17 items 1-2): why a plan misses in Orekit.

Each plan is replayed with the truth stepped one term at a time from the planner's own
assumptions to the scenario's full truth model:

    0  point-mass gravity, the planner's density law, air at rest in GCRF (the Taylor model's
       drag sees the inertial v)
    1  + co-rotation of the air (drag sees v - omega_E x r)
    2  + J2 (gravity degree 2, order 0)
    3  + the scenario's gravity field (10 x 10)
    4  + SRP, Sun and Moon
    5  + the real thermosphere (the scenario's variable case, NRLMSISE-00; co-rotating)

and, where the planner's law is not the scenario's constant density, two branches that swap
the planner's law for that constant density (the paper replays' density): "1c" off rung 1
(the density law alone, without J2) and "4c" off rung 4 (the paper replays' truth). Rung 1 is
the Sin 2017 planner's own drag velocity (its v_rel = r (omega - omega_E cos i) is the
along-track part of v - omega_E x r); rung 0 is Li & Mason's.

Every rung is an ordinary planned run (`runs.pipeline.run_scenario` with the one plan) into
`<runs>/<scenario>.<rung>/`, reused when that folder holds a finished run with the same key,
and is scored by `runs.comparison` against the plan's own predicted trajectory: worst and RMS
final spacing error against the target (the ring's closing pair included for Sin 2017), the
worst final deviation from the planned separations, and the altitude spent.
"""

from __future__ import annotations

import json
import os
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np
import pandas as pd

from ..config.errors import InputError
from ..config.scenario import (
    ConstantDensity,
    Gravity,
    HarrisPriesterMinDensity,
    Scenario,
    Srp,
    ThirdBodies,
    Truth,
    VariableDensity,
    load_scenario,
)
from ..config.scenario import ExponentialDensity as ExponentialCase
from ..planners.adapters import li_mason_problem, plan_scenario
from ..planners.li_mason import taylor
from ..planners.registry import LI_MASON_METHODS
from ..runs.comparison import compare, scoring_for
from ..runs.folder import PLANNED_TRAJECTORY, load_run
from ..runs.pipeline import run_scenario
from ..runs.replay import run_key
from .common import planned_raan_spread_deg, replay_manifest

DEFAULT_OUT = Path("reports/error_budget")
DEFAULT_RUNS = Path("runs/error_budget")
N5_PLANS = {
    "li_mason_optimal": "li_mason_2014_optimal_hbt.yaml",
    "li_mason_sbb": "li_mason_2014_sbb_hbt.yaml",
    "sin_lp_n5": "sin_2017_n5_lp.yaml",
    "sin_mpc_n5": "sin_2017_n5_mpc.yaml",
    "sin_nlp_n5": "sin_2017_n5_nlp.yaml",
}
# 105 satellites x 71 days x 8 rungs each: 80 min of rung time on 2 cores (reports/error_budget),
# so only on request (`--n105`)
N105_PLANS = {
    "sin_lp_n105": "sin_2017_n105_lp.yaml",
    "sin_mpc_n105": "sin_2017_n105_mpc.yaml",
    "sin_nlp_n105": "sin_2017_n105_nlp.yaml",
}
# branch -> the rung whose density law it swaps for the scenario's constant density
BRANCHES = {"1c": "1", "4c": "4"}


@dataclass(frozen=True)
class Rung:
    """One truth model of the ladder: `key` names it ("0" ... "5", or one of BRANCHES), `term` is what
    it adds to the rung before it (`base`), `title` the whole model in words."""

    key: str
    term: str
    title: str
    truth: Truth
    base: str | None  # the rung it adds its term to (None for rung 0)


def planner_density(scenario: Scenario):
    """The planner's own density law as a truth density case, with the air at rest.

    Li & Mason: the Taylor model's callable (its constant rho, or an exponential law, above the
    6378.137 km sphere); Sin 2017: the simplified Harris-Priester minimum column above the
    recreation's 6371 km sphere, or `planner.density_kg_m3` where given (it replaces the table).
    Planning-model corrections (`planner.options` corotating_atmosphere, j2_drift,
    j2_mean_start) put a term of a later rung into the plan: rung 0 then no longer reproduces
    it, and the ladder shows by how much."""
    if scenario.planner.method not in LI_MASON_METHODS:
        if scenario.planner.density_kg_m3 is not None:
            return ConstantDensity(mode="constant", rho_kg_m3=scenario.planner.density_kg_m3,
                                   co_rotating=False)
        return HarrisPriesterMinDensity(mode="harris-priester-min", co_rotating=False)
    law = li_mason_problem(scenario)[0].density
    if isinstance(law, taylor.ConstantDensity):
        return ConstantDensity(mode="constant", rho_kg_m3=law.density_kg_m3, co_rotating=False)
    if isinstance(law, taylor.ExponentialDensity):
        return ExponentialCase(mode="exponential", rho0_kg_m3=law.density_ref_kg_m3,
                               altitude_ref_km=law.altitude_ref_m / 1e3,
                               scale_height_km=law.scale_height_m / 1e3, co_rotating=False)
    raise InputError("planner", f"has a density law ({type(law).__name__}) that is no truth "
                     "density mode", "plan with a constant or exponential density")


def _full_cases(truth: Truth):
    """The scenario's constant case (None without one) and its variable case (NRLMSISE-00
    when it has none)."""
    constant = next((d for d in truth.density if d.mode == "constant"), None)
    variable = next((d for d in truth.density if d.mode == "variable"),
                    VariableDensity(mode="variable", model="nrlmsise00"))
    return constant, variable


def ladder(scenario: Scenario) -> list[Rung]:
    """The rungs of `scenario`'s plan, each the one before with one term added (the
    BRANCHES: a rung with its density swapped for the scenario's constant case)."""
    full = scenario.truth
    still = planner_density(scenario)
    rotating = still.model_copy(update={"co_rotating": True})
    constant, variable = _full_cases(full)

    def truth(base: Truth, **update) -> Truth:
        return base.model_copy(update=update)

    t0 = truth(full, gravity=Gravity(degree=0, order=0), srp=Srp(enabled=False),
               third_bodies=ThirdBodies(sun=False, moon=False), density=[still])
    t1 = truth(t0, density=[rotating])
    t2 = truth(t1, gravity=Gravity(degree=2, order=0))
    t3 = truth(t2, gravity=full.gravity)
    t4 = truth(t3, srp=full.srp, third_bodies=full.third_bodies)
    t5 = truth(t4, density=[variable])
    rungs = [
        Rung("0", "", "point mass, planner's density, still air", t0, None),
        Rung("1", "co-rotating air", "+ co-rotating air", t1, "0"),
        Rung("2", "J2", "+ J2 (2 x 0)", t2, "1"),
        Rung("3", f"{full.gravity.degree} x {full.gravity.order} gravity",
             f"+ {full.gravity.degree} x {full.gravity.order} gravity", t3, "2"),
        Rung("4", "SRP, Sun, Moon", "+ SRP, Sun, Moon", t4, "3"),
        Rung("5", variable.label, f"+ {variable.label} (co-rotating)", t5, "4"),
    ]
    if constant is not None and constant.model_dump() != rotating.model_dump():
        by_key = {r.key: r for r in rungs}
        rungs += [Rung(key, "planner's density -> constant",
                       f"rung {of} in the constant {constant.rho_kg_m3:g} kg/m³",
                       truth(by_key[of].truth, density=[constant]), of)
                  for key, of in BRANCHES.items()]
    return rungs


def rung_scenario(scenario: Scenario, rung: Rung) -> Scenario:
    """The scenario with the rung's truth; its name (and so its run folder) says the rung."""
    return scenario.model_copy(update={"name": f"{scenario.name}.r{rung.key}", "truth": rung.truth})


def _cached(folder: Path, scenario: Scenario, base: Path):
    """The finished run in `folder` if it has this scenario's key, else None."""
    try:
        run = load_run(folder)
    except InputError:  # nothing there, unfinished or damaged: (re)computed by the caller
        return None
    return run if run_key(scenario, base).same_scenario_run(run.key) else None


def _scores(run, planned: pd.DataFrame, scenario: Scenario) -> dict:
    """The comparison's final scores of a one-case rung, and the worst final deviation from
    the planned separations (the closing pair's too for a ring)."""
    scoring = scoring_for(scenario)
    result = compare(run.trajectories, planned, scoring)
    (row,) = result.summary.to_dict("records")
    seps = result.separations
    last = seps[seps["elapsed_s"] <= row["window_days"] * 86400.0 + 1e-6]
    final = last[last["elapsed_s"] == last["elapsed_s"].max()]["error_deg"].to_numpy()
    if scoring.ring:
        final = np.append(final, -final.sum())
    start = run.trajectories[run.trajectories["elapsed_s"] == 0.0]
    window_s = row["window_days"] * 86400.0
    mean_sma = run.trajectories[["elapsed_s", "satellite", "sat_index", "sma_mean_km"]].rename(
        columns={"sma_mean_km": "sma_km"})
    return {"worst_error_deg": row["achieved_final_error_max_deg"],
            "rms_error_deg": row["achieved_final_error_rms_deg"],
            "worst_vs_plan_deg": float(np.max(np.abs(final))),
            "altitude_spent_km": row["achieved_altitude_spent_km"],
            "raan_spread_deg": row["final_raan_spread_deg"],
            # what the J2 secular nodal rate makes of the rung's own mean semi-major axes: the
            # RAAN spread is J2's differential precession where this matches the rung's
            "j2_raan_spread_deg": planned_raan_spread_deg(
                mean_sma, scenario.fleet.orbit.inclination_deg, window_s),
            # where the fleet really starts: under J2 the osculating start's mean
            # semi-major axis is not the planner's radius
            "start_mean_sma_km": float(start["sma_mean_km"].mean()),
            "planned_worst_error_deg": row["planned_final_error_max_deg"],
            "planned_rms_error_deg": row["planned_final_error_rms_deg"],
            "planned_altitude_spent_km": row["planned_altitude_spent_km"]}


def budget_rows(plan_id: str, path: Path, runs: Path, *, progress=None,
                threads: int | None = None) -> tuple[list[dict], dict]:
    """Plan `path` once (only if some rung is not cached) and score every rung: one row per
    rung, plus the plan's own prediction as rung "plan"; and the run folders used."""
    scenario, base = load_scenario(path)
    plan = None
    rows, used = [], {}
    for rung in ladder(scenario):
        variant = rung_scenario(scenario, rung)
        folder = runs / variant.name
        run = _cached(folder, variant, base)
        computed = run is None
        if computed:
            if plan is None:
                plan = plan_scenario(scenario)
            run_scenario(variant, base, folder, plan=plan, progress=progress, threads=threads)
            run = load_run(folder)
        planned = pd.read_parquet(folder / PLANNED_TRAJECTORY)
        scores = _scores(run, planned, scenario)
        if not rows:
            rows.append({"plan": plan_id, "rung": "plan", "term": "", "base": "",
                         "title": f"the planner's own prediction ({scenario.planner.method})",
                         "worst_error_deg": scores["planned_worst_error_deg"],
                         "rms_error_deg": scores["planned_rms_error_deg"], "worst_vs_plan_deg": 0.0,
                         "altitude_spent_km": scores["planned_altitude_spent_km"],
                         "raan_spread_deg": np.nan,  # the planners' models carry no RAAN
                         "j2_raan_spread_deg": planned_raan_spread_deg(
                             planned, scenario.fleet.orbit.inclination_deg,
                             scenario.duration_days * 86400.0),
                         "start_mean_sma_km": float(planned.loc[planned["elapsed_s"] == 0.0,
                                                                "sma_km"].mean()),
                         "sat_days": 0.0, "wall_s": 0.0, "computed": False})
        rows.append({"plan": plan_id, "rung": rung.key, "term": rung.term, "base": rung.base or "plan",
                     "title": rung.title, **{k: v for k, v in scores.items() if not k.startswith("planned_")},
                     "sat_days": run.manifest["sat_days_total"], "wall_s": run.manifest["wall_s"],
                     "computed": computed})
        used[f"{plan_id}.r{rung.key}"] = run
    return rows, used


SCORES = ("worst_error_deg", "rms_error_deg", "worst_vs_plan_deg", "altitude_spent_km",
          "raan_spread_deg")


def with_increments(table: pd.DataFrame) -> pd.DataFrame:
    """Each score's increment over the rung the row's term was added to (`base`)."""
    table = table.copy()
    indexed = table.set_index(["plan", "rung"])
    for score in SCORES:
        base = [indexed.loc[(p, b), score] if b else np.nan for p, b in zip(table["plan"], table["base"])]
        table[f"d_{score}"] = table[score] - np.asarray(base, dtype=float)
    return table


def markdown(table: pd.DataFrame) -> str:
    """budget.md from the budget table (budget.csv's columns)."""
    head = ("| plan | rung | adds | worst err (deg) | RMS err (deg) | worst vs plan (deg) | "
            "altitude spent (km) | Δ worst | Δ RMS | Δ vs plan | Δ altitude | start mean a (km) | "
            "RAAN spread (deg) | Δ RAAN | J2 RAAN on mean a (deg) |")
    lines = [head, "|" + "---|" * 15]

    def f(x, fmt):
        return "" if pd.isna(x) else format(x, fmt)

    for r in table.itertuples(index=False):
        # angles to 4 significant digits: rung 0 is 1e-4 deg from the plan, rung 5 hundreds
        lines.append(f"| {r.plan} | {r.rung} | {r.term or r.title} | {f(r.worst_error_deg, '.4g')} | "
                     f"{f(r.rms_error_deg, '.4g')} | {f(r.worst_vs_plan_deg, '.4g')} | "
                     f"{f(r.altitude_spent_km, '.3f')} | {f(r.d_worst_error_deg, '+.4g')} | "
                     f"{f(r.d_rms_error_deg, '+.4g')} | {f(r.d_worst_vs_plan_deg, '+.4g')} | "
                     f"{f(r.d_altitude_spent_km, '+.3f')} | {f(r.start_mean_sma_km, '.3f')} | "
                     f"{f(r.raan_spread_deg, '.4f')} | {f(r.d_raan_spread_deg, '+.4f')} | "
                     f"{f(r.j2_raan_spread_deg, '.4f')} |")
    return "\n".join(lines) + "\n"


def plot_plan(path: Path, rows: pd.DataFrame) -> None:
    """Spacing error (worst, RMS, worst vs plan) and altitude spent against rung."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    labels = [r if r == "plan" else f"{r}: {term or title}"
              for r, term, title in zip(rows["rung"], rows["term"], rows["title"])]
    x = np.arange(len(rows))
    chain = ~rows["rung"].isin(list(BRANCHES)).to_numpy()  # the branches are points, not a line
    fig, (ax, ax2) = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True)
    for k, (score, marker, line) in enumerate((("worst_error_deg", "o", "-"),
                                               ("rms_error_deg", "s", "--"),
                                               ("worst_vs_plan_deg", "^", ":"))):
        ax.plot(x[chain], rows[score][chain], marker + line, color=f"C{k}",
                label=score.replace("_deg", " (deg)").replace("_", " "))
        ax.plot(x[~chain], rows[score][~chain], marker, color=f"C{k}", mfc="none")
    # from 1e-4 deg (rung 0) to hundreds (NRLMSISE-00): logarithmic, with 0 (the plan itself)
    ax.set_yscale("symlog", linthresh=1e-4)
    ax.set_ylabel("final spacing error (deg)")
    ax.set_title(f"{rows['plan'].iloc[0]}: error against rung (hollow: constant-density branches)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax2.plot(x[chain], rows["altitude_spent_km"][chain], "o-", color="C3")
    ax2.plot(x[~chain], rows["altitude_spent_km"][~chain], "o", color="C3", mfc="none")
    ax2.set_ylabel("altitude spent (km)")
    ax2.grid(alpha=0.3)
    ax2.set_xticks(x, labels, rotation=30, ha="right", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def error_budget(scenarios: Path, out: Path = DEFAULT_OUT, runs: Path = DEFAULT_RUNS, *,
                 n105: bool = False, progress: Callable[[float, float], None] | None = None,
                 threads: int | None = None) -> pd.DataFrame:
    """The budget of every N = 5 plan (and with `n105` the three N = 105 Sin plans) into
    `out`: budget.csv, budget.md, one budget_<plan>.png each, runs.json (the run folders and
    keys), timing.json (this call's wall time)."""

    wall0, cpu0, load0 = time.perf_counter(), time.process_time(), os.getloadavg()
    plans = {**N5_PLANS, **(N105_PLANS if n105 else {})}
    rows, used = [], {}
    for plan_id, name in plans.items():
        plan_rows, plan_runs = budget_rows(plan_id, scenarios / name, runs, progress=progress,
                                           threads=threads)
        rows += plan_rows
        used.update(plan_runs)
    table = with_increments(pd.DataFrame(rows))
    out.mkdir(parents=True, exist_ok=True)
    table.to_csv(out / "budget.csv", index=False)
    (out / "budget.md").write_text(markdown(table))
    for plan_id, group in table.groupby("plan", sort=False):
        plot_plan(out / f"budget_{plan_id}.png", group.reset_index(drop=True))
    replay_manifest(out, used)
    # the process's CPU time (every JVM thread's included) beside the wall time: on a shared
    # machine the wall time says as much about the other jobs as about this one
    computed = table[table["computed"].astype(bool)]
    (out / "timing.json").write_text(json.dumps({
        "plans": list(plans), "wall_s": time.perf_counter() - wall0,
        "cpu_s": time.process_time() - cpu0,
        # the machine's 1, 5, 15 min load averages at the start and the end
        "load_average_start": list(load0), "load_average_end": list(os.getloadavg()),
        "cpus": os.cpu_count(), "rungs_computed": len(computed),
        "rungs_reused": int((table["rung"] != "plan").sum()) - len(computed),
        "sat_days_computed": float(computed["sat_days"].sum())}, indent=1) + "\n")
    return table


__all__ = ["BRANCHES", "N105_PLANS", "N5_PLANS", "Rung", "error_budget", "ladder", "planner_density",
           "rung_scenario", "with_increments"]
