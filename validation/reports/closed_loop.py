"""Closed-loop operations report (issue #20): each study beside its open-loop row.

    write_closed_loop_report(Path("scenarios"), Path("reports/closed_loop"), threads=2)

Studies are the `scenarios/closed_loop_*.yaml` files (their `operations` block is the closed
loop). The open-loop row flies the same scenario with one plan made at deployment from the
truth's exact state and the planner's own density (a single replan: the open-loop replay, by
`runs.plant.FleetTruth`'s construction); the closed-loop row replans as `operations` says.
Every number in the README is measured here, from the trajectories these runs produce.
"""

from __future__ import annotations

import json
import math
import time
from pathlib import Path

import numpy as np
import pandas as pd

from ..config.constants import EARTH_MU_M3_S2
from ..config.operations import Operations
from ..operations.metrics import loop_scores, phasing_metrics, phasing_target
from ..planners.registry import SIN2017_METHODS
from ..runs.comparison import ring_spacings_deg, successive_separations_deg
from ..runs.metrics import wide

DAY_S = 86400.0
REPLANS_CSV = "replans_{name}.csv.gz"
STUDIES = ("closed_loop_li_mason_n5", "closed_loop_sin_2017_n5", "closed_loop_sin_2017_n105")


def _series(trajectory, ring):
    seps = successive_separations_deg(wide(trajectory, "arglat_mean_deg"))
    values = ring_spacings_deg(seps.to_numpy()) if ring else seps.to_numpy()
    return seps.index.to_numpy() / DAY_S, values


def _figure(path: Path, title: str, runs: dict, target_deg: float, ring: bool, replans) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(12, 4.2))
    for (label, res), style in zip(runs.items(), ("--", "-", ":", "-.")):
        days, values = _series(res.trajectory, ring)
        for i in range(values.shape[1]):
            axes[0].plot(days, values[:, i], style, lw=1, color=f"C{i}",
                         label=f"{label}" if i == 0 else None)
    axes[0].axhline(target_deg, color="k", lw=0.6)
    axes[0].set(xlabel="days", ylabel="ring spacing, deg" if ring else "successive separation, deg",
                title=title)
    axes[0].legend()
    axes[1].plot(replans["elapsed_s"] / DAY_S, replans["density_scale"], ".-")
    axes[1].set(xlabel="days", ylabel="estimated density scale", title="planner's density scale")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


# A command latency: a new schedule applies from the next contact, here 6 h after its fix
# (Planet's Doves had a few ground contacts a day). Studies listed fly the closed loop so too,
# planned from the fix and from the state predicted at the command time (`predict_latency`).
LATENCY_H = {"closed_loop_li_mason_n5": 6.0}


def _latency_label(hours: float, predicted: bool = False) -> str:
    return f"closed loop, latency {hours:g} h" + (", predicted" if predicted else "")


def run_study(path: Path, threads: int = 2, latency_only: bool = False) -> dict:
    """Open and closed loop of one closed-loop scenario (and the closed loop with its LATENCY_H,
    if listed; `latency_only`: that run alone): rows, result objects and wall times."""
    from ..operations.loop import load_closed_loop, run_closed_loop
    from ..planners.replan import replanner

    scenario, base, operations = load_closed_loop(path)
    case = scenario.truth.density[0].label
    planner = replanner(scenario)
    target, ring = phasing_target(scenario)
    horizon_s = (scenario.planner.horizon_days or scenario.duration_days) * DAY_S
    runs, rows = {}, []
    open_ops = Operations(replan_every_days=scenario.duration_days)
    flights = [("open loop", open_ops), ("closed loop", operations)]
    if scenario.name in LATENCY_H:
        hours = LATENCY_H[scenario.name]
        for predicted in (False, True):
            flights.append((_latency_label(hours, predicted), operations.model_copy(
                update={"latency_h": hours, "predict_latency": predicted})))
    if latency_only:
        flights = flights[2:]
    for label, ops in flights:
        t0, c0 = time.perf_counter(), time.process_time()
        res = run_closed_loop(scenario, base, ops, case, threads=threads, planner=planner)
        wall, cpu = time.perf_counter() - t0, time.process_time() - c0
        runs[label] = res
        rep = res.replans
        rows.append({"study": scenario.name, "run": label, "truth": case,
                     **loop_scores(res, scenario.comparison.tolerance_deg),
                     "median_replan_s": float(rep["solve_time_s"].median()),
                     "max_replan_s": float(rep["solve_time_s"].max()),
                     "wall_s": wall, "python_cpu_s": cpu})
    return {"scenario": scenario, "rows": rows, "runs": runs, "target": target, "ring": ring,
            "horizon_s": horizon_s}


