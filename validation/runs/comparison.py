"""Planned beside achieved: pure functions of DataFrames (no I/O, no Orekit).

Inputs: a run's trajectories (README "Run folders": `time_utc, elapsed_s, case, satellite,
sat_index, arglat_mean_deg, sma_mean_km, area_m2`, and `raan_deg` for the RAAN spread) and,
optionally, a planned trajectory in the schema of `planners.plan` (`elapsed_s, satellite,
sat_index, arglat_deg, sma_km, area_m2, ...`). The planned one is the same for every density case.

Separations are the successive ones of `metrics` (theta_i = u_i - u_{i+1}, fleet order,
positive when i leads), taken as the wrapped difference at each sample and then made continuous
in time (`metrics.angle_difference_deg`): on a replay's grid that is exactly `metrics.
successive_separations_deg`, and it also holds on a planner's coarse grid (Li & Mason's one
orbit, IPOPT's hours, Sin 2017's days), where each satellite's own angle cannot be unwrapped.

Window: every score runs over [0, W], W the planned trajectory's end (the planning horizon),
or the case's last sample without a plan; the achieved series is cut at W (interpolated there
when W falls between samples), so planned and achieved are scored over the same span.

Utility (Li & Mason Eqs 9, 12, 13; `planners.li_mason.utility.total_utility`): the trapezoid
rule over the series' own samples of sum_i f(theta_i), plus (n - 1) L(v_W) f_max with v_W the
circular speed sqrt(mu / a) of the first satellite's (sat_index 0) mean semi-major axis at W,
as both Li & Mason planners score (Eq 11 ends every satellite at one speed). On the planned
trajectory of a Li & Mason plan this *is* the planner's objective (SBB's `total_deg_days`,
IPOPT's `objective_deg_days`). Scenarios without a utility block score with the HBT at its
default parameters (steepness 10, centre 0.75) and the default lifetime L(v) = c1 exp(c2 v)
(`planners.li_mason.lifetime.LifetimeModel`); see `scoring_for`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable

import numpy as np
import pandas as pd

from ..config.constants import EARTH_MU_M3_S2
from ..planners.li_mason.lifetime import LifetimeModel
from ..planners.li_mason.utility import HyperbolicTangentUtility, total_utility
from ..planners.plan import check_planned_trajectory
from ..planners.registry import SIN2017_METHODS
from . import metrics

_DAY = 86400.0
DEFAULT_TOLERANCE_DEG = 0.5
SERIES_COLUMNS = ("case", "elapsed_s", "time_utc", "pair", "planned_sep_deg", "achieved_sep_deg",
                  "error_deg")
ALTITUDE_COLUMNS = ("case", "satellite", "sat_index", "planned_drop_km", "achieved_drop_km",
                    "error_km")
SUMMARY_COLUMNS = (
    "case", "has_plan", "window_days", "target_deg", "tolerance_deg",
    "planned_utility_deg_days", "achieved_utility_deg_days", "utility_ratio",
    "planned_acquisition_deg_days", "achieved_acquisition_deg_days",
    "planned_final_error_max_deg", "achieved_final_error_max_deg",
    "planned_final_error_rms_deg", "achieved_final_error_rms_deg",
    "planned_time_to_target_days", "achieved_time_to_target_days",
    "planned_altitude_spent_km", "achieved_altitude_spent_km",
    "final_raan_spread_deg",
)


@dataclass(frozen=True)
class Scoring:
    """How a case is scored: the target between successive satellites (deg), the separation
    utility f(theta_rad, theta_target_rad) and lifetime L(v_m_s) -> s of Eq 12, and the
    tolerance (deg) of "on target" for the time to target."""

    target_deg: float
    utility: Callable = field(default_factory=HyperbolicTangentUtility)
    lifetime: Callable = field(default_factory=LifetimeModel)
    tolerance_deg: float = DEFAULT_TOLERANCE_DEG
    ring: bool = False  # the target closes a ring (N x target = 360): score the closing pair too


@dataclass(frozen=True)
class Comparison:
    """The three tables of `compare` (columns SERIES_COLUMNS, ALTITUDE_COLUMNS, SUMMARY_COLUMNS)."""

    separations: pd.DataFrame
    altitude: pd.DataFrame
    summary: pd.DataFrame


def scoring_for(scenario, tolerance_deg: float | None = None) -> Scoring:
    """The scenario's scoring: `comparison.target_deg`, else the planner's target
    (`planner.theta_target_deg`, else 20 deg for Li & Mason and the ring spacing 360/N for
    Sin 2017), else none (NaN: a given schedule states no goal, and a made-up one would score
    it as failing); `comparison.tolerance_deg` unless `tolerance_deg` is given; the scenario's
    utility and lifetime blocks, else the HBT with default parameters and the default lifetime
    model."""
    from ..planners.adapters import li_mason_lifetime, li_mason_utility

    planner = scenario.planner
    n = len(scenario.fleet.members())
    target = scenario.comparison.target_deg
    if target is None and planner is not None:
        target = planner.theta_target_deg or (360.0 / n if planner.method in SIN2017_METHODS else 20.0)
    tolerance = scenario.comparison.tolerance_deg if tolerance_deg is None else tolerance_deg
    ring = target is not None and n > 2 and abs(n * target - 360.0) < 1e-6
    return Scoring(math.nan if target is None else float(target), li_mason_utility(scenario),
                   li_mason_lifetime(scenario), tolerance, ring)


# --- separations ------------------------------------------------------------------------------

def _pairs(names: list[str]) -> list[str]:
    return [f"{a}-{b}" for a, b in zip(names, names[1:])]


def successive_separations_deg(arglat_deg: pd.DataFrame) -> pd.DataFrame:
    """theta_i = u_i - u_{i+1} (deg) from a time x satellite table of arguments of latitude
    (fleet order, any turn count), continuous in time, starting in (-180, 180]; columns 'A-B'."""
    u = arglat_deg.to_numpy(dtype=float)
    names = [str(c) for c in arglat_deg.columns]
    wrapped = np.mod(u[:, :-1] - u[:, 1:] + 180.0, 360.0) - 180.0
    seps = metrics.angle_difference_deg(wrapped, np.zeros_like(wrapped))
    return pd.DataFrame(seps, index=arglat_deg.index, columns=_pairs(names))


def _planned_wide(planned: pd.DataFrame, column: str) -> pd.DataFrame:
    names = planned.drop_duplicates("sat_index").sort_values("sat_index")["satellite"].tolist()
    return planned.pivot(index="elapsed_s", columns="satellite", values=column)[names]


def _cut(t: np.ndarray, values: np.ndarray, window_s: float) -> tuple[np.ndarray, np.ndarray]:
    """Samples (time along axis 0) before window_s, plus the series interpolated at window_s."""
    keep = t < window_s - 1e-9
    at_end = np.array([np.interp(window_s, t, v) for v in values.T])
    return np.append(t[keep], window_s), np.vstack([values[keep], at_end[None, :]])


def time_to_target_s(t: np.ndarray, separations_deg: np.ndarray, target_deg: float,
                     tolerance_deg: float) -> float:
    """First sample time from which every separation (columns) stays within tolerance of the
    target to the end of the series; NaN when the last sample is off target."""
    ok = np.all(np.abs(separations_deg - target_deg) <= tolerance_deg, axis=1)
    if not ok[-1]:
        return math.nan
    bad = np.flatnonzero(~ok)
    return float(t[0] if bad.size == 0 else t[bad[-1] + 1])


def _speed_m_s(sma_km: float) -> float:
    return math.sqrt(EARTH_MU_M3_S2 / (sma_km * 1e3))


def ring_spacings_deg(successive_deg: np.ndarray) -> np.ndarray:
    """The N - 1 successive separations (last axis) and the ring's closing pair, last -> first:
    360 minus their sum."""
    seps = np.asarray(successive_deg, dtype=float)
    return np.concatenate([seps, 360.0 - seps.sum(axis=-1, keepdims=True)], axis=-1)


@dataclass(frozen=True)
class _Half:
    """One side (planned or achieved) of a case, cut to the window."""

    t: np.ndarray  # (K,)
    seps: np.ndarray  # (K, pairs) deg
    sma_km: np.ndarray  # (K, n)

    def utility(self, scoring: Scoring):
        return total_utility(self.t, np.radians(self.seps.T), _speed_m_s(self.sma_km[-1, 0]),
                             scoring.utility, math.radians(scoring.target_deg), scoring.lifetime)

    def spacing_deg(self, scoring: Scoring) -> np.ndarray:
        """The separations the target applies to: the successive ones and, for a ring, the
        closing pair last -> first, 360 - sum (a fleet spaced by the successive pairs alone
        can still leave one wide gap: Sin 2017's MPC in constant density misses by 5.1 deg on
        the successive pairs and 18.0 deg on the closing one)."""
        return ring_spacings_deg(self.seps) if scoring.ring else self.seps

    def scores(self, scoring: Scoring, prefix: str) -> dict:
        spent = float(np.max(self.sma_km[0] - self.sma_km[-1]))
        if self.seps.shape[1] == 0:  # one satellite: no separation to score
            nan = float("nan")
            return {f"{prefix}_utility_deg_days": nan, f"{prefix}_acquisition_deg_days": nan,
                    f"{prefix}_final_error_max_deg": nan, f"{prefix}_final_error_rms_deg": nan,
                    f"{prefix}_time_to_target_days": nan, f"{prefix}_altitude_spent_km": spent}
        u = self.utility(scoring)
        spacing = self.spacing_deg(scoring)
        err = spacing[-1] - scoring.target_deg
        return {f"{prefix}_utility_deg_days": u.total_deg_days,
                f"{prefix}_acquisition_deg_days": u.acquisition_deg_days,
                f"{prefix}_final_error_max_deg": float(np.max(np.abs(err))),
                f"{prefix}_final_error_rms_deg": float(np.sqrt(np.mean(err**2))),
                f"{prefix}_time_to_target_days": time_to_target_s(
                    self.t, spacing, scoring.target_deg, scoring.tolerance_deg) / _DAY,
                f"{prefix}_altitude_spent_km": spent}


def _half(t: np.ndarray, arglat: pd.DataFrame, sma: pd.DataFrame, window_s: float) -> _Half:
    seps = successive_separations_deg(arglat).to_numpy()
    t_cut, seps_cut = _cut(t, seps, window_s)
    _, sma_cut = _cut(t, sma.to_numpy(dtype=float), window_s)
    return _Half(t_cut, seps_cut, sma_cut)


def _cases(trajectories: pd.DataFrame):
    if "case" not in trajectories.columns:
        yield "", trajectories
        return
    for case in pd.unique(trajectories["case"]):
        yield case, trajectories[trajectories["case"] == case]


def _check_planned(planned: pd.DataFrame | None, names: list[str]) -> pd.DataFrame | None:
    if planned is None:
        return None
    check_planned_trajectory(planned)
    planned_names = planned.drop_duplicates("sat_index").sort_values("sat_index")["satellite"].tolist()
    if planned_names != names:
        raise ValueError(f"the plan's satellites {planned_names[:5]}... are not the run's "
                         f"{names[:5]}... (same names, same fleet order)")
    return planned


def _names(traj: pd.DataFrame) -> list[str]:
    return traj.drop_duplicates("satellite").sort_values("sat_index")["satellite"].tolist()


# --- the three tables ---------------------------------------------------------------------------

def separation_series(trajectories: pd.DataFrame, planned: pd.DataFrame | None = None) -> pd.DataFrame:
    """Per case and successive pair, at the achieved samples: SERIES_COLUMNS. planned_sep_deg is
    the plan's separation interpolated linearly between its steps, NaN outside the plan's span
    or without a plan; error_deg = achieved - planned."""
    frames = []
    for case, traj in _cases(trajectories):
        names = _names(traj)
        plan = _check_planned(planned, names)
        achieved = successive_separations_deg(metrics.wide(traj, "arglat_mean_deg"))
        t = achieved.index.to_numpy(dtype=float)
        if plan is not None:
            planned_seps = successive_separations_deg(_planned_wide(plan, "arglat_deg"))
            tp = planned_seps.index.to_numpy(dtype=float)
            inside = (t >= tp[0] - 1e-9) & (t <= tp[-1] + 1e-9)
        times = (traj.drop_duplicates("elapsed_s").set_index("elapsed_s")["time_utc"]
                 .reindex(achieved.index).reset_index(drop=True))
        for pair in achieved.columns:
            a = achieved[pair].to_numpy()
            p = np.full_like(a, np.nan)
            if plan is not None:
                p[inside] = np.interp(t[inside], tp, planned_seps[pair].to_numpy())
            frames.append(pd.DataFrame({"case": case, "elapsed_s": t, "time_utc": times,
                                        "pair": pair, "planned_sep_deg": p,
                                        "achieved_sep_deg": a, "error_deg": a - p}))
    if not frames:
        return pd.DataFrame(columns=list(SERIES_COLUMNS))
    return pd.concat(frames, ignore_index=True)[list(SERIES_COLUMNS)]


def _window(traj_t: np.ndarray, planned: pd.DataFrame | None, window_s: float | None) -> float:
    if window_s is not None:
        return float(min(window_s, traj_t[-1]))
    if planned is not None:
        return float(min(planned["elapsed_s"].max(), traj_t[-1]))
    return float(traj_t[-1])


def _sides(traj: pd.DataFrame, plan: pd.DataFrame | None, window_s: float | None):
    t = np.sort(traj["elapsed_s"].unique()).astype(float)
    window = _window(t, plan, window_s)
    achieved = _half(t, metrics.wide(traj, "arglat_mean_deg"), metrics.wide(traj, "sma_mean_km"), window)
    planned = None
    if plan is not None:
        arglat = _planned_wide(plan, "arglat_deg")
        planned = _half(arglat.index.to_numpy(dtype=float), arglat, _planned_wide(plan, "sma_km"),
                        window)
    return window, achieved, planned


def altitude_spent(trajectories: pd.DataFrame, planned: pd.DataFrame | None = None,
                   window_s: float | None = None) -> pd.DataFrame:
    """Per case and satellite, the altitude spent over the window (module docstring): the drop
    of the mean semi-major axis, km, planned (`sma_km`; NaN without a plan) and achieved
    (`sma_mean_km`); error_km = achieved - planned. Columns ALTITUDE_COLUMNS."""
    rows = []
    for case, traj in _cases(trajectories):
        names = _names(traj)
        plan = _check_planned(planned, names)
        _, achieved, planned_half = _sides(traj, plan, window_s)
        drop_a = achieved.sma_km[0] - achieved.sma_km[-1]
        drop_p = (planned_half.sma_km[0] - planned_half.sma_km[-1] if planned_half is not None
                  else np.full(len(names), np.nan))
        for k, name in enumerate(names):
            rows.append({"case": case, "satellite": name, "sat_index": np.int32(k),
                         "planned_drop_km": float(drop_p[k]), "achieved_drop_km": float(drop_a[k]),
                         "error_km": float(drop_a[k] - drop_p[k])})
    out = pd.DataFrame(rows, columns=list(ALTITUDE_COLUMNS))
    return out.astype({"sat_index": "int32"})


def summary(trajectories: pd.DataFrame, planned: pd.DataFrame | None, scoring: Scoring,
            window_s: float | None = None) -> pd.DataFrame:
    """One row per case (SUMMARY_COLUMNS), every score over the window [0, W]:

    * utility (Eq 12, deg*days) planned and achieved, their ratio achieved / planned, and the
      acquisition part of each;
    * worst and RMS final spacing error |theta_i(W) - target| (deg), over the successive pairs
      and, when the target closes a ring (`Scoring.ring`), the closing pair;
    * time to target (days): first time from which every scored pair stays within
      `scoring.tolerance_deg` of the target to W, NaN if off target at W;
    * altitude spent (km): the largest drop of the mean semi-major axis in the fleet;
    * final_raan_spread_deg: achieved RAAN spread (max - min) at W (NaN without `raan_deg`;
      the planned trajectory carries no RAAN).

    Without a plan every planned column (and the ratio) is NaN and `has_plan` is False.
    """
    rows = []
    nan_planned = {c: math.nan for c in SUMMARY_COLUMNS if c.startswith("planned_")}
    for case, traj in _cases(trajectories):
        plan = _check_planned(planned, _names(traj))
        window, achieved, planned_half = _sides(traj, plan, window_s)
        row = {"case": case, "has_plan": plan is not None, "window_days": window / _DAY,
               "target_deg": scoring.target_deg, "tolerance_deg": scoring.tolerance_deg,
               **achieved.scores(scoring, "achieved"),
               **(planned_half.scores(scoring, "planned") if planned_half is not None else nan_planned)}
        row["utility_ratio"] = row["achieved_utility_deg_days"] / row["planned_utility_deg_days"]
        row["final_raan_spread_deg"] = math.nan
        if "raan_deg" in traj.columns:
            spread = metrics.raan_spread_deg(traj)
            row["final_raan_spread_deg"] = float(np.interp(window, spread.index.to_numpy(float),
                                                           spread.to_numpy(float)))
        rows.append(row)
    return pd.DataFrame(rows, columns=list(SUMMARY_COLUMNS))


def planned_utility(planned: pd.DataFrame, scoring: Scoring, window_s: float | None = None):
    """Eq 12 of a planned trajectory alone over [0, W] (default: its whole span), as a
    `UtilityBreakdown` (rad*s, with deg*days properties): the number `summary` reports as
    planned_utility_deg_days, and for Li & Mason plans the planner's own objective."""
    check_planned_trajectory(planned)
    arglat = _planned_wide(planned, "arglat_deg")
    t = arglat.index.to_numpy(dtype=float)
    window = t[-1] if window_s is None else min(window_s, t[-1])
    return _half(t, arglat, _planned_wide(planned, "sma_km"), window).utility(scoring)


