"""Li & Mason Table 1 and Figures 2, 4, 5, 8, 9, 10 from plans, with an optional Orekit replay.

The replay is the lead's callback ``replay(schedule_df, planned_df, meta) -> dict`` returning the
achieved series on its own time grid:

    time_s          (K,)            seconds since the epoch
    separation_deg  (n_sat - 1, K)  successive separations, satellite i minus i + 1
    altitude_m      (n_sat, K)      mean altitude (its circular speed enters the lifetime term)
    raan_deg        (n_sat, K)      optional

``meta`` says what to run: method, utility, density ("constant" or "variable"), epoch_utc,
horizon_days, n_sat, theta_target_deg. Planned and achieved series are scored by the same
`score_series` (Eq 12 over the same window), so the two columns are comparable.
"""

from __future__ import annotations

import math
from dataclasses import asdict
from pathlib import Path
from typing import Callable

import numpy as np
import pandas as pd

from ..planners.li_mason.lifetime import LifetimeModel
from ..planners.li_mason.optimal_control import solve_optimal_control
from ..planners.li_mason.sbb import SbbResult, plan_sbb
from ..planners.li_mason.schedule import Plan, planned_timeseries, schedule_dataframe
from ..planners.li_mason.taylor import (
    ConstantDensity,
    ExponentialDensity,
    PhasingProblem,
    altitude_from_speed,
    eq4_speed,
    j2_nodal_rate,
    propagate,
    radius_from_speed,
    separation_rate,
    speed_from_altitude,
)
from ..planners.li_mason.utility import HyperbolicTangentUtility, UtilityBreakdown, total_utility

DEFAULT_EPOCH_UTC = "2014-02-11T00:00:00Z"  # Flock 1 deployment season; the replay notes' epoch
RAAN_AT_DAYS = 60.0
# Li & Mason Table 1 (deg*days, % of Taylor optimal); their numerical runs used constant density.
PAPER_TABLE1 = {("optimal", "Taylor"): (2649.1, 100.0), ("optimal", "Orekit, constant rho"): (2159.6, 81.5),
                ("sbb", "Taylor"): (2574.3, 97.2), ("sbb", "Orekit, constant rho"): (2247.2, 84.8)}
_DAY = 86400.0


def score_series(time_s, separation_deg, final_altitude_m: float, problem: PhasingProblem, utility,
                 lifetime, window_s: float | None = None) -> UtilityBreakdown:
    """Eq 12 of any successive-separation series (planned or achieved) over [0, window].

    The series is cut at the window (interpolated there); the lifetime term uses the circular
    speed of `final_altitude_m`, the altitude at the window's end.
    """
    t = np.asarray(time_s, dtype=float)
    sep = np.atleast_2d(np.asarray(separation_deg, dtype=float))
    window = problem.horizon_s if window_s is None else window_s
    if t[-1] < window - 1e-6:
        raise ValueError(f"series ends at {t[-1] / _DAY:.2f} days, before the {window / _DAY:.2f}-day window")
    keep = t < window
    t_cut = np.append(t[keep], window)
    sep_cut = np.hstack([sep[:, keep], [[np.interp(window, t, s)] for s in sep]])
    return total_utility(t_cut, np.radians(sep_cut), float(speed_from_altitude(final_altitude_m)),
                         utility, problem.theta_target_rad, lifetime)


def time_to_target_s(time_s, separation_deg, theta_target_deg: float, tolerance_deg: float) -> float:
    """First time from which every successive separation stays within tolerance of the target
    (NaN if that never happens in the series)."""
    ok = np.all(np.abs(np.atleast_2d(separation_deg) - theta_target_deg) <= tolerance_deg, axis=0)
    if not ok[-1]:
        return math.nan
    bad = np.flatnonzero(~ok)
    return float(time_s[0] if bad.size == 0 else time_s[bad[-1] + 1])


def _raan_spread_deg(time_s, raan_deg, at_s: float) -> float:
    raan = np.unwrap(np.radians(np.atleast_2d(raan_deg)), axis=1)
    values = np.array([np.interp(min(at_s, time_s[-1]), time_s, r) for r in raan])
    return float(np.degrees(np.ptp(values)))


def series_metrics(series: dict, problem: PhasingProblem, utility, lifetime,
                   tolerance_deg: float = 0.5) -> dict:
    """Table 1 columns of one series (the replay's dict layout)."""
    t = np.asarray(series["time_s"], dtype=float)
    sep = np.atleast_2d(series["separation_deg"])
    alt = np.atleast_2d(series["altitude_m"])
    window = problem.horizon_s
    alt_end = np.array([np.interp(window, t, a) for a in alt])
    score = score_series(t, sep, float(alt_end.mean()), problem, utility, lifetime)
    out = {"total_deg_days": score.total_deg_days, "acquisition_deg_days": score.acquisition_deg_days,
           "lifetime_deg_days": score.lifetime_deg_days,
           "final_separations_deg": [float(np.interp(window, t, s)) for s in sep],
           "time_to_target_days": time_to_target_s(t, sep, problem.theta_target_deg, tolerance_deg) / _DAY,
           "altitude_lost_km": float((alt[:, 0] - alt_end).mean() / 1e3)}
    if series.get("raan_deg") is not None:
        out["raan_spread_deg"] = _raan_spread_deg(t, series["raan_deg"], RAAN_AT_DAYS * _DAY)
    return out


