"""A closed loop's phasing scores (issue #20), read from its trajectory: separations at the
horizon end, their drift, the altitude spent, and whether the issue's criterion is met.

The criterion: every successive separation (Sin 2017: every ring spacing) within the tolerance
of the target at the horizon end, and drifting by less than DRIFT_LIMIT_DEG_DAY there.

The drift there is a rate at an instant. When the truth flies on for a day past the horizon at
nominal area, each separation is free: satellites whose C_D differ decay apart at a constant
rate, so the separation is a parabola, and its slope at the horizon end (a quadratic fitted to
the day's samples) is the drift the loop left. The change over that day is kept beside it
(`max_free_drift_deg_day`): it adds what the C_D spread does once the loop stops (with C_D
+-10 %, up to ~0.07 deg/day at 400 km in 2014), which no plan that ends at the horizon
controls. The tolerance is the scenario's `comparison.tolerance_deg` (default 0.5 deg, the issue's Li & Mason number;
the Sin 2017 ensemble scenario sets the issue's 1 deg).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..runs.comparison import ring_spacings_deg, successive_separations_deg
from ..runs.metrics import wide

DAY_S = 86400.0
DRIFT_LIMIT_DEG_DAY = 0.05  # issue #20: "drifting by less than 0.05 deg/day"


def phasing_target(scenario) -> tuple[float, bool]:
    """(target separation in deg, whether it closes a ring): the ring spacing 360/N for Sin
    2017, else the planner's theta_target_deg (20 deg by default)."""
    if scenario.planner.method.startswith("sin2017"):
        return 360.0 / len(scenario.fleet.members()), True
    return float(scenario.planner.theta_target_deg or 20.0), False


def phasing_metrics(trajectory: pd.DataFrame, target_deg: float, ring: bool, end_s: float) -> dict:
    """Successive separations (or ring spacings) at `end_s`, their worst error against the
    target, their drift over the last day (deg/day), and the altitude the fleet spent."""
    u = wide(trajectory, "arglat_mean_deg")
    seps = successive_separations_deg(u)
    t = seps.index.to_numpy()
    values = seps.to_numpy()
    if ring:
        values = ring_spacings_deg(values)
    at = lambda s: values[int(np.argmin(np.abs(t - s)))]  # noqa: E731
    final = at(end_s)
    # drift: the slope at the horizon end of the free day after it when the truth flies on
    # (nominal area), else the change over the horizon's last day (with its manoeuvres)
    after = t[-1] >= end_s + DAY_S - 1e-6
    if after:
        free = at(end_s + DAY_S) - final
        day = (t >= end_s - 1e-6) & (t <= end_s + DAY_S + 1e-6)
        x = (t[day] - end_s) / DAY_S
        drift = np.array([np.polyfit(x, v, 2)[1] for v in values[day].T])
    else:
        drift, free = final - at(end_s - DAY_S), np.full(final.shape, np.nan)
    sma = wide(trajectory, "sma_mean_km")
    spent = sma.iloc[0].to_numpy() - sma.loc[sma.index[int(np.argmin(np.abs(sma.index - end_s)))]].to_numpy()
    return {"separations_deg": [round(float(x), 3) for x in final],
            "max_error_deg": float(np.max(np.abs(final - target_deg))),
            "max_drift_deg_day": float(np.max(np.abs(drift))),
            "max_free_drift_deg_day": float(np.max(np.abs(free))),
            "drift_over": ("the rate at the horizon end (the free day after, fitted)" if after
                           else "the horizon's last day"),
            "mean_altitude_spent_km": float(np.mean(spent)),
            "max_altitude_spent_km": float(np.max(spent))}


def loop_scores(result, tolerance_deg: float) -> dict:
    """A `ClosedLoopResult`'s scores: `phasing_metrics` at its horizon end (where a verdict
    moved it: the end it moved to, within the truth's span), the replans, infeasible verdicts
    and final density scale, and `on_target` (the module docstring's criterion)."""
    scenario, rep = result.scenario, result.replans
    target, ring = phasing_target(scenario)
    end_s = min(float(rep["horizon_end_days"].iloc[-1]) * DAY_S, scenario.duration_days * DAY_S)
    m = phasing_metrics(result.trajectory, target, ring, end_s)
    return {**m, "target_deg": target, "tolerance_deg": float(tolerance_deg),
            "horizon_end_days": end_s / DAY_S, "replans": int(len(rep)),
            "infeasible_verdicts": int((rep["status"] != "planned").sum()),
            "final_density_scale": float(rep["density_scale"].iloc[-1]),
            "on_target": bool(m["max_error_deg"] <= tolerance_deg
                              and m["max_drift_deg_day"] < DRIFT_LIMIT_DEG_DAY)}


__all__ = ["phasing_metrics", "phasing_target", "loop_scores", "DRIFT_LIMIT_DEG_DAY"]
