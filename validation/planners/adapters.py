"""From a scenario's `planner` block to a drag schedule: the bridge between planners and replay.

Each planner reads the fleet, spacecraft and orbit from the scenario, so the simplified model
plans for the same satellites Orekit replays. `plan_scenario` returns a `PlanResult` (`plan.py`): the
schedule table replay reads (satellite, start_utc, end_utc, area_m2), the planner's own frame,
and the tidy planned trajectory (`PlanResult.trajectory`, `plan.check_planned_trajectory`) and
schedule (`PlanResult.schedule_table`) for planned-vs-achieved (`runs.comparison`).

`ADAPTERS` maps every method of `planners.registry.PLANNER_METHODS` to its plan and check
functions; nothing registers itself on import.
"""

from __future__ import annotations

import dataclasses
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Callable

from ..config.constants import WGS84_EQUATORIAL_RADIUS_M
from ..config.errors import InfeasiblePlan, InputError
from ..config.scenario import Scenario
from .corrections import mean_start_radius_m
from .plan import PlanResult
from .registry import (
    LI_MASON_METHODS,
    SIN2017_METHODS,
    check_circular,
    horizon_days,
    planner_options,
)
from .sin2017 import adapter as planning_sin2017


def _altitude_m(scenario: Scenario) -> float:
    """The start altitude, refused outside the Taylor model's range (`taylor.VALID_ALTITUDE_M`)."""
    from .li_mason.taylor import VALID_ALTITUDE_M

    orbit = scenario.fleet.orbit
    check_circular(orbit, "Li & Mason's Taylor model")
    low_m, high_m = VALID_ALTITUDE_M
    if orbit.altitude_km is not None:
        altitude_m, name, given_km, offset_km = orbit.altitude_km * 1e3, "altitude_km", orbit.altitude_km, 0.0
    else:
        altitude_m = orbit.semi_major_axis_km * 1e3 - WGS84_EQUATORIAL_RADIUS_M
        name, given_km, offset_km = "semi_major_axis_km", orbit.semi_major_axis_km, WGS84_EQUATORIAL_RADIUS_M / 1e3
    if not low_m <= altitude_m <= high_m:
        low_km, high_km = offset_km + low_m / 1e3, offset_km + high_m / 1e3
        raise InputError(f"fleet.orbit.{name}", f"is {given_km:g} km, outside the range of Li & Mason's "
                         f"Taylor model, {low_km:g}-{high_km:g} km (low circular orbits that drag "
                         "phases within months)", f"use {name} between {low_km:g} and {high_km:g}")
    return altitude_m


def _build(cls, field_name: str, params: dict):
    try:
        return cls(**params)
    except TypeError as exc:
        names = [f.name for f in dataclasses.fields(cls) if f.name != "name"]
        raise InputError(field_name, f"has an unknown parameter ({exc})", f"use only {names}") from None


# --- Li & Mason 2014 ----------------------------------------------------------------------------

def li_mason_problem(scenario: Scenario):
    from .li_mason.taylor import ConstantDensity, PhasingProblem, Spacecraft

    if scenario.fleet.count is None and any(
            s.offsets != type(s.offsets)() for s in scenario.fleet.members()):
        raise InputError("fleet", "Li & Mason plans for co-located satellites",
                         "drop the per-satellite offsets or use an explicit schedule")
    sc = scenario.spacecraft
    p = scenario.planner
    opts = planner_options(p.method, dict(p.options))
    if len(scenario.fleet.members()) < 2:
        raise InputError("fleet.count", "phasing needs at least 2 satellites", "use fleet.count >= 2")
    altitude_m = _altitude_m(scenario)
    if opts["j2_mean_start"]:
        altitude_m = mean_start_radius_m(scenario.fleet.orbit, altitude_m + WGS84_EQUATORIAL_RADIUS_M) \
            - WGS84_EQUATORIAL_RADIUS_M
    return PhasingProblem(
        spacecraft=Spacecraft(mass_kg=sc.mass_kg, drag_coefficient=sc.drag_coefficient,
                              area_min_m2=sc.area_nominal_m2, area_max_m2=sc.area_max_m2),
        n_sat=len(scenario.fleet.members()),
        theta_target_deg=p.theta_target_deg or 20.0,
        initial_altitude_m=altitude_m,
        inclination_deg=scenario.fleet.orbit.inclination_deg,
        horizon_days=horizon_days(scenario),
        density=ConstantDensity(p.density_kg_m3 or 2.5e-12),
        step_s=opts["step_s"],
        corotating_atmosphere=opts["corotating_atmosphere"],
        j2_drift=opts["j2_drift"],
    ), opts


def li_mason_utility(scenario: Scenario):
    from .li_mason.utility import HyperbolicTangentUtility, InverseParabolicUtility, LinearUtility

    spec = scenario.utility
    kind = spec.kind if spec else "hbt"
    cls = {"hbt": HyperbolicTangentUtility, "linear": LinearUtility,
           "inverse-parabolic": InverseParabolicUtility}[kind]
    return _build(cls, "utility.params", dict(spec.params) if spec else {})