def compare(trajectories: pd.DataFrame, planned: pd.DataFrame | None, scoring: Scoring,
            window_s: float | None = None) -> Comparison:
    """Planned beside achieved for every case of a run: separations (time series per case and
    pair), altitude (per satellite) and summary (per case); see each function.

    `trajectories`: a run's trajectory table (any cases); `planned`: a planned trajectory
    (`planners.plan` schema) or None for a schedule-only run; `scoring`: target, utility,
    lifetime and tolerance (`scoring_for(scenario)`); `window_s`: end of the scoring window
    (default: the plan's end, else the run's).

    >>> import pandas as pd
    >>> from validation.planners.plan import trajectory_frame
    >>> t = [0.0, 43200.0, 86400.0]
    >>> plan = trajectory_frame("2014-02-11T00:00:00Z", ["a", "b"], t,
    ...                         [[0, 10, 20], [0, 0, 0]], [[6778.0, 6777.9, 6777.8], [6778.0] * 3],
    ...                         [[0.225, 0.225, 0.0371], [0.0371] * 3])
    >>> run = plan.rename(columns={"arglat_deg": "arglat_mean_deg", "sma_km": "sma_mean_km"})
    >>> run.insert(2, "case", "constant")
    >>> c = compare(run, plan, Scoring(target_deg=20.0))
    >>> c.separations[["pair", "planned_sep_deg", "error_deg"]].values.tolist()[-1]
    ['a-b', 20.0, 0.0]
    >>> row = c.summary.iloc[0]
    >>> bool(row.has_plan), float(row.utility_ratio), round(float(row.achieved_altitude_spent_km), 3)
    (True, 1.0, 0.2)
    >>> bool(compare(run, None, Scoring(20.0)).summary.planned_utility_deg_days.isna().all())
    True
    """
    return Comparison(separation_series(trajectories, planned),
                      altitude_spent(trajectories, planned, window_s),
                      summary(trajectories, planned, scoring, window_s))


