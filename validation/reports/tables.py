"""Paper tables: plan with the paper's model, replay in Orekit, put planned beside achieved.

`dragval tables li-mason-2014` and `dragval tables sin-2017` call these; each step that is
already done (same scenario, code and data) is reused from its run folder.
"""

from __future__ import annotations

from pathlib import Path
from typing import Callable

import numpy as np
import pandas as pd

from ..config.scenario import NominalSchedule, load_scenario
from ..planners.adapters import li_mason_problem, plan_scenario
from ..runs.comparison import Scoring, compare, ring_spacings_deg, scoring_for, separation_series
from ..runs.folder import Run, load_run
from ..runs.pipeline import run_scenario
from .common import case_label, replay_manifest

LI_MASON_ROWS = {"optimal": "li_mason_2014_optimal_hbt.yaml", "sbb": "li_mason_2014_sbb_hbt.yaml"}
LI_MASON_PLANNED_ONLY = {"linear": "li_mason_2014_optimal_linear.yaml",
                         "inverse-parabolic": "li_mason_2014_optimal_inverse-parabolic.yaml"}


def _plan_and_replay(path: Path, runs: Path, progress, threads):
    scenario, base = load_scenario(path)
    plan = plan_scenario(scenario)
    out = run_scenario(scenario, base, runs / scenario.name, plan=plan, progress=progress,
                       threads=threads)
    return scenario, plan, load_run(out)


def li_mason_2014(scenarios: Path, out: Path, runs: Path, *,
                  progress: Callable[[float, float], None] | None = None,
                  threads: int | None = None) -> pd.DataFrame:
    """Table 1 and Figures 1, 2, 4, 5, 8, 9, 10 into `out` (Markdown, CSV, LaTeX, PNG).

    Planned beside achieved is `runs.comparison` of each run's density cases against the plan's
    tidy planned trajectory (`PlanResult.trajectory`, the run folder's planned_trajectory)."""
    from . import li_mason_2014 as lm

    done = {m: _plan_and_replay(scenarios / f, runs, progress, threads) for m, f in LI_MASON_ROWS.items()}
    scenario = done["optimal"][0]
    problem, _ = li_mason_problem(scenario)
    scoring = scoring_for(scenario)
    planned = {m: d[1].trajectory for m, d in done.items()}
    replays = {m: {density: d[2].case(case_label(d[2], density)) for density in ("constant", "variable")}
               for m, d in done.items()}

    out.mkdir(parents=True, exist_ok=True)
    plans = {m: d[1].plan for m, d in done.items()}
    fitted, fitted_runs = lm.replanned_with_fitted_lifetime(scenarios, runs, progress=progress,
                                                            threads=threads)
    table = lm.build_table1(out, replays, problem, scoring.utility, scoring.lifetime, scenario.epoch,
                            plans=plans, tolerance_deg=scoring.tolerance_deg, planned=planned,
                            replanned=fitted)
    for method, figure in (("optimal", "fig9_optimal"), ("sbb", "fig10_sbb")):
        seps = separation_series(replays[method]["constant"], planned[method])
        lm.figure_9_10(out / f"{figure}.png", seps,
                       f"{method} / HBT: Taylor plan vs Orekit (constant density)")
    optimal_by_utility = {"hbt": plans["optimal"]}
    for name, f in LI_MASON_PLANNED_ONLY.items():
        path = scenarios / f
        if path.exists():
            optimal_by_utility[name] = plan_scenario(load_scenario(path)[0]).plan
    lm.figures_4_5(out / "fig4_separations.png", out / "fig5_drag_profiles.png", optimal_by_utility, problem)
    lm.figure8(out / "fig8_sbb.png", done["sbb"][1].detail, problem, out / "fig8b_sbb_utility_vs_t1.png")
    fig2_runs = lm.figure2_report(out, scenarios / LI_MASON_ROWS["optimal"], runs, problem,
                                  progress=progress, threads=threads)
    replay_manifest(out, {**{m: d[2] for m, d in done.items()}, **fitted_runs, **fig2_runs})
    return table