def li_mason_lifetime(scenario: Scenario):
    from .li_mason.lifetime import LifetimeModel

    if scenario.lifetime is None:
        return LifetimeModel()
    return LifetimeModel(scenario.lifetime.c1_s, scenario.lifetime.c2_s_per_m)


def _plan_li_mason(scenario: Scenario) -> PlanResult:
    from .li_mason.optimal_control import solve_optimal_control
    from .li_mason.sbb import plan_sbb
    from .li_mason.schedule import planned_timeseries, planned_trajectory, schedule_dataframe

    problem, opts = li_mason_problem(scenario)
    utility, lifetime = li_mason_utility(scenario), li_mason_lifetime(scenario)
    if scenario.planner.method == "li-mason-sbb":
        sbb = plan_sbb(problem, utility, lifetime)
        plan, info, detail = sbb.plan, {"concave": sbb.concave}, sbb
    else:
        try:
            guess = plan_sbb(problem, utility, lifetime).plan
        except InfeasiblePlan:
            # optimal control reaches targets SBB cannot (its bound is 2 sqrt(n-1) against n
            # back-to-back manoeuvres) and starts from its own guess then
            guess = None
        plan = solve_optimal_control(problem, utility, lifetime, n_intervals=opts["n_intervals"],
                                     rk4_substeps=opts["rk4_substeps"], initial_guess=guess)
        info, detail = {}, None
    schedule = schedule_dataframe(plan, scenario.epoch, problem.horizon_s, problem.spacecraft.area_min_m2)
    planned = planned_timeseries(plan, problem, utility, scenario.epoch)
    trajectory = planned_trajectory(plan, problem, scenario.epoch,
                                    [m.name for m in scenario.fleet.members()],
                                    scenario.fleet.orbit.arg_latitude_deg)
    return PlanResult(scenario.planner.method, schedule, planned, plan,
                      {**info, **{k: v for k, v in plan.info.items() if not str(k).startswith("node_")}},
                      detail, trajectory)


def _check_li_mason(scenario: Scenario) -> None:
    """Input checks and the planner's own analytic reachability bound, without solving: the
    plans take 23 s (SBB) to 28-42 s (optimal) on the paper's scenarios."""
    from .li_mason.optimal_control import check_horizon
    from .li_mason.sbb import t1_range

    problem, _ = li_mason_problem(scenario)
    li_mason_utility(scenario)
    li_mason_lifetime(scenario)
    if scenario.planner.method == "li-mason-sbb":
        t1_range(problem)
    else:
        check_horizon(problem)
    return None


@dataclass(frozen=True)
class Adapter:
    """A planner family behind scenario blocks: plan, and check without (or with) planning."""

    plan: Callable[[Scenario], PlanResult]
    check: Callable[[Scenario], PlanResult | None]


_LI_MASON = Adapter(_plan_li_mason, _check_li_mason)
_SIN2017 = Adapter(planning_sin2017.plan, planning_sin2017.check)
ADAPTERS = {**dict.fromkeys(LI_MASON_METHODS, _LI_MASON), **dict.fromkeys(SIN2017_METHODS, _SIN2017)}


def _adapter(method: str) -> Adapter:
    if method not in ADAPTERS:
        raise InputError("planner.method", f"'{method}' has no implementation here",
                         f"use one of {sorted(ADAPTERS)}")
    return ADAPTERS[method]


def check_planner(scenario: Scenario) -> PlanResult | None:
    """Every planner check `dragval validate` makes: options (type and range), the model's
    orbit range, and feasibility of the target. Raises InputError (InfeasiblePlan for an
    unreachable target).

    Returns the plan when proving feasibility meant computing it (Sin 2017: only solving
    proves it, and it takes seconds), so `run` can pass it on instead of planning twice;
    None when a cheap test sufficed (Li & Mason's analytic reachability bounds) or there is
    no planner.
    """
    if scenario.planner is None:
        return None
    with _solver_failure_is_input(scenario):
        return _adapter(scenario.planner.method).check(scenario)


def plan_scenario(scenario: Scenario) -> PlanResult:
    """Run the scenario's planner. Infeasible targets raise InfeasiblePlan (an InputError)."""
    with _solver_failure_is_input(scenario):
        return _adapter(scenario.planner.method).plan(scenario)


@contextmanager
def _solver_failure_is_input(scenario: Scenario):
    """A solver that gives up (HiGHS status, a bound broken by an "optimal" answer) does so on
    settings the user chose, e.g. eps_theta_deg: 90; say so in one line instead of a traceback."""
    from .sin2017.lp import PlannerError

    try:
        yield
    except PlannerError as exc:
        raise InputError("planner", f"{scenario.planner.method} could not solve this problem "
                         f"({str(exc)[:160]})", "change planner.options (e.g. a smaller "
                         "eps_theta_deg or a larger eps_omega_rad_s) or horizon_days") from None


__all__ = ["ADAPTERS", "PlanResult", "check_planner", "plan_scenario", "li_mason_problem",
           "li_mason_utility", "li_mason_lifetime"]
