"""Every planner replans from a state: a `FleetSnapshot` and the remaining horizon.

Each family maps the snapshot into its own model's state and solves its own problem again:

- Sin 2017 (LP, MPC, NLP): radii r_i = r0 + (a_i - a_ref) on the model's 6371 km sphere, rates
  from the model's own r -> w relation, angles theta_i = the snapshot's along-track angles; the
  LP (and the MPC, whose day is that LP) over the remaining whole days, the NLP warm-started
  from the LP. HiGHS's or IPOPT's proof of infeasibility is the verdict. A snapshot's
  per-satellite drag factors enter the LP's model (`sin2017.model`, module docstring; the
  NLP plans identical satellites and refuses them).
- Li & Mason optimal control: speeds v_i = sqrt(mu / r_i), r_i the model's radius plus the
  offset, and the successive separations; IPOPT from the previous replan's plan
  (`optimal_control.StartState`), and when IPOPT calls that start infeasible, once more from
  no previous plan: its infeasibility is local to where it started, the verdict is the second.
- Li & Mason SBB: the same speeds and separations; the remaining single manoeuvres are
  re-targeted pair by pair from the state (`sbb.retarget_times`), the leader keeping what
  remains of its t1; a pair that one remaining manoeuvre cannot bring to Eq 11 in the
  horizon is the verdict.

A replan from `snapshot.deployment_snapshot` takes the paper's own path and returns today's
plan bit for bit (tests/planners/test_replan.py). `density_scale` multiplies the planner's
density (the closed loop's estimate of the true air; 1 = the paper's model).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, replace

import numpy as np

from ..config.errors import InfeasiblePlan
from .snapshot import INFEASIBLE, PLANNED, FleetSnapshot, Replan, shortest_feasible_horizon_s

DAY_S = 86400.0
FAILED = "failed"  # in a reason: the solver stopped without a plan and without a proof


def _is_deployment(snapshot: FleetSnapshot) -> bool:
    return (snapshot.elapsed_s == 0.0 and not np.any(snapshot.along_track_rad)
            and not np.any(snapshot.sma_offset_m))


# --- Sin 2017 -----------------------------------------------------------------------------------

@dataclass
class Sin2017Replanner:
    """Replans with the scenario's Sin 2017 parameters `params` (`sin2017.adapter.sin2017_params`)."""

    params: object  # Sin2017Params
    method: str = "sin2017-lp"
    lp_method: str = "highs"

    def state(self, snapshot: FleetSnapshot, p=None):
        """The model's FleetState of `snapshot` (deviations from satellite 0's orbit)."""
        from .sin2017.model import FleetState

        p = p or self.params
        rates = np.array([replace(p, altitude0_m=p.altitude0_m + off).omega0_rad_s
                          for off in snapshot.sma_offset_m])
        radii = p.r0_m + snapshot.sma_offset_m  # exactly r0 at the deployment (offsets 0.0)
        return FleetState(float(radii[0]), float(rates[0]), radii - radii[0], rates - rates[0],
                          np.asarray(snapshot.along_track_rad, float).copy())

    def decay_rate_m_s(self, sma_offset_m, area_m2) -> np.ndarray:
        """The model's dr/dt (m/s) at radii r0 + offset flying `area_m2` (the estimator's m_i)."""
        from .corrections import j2_arglat_rate_factor
        from .sin2017.model import drag_sensitivities

        p = self.params
        r = p.r0_m + np.asarray(sma_offset_m, float)
        w = np.sqrt(p.mu_m3_s2 / r**3)
        if p.j2_drift:
            w = w * j2_arglat_rate_factor(r, p.inclination_rad)
        s_r, _ = drag_sensitivities(r, w, p.density_kg_m3(r - p.r_earth_m), p)
        return s_r * np.asarray(area_m2, float)

    def _steps(self, horizon_s: float) -> int:
        steps = horizon_s / self.params.dt_s
        if steps < 1 - 1e-9 or abs(steps - round(steps)) > 1e-6:
            raise ValueError(f"a Sin 2017 replan covers whole days, not {horizon_s / DAY_S:g}")
        return int(round(steps))

    def _lp(self, snapshot, horizon_s, p):
        from .sin2017.lp import PlannerError, build_problem, try_solve_lp

        prob = build_problem(self.state(snapshot, p), p, self._steps(horizon_s))
        try:
            return prob, try_solve_lp(prob, self.lp_method)
        except PlannerError:
            if self.lp_method == "highs-ds":
                raise
            return prob, try_solve_lp(prob, "highs-ds")

    def _params(self, snapshot: FleetSnapshot, density_scale: float):
        """The scenario's parameters in the replan's air, with the snapshot's drag factors."""
        p = replace(self.params, density_scale=float(density_scale))
        if snapshot.drag_low is None:
            return p
        return replace(p, drag_low=tuple(snapshot.drag_low),
                       drag_authority=tuple(snapshot.drag_authority))

    def feasible(self, snapshot: FleetSnapshot, horizon_s: float, density_scale: float = 1.0) -> bool:
        """The LP's own verdict (HiGHS status) over `horizon_s`."""
        return self._lp(snapshot, horizon_s, self._params(snapshot, density_scale))[1] is not None

    def replan(self, snapshot: FleetSnapshot, horizon_s: float, density_scale: float = 1.0,
               previous: Replan | None = None) -> Replan:
        from .sin2017.lp import diagnose_infeasibility

        started = time.perf_counter()
        p = self._params(snapshot, density_scale)
        h = self._steps(horizon_s)
        prob, plan = self._lp(snapshot, horizon_s, p)
        breaks = np.arange(h + 1) * p.dt_s
        if plan is None:
            reason = diagnose_infeasibility(prob).problem
            return Replan(INFEASIBLE, self.method, horizon_s, "HiGHS: infeasible", reason=reason,
                          solve_time_s=time.perf_counter() - started)
        u, solver = plan.u_m2, f"HiGHS: {plan.message}"
        info = {"predicted_drop_km": plan.predicted_drop_m / 1e3,
                "max_spacing_error_deg": float(np.degrees(np.max(np.abs(plan.spacing_error_rad))))}
        if self.method == "sin2017-nlp":
            from .sin2017.nlp import solve_nlp

            res = solve_nlp(replace(p, n_steps=h), u_guess=u, state0=prob.state)
            if not res.feasible:
                return Replan(INFEASIBLE, self.method, horizon_s, f"IPOPT: {res.ipopt_status}",
                              reason=f"IPOPT found no feasible plan ({res.ipopt_status})",
                              solve_time_s=time.perf_counter() - started)
            u, solver = res.u_m2, f"IPOPT: {res.ipopt_status}"
            info["predicted_drop_km"] = res.drop_m / 1e3
        return Replan(PLANNED, self.method, horizon_s, solver, breaks, np.asarray(u, float),
                      solve_time_s=time.perf_counter() - started, info=info)