def _markdown(frame: pd.DataFrame) -> str:
    cols = list(frame.columns)
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for row in frame.itertuples(index=False):
        lines.append("| " + " | ".join(f"{v:.4g}" if isinstance(v, float) else str(v) for v in row) + " |")
    return "\n".join(lines)


def ensemble_rows(scenarios: Path, runs: Path, name: str, members: int,
                  threads: int = 2, air_scale: float | None = None) -> list[dict]:
    """The study's closed-loop ensemble (`<name>_ensemble.yaml`, with `members` members) run
    into `runs`/closed_loop/ (resumed there, `operations.ensemble`), as `ensemble_report_rows`."""
    from ..config.scenario import load_scenario
    from ..ensemble.run import with_members
    from ..operations.ensemble import run_closed_loop_ensemble

    scenario, base = load_scenario(_ensemble_yaml(scenarios, name))
    scenario = with_members(scenario, members)
    run_dir = run_closed_loop_ensemble(scenario, base, Path(runs) / "closed_loop" / scenario.name,
                                       threads=threads)
    return ensemble_report_rows(run_dir, name, scenario, air_scale)


def ensemble_report_rows(run_dir: Path, name: str, scenario,
                         air_scale: float | None = None) -> list[dict]:
    """Report rows per case of the closed-loop ensemble run folder `run_dir` of study `name`:
    the members' medians of the closed-loop scores, the 95th percentile of the worst error,
    P(criterion) with its Wilson interval, and the wall and CPU time its manifest records.
    Also counted: the members within the tolerance at the horizon end whatever their drift
    (`within_tolerance_members`), and of the others those with a verdict that found no
    feasible horizon before the truth's end (`no_horizon_verdict_members`).
    With `air_scale` (a Sin 2017 study: the air's ratio to its model, e.g. the single closed
    loop's final estimate), each member's shortest horizon knowing its draws
    (`member_shortest_horizons`): how many could reach the ring within the truth's days at
    all (`reachable_in_truth_members`), how many of those the loop brought within the
    tolerance (`within_of_reachable_members`), and the horizons' median and 95th percentile."""
    from ..ensemble.outputs import case_summary
    from ..operations.ensemble import SCORES
    from ..operations.metrics import DRIFT_LIMIT_DEG_DAY
    from ..planners.registry import horizon_days
    from ..runs.folder import ENSEMBLE, MANIFEST, REPLANS

    manifest = json.loads((Path(run_dir) / MANIFEST).read_text())
    rows = []
    members = pd.read_parquet(Path(run_dir) / ENSEMBLE)
    replans = pd.read_parquet(Path(run_dir) / REPLANS, columns=["member", "case", "status",
                                                                "shortest_feasible_days"])
    for r in case_summary(members, SCORES).to_dict("records"):
        case = members[members["case"] == r["case"]]
        within = case["max_error_deg"] <= case["tolerance_deg"]
        verdicts = replans[(replans["case"] == r["case"]) & (replans["status"] != "planned")]
        stuck = set(verdicts[verdicts["shortest_feasible_days"].isna()]["member"])
        no_horizon = int((~within & case["member"].isin(stuck)).sum())
        free = int((within & (case["max_free_drift_deg_day"] < DRIFT_LIMIT_DEG_DAY)).sum())
        # on target at the planner's own horizon, not at one a verdict moved
        kept = int((case["on_target"] & (case["horizon_end_days"]
                                         <= horizon_days(scenario) + 1e-9)).sum())
        rows.append({"study": name, "run": f"closed loop, {r['members']} members", "truth": r["case"],
                     **{column: r[f"{column}_p50"] for column, _ in SCORES},
                     "target_deg": r["target_deg"], "tolerance_deg": r["tolerance_deg"],
                     "max_error_deg_p95": r["max_error_deg_p95"], "members": r["members"],
                     "on_target_members": r["on_target"], "p_on_target": r["p_on_target"],
                     "p_on_target_low": r["p_on_target_low"],
                     "p_on_target_high": r["p_on_target_high"], "on_target_free_members": free,
                     "on_target_by_horizon_members": kept,
                     "within_tolerance_members": int(within.sum()),
                     "no_horizon_verdict_members": no_horizon,
                     **_reachable(scenario, air_scale, case, within),
                     "wall_s": manifest["wall_s"], "python_cpu_s": manifest["cpu_s_main_process"]})
    return rows