def planned_series(plan: Plan, problem: PhasingProblem) -> dict:
    """The plan's Taylor trajectory in the replay's dict layout, with a J2 RAAN estimate."""
    traj = plan.trajectory(problem)
    rate = j2_nodal_rate(radius_from_speed(traj.speed_m_s), math.radians(problem.inclination_deg))
    steps = 0.5 * (rate[:, 1:] + rate[:, :-1]) * np.diff(traj.times_s)
    raan = np.degrees(np.hstack([np.zeros((rate.shape[0], 1)), np.cumsum(steps, axis=1)]))
    return {"time_s": traj.times_s, "separation_deg": np.degrees(traj.separations_rad),
            "altitude_m": altitude_from_speed(traj.speed_m_s), "raan_deg": raan}


def _fmt_list(values) -> str:
    return ", ".join(f"{v:.2f}" for v in values)


def _row(method: str, evaluation: str, metrics: dict | None, reference: float | None) -> dict:
    paper = PAPER_TABLE1.get((method, evaluation))
    row = {"method": f"{'optimal' if method == 'optimal' else 'SBB'}/HBT", "evaluation": evaluation}
    if metrics is None:
        row.update({k: "not run" for k in ("total utility [deg*days]", "acquisition part",
                                           "lifetime part", "relative performance [%]",
                                           "final successive separations [deg]",
                                           "time to target [days]", "altitude lost [km]",
                                           f"RAAN spread at {RAAN_AT_DAYS:g} d [deg]")})
    else:
        ttt = metrics["time_to_target_days"]
        row.update({
            "total utility [deg*days]": f"{metrics['total_deg_days']:.1f}",
            "acquisition part": f"{metrics['acquisition_deg_days']:.1f}",
            "lifetime part": f"{metrics['lifetime_deg_days']:.1f}",
            "relative performance [%]": f"{100 * metrics['total_deg_days'] / reference:.2f}",
            "final successive separations [deg]": _fmt_list(metrics["final_separations_deg"]),
            "time to target [days]": "not reached" if math.isnan(ttt) else f"{ttt:.2f}",
            "altitude lost [km]": f"{metrics['altitude_lost_km']:.2f}",
            f"RAAN spread at {RAAN_AT_DAYS:g} d [deg]":
                f"{metrics['raan_spread_deg']:.3f}" if "raan_spread_deg" in metrics else "n/a"})
    row["paper total [deg*days]"] = f"{paper[0]:.1f}" if paper else "-"
    row["paper relative [%]"] = f"{paper[1]:.1f}" if paper else "-"
    return row


def _markdown(df: pd.DataFrame) -> str:
    lines = ["| " + " | ".join(df.columns) + " |", "|" + "---|" * len(df.columns)]
    lines += ["| " + " | ".join(str(v) for v in r) + " |" for r in df.itertuples(index=False)]
    return "\n".join(lines) + "\n"


