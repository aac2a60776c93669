"""Plans as data: the piecewise-constant area schedule handed to the Orekit replay, the
planned time series (Taylor model, Eqs 5-7) to plot beside the achieved one, and the planned
states at the planner's own nodes behind the tidy planned trajectory (`planners.plan`)."""

from __future__ import annotations

from dataclasses import dataclass, field
from datetime import timedelta

import numpy as np
import pandas as pd

from ...config.timeutil import iso_utc, parse_utc
from ..plan import trajectory_frame
from .taylor import (
    PhasingProblem,
    TaylorTrajectory,
    altitude_from_speed,
    eq4_phase,
    eq4_phase_j2,
    eq4_speed,
    propagate,
    radius_from_speed,
    time_grid,
)
from .utility import RAD_S_TO_DEG_DAYS, accumulated_utility

# Two areas closer than this (relative) are one command: IPOPT returns bounds to ~1e-9.
_SAME_AREA_REL = 1e-6


@dataclass
class Plan:
    """Per-satellite areas `areas_m2[i, k]` on [breaks_s[k], breaks_s[k+1]), seconds from epoch.

    Before breaks_s[0] = 0 nothing happens; after breaks_s[-1] every satellite flies the nominal
    area. `final_time_s` is when the planner puts the fleet on target (t_f of Eq 9).
    """

    method: str
    utility_name: str
    breaks_s: np.ndarray
    areas_m2: np.ndarray
    final_time_s: float
    info: dict = field(default_factory=dict)

    @property
    def n_sat(self) -> int:
        return self.areas_m2.shape[0]

    def trajectory(self, problem: PhasingProblem, until_s: float | None = None) -> TaylorTrajectory:
        """This plan through the Taylor model, to `until_s` (default: the problem's horizon)."""
        until = problem.horizon_s if until_s is None else until_s
        return propagate(problem, self.breaks_s, self.areas_m2, max(until, self.breaks_s[-1]))


def _merged_intervals(breaks_s, areas_m2):
    """(start, end, area) runs of one satellite with consecutive equal areas merged."""
    runs: list[list[float]] = []
    for k, area in enumerate(areas_m2):
        if runs and abs(area - runs[-1][2]) <= _SAME_AREA_REL * max(abs(area), 1e-30):
            runs[-1][1] = breaks_s[k + 1]
        else:
            runs.append([breaks_s[k], breaks_s[k + 1], area])
    return runs


def schedule_dataframe(plan: Plan, epoch_utc: str, until_s: float | None = None,
                       area_nominal_m2: float | None = None) -> pd.DataFrame:
    """Columns satellite (0-based), start_utc, end_utc (ISO-8601 'Z'), area_m2.

    With `until_s` beyond the plan's end a nominal-area interval is appended to each satellite
    (`area_nominal_m2` required), so the schedule covers the whole replay span explicitly.
    """
    epoch = parse_utc(epoch_utc)
    breaks = np.asarray(plan.breaks_s, dtype=float)
    areas = np.asarray(plan.areas_m2, dtype=float)
    if until_s is not None and until_s > breaks[-1]:
        if area_nominal_m2 is None:
            raise ValueError("extending a schedule needs area_nominal_m2")
        breaks = np.append(breaks, until_s)
        areas = np.hstack([areas, np.full((areas.shape[0], 1), area_nominal_m2)])
    rows = []
    for i in range(areas.shape[0]):
        for start, end, area in _merged_intervals(breaks, areas[i]):
            rows.append({"satellite": i,
                         "start_utc": iso_utc(epoch + timedelta(seconds=float(start))),
                         "end_utc": iso_utc(epoch + timedelta(seconds=float(end))),
                         "area_m2": float(area)})
    return pd.DataFrame(rows, columns=["satellite", "start_utc", "end_utc", "area_m2"])