# --- Li & Mason ---------------------------------------------------------------------------------

@dataclass
class LiMasonOptimalReplanner:
    """Replans Li & Mason's optimal control from a state. `problem`, `utility`, `lifetime` are
    the scenario's (`adapters.li_mason_problem` ...); a replan under way solves on
    `replan_intervals` intervals (the paper's 150 over its whole acquisition take 28-42 s; a
    daily replan needs ~1 s), warm-started from the previous replan."""

    problem: object  # PhasingProblem
    utility: object
    lifetime: object
    n_intervals: int = 150
    rk4_substeps: int = 2
    replan_intervals: int = 40
    method: str = "li-mason-optimal"
    retry_unguessed: bool = True  # a warm start proven infeasible is solved once more unguessed
    hold_to_horizon: bool = True  # with per-satellite drag: t_f at the horizon end (`_solve`)

    def decay_rate_m_s(self, sma_offset_m, area_m2) -> np.ndarray:
        """The Taylor model's da/dt (m/s) at radius r0 + offset flying `area_m2`: Eq 8's dv/dt
        through r = mu / v^2, dr/dt = -2 (r / v) dv/dt (the estimator's m_i)."""
        from .li_mason.taylor import EARTH_RADIUS_M, circular_speed, speed_rate

        pr = self.problem
        r = EARTH_RADIUS_M + pr.initial_altitude_m + np.asarray(sma_offset_m, float)
        v = circular_speed(r)
        dv = speed_rate(v, np.asarray(area_m2, float), pr.effective_density(v, 0.0),
                        pr.spacecraft.drag_coefficient, pr.spacecraft.mass_kg)
        return -2.0 * r / v * dv

    def _problem(self, snapshot: FleetSnapshot, horizon_s: float, density_scale: float):
        from .li_mason.taylor import ConstantDensity

        pr = self.problem
        density = pr.density if density_scale == 1.0 else ConstantDensity(
            pr.density.density_kg_m3 * density_scale)
        altitude0 = pr.initial_altitude_m + float(snapshot.sma_offset_m[0])
        return replace(pr, initial_altitude_m=altitude0, horizon_days=horizon_s / DAY_S,
                       density=density)

    def _solve(self, snapshot, horizon_s, density_scale, previous):
        from .li_mason.optimal_control import StartState, solve_optimal_control
        from .li_mason.sbb import plan_sbb
        from .li_mason.taylor import EARTH_RADIUS_M, circular_speed

        pr = self._problem(snapshot, horizon_s, density_scale)
        if _is_deployment(snapshot) and density_scale == 1.0 and horizon_s == self.problem.horizon_s:
            # the paper's problem: the adapter's path, SBB guess included (`adapters._plan_li_mason`)
            try:
                guess = plan_sbb(pr, self.utility, self.lifetime).plan
            except InfeasiblePlan:
                guess = None
            return solve_optimal_control(pr, self.utility, self.lifetime,
                                         n_intervals=self.n_intervals,
                                         rk4_substeps=self.rk4_substeps, initial_guess=guess)
        radii = EARTH_RADIUS_M + self.problem.initial_altitude_m + snapshot.sma_offset_m
        guess_breaks = guess_areas = None
        if previous is None:  # e.g. a noisy first fix: start IPOPT from the paper's plan
            previous = replace(self.paper_plan(snapshot.n_sat),
                               info={**self.paper_plan(snapshot.n_sat).info,
                                     "elapsed_s": snapshot.elapsed_s})
        if previous is not None and previous.feasible:
            shift = snapshot.elapsed_s - previous.info["elapsed_s"]
            keep = previous.breaks_s - shift
            if keep[-1] > 0:
                first = max(int(np.searchsorted(keep, 0.0, side="right")) - 1, 0)
                guess_breaks = np.concatenate([[0.0], keep[first + 1:]])
                guess_areas = previous.areas_m2[:, first:]
        # Eq 12 counts the coast after t_f as the target held, true of identical satellites
        # only: with their own drag factors they decay apart from t_f on (in the densest air of
        # the closed-loop ensemble, ~450 m of semi-major axis a day, 0.3 deg/day of drift at a
        # horizon end reached 0.6 days after t_f). So with them the target is met at the
        # horizon end itself, t_f fixed there; the plan holds the fleet until then.
        hold = snapshot.drag_low is not None and self.hold_to_horizon
        start = StartState(circular_speed(radii), snapshot.separations_rad, guess_breaks, guess_areas,
                           min_final_time_s=horizon_s if hold else 0.0,
                           drag_low=snapshot.drag_low, drag_authority=snapshot.drag_authority)
        return solve_optimal_control(pr, self.utility, self.lifetime,
                                     n_intervals=self.replan_intervals,
                                     rk4_substeps=self.rk4_substeps, start=start)

    def _status(self, plan) -> str:
        return f"IPOPT: {plan.info.get('status')}"

    def paper_plan(self, n_sat: int) -> Replan:
        """The replan from the deployment (the paper's plan), computed once."""
        if getattr(self, "_paper", None) is None:
            self._paper = self.replan(FleetSnapshot(0.0, np.zeros(n_sat), np.ones(n_sat), 1.0,
                                                    np.full(n_sat, self.problem.spacecraft.area_min_m2)),
                                      self.problem.horizon_s)
        return self._paper

    def feasible(self, snapshot: FleetSnapshot, horizon_s: float, density_scale: float = 1.0) -> bool:
        return self.replan(snapshot, horizon_s, density_scale).feasible

    def replan(self, snapshot: FleetSnapshot, horizon_s: float, density_scale: float = 1.0,
               previous: Replan | None = None) -> Replan:
        from .li_mason.optimal_control import SolverFailure

        started = time.perf_counter()
        try:
            try:
                plan = self._solve(snapshot, horizon_s, density_scale, previous)
            except InfeasiblePlan:
                if previous is None or not self.retry_unguessed:
                    raise
                # IPOPT's infeasibility is local to where it started: before a verdict, the
                # problem once more from no previous plan (as the shortest-horizon search has it)
                plan = self._solve(snapshot, horizon_s, density_scale, None)
        except InfeasiblePlan as exc:
            return Replan(INFEASIBLE, self.method, horizon_s, "IPOPT: infeasible",
                          reason=exc.problem, solve_time_s=time.perf_counter() - started,
                          info={"elapsed_s": snapshot.elapsed_s})
        except SolverFailure as exc:
            return Replan(INFEASIBLE, self.method, horizon_s, f"IPOPT: {exc}",
                          reason=f"{FAILED}: {exc} (no plan, no proof)",
                          solve_time_s=time.perf_counter() - started,
                          info={"elapsed_s": snapshot.elapsed_s, "failed": True})
        info = {"elapsed_s": snapshot.elapsed_s, "final_time_s": float(plan.final_time_s),
                "iterations": int(plan.info.get("iterations", 0)),
                "final_theta_error_deg": list(plan.info.get("final_theta_error_deg", []))}
        # SBB's manoeuvre times: the next replan re-targets them
        info.update({k: list(plan.info[k]) for k in ("starts_s", "durations_s") if k in plan.info})
        return Replan(PLANNED, self.method, horizon_s, self._status(plan),
                      np.asarray(plan.breaks_s, float), np.asarray(plan.areas_m2, float),
                      solve_time_s=time.perf_counter() - started, info=info)