def build_table1(out_dir, replay: Callable | None = None, problem: PhasingProblem | None = None,
                 utility=None, lifetime=None, epoch_utc: str = DEFAULT_EPOCH_UTC,
                 plans: dict | None = None, tolerance_deg: float = 0.5) -> pd.DataFrame:
    """Table 1 as table1.md / .csv / .tex in `out_dir`; returns the DataFrame.

    `plans` = {"optimal": Plan, "sbb": Plan} (HBT) if already computed, else both are planned.
    Rows: each method scored on its Taylor trajectory and on the replay with constant and with
    variable density ("not run" without a replay). Relative performance is against the Taylor
    optimal row. Also writes each plan's schedule and planned series as CSV.
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    problem = problem or PhasingProblem()
    utility = utility or HyperbolicTangentUtility()
    lifetime = lifetime or LifetimeModel()
    if plans is None:
        plans = {"sbb": plan_sbb(problem, utility, lifetime).plan}
        plans["optimal"] = solve_optimal_control(problem, utility, lifetime, initial_guess=plans["sbb"])
    sc = problem.spacecraft
    metrics = {}
    for method, plan in plans.items():
        sched = schedule_dataframe(plan, epoch_utc, problem.horizon_s, sc.area_min_m2)
        planned_df = planned_timeseries(plan, problem, utility, epoch_utc)
        sched.to_csv(out / f"schedule_{method}_{utility.name}.csv", index=False)
        planned_df.to_csv(out / f"planned_{method}_{utility.name}.csv", index=False)
        metrics[(method, "Taylor")] = series_metrics(planned_series(plan, problem), problem, utility,
                                                     lifetime, tolerance_deg)
        for density, label in (("constant", "Orekit, constant rho"), ("variable", "Orekit, variable rho")):
            if replay is None:
                metrics[(method, label)] = None
                continue
            meta = {"method": method, "utility": utility.name, "density": density,
                    "epoch_utc": epoch_utc, "horizon_days": problem.horizon_days,
                    "n_sat": problem.n_sat, "theta_target_deg": problem.theta_target_deg,
                    "spacecraft": asdict(sc), "initial_altitude_m": problem.initial_altitude_m,
                    "inclination_deg": problem.inclination_deg}
            metrics[(method, label)] = series_metrics(replay(sched, planned_df, meta), problem,
                                                      utility, lifetime, tolerance_deg)
    reference = metrics[("optimal", "Taylor")]["total_deg_days"]
    rows = [_row(m, e, v, reference) for (m, e), v in metrics.items()]
    df = pd.DataFrame(rows)
    df.to_csv(out / "table1.csv", index=False)
    note = (f"\nHorizon {problem.horizon_days:g} days; time to target: all successive separations "
            f"within {tolerance_deg:g} deg of {problem.theta_target_deg:g} deg; altitude lost: "
            f"fleet mean at the horizon; Taylor RAAN: J2 secular rate on the planned altitudes.\n")
    (out / "table1.md").write_text(_markdown(df) + note)
    (out / "table1.tex").write_text(df.to_latex(index=False, escape=True))
    return df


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
    (label -> rho(h, t)), and optionally an achieved series {"time_s", "rate_deg_per_day"}."""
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
    if achieved is not None:
        ax.plot(np.asarray(achieved["time_s"]) / _DAY, achieved["rate_deg_per_day"], ":", label="Orekit")
    ax.set_xlabel("time (days)")
    ax.set_ylabel("d theta / dt (deg/day)")
    ax.set_title(f"Separation rate, max vs nominal area, Taylor step {problem.step_s:g} s")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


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


def figure_9_10(path, planned: dict, achieved: dict | None, title: str):
    """Figures 9/10 analogue: (a) separations from satellite 0, (b) successive separations;
    planned solid, achieved dashed (series in the replay's dict layout)."""
    plt = _pyplot()
    fig, ax = plt.subplots(1, 2, figsize=(10, 3.8))
    for series, style, tag in ((planned, "-", "planned"), (achieved, "--", "Orekit")):
        if series is None:
            continue
        days = np.asarray(series["time_s"]) / _DAY
        sep = np.atleast_2d(series["separation_deg"])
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
    """Planned Eq 12 totals (SBB and optimal, HBT) when one unpublished constant moves."""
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
        scores = {m: series_metrics(planned_series(p, problem), problem, utility, lifetime)
                  for m, p in (("sbb", sbb.plan), ("optimal", opt))}
        rows.append({"case": label,
                     "L(v0) [days]": lifetime(problem.initial_speed_m_s) / _DAY,
                     "optimal total": scores["optimal"]["total_deg_days"],
                     "SBB total": scores["sbb"]["total_deg_days"],
                     "SBB / optimal [%]": 100 * scores["sbb"]["total_deg_days"] / scores["optimal"]["total_deg_days"],
                     "optimal acquisition": scores["optimal"]["acquisition_deg_days"],
                     "SBB acquisition": scores["sbb"]["acquisition_deg_days"],
                     "optimal t_f [days]": opt.final_time_s / _DAY,
                     "SBB t_f [days]": sbb.plan.final_time_s / _DAY,
                     "OC solve [s]": opt.info["solve_time_s"], "SBB solve [s]": sbb.plan.info["solve_time_s"]})
    return pd.DataFrame(rows)


def write_report(out_dir, replay: Callable | None = None, with_sensitivity: bool = True) -> dict:
    """Every planner-side product: plans for three utilities, Table 1, Figures 1, 2, 4, 5, 8
    (9, 10 with a replay), the sensitivity table, and a JSON of measured numbers."""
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
    table = build_table1(out, replay, problem, hbt, lifetime, plans={"optimal": optimal["hbt"], "sbb": sbb.plan})
    plot_lifetime_figure(*analytic_lifetime_samples(), lifetime, out / "fig1_lifetime.png",
                         "Provisional lifetime model (analytic decay, exponential atmosphere)")
    figure2(out / "fig2_separation_rate.png", problem)
    figures_4_5(out / "fig4_separations.png", out / "fig5_drag_profiles.png", optimal, problem)
    figure8(out / "fig8_sbb.png", sbb, problem, out / "fig8b_sbb_utility_vs_t1.png")
    sbb.curve.to_csv(out / "sbb_utility_vs_t1.csv", index=False)
    if replay is None:
        for name, plan in (("fig9_optimal", optimal["hbt"]), ("fig10_sbb", sbb.plan)):
            figure_9_10(out / f"{name}_planned.png", planned_series(plan, problem), None,
                        f"{name[6:]} / HBT, planned (Taylor) only")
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
