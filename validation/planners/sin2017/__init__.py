"""Sin, Arcak & Packard 2017 differential-drag planners, as recreated by Andenmatten et al. 2018.

Modules: `density` (simplified Harris-Priester), `model` (discrete drag model, parameters),
`lp` (open-loop LP, HiGHS), `mpc` (shrinking-horizon MPC with a pluggable plant), `nlp`
(CasADi + IPOPT), `schedule` (plan -> UTC schedule table), `adapter` (from a scenario's planner
block). Report tables and figures are in `validation.reports.sin_2017`.
"""

from ...config.lazy import lazy_exports

# Imported on first use (validation.config.lazy): the replay layer imports this package's
# modules without paying for scipy.optimize, scipy.integrate and CasADi's planners.
_PUBLIC = {
    "InfeasibleLP": (".lp", "InfeasibleLP"),
    "LPPlan": (".lp", "LPPlan"),
    "PlannerError": (".lp", "PlannerError"),
    "plan_open_loop": (".lp", "plan_open_loop"),
    "solve_lp": (".lp", "solve_lp"),
    "FleetState": (".model", "FleetState"),
    "Sin2017Params": (".model", "Sin2017Params"),
    "initial_state": (".model", "initial_state"),
    "MPCResult": (".mpc", "MPCResult"),
    "run_mpc": (".mpc", "run_mpc"),
    "plan_to_schedule": (".schedule", "plan_to_schedule"),
}

__all__ = list(_PUBLIC)
__getattr__, __dir__ = lazy_exports(__name__, _PUBLIC)