SIN_TEMPLATE = "sin_2017_n5_lp.yaml"
SIN_REPLAYED = {"lp_n5", "mpc_highs_n5", "nlp_n5"}
# N = 105 at eps_theta = 0.1 deg has no LP plan: the open-loop row replays the relaxed one
SIN_REPLAYED_N105 = {"lp_relaxed_n105", "mpc_highs_n105", "nlp_n105"}


def ring_spacing_error_deg(final_successive_deg) -> float:
    """Worst deviation from the even ring 360/N, closing pair included (N−1 successive
    separations given; the closing one is what is left of 360°), for a planner's own arrays;
    a run's is the comparison summary's final error with `Scoring(ring=True)`."""
    spacings = ring_spacings_deg(np.asarray(list(final_successive_deg), dtype=float))
    return float(np.max(np.abs(spacings - 360.0 / spacings.size)))


def _orekit_cells(run: Run) -> dict:
    """The Sin 2017 tables' Orekit columns of one replay, per density case that was replayed,
    from `runs.comparison` over the whole run (no planned trajectory: the report's planner cases
    are not `PlanResult`s): the altitude spent (largest drop of the mean semi-major axis) and
    the worst ring spacing error at the end, closing pair included (`Scoring.ring`)."""
    n = run.trajectories["satellite"].nunique()
    result = compare(run.trajectories, None, Scoring(target_deg=360.0 / n, ring=True))
    summary = result.summary.set_index("case")
    cells = {}
    for density, prefix in (("constant", "orekit_const"), ("variable", "orekit_var")):
        try:
            case = case_label(run, density)
        except KeyError:  # that density case was not replayed
            continue
        cells[f"{prefix}_drop_km"] = float(summary.loc[case, "achieved_altitude_spent_km"])
        cells[f"{prefix}_spacing_err_deg"] = float(summary.loc[case, "achieved_final_error_max_deg"])
    return cells


def plan_replay_scenario(template, name: str, count: int, densities: list[str] | None = None):
    """`template` for replaying a planner's schedule (passed to `replay` as intervals): `count`
    satellites, no planner, a nominal schedule underneath, and only the density cases whose
    labels are in `densities` (all by default)."""
    truth = template.truth
    if densities is not None:
        truth = truth.model_copy(update={"density": [d for d in truth.density if d.label in densities]})
    return template.model_copy(update={
        "name": name, "fleet": template.fleet.model_copy(update={"count": count}), "planner": None,
        "truth": truth, "schedule": NominalSchedule(kind="nominal")})


def sin_2017(scenarios: Path, out: Path, runs: Path, *,
             progress: Callable[[float, float], None] | None = None,
             threads: int | None = None, full: bool = False,
             n105_mpc_constant: bool = False) -> pd.DataFrame:
    """The Sin 2017 / Andenmatten 2018 tables with Orekit columns into `out`.

    Every plan is replayed with the template scenario's truth model (sin_2017_n5_lp.yaml) for
    its fleet size. The N = 105 replays of the three published methods (2 × 7455 satellite-days
    per plan) run only with `full`; `n105_mpc_constant` replays just the N = 105 MPC plan, in
    constant density only. Planner variants (interior-point MPC, NLP without the rate bound)
    are planner studies and are not replayed."""
    from ..config.schedule import intervals_from_frame
    from ..planners.sin2017.adapter import sin2017_params
    from ..runs.replay import replay
    from . import sin_2017 as st

    template, base = load_scenario(scenarios / SIN_TEMPLATE)
    params, _ = sin2017_params(template)
    runs_used: dict[str, Run] = {}

    def replay_cb(schedule_df: pd.DataFrame, meta: dict) -> dict:
        n = int(meta["params"]["n_sat"])
        # the variants (MPC with the interior-point LP, NLP without the rate bound) are planner
        # studies; the replayed rows are the three methods the papers publish
        only_constant = n105_mpc_constant and not full and meta["case_id"] == "mpc_highs_n105"
        wanted = SIN_REPLAYED | (SIN_REPLAYED_N105 if full else set())
        if not (only_constant or meta["case_id"] in wanted):
            return {}
        scenario = plan_replay_scenario(template, f"sin_2017_{meta['case_id']}", n,
                                        ["constant"] if only_constant else None)
        run = load_run(replay(scenario, base, runs / scenario.name, progress=progress, threads=threads,
                              intervals=intervals_from_frame(schedule_df)))
        runs_used[meta["case_id"]] = run
        return _orekit_cells(run)

    out.mkdir(parents=True, exist_ok=True)
    table = st.build_tables(out, replay_cb, params=params.with_edges(n_sat=5), epoch_utc=template.epoch)
    replay_manifest(out, runs_used)
    return table


