"""Sin et al. 2017 (as recreated by Andenmatten et al. 2018) planners behind scenario blocks.

The recreation's Earth is a 6371 km sphere, so a Sin 2017 scenario gives its orbit as
`semi_major_axis_km` (6846 km = 475 km above that sphere) and Orekit starts from the same radius.

The tidy planned trajectory (`PlanResult.trajectory`, see `planners.plan`) is what each method
predicts, one row per day and satellite: the LP its frozen-sensitivity model (the one it plans
with, whose drop is `predicted_drop_km`); the MPC and the NLP the discrete nonlinear model they
plan in (the MPC's plant). arglat_deg = the
fleet's initial argument of latitude + omega_base t + dtheta_i (the model's absolute angle
theta_i), sma_km = r_earth + altitude on the model's own sphere, i.e. (r0 + dr_i) / 1000 with r0
the scenario's semi-major axis, so the planned drop is the model's.

`planner.density_kg_m3`, when given, replaces the Harris-Priester table by that one density (the
atmosphere of a constant-density replay); `planner.options` `corotating_atmosphere`, `j2_drift`,
`j2_mean_start` are the planning-model corrections (`planners.corrections`), default off.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from ...config.errors import InfeasiblePlan, InputError
from ..plan import PlanResult, trajectory_frame
from ..registry import check_circular, horizon_days, planner_options

if TYPE_CHECKING:
    from ...config.scenario import Scenario

ORBIT_FIELD = "fleet.orbit.semi_major_axis_km"


def sin2017_params(scenario: Scenario):
    from .model import Sin2017Params

    opts = planner_options(scenario.planner.method, dict(scenario.planner.options))
    base = Sin2017Params()
    orbit = scenario.fleet.orbit
    if orbit.semi_major_axis_km is None:
        raise InputError("fleet.orbit", "Sin 2017 scenarios give semi_major_axis_km",
                         "write semi_major_axis_km: 6846 (475 km above the planner's 6371 km sphere)")
    if scenario.fleet.count is None:
        raise InputError("fleet", "the Sin 2017 planners phase co-located satellites",
                         "use fleet.count")
    if scenario.planner.theta_target_deg is not None:
        raise InputError("planner.theta_target_deg", "is fixed by the ring (360/N) for Sin 2017",
                         "remove it")
    check_circular(orbit, "the Sin 2017 model")
    sc = scenario.spacecraft
    try:
        p = base.with_edges(
            n_sat=scenario.fleet.count,
            duration_days=horizon_days(scenario),
            eps_theta_deg=float(opts["eps_theta_deg"]),
            eps_omega_rad_s=float(opts["eps_omega_rad_s"]),
            altitude0_m=_start_radius_m(scenario, opts) - base.r_earth_m,
            inclination_rad=math.radians(orbit.inclination_deg),
            cd=sc.drag_coefficient, mass_kg=sc.mass_kg,
            area_min_m2=sc.area_nominal_m2, area_max_m2=sc.area_max_m2,
            corotating_atmosphere=opts["corotating_atmosphere"], j2_drift=opts["j2_drift"],
            density_constant_kg_m3=scenario.planner.density_kg_m3)
    except ValueError as exc:
        raise InputError("planner", str(exc), "use a whole number of days and valid tolerances") from None
    _check_model_range(p)
    return p, opts


def _start_radius_m(scenario: Scenario, opts: dict) -> float:
    """The model's start radius: the scenario's semi-major axis, or its J2 mean value with
    `j2_mean_start` (`corrections.mean_start_radius_m`)."""
    from ..corrections import mean_start_radius_m

    radius_m = scenario.fleet.orbit.semi_major_axis_km * 1e3
    return mean_start_radius_m(scenario.fleet.orbit, radius_m) if opts["j2_mean_start"] else radius_m


def _check_model_range(p) -> None:
    """The daily model's altitude range for this spacecraft and horizon (see `model`)."""
    from .model import MAX_DAY_DROP_SCALE_HEIGHTS, valid_altitude_range_m

    low_m, high_m = valid_altitude_range_m(p)
    if low_m <= p.altitude0_m <= high_m:
        return
    r_km = p.r_earth_m / 1e3
    days = p.n_steps * p.dt_s / 86400.0
    if low_m > high_m:
        raise InputError(ORBIT_FIELD, f"no start altitude suits the Sin 2017 daily model over {days:g} "
                         "days for this spacecraft (a day at minimum area descends more than "
                         f"{MAX_DAY_DROP_SCALE_HEIGHTS:g} density scale heights even at "
                         f"{high_m / 1e3:g} km)", "lower area_nominal_m2 or raise mass_kg")
    low_km, high_km = r_km + low_m / 1e3, r_km + high_m / 1e3
    raise InputError(ORBIT_FIELD, f"is {(p.r0_m / 1e3):g} km ({p.altitude0_m / 1e3:.0f} km above the planner's "
                     f"{r_km:g} km sphere), outside the Sin 2017 model's range {low_km:.0f}-{high_km:.0f} km "
                     f"for this spacecraft over {days:g} days (below it a day at minimum area descends "
                     f"more than {MAX_DAY_DROP_SCALE_HEIGHTS:g} density scale heights; above it the "
                     "density table ends)", f"use semi_major_axis_km between {low_km:.0f} and {high_km:.0f}")