def compare_scenario(trajectories: pd.DataFrame, scenario, plan=None,
                     tolerance_deg: float | None = None) -> Comparison:
    """`compare` with the scenario's scoring (`scoring_for`); `plan` a PlanResult (its
    `trajectory`), a planned-trajectory DataFrame, or None."""
    planned = getattr(plan, "trajectory", plan)
    return compare(trajectories, planned, scoring_for(scenario, tolerance_deg))


def case_metrics(row) -> dict:
    """One summary row as metrics.json's `comparison` entry of its case: `planned` and
    `achieved` side by side (same keys, SUMMARY_COLUMNS without the prefix), the target and
    window they were scored on, and the utility ratio. Values that are not numbers (no plan, no
    target, never on target) are left out: JSON has no NaN, and a baseline then reports a
    metric that appears or disappears."""
    def clean(items) -> dict:
        return {k: float(v) for k, v in items if not math.isnan(float(v))}

    sides = {side: clean((c[len(side) + 1:], row[c]) for c in SUMMARY_COLUMNS
                         if c.startswith(side + "_"))
             for side in ("planned", "achieved")}
    head = clean((c, row[c]) for c in ("window_days", "target_deg", "tolerance_deg", "utility_ratio"))
    return {"has_plan": bool(row["has_plan"]), **head, **{k: v for k, v in sides.items() if v}}