def sin_2017_mpc_orekit(scenarios: Path, out: Path, *, eps_omega_rad_s: float = 1e-9,
                        threads: int | None = None) -> pd.DataFrame:
    """The shrinking-horizon MPC closed on the Orekit truth (one day per step), N = 5, for each
    density case of the template scenario; writes mpc_orekit.{md,csv} and a figure.

    ε_ω is physical here (default 1e-9 rad/s ≈ 5°/year of drift): the fleet state comes from
    mean elements whose rate noise is ~1e-10 rad/s, so the planners' 1e-18 cannot be met."""
    import math
    import time

    from ..planners.sin2017.adapter import sin2017_params
    from ..planners.sin2017.mpc import run_mpc
    from ..runs.plant import OrekitPlant

    template, _ = load_scenario(scenarios / SIN_TEMPLATE)
    p, _ = sin2017_params(template)
    p = p.with_edges(eps_omega_rad_s=eps_omega_rad_s)
    rows, series = [], {}
    for density in template.truth.density:
        t0 = time.perf_counter()
        res = run_mpc(p, plant=OrekitPlant(template, density, threads or template.execution.threads))
        seps = np.degrees(res.dtheta_rad[:-1] - res.dtheta_rad[1:])
        series[density.label] = seps
        relaxed = [d for d in res.days if d.relaxed]
        rows.append({"plant": f"Orekit, {density.label}", "N": p.n_sat, "T_days": p.n_steps,
                     "eps_theta_deg": math.degrees(p.eps_theta_rad), "eps_omega_rad_s": p.eps_omega_rad_s,
                     "altitude_drop_km": float(np.max(-res.dr_m[:, -1]) / 1e3),
                     "worst_spacing_error_deg": ring_spacing_error_deg(seps[:, -1]),
                     "final_relative_rate_rad_s": float(np.ptp(res.domega_rad_s[:, -1])),
                     "feasible": bool(res.feasible), "relaxed_days": len(relaxed),
                     "max_spacing_slack_deg": max((d.max_slack_spacing_deg for d in relaxed), default=0.0),
                     "wall_s": time.perf_counter() - t0})
    table = pd.DataFrame(rows)
    out.mkdir(parents=True, exist_ok=True)
    table.to_csv(out / "mpc_orekit.csv", index=False)
    from .sin_2017 import to_markdown

    (out / "mpc_orekit.md").write_text(to_markdown(table))
    _plot_spacings(out / "fig_mpc_orekit.png", series, 360.0 / p.n_sat)
    return table


