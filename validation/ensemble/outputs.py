"""An ensemble's scores: per member from the planned-vs-achieved layer (runs.comparison), and
for the run folder ensemble.parquet, ensemble_series.parquet, ensemble.md and figures/.

Percentiles are members' own values (numpy's "inverted_cdf": the 5th percentile of 20 members
is the best one), so a time to target that some members never reach reads "never" instead of
an interpolation with infinity. The probability of meeting the target is the fraction of
members whose final worst spacing error is within the tolerance, with its 95 % Wilson interval.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd

from ..config.constants import WGS84_EQUATORIAL_RADIUS_M
from ..runs.comparison import SUMMARY_COLUMNS, compare
from ..runs.figures import case_stems, png_bytes
from ..runs.folder import ENSEMBLE, ENSEMBLE_FIGURE, ENSEMBLE_MD, ENSEMBLE_SERIES, FIGURES
from ..runs.storage import write_bytes_atomic, write_parquet_atomic, write_text_atomic
from .dispersions import MemberDraw, draw_columns

SERIES_STEP_S = 6 * 3600.0  # the fan charts' cadence: a member keeps ~4 samples a day
PERCENTILES = (5, 50, 95)
MAX_PANELS = 8  # pairs or satellites drawn per fan chart (the first ones, in fleet order)
_R_E_KM = WGS84_EQUATORIAL_RADIUS_M / 1e3
_DAY = 86400.0


def _decimated(t: np.ndarray, step_s: float) -> np.ndarray:
    """Every k-th of the sorted sample times, about `step_s` apart, the last one kept."""
    stride = max(1, round(step_s / (t[1] - t[0]))) if len(t) > 1 else 1
    keep = t[::stride]
    return keep if keep[-1] == t[-1] else np.append(keep, t[-1])


def member_tables(scenario, draw: MemberDraw, tables: list[pd.DataFrame],
                  planned: pd.DataFrame | None, scoring,
                  failures: dict[str, str] | None = None) -> tuple[pd.DataFrame, pd.DataFrame]:
    """One member's rows of ensemble.parquet (per case and satellite: the draws, that
    satellite's altitude spent and its case's comparison summary, SUMMARY_COLUMNS, plus
    `on_target` and `failure`) and of ensemble_series.parquet (separations per pair and mean
    altitude per satellite every SERIES_STEP_S, achieved beside planned). `failures`: case ->
    why its truth could not be flown; such a case's rows keep the draws, are off target and
    score NaN (left out of the percentiles), and it has no series."""
    failures = failures or {}
    rows, series = [], []
    if tables:
        traj = pd.concat(tables, ignore_index=True)
        result = compare(traj, planned, scoring)
        summary = result.summary.set_index("case")
        for r in result.altitude.itertuples(index=False):
            s = summary.loc[r.case]
            rows.append({"member": np.int32(draw.member), "case": r.case, "satellite": r.satellite,
                         "sat_index": np.int32(r.sat_index), **draw_columns(draw, int(r.sat_index)),
                         "planned_drop_km": r.planned_drop_km, "achieved_drop_km": r.achieved_drop_km,
                         **{c: s[c] for c in SUMMARY_COLUMNS if c != "case"},
                         "on_target": bool(s["achieved_final_error_max_deg"] <= scoring.tolerance_deg),
                         "failure": ""})
        series.append(member_series(draw.member, traj, result.separations, planned))
    names = [m.name for m in scenario.fleet.members()]
    for case, failure in failures.items():
        for k, name in enumerate(names):
            rows.append({"member": np.int32(draw.member), "case": case, "satellite": name,
                         "sat_index": np.int32(k), **draw_columns(draw, k),
                         "planned_drop_km": math.nan, "achieved_drop_km": math.nan,
                         **{c: math.nan for c in SUMMARY_COLUMNS if c != "case"},
                         "has_plan": planned is not None,
                         "window_days": float(scenario.duration_days),
                         "target_deg": float(scoring.target_deg),
                         "tolerance_deg": float(scoring.tolerance_deg),
                         "on_target": False, "failure": failure})
    return pd.DataFrame(rows), pd.concat(series, ignore_index=True) if series else empty_series()


def empty_series() -> pd.DataFrame:
    """A member's series piece when every case of it failed: no rows, a flown one's columns."""
    return pd.DataFrame({"member": pd.Series(dtype=np.int32), "case": pd.Series(dtype=str),
                         "quantity": pd.Series(dtype=str), "name": pd.Series(dtype=str),
                         **{c: pd.Series(dtype=float) for c in ("elapsed_s", "achieved", "planned")}})


def failure_note(ensemble: pd.DataFrame) -> tuple[str, ...]:
    """ensemble.md's lines on the members whose truth failed (none: no lines)."""
    if "failure" not in ensemble:
        return ()
    failed = per_member(ensemble[ensemble["failure"].fillna("") != ""])
    if failed.empty:
        return ()
    return (f"Members whose truth failed ({len(failed)}; kept, off target, out of the "
            "percentiles): " + "; ".join(f"{int(r.member)} ({r.case}): {r.failure}"
                                        for r in failed.itertuples()) + ".", "")