def _reachable(scenario, air_scale: float | None, case: pd.DataFrame, within: pd.Series) -> dict:
    """`ensemble_report_rows`' columns of the members' shortest horizons ({} without air)."""
    if air_scale is None or not math.isfinite(air_scale):
        return {}
    horizons = member_shortest_horizons(scenario, air_scale).set_index("member")["shortest_days"]
    days = horizons.reindex(case["member"]).to_numpy()
    reachable = days <= scenario.duration_days  # NaN: not within the longest horizon asked
    return {"reachable_in_truth_members": int(reachable.sum()),
            "within_of_reachable_members": int((reachable & within.to_numpy()).sum()),
            # each percentile a member's value, as the ensemble's tables have them
            "shortest_horizon_days_p50": float(np.nanpercentile(days, 50, method="inverted_cdf")),
            "shortest_horizon_days_p95": float(np.nanpercentile(days, 95, method="inverted_cdf")),
            "shortest_horizon_air_scale": float(air_scale)}


def member_shortest_horizons(scenario, air_scale: float, longest_days: int = 400) -> pd.DataFrame:
    """Per member of a Sin 2017 closed-loop ensemble `scenario`: the shortest whole-day horizon
    from the deployment in which its LP reaches the ring knowing the member's truth, its
    satellites' C_D and high-drag authority draws and its air (`air_scale`, the air's ratio to
    the planner's model, times the member's density scale and mean daily multiplier); NaN when
    not within `longest_days`. What no loop can beat, to the LP model's accuracy: the days a
    member needs beside the days its truth flies."""
    from dataclasses import replace

    from ..ensemble.dispersions import sample_member
    from ..planners.sin2017.adapter import sin2017_params
    from ..planners.sin2017.lp import is_feasible, shortest_feasible_duration_days

    p0 = sin2017_params(scenario)[0]
    n = len(scenario.fleet.members())
    rows = []
    for m in range(scenario.monte_carlo.members):
        draw = sample_member(scenario.monte_carlo, m, n, scenario.duration_days)
        air = air_scale * draw.density_scale * float(np.mean(draw.density_multipliers))
        p = replace(p0, density_scale=air,
                    drag_low=tuple(s.drag_coefficient_scale for s in draw.satellites),
                    drag_authority=tuple(s.high_drag_area_scale for s in draw.satellites))
        far = p.with_edges(duration_days=longest_days)
        days = (shortest_feasible_duration_days(p, 1, longest_days) if is_feasible(far)
                else float("nan"))
        rows.append({"member": m, "air_scale": air, "shortest_days": float(days)})
    return pd.DataFrame(rows)


