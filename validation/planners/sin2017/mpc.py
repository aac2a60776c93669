"""Shrinking-horizon MPC of Sin 2017: re-plan every day, apply the first day's areas.

Day j (0-based) plans the remaining H = T - j days from the measured state, with S^R, S^W frozen
on a fresh minimum-area reference from that state. When HiGHS proves the hard LP infeasible the
day is planned with the elastic LP (penalised slacks on the terminal spacing and rate rows) and
the slack is recorded: a relaxed day is never hidden.

The plant is any callable ``plant(state, u_m2, params, day) -> FleetState``; the default is the
discrete nonlinear model, and an Orekit replay can be passed instead (convert its mean elements
with `FleetState.from_absolute`).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Callable

import numpy as np

from .lp import PlannerError, build_problem, meets_terminal_constraints, solve_soft_lp, try_solve_lp
from .model import (
    FleetState,
    Sin2017Params,
    initial_state,
    plant_step,
    relative_rate_rad_s,
    spacing_error_rad,
)

Plant = Callable[[FleetState, np.ndarray, Sin2017Params, int], FleetState]


def discrete_plant(state: FleetState, u_m2: np.ndarray, p: Sin2017Params, day: int) -> FleetState:
    """Default plant: one day of the discrete nonlinear model (the day index is not needed)."""
    return plant_step(state, u_m2, p)


@dataclass(frozen=True)
class DayRecord:
    day: int
    horizon: int
    relaxed: bool
    max_slack_spacing_deg: float
    max_slack_rate_rad_s: float
    predicted_drop_m: float
    solve_time_s: float
    lp_method: str              # the HiGHS method whose plan was applied


@dataclass(frozen=True)
class MPCResult:
    params: Sin2017Params
    u_m2: np.ndarray            # applied areas, N x T
    dr_m: np.ndarray            # plant states, N x (T+1)
    domega_rad_s: np.ndarray
    dtheta_rad: np.ndarray
    days: tuple[DayRecord, ...]
    solve_time_s: float         # sum over the daily LP solves (HiGHS only)
    wall_time_s: float          # whole loop, plant included

    @property
    def relaxed_days(self) -> list[int]:
        return [d.day for d in self.days if d.relaxed]

    @property
    def final_drop_m(self) -> float:
        return float(np.max(-self.dr_m[:, -1]))

    @property
    def final_spacing_error_rad(self) -> np.ndarray:
        return spacing_error_rad(self.dtheta_rad[:, -1])

    @property
    def final_rate_rad_s(self) -> np.ndarray:
        return relative_rate_rad_s(self.domega_rad_s[:, -1])

    @property
    def feasible(self) -> bool:
        """Judged on the plant's final state, not on solver statuses."""
        return meets_terminal_constraints(self.dtheta_rad[:, -1], self.domega_rad_s[:, -1],
                                          self.params)


def _plan_day(prob, lp_method: str):
    """Hard plan (None if infeasible) and the method that produced it.

    A plan that fails the post-solve tolerance check (HiGHS IPM has returned rate rows 16 % over
    a 1e-18 rad/s bound) is re-solved once with dual simplex rather than applied.
    """
    try:
        return try_solve_lp(prob, lp_method), lp_method
    except PlannerError:
        if lp_method == "highs-ds":
            raise
        return try_solve_lp(prob, "highs-ds"), "highs-ds"


def _soft_day(prob, method: str):
    """The relaxed day's LP; when one HiGHS method stalls numerically (status 4 was seen on
    states fed back from Orekit) the others are tried before giving up."""

    tried = []
    for m in [method] + [m for m in ("highs-ipm", "highs-ds") if m != method]:
        try:
            return solve_soft_lp(prob, m), m
        except PlannerError as exc:
            tried.append(f"{m}: {exc}")
    raise PlannerError("soft LP failed with every HiGHS method: " + "; ".join(tried))


def run_mpc(p: Sin2017Params, plant: Plant | None = None, state0: FleetState | None = None,
            on_day: Callable[[DayRecord, FleetState], None] | None = None,
            lp_method: str = "highs") -> MPCResult:
    """Closed loop over p.n_steps days; `on_day` sees each record and the new plant state.

    lp_method is passed to HiGHS (see `lp.try_solve_lp`): the daily LPs have many optimal
    solutions and the closed loop depends on which one is applied.
    """
    plant = plant or discrete_plant
    state = state0 or initial_state(p)
    n, t_steps = state.n_sat, p.n_steps
    hist = {k: np.empty((n, t_steps + 1)) for k in ("dr", "dw", "dth")}
    u_applied = np.empty((n, t_steps))
    days = []
    t_start = time.perf_counter()
    r_base0, w_base0 = state.r_base_m, state.omega_base_rad_s

    def record_state(k: int, s: FleetState):
        # Plants may rebase their deviations; history is kept on the initial base orbit.
        hist["dr"][:, k] = (s.r_base_m - r_base0) + s.dr_m
        hist["dw"][:, k] = (s.omega_base_rad_s - w_base0) + s.domega_rad_s
        hist["dth"][:, k] = s.dtheta_rad + (s.omega_base_rad_s - w_base0) * s.elapsed_s

    record_state(0, state)
    for day in range(t_steps):
        prob = build_problem(state, p, t_steps - day)
        plan, method = _plan_day(prob, lp_method)
        relaxed = plan is None
        if relaxed:
            plan, method = _soft_day(prob, method)
        u_applied[:, day] = plan.u_m2[:, 0]
        rec = DayRecord(day, prob.horizon, relaxed,
                        math.degrees(float(np.max(plan.slack_spacing_rad))),
                        float(np.max(plan.slack_rate_rad_s)), plan.predicted_drop_m,
                        plan.solve_time_s, method)
        days.append(rec)
        state = plant(state, u_applied[:, day], p, day)
        record_state(day + 1, state)
        if on_day is not None:
            on_day(rec, state)
    return MPCResult(p, u_applied, hist["dr"], hist["dw"], hist["dth"], tuple(days),
                     float(sum(d.solve_time_s for d in days)), time.perf_counter() - t_start)