def member_series(member: int, traj: pd.DataFrame, separations: pd.DataFrame,
                  planned: pd.DataFrame | None) -> pd.DataFrame:
    """A member's rows of ensemble_series.parquet from its trajectory and its separation series
    (`comparison.compare(...).separations`): separations per pair and mean altitude per
    satellite every SERIES_STEP_S, achieved beside planned (NaN without a plan)."""
    keep = _decimated(np.sort(traj["elapsed_s"].unique()), SERIES_STEP_S)
    seps = separations[separations["elapsed_s"].isin(keep)]
    parts = [pd.DataFrame({"case": seps["case"], "quantity": "separation_deg", "name": seps["pair"],
                           "elapsed_s": seps["elapsed_s"], "achieved": seps["achieved_sep_deg"],
                           "planned": seps["planned_sep_deg"]})]
    alt = traj[traj["elapsed_s"].isin(keep)]
    planned_alt = np.full(len(alt), np.nan)
    if planned is not None:
        for name, group in planned.groupby("satellite", sort=False):
            mask = (alt["satellite"] == name).to_numpy()
            t = alt["elapsed_s"].to_numpy()[mask]
            inside = t <= group["elapsed_s"].max() + 1e-9
            values = np.interp(t, group["elapsed_s"], group["sma_km"]) - _R_E_KM
            planned_alt[np.flatnonzero(mask)[inside]] = values[inside]
    parts.append(pd.DataFrame({"case": alt["case"], "quantity": "altitude_km", "name": alt["satellite"],
                               "elapsed_s": alt["elapsed_s"],
                               "achieved": alt["sma_mean_km"] - _R_E_KM, "planned": planned_alt}))
    series = pd.concat(parts, ignore_index=True)
    series.insert(0, "member", np.int32(member))
    return series


def percentiles(values, q=PERCENTILES, *, nan_is_never: bool = False) -> list[float]:
    """Members' values at the percentiles q. NaN is +inf with `nan_is_never` (a time to
    target never reached), else left out (NaN when every member's is)."""
    x = np.asarray(values, dtype=float)
    x = np.where(np.isnan(x), np.inf, x) if nan_is_never else x[~np.isnan(x)]
    if not len(x):
        return [math.nan] * len(q)
    return [float(v) for v in np.percentile(x, q, method="inverted_cdf")]


def wilson_interval(k: int, n: int, z: float = 1.959963984540054) -> tuple[float, float]:
    """95 % Wilson score interval of a binomial proportion k / n."""
    if n == 0:
        return math.nan, math.nan
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return max(0.0, centre - half), min(1.0, centre + half)


SCORES = (  # ensemble.md rows: column, label
    ("achieved_final_error_max_deg", "final worst spacing error (deg)"),
    ("achieved_final_error_rms_deg", "final RMS spacing error (deg)"),
    ("achieved_time_to_target_days", "time to target (days)"),
    ("achieved_altitude_spent_km", "altitude spent, largest in the fleet (km)"),
    ("achieved_utility_deg_days", "utility (deg·days)"),
    ("utility_ratio", "utility achieved / planned"),
)


def per_member(ensemble: pd.DataFrame) -> pd.DataFrame:
    """One row per member and case (the case scores repeat on each satellite's row)."""
    return ensemble.drop_duplicates(["member", "case"])


def _planned_value(group: pd.DataFrame, column: str) -> float:
    """The plan's own value of an `achieved_*` score (its `planned_*` twin, the same on every
    member's row but a failed one's, which has none); NaN without a twin."""
    twin = column.replace("achieved_", "planned_")
    known = group[twin].dropna() if twin != column and twin in group else ()
    return float(known.iloc[0]) if len(known) else math.nan


