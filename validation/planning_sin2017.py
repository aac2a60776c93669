"""Sin et al. 2017 (as recreated by Andenmatten et al. 2018) planners behind scenario blocks.

The recreation's Earth is a 6371 km sphere, so a Sin 2017 scenario gives its orbit as
`semi_major_axis_km` (6846 km = 475 km above that sphere) and Orekit starts from the same radius.
"""

from __future__ import annotations

import math

from .errors import InputError
from .planning import PlanResult, planner_options, register_planner
from .scenario import Scenario

_OPTIONS = {"eps_theta_deg": 0.1, "eps_omega_rad_s": 1e-18, "lp_method": "highs"}


def sin2017_params(scenario: Scenario):
    from .planners.sin2017.model import Sin2017Params

    opts = planner_options(scenario, _OPTIONS)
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
    sc = scenario.spacecraft
    try:
        return base.with_edges(
            n_sat=scenario.fleet.count,
            duration_days=scenario.planner.horizon_days or scenario.duration_days,
            eps_theta_deg=float(opts["eps_theta_deg"]),
            eps_omega_rad_s=float(opts["eps_omega_rad_s"]),
            altitude0_m=orbit.semi_major_axis_km * 1e3 - base.r_earth_m,
            inclination_rad=math.radians(orbit.inclination_deg),
            cd=sc.drag_coefficient, mass_kg=sc.mass_kg,
            area_min_m2=sc.area_nominal_m2, area_max_m2=sc.area_max_m2), opts
    except ValueError as exc:
        raise InputError("planner", str(exc), "use a whole number of days and valid tolerances") from None


def _plan(scenario: Scenario) -> PlanResult:
    import numpy as np
    import pandas as pd

    from .planners.sin2017.lp import plan_open_loop
    from .planners.sin2017.model import initial_state, propagate
    from .planners.sin2017.mpc import run_mpc
    from .planners.sin2017.nlp import solve_nlp
    from .planners.sin2017.schedule import plan_to_schedule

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
            from .errors import InfeasiblePlan

            raise InfeasiblePlan("planner", "the MPC closed loop misses the terminal constraints",
                                 "relax options.eps_theta_deg or lengthen horizon_days")
    else:
        res = solve_nlp(p)
        if not res.feasible:
            from .errors import InfeasiblePlan

            raise InfeasiblePlan("planner", f"IPOPT found no feasible plan ({res.ipopt_status})",
                                 "relax options.eps_theta_deg or lengthen horizon_days")
        u, info = res.u_m2, {"ipopt_status": str(res.ipopt_status), "predicted_drop_km": res.drop_m / 1e3}
    sim = propagate(initial_state(p), u, p)
    t_s = np.arange(sim.dtheta_rad.shape[1]) * p.dt_s
    planned = pd.DataFrame({"time_s": t_s,
                            **{f"theta_{i}_deg": np.degrees(sim.dtheta_rad[i]) for i in range(p.n_sat)},
                            **{f"dr_{i}_m": sim.dr_m[i] for i in range(p.n_sat)}})
    # the plan re-simulated in the discrete nonlinear model (the LP predicts with frozen sensitivities)
    info["model_drop_km"] = float(np.max(-sim.dr_m[:, -1]) / 1e3)
    return PlanResult(method, plan_to_schedule(u, scenario.epoch, p.dt_s), planned, u, info)


def _check(scenario: Scenario) -> None:
    sin2017_params(scenario)


for _method in ("sin2017-lp", "sin2017-mpc", "sin2017-nlp"):
    register_planner(_method, _plan, _check)