@dataclass
class LiMasonSbbReplanner(LiMasonOptimalReplanner):
    """Replans Li & Mason's SBB from a state: the remaining manoeuvres of the plan in force
    (the paper's plan before any replan) re-targeted by `sbb.retarget_times`."""

    method: str = "li-mason-sbb"
    retry_unguessed: bool = False  # SBB re-targets; the paper's plan is no fresh start

    def _status(self, plan) -> str:
        return "SBB: " + ("t1 searched" if "t1_s" in plan.info else "re-targeted")

    def _solve(self, snapshot, horizon_s, density_scale, previous):
        from .li_mason.sbb import SbbTimes, plan_from_times, plan_sbb, retarget_times
        from .li_mason.taylor import EARTH_RADIUS_M, circular_speed

        pr = self._problem(snapshot, horizon_s, density_scale)
        if _is_deployment(snapshot) and density_scale == 1.0 and horizon_s == self.problem.horizon_s:
            return plan_sbb(pr, self.utility, self.lifetime).plan  # the adapter's call
        if previous is None or not previous.feasible or "starts_s" not in previous.info:
            previous = self.paper_plan(snapshot.n_sat)
        shift = snapshot.elapsed_s - previous.info["elapsed_s"]
        times = SbbTimes(np.asarray(previous.info["starts_s"], float) - shift,
                         np.asarray(previous.info["durations_s"], float))
        radii = EARTH_RADIUS_M + self.problem.initial_altitude_m + snapshot.sma_offset_m
        new = retarget_times(pr, circular_speed(radii), snapshot.separations_rad, times)
        return plan_from_times(new, pr, self.utility.name,
                               {"starts_s": new.starts_s.tolist(),
                                "durations_s": new.durations_s.tolist()})


