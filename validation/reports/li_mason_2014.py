"""Li & Mason Table 1 and Figures 2, 4, 5, 8, 9, 10 from plans, with an optional Orekit replay.

Every planned-versus-achieved number comes from `runs.comparison` on tidy frames: the plan's
planned trajectory (`planners.plan` schema, `PlanResult.trajectory`; here built by
`schedule.planned_trajectory`) and, for the replay rows, one density case of a run's
trajectories. Table 1 scores both over the common window [0, horizon] (`compare(...,
window_s=horizon)`); the "Taylor" rows are the comparison's planned side. What stays here is
the paper's: its published numbers, the table layout, the J2 RAAN estimate of the plan (the
paper's "about 1 deg over 2 months"; the planned trajectory carries no RAAN) and the figures.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd

from ..planners.adapters import li_mason_problem
from ..planners.li_mason.lifetime import OREKIT_FIT, LifetimeModel
from ..planners.li_mason.optimal_control import solve_optimal_control
from ..planners.li_mason.sbb import SbbResult, plan_sbb
from ..planners.li_mason.schedule import (
    Plan,
    planned_timeseries,
    planned_trajectory,
    schedule_dataframe,
)
from ..planners.li_mason.taylor import (
    EARTH_RADIUS_M,
    ConstantDensity,
    ExponentialDensity,
    PhasingProblem,
    eq4_speed,
    propagate,
    separation_rate,
    speed_from_altitude,
)
from ..planners.li_mason.utility import HyperbolicTangentUtility
from ..planners.plan import wide
from ..runs import comparison
from .common import case_label, planned_raan_spread_deg

DEFAULT_EPOCH_UTC = "2014-02-11T00:00:00Z"  # Flock 1 deployment season; the replay notes' epoch
# Li & Mason Table 1 (deg*days, % of Taylor optimal); their numerical runs used constant density.
PAPER_TABLE1 = {("optimal", "Taylor"): (2649.1, 100.0), ("optimal", "Orekit, constant rho"): (2159.6, 81.5),
                ("sbb", "Taylor"): (2574.3, 97.2), ("sbb", "Orekit, constant rho"): (2247.2, 84.8)}
REPLAY_ROWS = (("constant", "Orekit, constant rho"), ("variable", "Orekit, variable rho"))
_DAY = 86400.0


def fleet_names(n_sat: int) -> list[str]:
    """Satellite names of a plan made without a scenario (the planner-side report)."""
    return [f"sat{k}" for k in range(n_sat)]


def plan_trajectory(plan: Plan, problem: PhasingProblem, epoch_utc: str = DEFAULT_EPOCH_UTC,
                    names=None, arg_latitude_deg: float = 0.0) -> pd.DataFrame:
    """The tidy planned trajectory of a plan made without a scenario, as
    `planners.adapters` builds it for a scenario (`PlanResult.trajectory`)."""
    return planned_trajectory(plan, problem, epoch_utc, names or fleet_names(plan.n_sat),
                              arg_latitude_deg)


def as_replay(planned: pd.DataFrame, case: str = "Taylor") -> pd.DataFrame:
    """A planned trajectory in a run's trajectory columns: the plan as its own perfect replay,
    so that `comparison.compare(as_replay(p), p, ...)` scores a plan that was not replayed."""
    run = planned.rename(columns={"arglat_deg": "arglat_mean_deg", "sma_km": "sma_mean_km"})
    run.insert(2, "case", case)
    return run


def final_separations_deg(result: comparison.Comparison, case: str, side: str) -> list[float]:
    """Successive separations of one side ('planned' or 'achieved') of a comparison case at the
    end of its scoring window, fleet order (the separation series interpolated at W, as the
    comparison cuts every score there)."""
    window_s = float(result.summary.set_index("case").loc[case, "window_days"]) * _DAY
    column = f"{side}_sep_deg"
    seps = result.separations[result.separations["case"] == case]
    seps = seps[np.isfinite(seps[column])]  # the planned side is NaN outside the plan's span
    return [float(np.interp(window_s, g["elapsed_s"].to_numpy(float), g[column].to_numpy(float)))
            for _, g in seps.groupby("pair", sort=False)]


def table1_metrics(result: comparison.Comparison, case: str, side: str) -> dict:
    """Table 1 columns of one side of one comparison case: Eq 12 (the summary's utility and its
    acquisition part; the lifetime part is their difference), final separations, time to target
    and the fleet-mean altitude lost (mean of the comparison's per-satellite drops)."""
    row = result.summary.set_index("case").loc[case]
    alt = result.altitude[result.altitude["case"] == case]
    total, acquisition = float(row[f"{side}_utility_deg_days"]), float(row[f"{side}_acquisition_deg_days"])
    return {"total_deg_days": total, "acquisition_deg_days": acquisition,
            "lifetime_deg_days": total - acquisition,
            "final_separations_deg": final_separations_deg(result, case, side),
            "time_to_target_days": float(row[f"{side}_time_to_target_days"]),
            "altitude_lost_km": float(alt[f"{side}_drop_km"].mean()),
            "raan_spread_deg": float(row["final_raan_spread_deg"])}


def _fmt_list(values) -> str:
    return ", ".join(f"{v:.2f}" for v in values)


def lifetime_label(model: LifetimeModel) -> str:
    """A lifetime model's name in Table 1: provisional (the analytic fit the scenarios carry),
    the Orekit fit, or its constants."""
    if model == LifetimeModel():
        return "provisional"
    if model == OREKIT_FIT:
        return "Orekit fit"
    return f"c1 = {model.c1_s:.4g} s, c2 = {model.c2_s_per_m:.6g} s/m"


def _row(method: str, evaluation: str, metrics: dict | None, reference: float | None,
         raan_column: str, planned_with: str, scored_with: str) -> dict:
    # the paper's numbers belong to its own utility: beside the provisional rows only
    paper = PAPER_TABLE1.get((method, evaluation)) if planned_with == scored_with == "provisional" \
        else None
    row = {"method": f"{'optimal' if method == 'optimal' else 'SBB'}/HBT", "evaluation": evaluation,
           "L(v) planned with": planned_with, "L(v) in Eq 12": scored_with}
    if metrics is None:
        row.update({k: "not run" for k in ("total utility [deg*days]", "acquisition part",
                                           "lifetime part", "relative performance [%]",
                                           "final successive separations [deg]",
                                           "time to target [days]", "altitude lost [km]",
                                           raan_column)})
    else:
        ttt, raan = metrics["time_to_target_days"], metrics["raan_spread_deg"]
        row.update({
            "total utility [deg*days]": f"{metrics['total_deg_days']:.1f}",
            "acquisition part": f"{metrics['acquisition_deg_days']:.1f}",
            "lifetime part": f"{metrics['lifetime_deg_days']:.1f}",
            "relative performance [%]": f"{100 * metrics['total_deg_days'] / reference:.2f}",
            "final successive separations [deg]": _fmt_list(metrics["final_separations_deg"]),
            "time to target [days]": "not reached" if math.isnan(ttt) else f"{ttt:.2f}",
            "altitude lost [km]": f"{metrics['altitude_lost_km']:.2f}",
            raan_column: "n/a" if math.isnan(raan) else f"{raan:.3f}"})
    row["paper total [deg*days]"] = f"{paper[0]:.1f}" if paper else "-"
    row["paper relative [%]"] = f"{paper[1]:.1f}" if paper else "-"
    return row


def _markdown(df: pd.DataFrame) -> str:
    lines = ["| " + " | ".join(df.columns) + " |", "|" + "---|" * len(df.columns)]
    lines += ["| " + " | ".join(str(v) for v in r) + " |" for r in df.itertuples(index=False)]
    return "\n".join(lines) + "\n"


def _block_metrics(planned: dict, replays: dict | None, scoring: comparison.Scoring,
                   problem: PhasingProblem) -> dict:
    """Table 1's metrics of one block (one pair of plans, one scoring): each method's planned
    side ("Taylor") and each replay, {(method, evaluation): metrics or None (not run)}."""
    window_s = problem.horizon_s
    metrics = {}
    for method, plan_df in planned.items():
        taylor = comparison.compare(as_replay(plan_df), plan_df, scoring, window_s)
        metrics[(method, "Taylor")] = {**table1_metrics(taylor, "Taylor", "planned"),
                                       "raan_spread_deg": planned_raan_spread_deg(
                                           plan_df, problem.inclination_deg, window_s)}
        for density, label in REPLAY_ROWS:
            traj = (replays or {}).get(method, {}).get(density)
            if traj is None:
                metrics[(method, label)] = None
                continue
            result = comparison.compare(traj, plan_df, scoring, window_s)
            (case,) = result.summary["case"]
            metrics[(method, label)] = table1_metrics(result, case, "achieved")
    return metrics


def build_table1(out_dir, replays: dict | None = None, problem: PhasingProblem | None = None,
                 utility=None, lifetime=None, epoch_utc: str = DEFAULT_EPOCH_UTC,
                 plans: dict | None = None, tolerance_deg: float = comparison.DEFAULT_TOLERANCE_DEG,
                 planned: dict | None = None, rescore_lifetime: LifetimeModel | None = OREKIT_FIT,
                 replanned: dict | None = None) -> pd.DataFrame:
    """Table 1 as table1.md / .csv / .tex in `out_dir`; returns the DataFrame.

    `plans` = {"optimal": Plan, "sbb": Plan} (HBT) if already computed, else both are planned;
    `planned` their tidy planned trajectories ({method: DataFrame}, e.g. `PlanResult.
    trajectory`; default `plan_trajectory`). `replays` = {method: {"constant": trajectories,
    "variable": trajectories}}, one density case of a run each (a density left out reads "not
    run"). Rows: each method's planned side ("Taylor") and each replay, all from
    `comparison.compare(replay, planned, scoring, window_s=horizon)`, in blocks:

    1. planned and scored with `lifetime` (the paper's columns beside them);
    2. the same plans and replays scored with `rescore_lifetime` (default the Orekit fit;
       None leaves the block out): the planners did not see it;
    3. with `replanned` = {"lifetime": LifetimeModel, "planned": {...}, "replays": {...}}, plans
       made with that lifetime (e.g. scenarios li_mason_2014_*_fitted.yaml), scored with it.

    Relative performance is against the Taylor optimal row of the row's block. Also writes each
    plan's schedule and planner series as CSV.
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    problem = problem or PhasingProblem()
    utility = utility or HyperbolicTangentUtility()
    lifetime = lifetime or LifetimeModel()
    if plans is None:
        plans = {"sbb": plan_sbb(problem, utility, lifetime).plan}
        plans["optimal"] = solve_optimal_control(problem, utility, lifetime, initial_guess=plans["sbb"])
    planned = planned or {m: plan_trajectory(p, problem, epoch_utc) for m, p in plans.items()}
    raan_column = f"RAAN spread at {problem.horizon_days:g} d [deg]"
    sc = problem.spacecraft
    for method, plan in plans.items():
        sched = schedule_dataframe(plan, epoch_utc, problem.horizon_s, sc.area_min_m2)
        sched.to_csv(out / f"schedule_{method}_{utility.name}.csv", index=False)
        planned_timeseries(plan, problem, utility, epoch_utc).to_csv(
            out / f"planned_{method}_{utility.name}.csv", index=False)

    def scoring(model):
        return comparison.Scoring(problem.theta_target_deg, utility, model, tolerance_deg)

    blocks = [(lifetime, lifetime, planned, replays)]
    if rescore_lifetime is not None and rescore_lifetime != lifetime:
        blocks.append((lifetime, rescore_lifetime, planned, replays))
    if replanned is not None:
        blocks.append((replanned["lifetime"], replanned["lifetime"], replanned["planned"],
                       replanned.get("replays")))
    rows = []
    for planned_with, scored_with, block_planned, block_replays in blocks:
        metrics = _block_metrics(block_planned, block_replays, scoring(scored_with), problem)
        reference = metrics[("optimal", "Taylor")]["total_deg_days"]
        rows += [_row(m, e, v, reference, raan_column, lifetime_label(planned_with),
                      lifetime_label(scored_with)) for (m, e), v in metrics.items()]
    df = pd.DataFrame(rows)
    df.to_csv(out / "table1.csv", index=False)
    note = (f"\nHorizon {problem.horizon_days:g} days (every score over [0, horizon], "
            f"`runs.comparison`); Eq 12's lifetime term at the speed of satellite 0; time to "
            f"target: all successive separations within {tolerance_deg:g} deg of "
            f"{problem.theta_target_deg:g} deg; altitude lost: fleet mean at the horizon; Taylor "
            f"RAAN: J2 secular rate on the planned altitudes. Lifetime L(v) = c1 exp(c2 v): "
            f"{_lifetime_note(m for b in blocks for m in b[:2])}; relative performance against "
            f"the Taylor optimal row with the same L(v) planned with and in Eq 12.\n")
    (out / "table1.md").write_text(_markdown(df) + note)
    (out / "table1.tex").write_text(df.to_latex(index=False, escape=True))
    return df


def _lifetime_note(models) -> str:
    seen = {}
    for m in models:
        seen.setdefault(lifetime_label(m), m)
    return "; ".join(f"{label} c1 = {m.c1_s:.6e} s, c2 = {m.c2_s_per_m:.8g} s/m, "
                     f"L(400 km) = {m(speed_from_altitude(400e3)) / _DAY:.1f} days"
                     for label, m in seen.items())

# --- figures ------------------------------------------------------------------------------------

def _pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def figure2(path, problem: PhasingProblem | None = None, densities: dict | None = None,
            duration_days: float = 10.0, achieved: dict | None = None):
    """Figure 2 analogue: separation-angle rate of a satellite at maximum area relative to one at
    nominal area: Eq 4 (closed form), Taylor Eqs 5-7 with each density in `densities`
    (label -> rho(h, t)), and optionally measured series, label -> {"time_s",
    "rate_deg_per_day"} (e.g. `orekit_separation_rates`)."""
    problem = problem or PhasingProblem()
    densities = densities or {"Taylor, constant rho": ConstantDensity(),
                              "Taylor, exponential fit (H = 55 km)": ExponentialDensity()}
    sc = problem.spacecraft
    end = duration_days * _DAY
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(7, 4))
    t = np.linspace(0, end, 400)
    rho = ConstantDensity().density_kg_m3 if not isinstance(problem.density, ConstantDensity) \
        else problem.density.density_kg_m3
    v0 = problem.initial_speed_m_s
    v_max = eq4_speed(v0, t, sc.area_max_m2, rho, sc.drag_coefficient, sc.mass_kg)
    v_min = eq4_speed(v0, t, sc.area_min_m2, rho, sc.drag_coefficient, sc.mass_kg)
    ax.plot(t / _DAY, np.degrees(separation_rate(v_max, v_min)) * _DAY, "k-", lw=2,
            label=f"Eq 4, constant rho = {rho:.2g}")
    for label, density in densities.items():
        p = PhasingProblem(spacecraft=sc, initial_altitude_m=problem.initial_altitude_m,
                           density=density, step_s=problem.step_s)
        traj = propagate(p, [0.0, end], [[sc.area_max_m2], [sc.area_min_m2]], end)
        rate = traj.mean_motion_rad_s[0] - traj.mean_motion_rad_s[1]  # Eq 7 state
        ax.plot(traj.times_s / _DAY, np.degrees(rate) * _DAY, "--", label=label)
    for k, (label, series) in enumerate((achieved or {}).items()):
        ax.plot(np.asarray(series["time_s"]) / _DAY, series["rate_deg_per_day"], ":",
                color=f"C{k + len(densities)}", lw=1.5, label=label)
    ax.set_xlabel("time (days)")
    ax.set_ylabel("d theta / dt (deg/day)")
    ax.set_title(f"Separation rate, max vs nominal area, Taylor step {problem.step_s:g} s")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


# Figure 2's Orekit curves: rungs of the truth ladder (`error_budget.ladder`): the Taylor
# model's own physics, + the co-rotating air, and the paper replays' full constant-density truth
FIG2_RUNGS = ("0", "1", "4")


def figure2_scenario(scenario, rung, duration_days: float = 10.0):
    """Two satellites of `scenario`'s fleet and spacecraft, satellite 0 at maximum area and
    satellite 1 at nominal area for `duration_days`, flown in the ladder rung's truth (no
    planner): the experiment behind Figure 2. Its name says the rung."""
    from datetime import timedelta

    from ..config.scenario import Interval, IntervalSchedule

    end = scenario.epoch_utc + timedelta(days=duration_days)
    schedule = IntervalSchedule(kind="intervals", intervals=[Interval(
        satellite=0, start_utc=scenario.epoch, end_utc=end.strftime("%Y-%m-%dT%H:%M:%SZ"),
        area_m2=scenario.spacecraft.area_max_m2)])
    fleet = scenario.fleet.model_copy(update={"count": 2})
    return scenario.model_copy(update={
        "name": f"{scenario.name}.fig2.r{rung.key}", "duration_days": duration_days,
        "fleet": fleet, "planner": None, "schedule": schedule, "truth": rung.truth})


def separation_rate_deg_per_day(traj: pd.DataFrame, window_s: float) -> dict:
    """The measured Figure 2 rate of a two-satellite run: d/dt of the mean argument of latitude
    of satellite 0 less satellite 1, the centred difference over `window_s` (one orbit, so that
    what the mean elements leave of the short-period terms cancels) of a cubic spline through
    the samples (the 600 s samples do not divide an orbit)."""
    from scipy.interpolate import CubicSpline

    u = wide(traj, "arglat_mean_deg")
    t = u.index.to_numpy(float)
    sep = np.degrees(np.unwrap(np.radians(u.iloc[:, 0].to_numpy(float) - u.iloc[:, 1].to_numpy(float))))
    spline = CubicSpline(t, sep)
    half = 0.5 * window_s
    mid = t[(t - half >= t[0]) & (t + half <= t[-1])]
    return {"time_s": mid, "rate_deg_per_day": (spline(mid + half) - spline(mid - half)) / window_s * _DAY}


def orekit_separation_rates(scenario, base, runs, duration_days: float = 10.0,
                            rungs=FIG2_RUNGS, progress=None, threads=None) -> dict:
    """Figure 2's measured curves: `figure2_scenario` flown at each of `rungs` into
    `runs/<name>/` (reused when finished with the same key), label -> series of
    `separation_rate_deg_per_day`; and the run folders used."""
    from ..runs.folder import load_run
    from ..runs.pipeline import run_scenario
    from .error_budget import ladder

    by_key = {r.key: r for r in ladder(scenario)}
    problem, _ = li_mason_problem(scenario)
    period_s = 2 * math.pi * (EARTH_RADIUS_M + problem.initial_altitude_m) / problem.initial_speed_m_s
    series, used = {}, {}
    for key in rungs:
        rung = by_key[key]
        variant = figure2_scenario(scenario, rung, duration_days)
        run = load_run(run_scenario(variant, base, Path(runs) / variant.name, progress=progress,
                                    threads=threads))
        (case,) = run.manifest["cases"]
        series[f"Orekit rung {key}: {rung.title}"] = separation_rate_deg_per_day(
            run.case(case), period_s)
        used[f"fig2.r{key}"] = run
    return series, used


def figure2_report(out_dir, scenario_path, runs, problem: PhasingProblem | None = None, *,
                   progress=None, threads=None) -> dict:
    """fig2_separation_rate.png with the Orekit curves of `orekit_separation_rates` (the
    two-satellite experiment on `scenario_path`'s fleet, in `runs`) and
    fig2_separation_rate.csv: every curve's rate at days 1, 5 and 9.9. Returns the runs used."""
    from ..config.scenario import load_scenario

    scenario, base = load_scenario(Path(scenario_path))
    problem = problem or li_mason_problem(scenario)[0]
    out = Path(out_dir)
    measured, used = orekit_separation_rates(scenario, base, runs, progress=progress,
                                             threads=threads)
    figure2(out / "fig2_separation_rate.png", problem, achieved=measured)
    days = np.array([1.0, 5.0, 9.9])
    sc = problem.spacecraft
    rho = problem.density.density_kg_m3
    v0 = problem.initial_speed_m_s
    eq4 = np.degrees(separation_rate(
        eq4_speed(v0, days * _DAY, sc.area_max_m2, rho, sc.drag_coefficient, sc.mass_kg),
        eq4_speed(v0, days * _DAY, sc.area_min_m2, rho, sc.drag_coefficient, sc.mass_kg))) * _DAY
    rows = [{"curve": f"Eq 4, constant rho = {rho:g}", **dict(zip(_FIG2_COLUMNS, eq4))}]
    rows += [{"curve": label, **{c: float(np.interp(d * _DAY, m["time_s"], m["rate_deg_per_day"]))
                                 for c, d in zip(_FIG2_COLUMNS, days)}}
             for label, m in measured.items()]
    table = pd.DataFrame(rows)
    table["ratio to Eq 4 at 9.9 d"] = table[_FIG2_COLUMNS[-1]] / eq4[-1]
    table.to_csv(out / "fig2_separation_rate.csv", index=False)
    return used


_FIG2_COLUMNS = ["rate at 1 d [deg/day]", "rate at 5 d [deg/day]", "rate at 9.9 d [deg/day]"]
# Table 1's third block: the same two plans made with the Orekit-fitted lifetime
FITTED_ROWS = {"optimal": "li_mason_2014_optimal_hbt_fitted.yaml",
               "sbb": "li_mason_2014_sbb_hbt_fitted.yaml"}


def replanned_with_fitted_lifetime(scenarios, runs, *, progress=None, threads=None):
    """The FITTED_ROWS scenarios planned and replayed (`runs/<name>/`, reused when finished)
    as `build_table1`'s `replanned`, and the runs used ({} and None without the scenarios)."""
    from ..config.scenario import load_scenario
    from ..planners.adapters import plan_scenario
    from ..runs.comparison import scoring_for
    from ..runs.folder import load_run
    from ..runs.pipeline import run_scenario

    paths = {m: Path(scenarios) / f for m, f in FITTED_ROWS.items()}
    if not all(p.exists() for p in paths.values()):
        return None, {}
    planned, replays, used, lifetime = {}, {}, {}, None
    for method, path in paths.items():
        scenario, base = load_scenario(path)
        plan = plan_scenario(scenario)
        run = load_run(run_scenario(scenario, base, Path(runs) / scenario.name, plan=plan,
                                    progress=progress, threads=threads))
        planned[method] = plan.trajectory
        replays[method] = {d: run.case(case_label(run, d)) for d in ("constant", "variable")}
        used[f"{method}_fitted"] = run
        lifetime = scoring_for(scenario).lifetime
    return {"lifetime": lifetime, "planned": planned, "replays": replays}, used


def _plan_panels(axes_sep, axes_area, plan: Plan, problem: PhasingProblem, title: str):
    traj = plan.trajectory(problem)
    days = traj.times_s / _DAY
    for i, sep in enumerate(traj.separations_rad):
        axes_sep.plot(days, np.degrees(sep), label=f"theta {i}-{i + 1}")
    axes_sep.axhline(problem.theta_target_deg, color="k", lw=0.5)
    axes_sep.set_title(title, fontsize=9)
    axes_area.set_title(title, fontsize=9)
    axes_sep.set_ylabel("successive separation (deg)")
    for j, area in enumerate(plan.areas_m2):
        axes_area.step(plan.breaks_s / _DAY, np.append(area, area[-1]), where="post",
                       label=f"sat {j}", lw=1)
    axes_area.set_ylabel("area (m^2)")
    for ax in (axes_sep, axes_area):
        ax.set_xlim(0, max(plan.final_time_s / _DAY * 1.15, 1))
        ax.set_xlabel("time (days)")
        ax.grid(alpha=0.3)
    axes_sep.legend(fontsize=7)
    axes_area.legend(fontsize=7)


def figures_4_5(path4, path5, plans_by_utility: dict, problem: PhasingProblem):
    """Figures 4 and 5 analogues: separations and drag profiles of the optimal plan per utility."""
    plt = _pyplot()
    names = list(plans_by_utility)
    fig4, ax4 = plt.subplots(1, len(names), figsize=(4.5 * len(names), 3.8), squeeze=False)
    fig5, ax5 = plt.subplots(1, len(names), figsize=(4.5 * len(names), 3.8), squeeze=False)
    for k, name in enumerate(names):
        _plan_panels(ax4[0, k], ax5[0, k], plans_by_utility[name], problem, f"optimal, {name}")
    for fig, path in ((fig4, path4), (fig5, path5)):
        fig.tight_layout()
        fig.savefig(path, dpi=120)
        plt.close(fig)


def figure8(path, sbb: SbbResult, problem: PhasingProblem, curve_path=None):
    """Figure 8 analogue (SBB separations and drag profile); optionally the utility-vs-t1 curve."""
    plt = _pyplot()
    fig, ax = plt.subplots(1, 2, figsize=(10, 3.8))
    _plan_panels(ax[0], ax[1], sbb.plan, problem, f"SBB, {sbb.plan.utility_name}")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    if curve_path is not None:
        fig, ax = plt.subplots(figsize=(6, 3.8))
        ax.plot(sbb.curve["t1_days"], sbb.curve["total_deg_days"], "o-")
        ax.axvline(sbb.plan.info["t1_s"] / _DAY, color="k", lw=0.5)
        ax.set_xlabel("t1, first satellite's maximum-drag time (days)")
        ax.set_ylabel("total utility Eq 12 (deg*days)")
        ax.set_title(f"SBB utility against t1 (concave on samples: {sbb.concave})", fontsize=9)
        ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(curve_path, dpi=120)
        plt.close(fig)


def figure_9_10(path, separations: pd.DataFrame, title: str, achieved: bool = True):
    """Figures 9/10 analogue: (a) separations from satellite 0, (b) successive separations;
    planned solid, achieved dashed. `separations`: one case of `comparison.separation_series`
    (planned interpolated at the achieved samples); `achieved=False` draws the planned only."""
    plt = _pyplot()
    fig, ax = plt.subplots(1, 2, figsize=(10, 3.8))
    sides = (("planned", "-", "planned"),) + ((("achieved", "--", "Orekit"),) if achieved else ())
    wide_seps = {side: separations.pivot(index="elapsed_s", columns="pair", values=f"{side}_sep_deg")[
        list(pd.unique(separations["pair"]))] for side, _, _ in sides}
    for side, style, tag in sides:
        seps = wide_seps[side]
        days = seps.index.to_numpy(float) / _DAY
        sep = seps.to_numpy(float).T
        for i, cum in enumerate(np.cumsum(sep, axis=0)):
            ax[0].plot(days, cum, style, lw=1, label=f"{tag} sat 0 - sat {i + 1}")
        for i, s in enumerate(sep):
            ax[1].plot(days, s, style, lw=1, label=f"{tag} theta {i}-{i + 1}")
    ax[0].set_ylabel("separation from satellite 0 (deg)")
    ax[1].set_ylabel("successive separation (deg)")
    for a in ax:
        a.set_xlabel("time (days)")
        a.grid(alpha=0.3)
        a.legend(fontsize=6)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


# --- the planner-side report --------------------------------------------------------------------

def sensitivity_table(problem: PhasingProblem | None = None) -> pd.DataFrame:
    """Planned Eq 12 totals (SBB and optimal, HBT) when one unpublished constant moves, each
    `comparison.planned_utility` of the plan's tidy planned trajectory over [0, horizon]."""
    from dataclasses import replace

    from ..planners.li_mason.lifetime import analytic_lifetime_samples

    base = problem or PhasingProblem()
    cases = [("default", {}, HyperbolicTangentUtility(), LifetimeModel())]
    for c, s in ((0.5, 6.0), (0.8, 15.0), (0.75, 20.0)):
        cases.append((f"HBT centre {c:g}, steepness {s:g}", {}, HyperbolicTangentUtility(s, c), LifetimeModel()))
    for h in (45e3, 65e3):
        model = LifetimeModel.from_samples(*analytic_lifetime_samples(density=ExponentialDensity(scale_height_m=h)))
        cases.append((f"lifetime fit, H = {h / 1e3:g} km", {}, HyperbolicTangentUtility(), model))
    for days in (45.0, 90.0):
        cases.append((f"horizon {days:g} days", {"horizon_days": days}, HyperbolicTangentUtility(), LifetimeModel()))
    rows = []
    for label, changes, utility, lifetime in cases:
        problem = replace(base, **changes)
        sbb = plan_sbb(problem, utility, lifetime)
        opt = solve_optimal_control(problem, utility, lifetime, initial_guess=sbb.plan)
        scoring = comparison.Scoring(problem.theta_target_deg, utility, lifetime)
        scores = {m: comparison.planned_utility(plan_trajectory(p, problem), scoring, problem.horizon_s)
                  for m, p in (("sbb", sbb.plan), ("optimal", opt))}
        rows.append({"case": label,
                     "L(v0) [days]": lifetime(problem.initial_speed_m_s) / _DAY,
                     "optimal total": scores["optimal"].total_deg_days,
                     "SBB total": scores["sbb"].total_deg_days,
                     "SBB / optimal [%]": 100 * scores["sbb"].total_deg_days / scores["optimal"].total_deg_days,
                     "optimal acquisition": scores["optimal"].acquisition_deg_days,
                     "SBB acquisition": scores["sbb"].acquisition_deg_days,
                     "optimal t_f [days]": opt.final_time_s / _DAY,
                     "SBB t_f [days]": sbb.plan.final_time_s / _DAY,
                     "OC solve [s]": opt.info["solve_time_s"], "SBB solve [s]": sbb.plan.info["solve_time_s"]})
    return pd.DataFrame(rows)


def write_report(out_dir, replays: dict | None = None, with_sensitivity: bool = True) -> dict:
    """Every planner-side product: plans for three utilities, Table 1, Figures 1, 2, 4, 5, 8
    (9, 10 planned only), the sensitivity table, and a JSON of measured numbers. `replays` as
    in `build_table1`."""
    import json

    from ..planners.li_mason.lifetime import analytic_lifetime_samples

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    problem, lifetime = PhasingProblem(), LifetimeModel()
    hbt = HyperbolicTangentUtility()
    from ..planners.li_mason.utility import InverseParabolicUtility, LinearUtility

    sbb = plan_sbb(problem, hbt, lifetime)
    optimal = {}
    for utility in (InverseParabolicUtility(), LinearUtility(), hbt):
        optimal[utility.name] = solve_optimal_control(problem, utility, lifetime, initial_guess=sbb.plan)
    table = build_table1(out, replays, problem, hbt, lifetime, plans={"optimal": optimal["hbt"], "sbb": sbb.plan})
    plot_lifetime_figure(*analytic_lifetime_samples(), lifetime, out / "fig1_lifetime.png",
                         "Provisional lifetime model (analytic decay, exponential atmosphere)")
    figure2(out / "fig2_separation_rate.png", problem)
    figures_4_5(out / "fig4_separations.png", out / "fig5_drag_profiles.png", optimal, problem)
    figure8(out / "fig8_sbb.png", sbb, problem, out / "fig8b_sbb_utility_vs_t1.png")
    sbb.curve.to_csv(out / "sbb_utility_vs_t1.csv", index=False)
    for name, plan in (("fig9_optimal", optimal["hbt"]), ("fig10_sbb", sbb.plan)):
        planned = plan_trajectory(plan, problem)
        seps = comparison.separation_series(as_replay(planned), planned)
        figure_9_10(out / f"{name}_planned.png", seps, f"{name[6:]} / HBT, planned (Taylor) only",
                    achieved=False)
    facts = {"sbb": {k: v for k, v in sbb.plan.info.items()}, "sbb_concave": sbb.concave,
             "optimal": {name: {k: v for k, v in p.info.items() if not k.startswith("node_")}
                         | {"final_time_days": p.final_time_s / _DAY} for name, p in optimal.items()}}
    (out / "planner_numbers.json").write_text(json.dumps(facts, indent=2, default=float))
    if with_sensitivity:
        sens = sensitivity_table(problem)
        sens.to_csv(out / "sensitivity.csv", index=False)
        (out / "sensitivity.md").write_text(_markdown(sens.round(2)))
    return {"table": table, "sbb": sbb, "optimal": optimal}


def plot_lifetime_figure(velocities_m_s, lifetimes_s, model, path, title=None):
    """Figure 1 analogue: lifetime (days) against circular speed (km/s), samples and fit."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    v = np.asarray(velocities_m_s, dtype=float)
    grid = np.linspace(v.min(), v.max(), 200)
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(v / 1e3, np.asarray(lifetimes_s) / 86400, "o", label="samples")
    ax.plot(grid / 1e3, model(grid) / 86400, "-",
            label=f"fit L = c1 exp(c2 v), c1 = {model.c1_s:.3e} s, c2 = {model.c2_s_per_m:.4g} s/m")
    ax.set_xlabel("circular speed v (km/s)")
    ax.set_ylabel("lifetime L (days)")
    ax.set_title(title or "Lifetime against speed (Li & Mason Fig. 1 analogue)")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path