def _num(value: float, fmt: str) -> str:
    return "-" if math.isnan(value) else f"{value:{fmt}}"


def _pair(planned: float, achieved: float, fmt: str) -> str:
    if math.isnan(planned):
        return _num(achieved, fmt)
    return f"{_num(planned, fmt)} -> {_num(achieved, fmt)}"


def summary_lines(table: pd.DataFrame) -> list[str]:
    """The summary as text, one line per case ("planned -> achieved" where there is a plan),
    e.g. for `dragval run` to print.

    >>> row = dict.fromkeys(SUMMARY_COLUMNS, float("nan"))
    >>> row.update(case="constant", has_plan=False, window_days=10.0, target_deg=72.0,
    ...            achieved_utility_deg_days=1234.5, achieved_final_error_max_deg=1.25,
    ...            achieved_final_error_rms_deg=0.75, achieved_altitude_spent_km=2.5,
    ...            final_raan_spread_deg=0.01)
    >>> print(summary_lines(pd.DataFrame([row]))[0])
    constant (no plan, 10 d, target 72 deg): utility 1234.5 deg*d; final error max 1.25, rms 0.75 deg; on target after - d; altitude spent 2.50 km; RAAN spread 0.010 deg
    """
    lines = []
    for r in table.itertuples(index=False):
        target = ("no target: set comparison.target_deg" if math.isnan(r.target_deg)
                  else f"target {r.target_deg:g} deg")
        head = (f"{r.case} ({'planned -> achieved' if r.has_plan else 'no plan'}, "
                f"{r.window_days:g} d, {target})")
        ratio = "" if math.isnan(r.utility_ratio) else f" ({100 * r.utility_ratio:.2f} %)"
        ttt = [_num(v, ".2f") for v in (r.planned_time_to_target_days, r.achieved_time_to_target_days)]
        lines.append(
            f"{head}: utility {_pair(r.planned_utility_deg_days, r.achieved_utility_deg_days, '.1f')} "
            f"deg*d{ratio}; final error max "
            f"{_pair(r.planned_final_error_max_deg, r.achieved_final_error_max_deg, '.2f')}, rms "
            f"{_pair(r.planned_final_error_rms_deg, r.achieved_final_error_rms_deg, '.2f')} deg; "
            f"on target after {ttt[1] if not r.has_plan else ' -> '.join(ttt)} d; altitude spent "
            f"{_pair(r.planned_altitude_spent_km, r.achieved_altitude_spent_km, '.2f')} km; "
            f"RAAN spread {_num(r.final_raan_spread_deg, '.3f')} deg")
    return lines


__all__ = ["Scoring", "Comparison", "scoring_for", "compare", "compare_scenario",
           "separation_series", "altitude_spent", "summary", "summary_lines", "case_metrics",
           "planned_utility",
           "successive_separations_deg", "ring_spacings_deg", "time_to_target_s"]
