"""From a scenario's `planner` block to a drag schedule: the bridge between planners and replay.

Each planner reads the fleet, spacecraft and orbit from the scenario, so the simplified model
plans for the same satellites Orekit replays. `plan_scenario` returns the schedule table
(satellite, start_utc, end_utc, area_m2) and the planned trajectory for planned-vs-achieved.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import pandas as pd

from .errors import InputError
from .propagation import WGS84_EQUATORIAL_RADIUS_M
from .scenario import Scenario


@dataclass
class PlanResult:
    method: str
    schedule: pd.DataFrame  # satellite, start_utc, end_utc, area_m2
    planned: pd.DataFrame  # planner's own trajectory (method-specific columns, time_s first)
    plan: object = None  # the planner's native result, for tables and figures
    info: dict = field(default_factory=dict)
    detail: object = None  # e.g. the SBB search with its utility-versus-t1 curve


def planner_options(scenario: Scenario, allowed: dict) -> dict:
    """The planner options with defaults; an unknown option names itself."""
    given = dict(scenario.planner.options)
    for key in given:
        if key not in allowed:
            raise InputError(f"planner.options.{key}", f"is not an option of {scenario.planner.method}",
                             f"use one of {sorted(allowed)}")
    return {**allowed, **given}


def _altitude_m(scenario: Scenario) -> float:
    orbit = scenario.fleet.orbit
    if orbit.altitude_km is not None:
        return orbit.altitude_km * 1e3
    return orbit.semi_major_axis_km * 1e3 - WGS84_EQUATORIAL_RADIUS_M


def _build(cls, field_name: str, params: dict):
    try:
        return cls(**params)
    except TypeError as exc:
        names = [f.name for f in dataclasses.fields(cls) if f.name != "name"]
        raise InputError(field_name, f"has an unknown parameter ({exc})", f"use only {names}") from None


# --- Li & Mason 2014 ----------------------------------------------------------------------------

def li_mason_problem(scenario: Scenario):
    from .planners.li_mason.taylor import ConstantDensity, PhasingProblem, Spacecraft

    if scenario.fleet.count is None and any(
            s.offsets != type(s.offsets)() for s in scenario.fleet.members()):
        raise InputError("fleet", "Li & Mason plans for co-located satellites",
                         "drop the per-satellite offsets or use an explicit schedule")
    sc = scenario.spacecraft
    p = scenario.planner
    opts = planner_options(scenario, {"n_intervals": 150, "step_s": 5550.0})
    if len(scenario.fleet.members()) < 2:
        raise InputError("fleet.count", "phasing needs at least 2 satellites", "use fleet.count >= 2")
    return PhasingProblem(
        spacecraft=Spacecraft(mass_kg=sc.mass_kg, drag_coefficient=sc.drag_coefficient,
                              area_min_m2=sc.area_nominal_m2, area_max_m2=sc.area_max_m2),
        n_sat=len(scenario.fleet.members()),
        theta_target_deg=p.theta_target_deg or 20.0,
        initial_altitude_m=_altitude_m(scenario),
        inclination_deg=scenario.fleet.orbit.inclination_deg,
        horizon_days=p.horizon_days or scenario.duration_days,
        density=ConstantDensity(p.density_kg_m3 or 2.5e-12),
        step_s=float(opts["step_s"]),
    ), opts


def li_mason_utility(scenario: Scenario):
    from .planners.li_mason.utility import (HyperbolicTangentUtility, InverseParabolicUtility,
                                            LinearUtility)

    spec = scenario.utility
    kind = spec.kind if spec else "hbt"
    cls = {"hbt": HyperbolicTangentUtility, "linear": LinearUtility,
           "inverse-parabolic": InverseParabolicUtility}[kind]
    return _build(cls, "utility.params", dict(spec.params) if spec else {})


def li_mason_lifetime(scenario: Scenario):
    from .planners.li_mason.lifetime import LifetimeModel

    if scenario.lifetime is None:
        return LifetimeModel()
    return LifetimeModel(scenario.lifetime.c1_s, scenario.lifetime.c2_s_per_m)


def _plan_li_mason(scenario: Scenario) -> PlanResult:
    from .planners.li_mason.optimal_control import solve_optimal_control
    from .planners.li_mason.sbb import plan_sbb
    from .planners.li_mason.schedule import planned_timeseries, schedule_dataframe

    problem, opts = li_mason_problem(scenario)
    if problem.horizon_days > scenario.duration_days + 1e-9:
        raise InputError("planner.horizon_days", "is longer than duration_days",
                         "replay at least as long as the planning horizon")
    utility, lifetime = li_mason_utility(scenario), li_mason_lifetime(scenario)
    sbb = plan_sbb(problem, utility, lifetime)
    if scenario.planner.method == "li-mason-sbb":
        plan, info, detail = sbb.plan, {"concave": sbb.concave}, sbb
    else:
        plan = solve_optimal_control(problem, utility, lifetime, n_intervals=int(opts["n_intervals"]),
                                     initial_guess=sbb.plan)
        info, detail = {}, None
    schedule = schedule_dataframe(plan, scenario.epoch, problem.horizon_s, problem.spacecraft.area_min_m2)
    planned = planned_timeseries(plan, problem, utility, scenario.epoch)
    return PlanResult(scenario.planner.method, schedule, planned, plan,
                      {**info, **{k: v for k, v in plan.info.items() if not str(k).startswith("node_")}},
                      detail)


def _check_li_mason(scenario: Scenario) -> None:
    li_mason_problem(scenario)
    li_mason_utility(scenario)
    li_mason_lifetime(scenario)


_PLANNERS = {"li-mason-optimal": _plan_li_mason, "li-mason-sbb": _plan_li_mason}
_CHECKS = {"li-mason-optimal": _check_li_mason, "li-mason-sbb": _check_li_mason}


def register_planner(method: str, fn, check=None) -> None:
    _PLANNERS[method] = fn
    if check is not None:
        _CHECKS[method] = check


def check_planner(scenario: Scenario) -> None:
    """The planner's input checks, without solving (for `dragval validate`)."""
    if scenario.planner is None:
        return
    _load(scenario.planner.method)
    check = _CHECKS.get(scenario.planner.method)
    if check is not None:
        check(scenario)


def _load(method: str) -> None:
    if method not in _PLANNERS:
        from . import planning_sin2017  # noqa: F401  (registers the Sin 2017 planners)
    if method not in _PLANNERS:
        raise InputError("planner.method", f"'{method}' has no implementation here",
                         f"use one of {sorted(_PLANNERS)}")


def plan_scenario(scenario: Scenario) -> PlanResult:
    """Run the scenario's planner. Infeasible targets raise InfeasiblePlan (an InputError)."""
    _load(scenario.planner.method)
    return _PLANNERS[scenario.planner.method](scenario)


def sat_name_schedule(result: PlanResult, scenario: Scenario) -> pd.DataFrame:
    """The schedule with satellite names beside indices, as written into run folders."""
    names = [m.name for m in scenario.fleet.members()]
    table = result.schedule.copy()
    table.insert(1, "satellite_name", [names[int(k)] for k in table["satellite"]])
    return table


__all__ = ["PlanResult", "plan_scenario", "register_planner", "li_mason_problem",
           "li_mason_utility", "li_mason_lifetime"]