def trajectory_dataframe(traj: TaylorTrajectory, problem: PhasingProblem, utility,
                         epoch_utc: str | None = None) -> pd.DataFrame:
    """Wide time series: time_s, [time_utc], theta_{i}_deg (satellite i minus i+1), speed_{j}_m_s,
    altitude_{j}_m, area_{j}_m2 (area holding from that sample on), utility_cum_deg_days."""
    data = {"time_s": traj.times_s}
    if epoch_utc is not None:
        epoch = parse_utc(epoch_utc)
        data["time_utc"] = [iso_utc(epoch + timedelta(seconds=float(t))) for t in traj.times_s]
    for i, sep in enumerate(traj.separations_rad):
        data[f"theta_{i}_deg"] = np.degrees(sep)
    for j in range(traj.speed_m_s.shape[0]):
        data[f"speed_{j}_m_s"] = traj.speed_m_s[j]
        data[f"altitude_{j}_m"] = altitude_from_speed(traj.speed_m_s[j])
        data[f"area_{j}_m2"] = np.append(traj.areas_m2[j], traj.areas_m2[j, -1])
    cum = accumulated_utility(traj.times_s, traj.separations_rad, utility, problem.theta_target_rad)
    data["utility_cum_deg_days"] = cum * RAD_S_TO_DEG_DAYS
    return pd.DataFrame(data)


def planned_timeseries(plan: Plan, problem: PhasingProblem, utility, epoch_utc: str | None = None,
                       until_s: float | None = None) -> pd.DataFrame:
    """`trajectory_dataframe` of the plan propagated through the Taylor model."""
    return trajectory_dataframe(plan.trajectory(problem, until_s), problem, utility, epoch_utc)



@dataclass(frozen=True)
class PlannedStates:
    """A plan's prediction at the planner's own nodes, over [0, horizon].

    `phase_rad[k]` is satellite k's along-track angle about a common inertial reference, mean
    motion included (phase_rad[:, 0] = 0); `speed_m_s` the circular speed; `areas_m2[:, j]` the
    area in force from node j on (nominal at the last node).
    """

    times_s: np.ndarray  # (K,)
    phase_rad: np.ndarray  # (n_sat, K)
    speed_m_s: np.ndarray  # (n_sat, K)
    areas_m2: np.ndarray  # (n_sat, K)