def plan(scenario: Scenario) -> PlanResult:
    """Plan with the scenario's Sin 2017 method. Infeasible targets raise InfeasiblePlan."""
    import numpy as np
    import pandas as pd

    from .lp import plan_open_loop
    from .model import (
        MAX_DAY_DROP_SCALE_HEIGHTS,
        initial_state,
        min_area_reference,
        propagate,
        propagate_frozen,
        worst_day_drop_scale_heights,
    )
    from .mpc import run_mpc
    from .nlp import solve_nlp
    from .schedule import plan_to_schedule

    p, opts = sin2017_params(scenario)
    method = scenario.planner.method
    if method == "sin2017-lp":
        plan = plan_open_loop(p)
        u, info = plan.u_m2, {"predicted_drop_km": plan.predicted_drop_m / 1e3}
    elif method == "sin2017-mpc":
        res = run_mpc(p, lp_method=str(opts["lp_method"]))
        u = res.u_m2
        info = {"feasible": bool(res.feasible), "relaxed_days": [d.day for d in res.days if d.relaxed],
                "predicted_drop_km": res.final_drop_m / 1e3}
        if not res.feasible:
            raise InfeasiblePlan("planner", "the MPC closed loop misses the terminal constraints",
                                 "relax options.eps_theta_deg or lengthen horizon_days")
    else:
        res = solve_nlp(p)
        if not res.feasible:
            raise InfeasiblePlan("planner", f"IPOPT found no feasible plan ({res.ipopt_status})",
                                 "relax options.eps_theta_deg or lengthen horizon_days")
        u, info = res.u_m2, {"ipopt_status": str(res.ipopt_status), "predicted_drop_km": res.drop_m / 1e3}
    worst = worst_day_drop_scale_heights(p, u)
    if worst > MAX_DAY_DROP_SCALE_HEIGHTS:
        # the minimum-area range passed, but this plan's high-drag days take it lower
        raise InputError(ORBIT_FIELD, f"the {method} plan lowers a satellite by {worst:.2g} density scale "
                         f"heights in one day, beyond the daily model's {MAX_DAY_DROP_SCALE_HEIGHTS:g}",
                         "start higher or shorten horizon_days")
    sim = propagate(initial_state(p), u, p)
    t_s = np.arange(sim.dtheta_rad.shape[1]) * p.dt_s
    planned = pd.DataFrame({"time_s": t_s,
                            **{f"theta_{i}_deg": np.degrees(sim.dtheta_rad[i]) for i in range(p.n_sat)},
                            **{f"dr_{i}_m": sim.dr_m[i] for i in range(p.n_sat)}})
    # the plan re-simulated in the discrete nonlinear model (the LP predicts with frozen sensitivities)
    info["model_drop_km"] = float(np.max(-sim.dr_m[:, -1]) / 1e3)
    u = np.asarray(u, dtype=float)
    own = sim
    if method == "sin2017-lp":  # the LP's own prediction: sensitivities frozen at minimum area
        ref = min_area_reference(initial_state(p), p.n_steps, p)
        own = propagate_frozen(initial_state(p), u, ref.s_r, ref.s_w, p)
    areas = np.hstack([u, np.full((p.n_sat, 1), p.area_min_m2)])  # nominal once the plan ends
    trajectory = trajectory_frame(
        scenario.epoch, [m.name for m in scenario.fleet.members()], t_s,
        scenario.fleet.orbit.arg_latitude_deg + np.degrees(p.omega0_rad_s * t_s + own.dtheta_rad),
        (p.r0_m + own.dr_m) / 1e3, areas)
    return PlanResult(method, plan_to_schedule(u, scenario.epoch, p.dt_s), planned, u, info,
                      trajectory=trajectory)


def check(scenario: Scenario) -> PlanResult:
    """Every input check, then the plan itself: only solving proves a Sin 2017 target feasible
    (the LP's infeasibility does not bind the MPC or the NLP: at N = 105, eps_theta 0.98 deg the
    LP is infeasible and both others plan), and solving is cheap (N = 5: LP 0.9 s, MPC 2.0 s,
    NLP 0.5 s; N = 105: 2, 16 and 11 s), so the plan is returned for `run` to reuse."""
    return plan(scenario)