def replanner(scenario):
    """The scenario's planner as a replanner (the adapters' own problem building)."""
    from .registry import LI_MASON_METHODS, planner_options

    method = scenario.planner.method
    if method in LI_MASON_METHODS:
        from .adapters import li_mason_lifetime, li_mason_problem, li_mason_utility

        problem, opts = li_mason_problem(scenario)
        utility, lifetime = li_mason_utility(scenario), li_mason_lifetime(scenario)
        cls = LiMasonSbbReplanner if method == "li-mason-sbb" else LiMasonOptimalReplanner
        return cls(problem, utility, lifetime, opts["n_intervals"],
                                       opts["rk4_substeps"])
    from .sin2017.adapter import sin2017_params

    p, _ = sin2017_params(scenario)
    opts = planner_options(method, dict(scenario.planner.options))
    return Sin2017Replanner(p, method, str(opts["lp_method"]))


def replan_or_shortest(planner, snapshot: FleetSnapshot, horizon_s: float, density_scale: float,
                       previous: Replan | None, longest_s: float, step_s: float = DAY_S):
    """(replan, shortest feasible horizon or None): the replan over `horizon_s`, and when the
    planner proves it infeasible, the shortest horizon up to `longest_s` it does plan in
    (bisection on whole `step_s`, with the planner's own feasibility), else None."""
    result = planner.replan(snapshot, horizon_s, density_scale, previous)
    if result.feasible or result.info.get("failed"):
        return result, None
    shortest = shortest_feasible_horizon_s(
        lambda h: planner.feasible(snapshot, h, density_scale), horizon_s, longest_s, step_s)
    return result, shortest


__all__ = ["Sin2017Replanner", "LiMasonOptimalReplanner", "LiMasonSbbReplanner", "replanner", "replan_or_shortest",
           "PLANNED", "INFEASIBLE"]