def planned_states(plan: Plan, problem: PhasingProblem, samples_per_interval: int = 16) -> PlannedStates:
    """The states each Li & Mason planner scores its plan on, so that Eq 12 by the trapezoid
    rule on them (`utility.total_utility`, final speed of satellite 0) is the planner's own
    objective.

    SBB (and any plan without optimal-control nodes): the Taylor trajectory (Eqs 5-7) to the
    horizon, as `sbb.score_times`. Optimal control: IPOPT's multiple-shooting nodes on [0, t_f]
    and, between them, `samples_per_interval` samples of its own model solved exactly from each
    node (Eq 4 for the speeds, `eq4_phase` for the angles, the interval's constant area); then
    the coast its objective assumes: nominal area, speeds by Eq 4, separations held, on the
    Taylor step to the horizon. IPOPT integrates its objective by RK4 between the nodes, so a
    trapezoid on the nodes alone misses it by 1e-5 at 30 intervals; on 16 samples per interval
    the two agree to the planner's own RK4 error (3e-10 at the paper's 150 intervals, 2 RK4
    steps each). Only differences of phases enter any score; satellite 0's starts at 0.

    With the planning-model corrections the exact solutions hold the co-rotation factor F at
    each interval's start speed (IPOPT's RK4 follows F(v): they differ by F's change over an
    interval, ~1e-6 of the drag) and add the J2 phase `eq4_phase_j2` (exact).
    """
    sc = problem.spacecraft
    if not (plan.method == "optimal" and "node_times_s" in plan.info):
        traj = plan.trajectory(problem)
        areas = np.hstack([traj.areas_m2, np.full((plan.n_sat, 1), sc.area_min_m2)])
        return PlannedStates(traj.times_s, traj.phase_rad, traj.speed_m_s, areas)
    nodes = np.asarray(plan.info["node_times_s"], dtype=float)
    node_speeds = np.atleast_2d(np.asarray(plan.info["node_speeds_m_s"], dtype=float))
    node_thetas = np.radians(np.atleast_2d(np.asarray(plan.info["node_theta_deg"], dtype=float)))
    node_areas = np.atleast_2d(np.asarray(plan.areas_m2, dtype=float))
    t_f = float(nodes[-1])
    rho = float(problem.density(np.array([problem.initial_altitude_m]), t_f)[0])

    def model(v0):  # (rho, C_D, m) of Eq 4 from a state: F(v0) on rho with the co-rotation
        return (rho * problem.drag_factor(v0) if problem.corotating_atmosphere else rho,
                sc.drag_coefficient, sc.mass_kg)

    def phase_swept(v0, dt, area):
        phase = eq4_phase(v0, dt, area, *model(v0))
        if problem.j2_drift:
            phase = phase + eq4_phase_j2(v0, dt, area, *model(v0), problem.inclination_rad)
        return phase

    def swept(v0, dt, area):  # (speeds, angles swept) of every satellite dt >= 0 after a state
        v = eq4_speed(v0, dt, area, *model(v0))
        v[:, 0] = v0[:, 0]  # the state itself, not Eq 4's rounding of it at dt = 0
        return v, phase_swept(v0, dt, area)

    def separations(theta0, phase):  # successive separations from theta0 plus the angles swept
        return theta0 + phase[:-1] - phase[1:]

    times, speeds, thetas, phase0, areas = [], [], [], [], []
    start_phase0 = 0.0
    for k in range(nodes.size - 1):
        dt = np.linspace(0.0, nodes[k + 1] - nodes[k], samples_per_interval + 1)[None, :-1]
        area = node_areas[:, k:k + 1]
        v, phase = swept(node_speeds[:, k:k + 1], dt, area)
        times.append(nodes[k] + dt[0])
        speeds.append(v)
        thetas.append(separations(node_thetas[:, k:k + 1], phase))
        phase0.append(start_phase0 + phase[0])
        areas.append(np.repeat(area, dt.size, axis=1))
        start_phase0 += float(phase_swept(node_speeds[0, k], nodes[k + 1] - nodes[k], area[0, 0]))
    coast = time_grid([], problem.horizon_s, problem.step_s)
    coast = np.concatenate([[t_f], coast[coast > t_f + 1e-6]])
    v, phase = swept(node_speeds[:, -1:], coast[None, :] - t_f, sc.area_min_m2)
    times.append(coast)
    speeds.append(v)
    thetas.append(np.repeat(node_thetas[:, -1:], coast.size, axis=1))
    phase0.append(start_phase0 + phase[0])
    areas.append(np.full((plan.n_sat, coast.size), sc.area_min_m2))
    thetas = np.hstack(thetas)
    phase = np.concatenate(phase0)[None, :] - np.vstack([np.zeros((1, thetas.shape[1])),
                                                          np.cumsum(thetas, axis=0)])
    return PlannedStates(np.concatenate(times), phase, np.hstack(speeds), np.hstack(areas))


def planned_trajectory(plan: Plan, problem: PhasingProblem, epoch_utc: str, names,
                       arg_latitude_deg: float = 0.0):
    """The tidy planned trajectory (`planners.plan`) of `planned_states`: arglat_deg =
    `arg_latitude_deg` (the fleet's common start) + phase; sma_km = the model's radius mu / v^2."""
    states = planned_states(plan, problem)
    return trajectory_frame(epoch_utc, names, states.times_s,
                            arg_latitude_deg + np.degrees(states.phase_rad),
                            radius_from_speed(states.speed_m_s) / 1e3, states.areas_m2)