def case_summary(ensemble: pd.DataFrame, scores=SCORES) -> pd.DataFrame:
    """Per case: members, P(on target) with its interval, and the 5/50/95 percentiles of
    `scores` ((column, label) pairs; an `achieved_*` column's `planned_*` twin is the planned)."""
    rows = []
    for case, group in per_member(ensemble).groupby("case", sort=False):
        n, k = len(group), int(group["on_target"].sum())
        low, high = wilson_interval(k, n)
        row = {"case": case, "members": n, "on_target": k, "p_on_target": k / n,
               "p_on_target_low": low, "p_on_target_high": high,
               "target_deg": float(group["target_deg"].iloc[0]),
               "tolerance_deg": float(group["tolerance_deg"].iloc[0])}
        for column, _ in scores:
            row[f"{column}_planned"] = _planned_value(group, column)
            never = column == "achieved_time_to_target_days"
            for q, v in zip(PERCENTILES, percentiles(group[column], nan_is_never=never)):
                row[f"{column}_p{q}"] = v
        rows.append(row)
    return pd.DataFrame(rows)


def _cell(v: float) -> str:
    if math.isinf(v):
        return "never"
    return "-" if math.isnan(v) else f"{v:.4g}"


def dispersions_text(block) -> str:
    """The sentence of ensemble.md that states a `monte_carlo` block's dispersions."""
    d, s = block.density, block.initial_state_sigma
    return ("Dispersions (validation.ensemble.dispersions): density scale log-normal, "
            f"σ(ln) = {d.scale_log_sigma:g}; Gauss-Markov density multiplier σ(ln) = "
            f"{d.markov_log_sigma:g}, correlation {d.markov_correlation_days:g} d, held "
            f"{d.markov_step_days:g} d; C_D scale U{block.drag_coefficient_scale_range}; high-drag "
            f"area scale U{block.high_drag_area_scale_range} (on A - A_nom); initial position σ "
            f"radial {s.radial_m:g} m, along-track {s.along_track_m:g} m, cross-track "
            f"{s.cross_track_m:g} m.")


def markdown(scenario, ensemble: pd.DataFrame, *, scores=SCORES, criterion: str | None = None,
             notes: tuple[str, ...] = ()) -> str:
    """ensemble.md: the dispersions, then per case P(criterion) with its Wilson interval and
    the percentiles of `scores`. `criterion` (with `{tolerance}` for the case's tolerance) is
    what `on_target` means; default the final worst spacing error within the tolerance."""
    block = scenario.monte_carlo
    criterion = criterion or "final worst spacing error ≤ {tolerance} deg"
    lines = [f"# {scenario.name}: Monte-Carlo ensemble, {block.members} members (seed {block.seed})",
             "", dispersions_text(block), "", *notes, *failure_note(ensemble),
             "Each percentile is a member's value; 'never': not within the tolerance at the end "
             "of the window. Planned: the plan in the planner's own model.", ""]
    for r in case_summary(ensemble, scores).to_dict("records"):
        what = criterion.format(tolerance=f"{r['tolerance_deg']:g}")
        lines += [f"## {r['case']}", "",
                  f"Target {r['target_deg']:g} deg ± {r['tolerance_deg']:g} deg: "
                  f"P({what}) = "
                  f"{r['on_target']}/{r['members']} = {r['p_on_target']:.2f} "
                  f"(95 % Wilson interval {r['p_on_target_low']:.2f} ... {r['p_on_target_high']:.2f})",
                  "", "| score | planned | 5 % | 50 % | 95 % |", "|---|---|---|---|---|"]
        for column, label in scores:
            cells = [_cell(r[f"{column}_planned"])] + [_cell(r[f"{column}_p{q}"]) for q in PERCENTILES]
            lines.append(f"| {label} | " + " | ".join(cells) + " |")
        lines.append("")
    return "\n".join(lines)


# --- figures ------------------------------------------------------------------------------------

def _grid(n: int):
    from matplotlib.figure import Figure  # no pyplot: no global figure state between threads

    cols = 1 if n == 1 else 2
    rows = math.ceil(n / cols)
    fig = Figure(figsize=(8.0, 2.4 * rows + 0.6), layout="constrained")
    axes = fig.subplots(rows, cols, squeeze=False, sharex=True).ravel()
    for ax in axes[n:]:
        ax.set_visible(False)
    return fig, axes