def _plot_spacings(path: Path, series: dict, target_deg: float) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(series), figsize=(5 * len(series), 3.5), squeeze=False)
    for ax, (label, seps) in zip(axes[0], series.items()):
        for i, s in enumerate(seps):
            ax.plot(range(len(s)), s, label=f"θ{i} − θ{i + 1}")
        ax.axhline(target_deg, color="k", lw=0.8, ls="--")
        ax.set_title(f"MPC closed on Orekit ({label})")
        ax.set_xlabel("day")
        ax.set_ylabel("successive spacing (deg)")
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def sin_2017_n105_from_runs(out: Path, runs: Path) -> pd.DataFrame:
    """The N = 105 Orekit replays (3 × 14,910 satellite-days, hours of CPU) tabulated from the
    finished run folders `runs/sin_2017_<case>_n105`, without planning or propagating again,
    into `out/n105_orekit.{md,csv,tex}`. Each row names its run's cache key (scenario, code,
    Orekit data) and wall time, so a row from older code is visible as such."""
    import numpy as np

    from .sin_2017 import write_table

    planned = {}
    planner_csv = out / "planner_table.csv"
    if planner_csv.exists():
        planned = pd.read_csv(planner_csv).set_index("case_id")["predicted_drop_km"].to_dict()
    rows, used = [], {}
    for case_id in sorted(SIN_REPLAYED_N105):
        folder = runs / f"sin_2017_{case_id}"
        if not (folder / "manifest.json").exists():
            continue
        run = load_run(folder)
        used[case_id] = run
        row = {"case_id": case_id, "predicted_drop_km": planned.get(case_id, np.nan), **_orekit_cells(run)}
        row["sat_days"] = run.manifest["sat_days_total"]
        row["wall_min"] = run.manifest["wall_s"] / 60.0
        row["code_digest"] = run.key.code_digest if run.key else "unknown"
        row["finished_utc"] = run.manifest["finished_utc"][:19] + "Z"
        rows.append(row)
    if not rows:
        from ..config.errors import InputError

        raise InputError(str(runs), "no finished N = 105 run folder (sin_2017_*_n105) there",
                         "run `dragval tables sin-2017 --full` first, or pass --runs")
    table = pd.DataFrame(rows)
    write_table(table, out, "n105_orekit")
    replay_manifest(out, used, name="runs_n105.json")
    return table


ROBUSTNESS_GLOB = "robustness_*.yaml"  # issue #19: the plans' Monte-Carlo ensembles
ROBUSTNESS_ABLATION = "robustness_ablation"  # one dispersion at a time, in this subfolder
ROBUSTNESS_RUNS = "robustness"  # their run folders, under --runs
ROBUSTNESS_COLUMNS = {  # robustness.md: column -> heading
    "scenario": "scenario", "planner": "planner", "case": "density", "members": "members",
    "target": "target (deg)", "p_on_target": "P(on target)", "p_interval": "95 % interval",
    "achieved_final_error_max_deg_planned": "worst error planned",
    "achieved_final_error_max_deg_p5": "worst error p5", "achieved_final_error_max_deg_p50": "p50",
    "achieved_final_error_max_deg_p95": "p95",
    "achieved_time_to_target_days_p50": "time to target p50 (d)",
    "achieved_time_to_target_days_p95": "p95 (d)",
    "achieved_altitude_spent_km_planned": "altitude planned (km)",
    "achieved_altitude_spent_km_p5": "altitude p5", "achieved_altitude_spent_km_p50": "p50",
    "achieved_altitude_spent_km_p95": "p95",
    "utility_ratio_p5": "utility ratio p5", "utility_ratio_p50": "p50", "utility_ratio_p95": "p95",
}


def _cached_ensemble(folder: Path, scenario, base: Path) -> bool:
    """A finished ensemble of this scenario, code and data in `folder` (its plan's digest aside:
    the scenario and code determine it)."""
    import json

    from ..ensemble.run import ensemble_key
    from ..runs.folder import ENSEMBLE, MANIFEST, RunKey

    try:
        manifest = json.loads((folder / MANIFEST).read_text())
    except (OSError, ValueError):
        return False
    return ((folder / ENSEMBLE).is_file() and manifest.get("kind") == "ensemble"
            and manifest.get("members") == scenario.monte_carlo.members
            and ensemble_key(scenario, base).same_scenario_run(RunKey.from_manifest(manifest)))


def _num(v: float) -> str:
    import math

    return "never" if math.isinf(v) else "-" if math.isnan(v) else f"{v:.3g}"


