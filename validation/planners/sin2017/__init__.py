"""Sin, Arcak & Packard 2017 differential-drag planners, as recreated by Andenmatten et al. 2018.

Modules: `density` (simplified Harris-Priester), `model` (discrete drag model, parameters),
`lp` (open-loop LP, HiGHS), `mpc` (shrinking-horizon MPC with a pluggable plant), `nlp`
(CasADi + IPOPT), `schedule` (plan -> UTC schedule table), `adapter` (from a scenario's planner
block). Report tables and figures are in `validation.reports.sin_2017`.
"""

from .lp import InfeasibleLP, LPPlan, PlannerError, plan_open_loop, solve_lp
from .model import FleetState, Sin2017Params, initial_state
from .mpc import MPCResult, run_mpc
from .schedule import plan_to_schedule

__all__ = ["FleetState", "InfeasibleLP", "LPPlan", "MPCResult", "PlannerError", "Sin2017Params",
           "initial_state", "plan_open_loop", "plan_to_schedule", "run_mpc", "solve_lp"]