def fan_figure(series: pd.DataFrame, case: str, quantity: str, ylabel: str, members: int):
    part = series[(series["case"] == case) & (series["quantity"] == quantity)]
    names = list(pd.unique(part["name"]))[:MAX_PANELS]
    fig, axes = _grid(len(names))
    for ax, name in zip(axes, names):
        one = part[part["name"] == name]
        table = one.pivot(index="elapsed_s", columns="member", values="achieved")
        t_days = table.index.to_numpy(float) / _DAY
        # a band, so interpolated between members (numpy's default), unlike ensemble.md's values;
        # of the members flying at each time (operations.truth_after_horizon_days ends a
        # closed loop's truth after its own horizon)
        low, mid, high = np.nanpercentile(table.to_numpy(float), PERCENTILES, axis=1)
        ax.fill_between(t_days, low, high, color="tab:blue", alpha=0.25, lw=0, label="5–95 %")
        ax.plot(t_days, mid, color="tab:blue", lw=1.2, label="median")
        planned = one.drop_duplicates("elapsed_s").set_index("elapsed_s")["planned"]
        if planned.notna().any():
            ax.plot(planned.index.to_numpy(float) / _DAY, planned.to_numpy(float), "k--", lw=0.9,
                    label="planned")
        ax.set_title(str(name).replace("$", r"\$")[:60], fontsize=9)
        ax.set_ylabel(ylabel, fontsize=8)
        ax.tick_params(labelsize=7)
    axes[0].legend(fontsize=7)
    for ax in axes[-2:]:
        ax.set_xlabel("time since epoch (days)", fontsize=8)
    fig.suptitle(f"{case}: {members} members (median, 5–95 % band, planned dashed)", fontsize=10)
    return fig


def histogram_figure(ensemble: pd.DataFrame, case: str, column: str = "achieved_final_error_max_deg",
                     label: str = "final worst spacing error (deg)"):
    from matplotlib.figure import Figure

    group = per_member(ensemble)
    group = group[group["case"] == case]
    fig = Figure(figsize=(6.0, 3.6), layout="constrained")
    ax = fig.subplots()
    values = group[column].to_numpy(float)
    ax.hist(values[np.isfinite(values)], bins=max(5, min(30, len(values) // 3)), color="tab:blue",
            alpha=0.8)
    ax.axvline(float(group["tolerance_deg"].iloc[0]), color="tab:red", lw=1, label="tolerance")
    planned = _planned_value(group, column)
    if not math.isnan(planned):
        ax.axvline(planned, color="k", ls="--", lw=1, label="planned")
    ax.set_xlabel(label)
    ax.set_ylabel("members")
    ax.set_title(f"{case}: {label.split(' (')[0]}, {len(group)} members", fontsize=10)
    ax.legend(fontsize=8)
    return fig


def write_figures(directory: Path, ensemble: pd.DataFrame, series: pd.DataFrame,
                  histogram: tuple[str, str] | None = None) -> list[Path]:
    """Fan charts of `series` and, per case, a histogram of the `histogram` (column, label) of
    `ensemble` (default: the final worst spacing error)."""
    import matplotlib.style

    directory = Path(directory)
    cases = list(pd.unique(ensemble["case"]))
    stems = case_stems(cases)
    members = int(ensemble["member"].nunique())
    written = []
    with matplotlib.style.context("default"):  # a user's matplotlibrc must not change the bytes
        for case in cases:
            figures = {f"fan_altitude_{stems[case]}.png":
                       fan_figure(series, case, "altitude_km", "mean altitude a − R_E (km)", members),
                       f"hist_final_error_{stems[case]}.png": histogram_figure(ensemble, case,
                                                                              *(histogram or ()))}
            if (series["quantity"] == "separation_deg").any():
                figures[f"fan_separations_{stems[case]}.png"] = fan_figure(
                    series, case, "separation_deg", "successive separation (deg)", members)
            for name, fig in figures.items():
                assert ENSEMBLE_FIGURE.match(name), name
                write_bytes_atomic(directory / name, png_bytes(fig))
                written.append(directory / name)
    return sorted(written)


def write_outputs(result: Path, scenario, ensemble: pd.DataFrame, series: pd.DataFrame,
                  planned, scoring) -> None:
    """ensemble.parquet, ensemble_series.parquet, ensemble.md and the figures into `result`."""
    write_parquet_atomic(result / ENSEMBLE, ensemble)
    write_parquet_atomic(result / ENSEMBLE_SERIES, series)
    write_text_atomic(result / ENSEMBLE_MD, markdown(scenario, ensemble) + "\n")
    (result / FIGURES).mkdir(exist_ok=True)
    write_figures(result / FIGURES, ensemble, series)


__all__ = ["member_tables", "member_series", "case_summary", "markdown", "dispersions_text",
           "failure_note", "empty_series",
           "write_outputs", "write_figures", "percentiles", "wilson_interval", "SERIES_STEP_S"]