def robustness(scenarios: Path, out: Path, runs: Path, *, members: int | None = None,
               progress: Callable[[float, float], None] | None = None,
               threads: int | None = None, executor=None, from_runs: bool = False) -> pd.DataFrame:
    """Issue #19's table: every `scenarios/robustness_*.yaml` ensemble, then those of
    `scenarios/robustness_ablation/` (one dispersion at a time), (with `members` members
    instead of its own, if given) run into `runs/robustness/<name>` (a finished one of the same
    scenario, code and data is reused), then per scenario and case the probability of meeting
    the target and the percentiles of the scores (ensemble.outputs.case_summary) into
    `out/robustness.{md,csv}`, each ensemble's ensemble.md as `out/<name>.md`, its figures as
    `out/figures/<name>__<figure>.png` and `out/runs.json`. `from_runs`: tabulate the finished
    ensembles in `runs/robustness` as they are, without running any."""
    import json
    import shutil

    from ..config.errors import InputError
    from ..ensemble.outputs import case_summary
    from ..ensemble.run import run_ensemble, with_members
    from ..runs.folder import ENSEMBLE, ENSEMBLE_MD, FIGURES, MANIFEST
    from ..runs.storage import write_json_atomic, write_text_atomic

    paths = sorted(Path(scenarios).glob(ROBUSTNESS_GLOB)) + sorted(
        (Path(scenarios) / ROBUSTNESS_ABLATION).glob(ROBUSTNESS_GLOB))
    if not paths:
        raise InputError("--scenarios", f"'{scenarios}' holds no {ROBUSTNESS_GLOB}",
                         "give the folder of the robustness scenarios")
    rows, used = [], {}
    (out / FIGURES).mkdir(parents=True, exist_ok=True)
    for path in paths:
        scenario, base = load_scenario(path)
        scenario = with_members(scenario, members)
        folder = Path(runs) / ROBUSTNESS_RUNS / scenario.name
        if from_runs:
            if not (folder / ENSEMBLE).is_file():
                continue
        elif not _cached_ensemble(folder, scenario, base):
            run_ensemble(scenario, base, folder, progress=progress, threads=threads,
                         executor=executor)
        manifest = json.loads((folder / MANIFEST).read_text())
        used[scenario.name] = {"run": str(folder), "cache_key": manifest["cache_key"],
                               "members": manifest["members"], "wall_s": manifest["wall_s"],
                               "sat_days_computed": manifest["sat_days_computed"],
                               "finished_utc": manifest["finished_utc"]}
        for r in case_summary(pd.read_parquet(folder / ENSEMBLE)).to_dict("records"):
            rows.append({"scenario": scenario.name, "planner": scenario.planner.method
                         if scenario.planner else "-", **r,
                         "target": f"{r['target_deg']:g} ± {r['tolerance_deg']:g}",
                         "p_interval": f"{r['p_on_target_low']:.2f} ... {r['p_on_target_high']:.2f}"})
        shutil.copyfile(folder / ENSEMBLE_MD, out / f"{scenario.name}.md")
        for figure in sorted((folder / FIGURES).glob("*.png")):
            shutil.copyfile(figure, out / FIGURES / f"{scenario.name}__{figure.name}")
    if not rows:
        raise InputError(str(runs), "holds no finished robustness ensemble",
                         "run `dragval tables robustness` without --from-runs first")
    table = pd.DataFrame(rows)
    table.to_csv(out / "robustness.csv", index=False)
    head = list(ROBUSTNESS_COLUMNS.values())
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in table.to_dict("records"):
        lines.append("| " + " | ".join(
            f"{r[c]:.2f}" if c == "p_on_target" else _num(r[c]) if isinstance(r[c], float)
            else str(r[c]) for c in ROBUSTNESS_COLUMNS) + " |")
    write_text_atomic(out / "robustness.md", "\n".join(lines) + "\n")
    write_json_atomic(out / "runs.json", used)
    return table[list(ROBUSTNESS_COLUMNS)]


__all__ = ["li_mason_2014", "ring_spacing_error_deg", "robustness", "sin_2017",
           "sin_2017_mpc_orekit", "sin_2017_n105_from_runs"]