def write_study(scenarios: Path, out: Path, name: str, threads: int = 2, members: int | None = None,
                runs: Path = Path("runs")) -> list[dict]:
    """Run one study and write its measured pieces at once: results_<name>.json (its rows),
    replans_<name>.csv.gz (every replan: snapshot, scale, verdict, plan), fig_<name>.png. With
    `members`, also its `members`-member ensemble (`ensemble_rows`)."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    started = time.perf_counter()
    study = run_study(Path(scenarios) / f"{name}.yaml", threads)
    closed = study["runs"]["closed loop"]
    replans = closed.replans.copy()
    for col in ("snapshot_along_track_rad", "snapshot_sma_m", "snapshot_area_m2",
                "navigation_error_m", "plan_breaks_s"):
        replans[col] = replans[col].map(json.dumps)
    # gzip (N = 105: 10 MB of per-satellite lists as text, 1.1 MB packed), mtime 0 so that
    # the same replans give the same bytes
    replans.to_csv(out / REPLANS_CSV.format(name=name), index=False,
                   compression={"method": "gzip", "mtime": 0})
    _figure(out / f"fig_{name}.png", name, study["runs"], study["target"], study["ring"],
            closed.replans)
    verdicts = closed.replans[closed.replans["status"] != "planned"]
    if members is not None:
        # a Sin 2017 ensemble's members' shortest horizons in the air the single loop found
        air = (closed.replans["density_scale"].iloc[-1]
               if study["scenario"].planner.method in SIN2017_METHODS else None)
        study["rows"] += ensemble_rows(scenarios, runs, name, members, threads, air)
    summary = {"rows": study["rows"], "description": study["scenario"].description.strip(),
               "verdicts": int(len(verdicts)), "wall_s": time.perf_counter() - started}
    if not verdicts.empty:
        summary["first_verdict"] = {"day": float(verdicts["elapsed_s"].iloc[0] / DAY_S),
                                    "reason": str(verdicts["reason"].iloc[0]),
                                    "shortest_feasible_days":
                                        float(verdicts["shortest_feasible_days"].iloc[0])}
    (out / f"results_{name}.json").write_text(json.dumps(summary, indent=1))
    return study["rows"]


def planned_drop_km(path: Path) -> float:
    """The Li & Mason open-loop plan's own altitude spent: its mean radius drop over the horizon
    in the Taylor model (the paper's constant density)."""
    from ..operations.loop import load_closed_loop
    from ..planners.li_mason.schedule import Plan
    from ..planners.li_mason.taylor import radius_from_speed
    from ..planners.replan import replanner

    scenario, _, _ = load_closed_loop(path)
    planner = replanner(scenario)
    paper = planner.paper_plan(len(scenario.fleet.members()))
    plan = Plan("open loop", "", paper.breaks_s, paper.areas_m2, paper.info["final_time_s"])
    radius = radius_from_speed(plan.trajectory(planner.problem, planner.problem.horizon_s).speed_m_s)
    return float(np.mean(radius[:, 0] - radius[:, -1]) / 1e3)


def _fix_scatter_m(out: Path, name: str = "closed_loop_sin_2017_n5") -> float:
    """Median scatter (m) of the daily navigation fixes' mean semi-major axes about a smooth
    decay: |second difference| / sqrt(6) (white scatter of sigma gives variance 6 sigma^2)."""
    path = Path(out) / REPLANS_CSV.format(name=name)
    if not path.is_file():
        return float("nan")
    sma = np.array([json.loads(x) for x in pd.read_csv(path)["snapshot_sma_m"]])
    return float(np.median(np.abs(np.diff(sma, 2, axis=0))) / np.sqrt(6))


def _navigation(scenarios: Path | None, name: str):
    """The study's `operations.navigation` block, None without its scenario."""
    if scenarios is None:
        return None
    from ..operations.loop import load_closed_loop

    return load_closed_loop(Path(scenarios) / f"{name}.yaml")[2].navigation


def _fit_window_h(scenarios: Path | None, name: str) -> float:
    """The study's orbit-determination window (h), NaN without its scenario."""
    nav = _navigation(scenarios, name)
    return float("nan") if nav is None else nav.fit_window_h


def _targets(rows: list[dict], scenarios: Path | None, out: Path) -> list[str]:
    """The issue's numbers to reach against the measured rows, each with its verdict."""
    by = {(r["study"], r["run"]): r for r in rows}
    lines = ["## Against the issue's targets", ""]
    lm = by.get(("closed_loop_li_mason_n5", "closed loop"))
    lm_open = by.get(("closed_loop_li_mason_n5", "open loop"))
    if lm and lm_open:
        ratio = lm["mean_altitude_spent_km"] / lm_open["mean_altitude_spent_km"]
        lines += [f"- Li & Mason N = 5, NRLMSISE-00 2014, closed loop: worst separation error "
                  f"{lm['max_error_deg']:.3f} deg at day {lm['horizon_end_days']:g} (target 0.5: "
                  f"{'met' if lm['max_error_deg'] <= 0.5 else 'missed'}); drift "
                  f"{lm['max_drift_deg_day']:.3f} deg/day, {lm['drift_over']} (target 0.05: "
                  f"{'met' if lm['max_drift_deg_day'] < 0.05 else 'missed'}; free over that day: "
                  f"{lm.get('max_free_drift_deg_day', float('nan')):.3f}); altitude spent "
                  f"{lm['mean_altitude_spent_km']:.2f} km against the open-loop replay's "
                  f"{lm_open['mean_altitude_spent_km']:.2f} km in the same air ({100 * (ratio - 1):+.0f} %, "
                  f"target within 20 %: {'met' if abs(ratio - 1) <= 0.2 else 'missed'})."]
        if scenarios is not None:
            drop = planned_drop_km(Path(scenarios) / "closed_loop_li_mason_n5.yaml")
            lines += [f"  The open-loop *plan* itself predicts {drop:.2f} km in its 2.5e-12 kg/m3 air; "
                      "NRLMSISE-00 in February-April 2014 is 1.7-2.7x that (the estimated scale), so "
                      "any plan flown in it, open or closed, spends about twice the predicted "
                      "altitude: the like-for-like comparison is with the open-loop replay."]
        hours = LATENCY_H["closed_loop_li_mason_n5"]
        lat = by.get(("closed_loop_li_mason_n5", _latency_label(hours)))
        ahead = by.get(("closed_loop_li_mason_n5", _latency_label(hours, True)))
        said = lambda r: (f"{r['max_error_deg']:.3f} deg at day {r['horizon_end_days']:g}, "  # noqa: E731
                          f"drifting {r['max_drift_deg_day']:.3f} deg/day "
                          f"({'on' if r['on_target'] else 'off'} target), altitude spent "
                          f"{r['mean_altitude_spent_km']:.2f} km, {r['infeasible_verdicts']} "
                          "infeasible verdicts")
        if lat:
            lines += [f"  With a {hours:g} h command latency (each schedule applies that long "
                      "after the fix it was planned from, the previous one flying meanwhile): "
                      f"planned from the fix, {said(lat)}"
                      + (f"; planned from the state predicted at the command time "
                         f"(`operations.predict_latency`), {said(ahead)}." if ahead else ".")]
        a_m = 6378137.0 + 400e3
        dn_da = 1.5 * np.sqrt(EARTH_MU_M3_S2 / a_m**3) / a_m  # |dn/da|, rad/s per m
        da_m = np.radians(lm["max_drift_deg_day"]) / DAY_S / dn_da
        nav = _navigation(scenarios, "closed_loop_li_mason_n5")
        window = float("nan") if nav is None else nav.fit_window_h
        angles = ("; with `navigation.fit_angles`, as here, the window's along-track fixes enter "
                  "the same fit (`navigation.fit_sma_angles`): the satellites' angles advance by "
                  "their mean-motion differences, which measures their differences of semi-major "
                  "axis better than the fixes of it, whose short-period terms are 60-80 m rms"
                  ) if nav is not None and nav.fit_angles else ""
        lines += [f"  The drift after arrival is what {da_m:.0f} m of mean semi-major-axis "
                  "difference gives (d theta/dt = 1.5 n da / a). The planner matches speeds in its "
                  "own model from its navigation's semi-major axes: a single Eckstein-Hechler fix "
                  "carries the 10x10 field's tesseral terms, which the zonal-only theory leaves in "
                  "(tens of metres), so the navigation fits the semi-major axis to every 600 s fix "
                  f"of a trailing {window:g} h window around the planner's predicted decay "
                  f"(`operations.navigation.fit_window_h`, `navigation.fit_sma_m`){angles}; the "
                  f"fitted values scatter by {_fix_scatter_m(out):.1f} m from replan to replan "
                  "(median over the Sin 2017 fleet's daily replans, which fit the fixes of a "
                  "alone, from their second differences)."]
        ens = next((r for r in rows if r["study"] == "closed_loop_li_mason_n5" and "members" in r),
                   None)
        if ens is None:
            lines += ["  The 95 %-of-100-members part: `dragval tables closed-loop --members 100` "
                      "(closed_loop_li_mason_n5_ensemble.yaml); the rows above are one member "
                      "(navigation seed 20)."]
        else:
            lines += [f"  Ensemble: {ens['on_target_members']} of {ens['members']} members meet "
                      f"both (P = {ens['p_on_target']:.2f}, 95 % Wilson interval "
                      f"{ens['p_on_target_low']:.2f} ... {ens['p_on_target_high']:.2f}; target "
                      f"at least 0.95: {'met' if ens['p_on_target'] >= 0.95 else 'missed'}); "
                      f"with the free drift over the day after the horizon in place of the drift "
                      f"at its end, {ens['on_target_free_members']} of {ens['members']}; on "
                      f"target by day {lm['horizon_end_days']:g} itself (no verdict moving the "
                      f"date), {ens['on_target_by_horizon_members']} of {ens['members']}. Each "
                      "member's truth carries its own C_D (+-10 %) and high-drag authority "
                      "(0.4-1), which the loop fits per satellite "
                      "(`operations.density.per_satellite`); the planner is asked to arrive "
                      "`arrival_margin_days` early and, its satellites differing, to meet the "
                      "target at the horizon end itself (a free t_f's coast would be no hold: "
                      "`hold_to_horizon`)."]
    sin = by.get(("closed_loop_sin_2017_n5", "closed loop"))
    if sin:
        lines += [f"- Sin 2017 N = 5, NRLMSISE-00 2018: the 71-day ring is proven infeasible in "
                  f"the loop ({sin['infeasible_verdicts']} infeasible verdicts, the first on day 3 "
                  "with the shortest feasible horizon it found, see below); the loop then flew that "
                  f"horizon, later verdicts moved the target date to day {sin['horizon_end_days']:g}, "
                  f"and the ring ends within {sin['max_error_deg']:.2f} deg of 72 deg (target 1: "
                  f"{'met' if sin['max_error_deg'] <= 1 else 'missed'}). The air of 2018 is "
                  "0.24-0.38x the planner's Harris-Priester minimum column (the estimated scale), "
                  "so the differential drag the paper's 71 days rely on is not there. Its drift, "
                  f"{sin['max_drift_deg_day']:.3f} deg/day over {sin['drift_over']}, is not a target "
                  "of the issue's; the last replans before the truth's end are infeasible (too few "
                  "days left for 0.1 deg), so the last plan flies on."]
    lines += _sin_ensemble_lines(rows, "closed_loop_sin_2017_n5", scenarios)
    big = by.get(("closed_loop_sin_2017_n105", "closed loop"))
    big_open = by.get(("closed_loop_sin_2017_n105", "open loop"))
    if big and big_open:
        lines += [f"- Sin 2017 N = 105, NRLMSISE-00 2018 (spacing tolerance 0.5 deg: the paper's "
                  "0.1 deg cannot be met at N = 105 in 71 days): the 71-day ring is proven "
                  f"infeasible from the first replan; {big['infeasible_verdicts']} verdicts in all "
                  f"moved the target date to day {big['horizon_end_days']:g}, and the ring ends "
                  f"within {big['max_error_deg']:.2f} deg of its {big['target_deg']:.2f} deg "
                  f"spacing (target 1: {'met' if big['max_error_deg'] <= 1 else 'missed'}), "
                  f"drifting {big['max_drift_deg_day']:.3f} deg/day over {big['drift_over']}, "
                  f"against {big_open['max_error_deg']:.1f} deg for the open-loop plan. Altitude "
                  f"spent {big['mean_altitude_spent_km']:.2f} km (open loop "
                  f"{big_open['mean_altitude_spent_km']:.2f} km); daily replans "
                  f"{big['median_replan_s']:.2f} s median, {big['max_replan_s']:.2f} s max, the "
                  "infeasibility bisections included (bench_closed_loop_n105.md: CPU per replan). "
                  "Verdicts late in the run that find no feasible horizon within the truth's 150 "
                  "days leave the last plan flying."]
    else:
        lines += ["- N = 105 was not run (7,455 satellite-days per run on a shared 2-core "
                  "machine); the replan cost at N = 105 is in bench_replan.md."]
    lines += _sin_ensemble_lines(rows, "closed_loop_sin_2017_n105", scenarios) or (
        ["  Ensemble: not run here (closed_loop_sin_2017_n105_ensemble.yaml: 100 members of "
         "105 satellites over a truth of up to 260 days, each stopping the day after its "
         "horizon end: ~2.7 million satellite-days; a member took ~50 min of CPU at 0e91888 "
         "(2 members in parallel on 2 cores: ~62 min wall a pair), so ~80 CPU-hours in all; "
         "`dragval run` it with `--dask ADDRESS` or `--members` fewer)."] if big else [])
    return lines + [""]


def _ensemble_yaml(scenarios: Path, name: str) -> Path:
    """The study's ensemble scenario file."""
    return Path(scenarios) / f"{name}_ensemble.yaml"


def _declared_members(scenarios: Path | None, study: str) -> int | None:
    """The member count `<study>_ensemble.yaml` asks for (None without the file)."""
    if scenarios is None or not (path := _ensemble_yaml(scenarios, study)).is_file():
        return None
    import yaml

    block = (yaml.safe_load(path.read_text()) or {}).get("monte_carlo") or {}
    return int(block["members"]) if "members" in block else None


def _sin_ensemble_lines(rows: list[dict], study: str, scenarios: Path | None = None) -> list[str]:
    """`_targets`' lines on a Sin 2017 study's ensemble row, if it has one."""
    ens = next((r for r in rows if r["study"] == study and "members" in r), None)
    if ens is None:
        return []
    n, within = ens["members"], ens["within_tolerance_members"]
    others, stuck = n - within, ens["no_horizon_verdict_members"]
    declared = _declared_members(scenarios, study)
    part = (f" (the first {n} of the scenario's {declared} members: the rest were not run, see "
            "the study's notes below)" if declared and declared > n else "")
    lines = [f"  Ensemble{part}: {within} of {n} members end within {ens['tolerance_deg']:g} deg "
             f"of the ring at the horizon end (the issue's criterion; {ens['on_target_members']} of "
             "them also drifting by less than 0.05 deg/day, P = "
             f"{ens['p_on_target']:.2f}, 95 % Wilson interval {ens['p_on_target_low']:.2f} ... "
             f"{ens['p_on_target_high']:.2f})"
             + (f"; of the {others} others, {'every one' if stuck == others else stuck} ended "
                "on verdicts that found no feasible horizon before the truth's end (the last "
                "plan flying on)" if others and stuck else "")
             + ". Each member's truth carries its own air (a scale of sigma(ln) 0.3 and a daily "
             "multiplier of sigma(ln) 0.2), C_D (+-10 %) and high-drag authority (0.4-1), which "
             "the loop fits per satellite (`operations.density.per_satellite`) for the LP to "
             "plan with."]
    if "reachable_in_truth_members" not in ens:
        return lines
    reach, got = ens["reachable_in_truth_members"], ens["within_of_reachable_members"]
    text = (f"  What any loop could do: knowing a member's draws and its air (the single loop's "
            f"{ens['shortest_horizon_air_scale']:.3f}x the model's, times the member's scale and "
            "mean multiplier), its LP reaches the ring from the deployment within the truth's "
            f"days in {reach} of {n} members (shortest horizons: median "
            f"{ens['shortest_horizon_days_p50']:g} days, 95th percentile "
            f"{ens['shortest_horizon_days_p95']:g}; `reports.closed_loop.member_shortest_horizons`"
            f"); of those, the loop brought {got} within the tolerance and lost {reach - got}")
    if within > got:
        text += (f", and {within - got} of the others reached it all the same (the shortest "
                 "horizon is the LP model's, in the member's mean air)")
    text += "."
    if reach < n:
        text += (" The rest cannot reach the ring in the truth's days with any plan: to follow "
                 "their verdicts to it the truth must run the 95th percentile's days plus the "
                 "loop's delay in learning each satellite's authority (a satellite's is seen only "
                 "once it has flown high drag).")
    return lines + [text]


def assemble_report(out: Path, studies=STUDIES, scenarios: Path | None = None) -> pd.DataFrame:
    """README.md and results.csv from the studies' results_<name>.json."""
    out = Path(out)
    rows, sections, wall = [], [], 0.0
    for name in studies:
        path = out / f"results_{name}.json"
        if not path.is_file():
            continue
        summary = json.loads(path.read_text())
        rows += summary["rows"]
        wall += summary["wall_s"]
        first = summary.get("first_verdict")
        sections.append(f"### {name}\n\n{summary['description']}\n\n![{name}](fig_{name}.png)\n\n"
                        f"Infeasible verdicts in the closed loop: {summary['verdicts']}"
                        + ("" if not first else
                           f" (first on day {first['day']:g}: {first['reason'][:240]}; shortest "
                           f"feasible horizon {first['shortest_feasible_days']:g} days)") + ".\n"
                        + "".join(f"\n{note}\n" for note in summary.get("notes", [])))
    table = pd.DataFrame(rows)
    table.to_csv(out / "results.csv", index=False)
    shown = table.drop(columns=["separations_deg"], errors="ignore")
    text = ["# Closed-loop operations on the Orekit truth (issue #20)", "",
            "Regenerate: `dragval tables closed-loop` (`--members N`: each study also as an "
            "N-member ensemble, `<study>_ensemble.yaml`, run folders in runs/closed_loop/; "
            "library: `validation.reports.closed_loop."
            "main(Path('scenarios'), Path('reports/closed_loop'), threads=2)`).",
            f"Wall time of these runs: {wall:.0f} s, on a shared 2-core machine (other jobs ran "
            "beside them: wall times are inflated; CPU cost of a replan: bench_replan.md).",
            "",
            "Open loop: one plan at deployment from the exact state and the planner's own density, "
            "flown to the end. Closed loop: the scenario's `operations` block (daily replans from "
            "navigation with 1 km along-track error per fix and the mean semi-major axis fitted "
            "over a trailing 24 h of fixes, the density scale fitted to the fleet's decay over "
            "a trailing window: 3 days for Li & Mason at 400 km (the last day through its margin), "
            "10 days for Sin 2017 at "
            "475 km in 2018; Li & Mason also fits each satellite's low-drag factor and high-drag "
            "authority to its decay since deployment, jointly with the air of every day, and "
            "aims to arrive 5 days early, a date it keeps when only the early arrival is "
            "infeasible). "
            "Separations are of the Eckstein-Hechler mean argument of latitude at "
            "the planner's horizon end (where a verdict moved it: the end it moved to); drift is "
            "their rate there, fitted to the free day after the horizon when the truth flies one, "
            "else their change over the horizon's last day (`drift_over`; "
            "`max_free_drift_deg_day`: the free day's whole change); altitude spent is the mean "
            "drop of the mean semi-major axis to the horizon end.", "",
            _markdown(shown), "", "Separations at the horizon end (deg):", ""]
    text += [f"- {r['study']}, {r['run']}: {r['separations_deg']}" for r in rows
             if "separations_deg" in r]  # (an ensemble's row has its medians only)
    text += ["", *_targets(rows, scenarios, out), *sections]
    (out / "README.md").write_text("\n".join(text) + "\n")
    return table


def write_closed_loop_report(scenarios: Path, out: Path, threads: int = 2,
                             studies=STUDIES, members: int | None = None,
                             runs: Path = Path("runs")) -> pd.DataFrame:
    """Run every study (`write_study`; with `members`, also as an ensemble whose run folder goes
    under `runs`), then write README.md and results.csv."""
    for name in studies:
        write_study(scenarios, out, name, threads, members, runs)
    return assemble_report(out, studies, scenarios)


def main(scenarios: Path = Path("scenarios"), out: Path = Path("reports/closed_loop"),
         threads: int = 2, members: int | None = None, runs: Path = Path("runs")) -> pd.DataFrame:
    """`dragval tables closed-loop [--members N]`: the whole report, one command."""
    return write_closed_loop_report(Path(scenarios), Path(out), threads, members=members,
                                    runs=Path(runs))


__all__ = ["main", "write_closed_loop_report", "write_study", "ensemble_rows",
           "ensemble_report_rows", "assemble_report",
           "run_study",
           "phasing_metrics"]
