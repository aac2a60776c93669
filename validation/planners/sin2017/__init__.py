"""Sin, Arcak & Packard 2017 differential-drag planners, as recreated by Andenmatten et al. 2018.

Modules: `density` (simplified Harris-Priester), `model` (discrete drag model, parameters),
`lp` (open-loop LP, HiGHS), `mpc` (shrinking-horizon MPC with a pluggable plant), `nlp`
(CasADi + IPOPT), `schedule` (plan -> UTC schedule table), `adapter` (from a scenario's planner
block). Report tables and figures are in `validation.reports.sin_2017`.
"""

from ...config.lazy import lazy_exports, names_in

# Imported on first use (validation.config.lazy): the replay layer imports this package's
# modules without paying for scipy.optimize, scipy.integrate and CasADi's planners.
_PUBLIC = names_in({
    ".lp": ("InfeasibleLP", "LPPlan", "PlannerError", "plan_open_loop", "solve_lp"),
    ".model": ("FleetState", "Sin2017Params", "initial_state"),
    ".mpc": ("MPCResult", "run_mpc"),
    ".schedule": ("plan_to_schedule",),
})

__all__ = list(_PUBLIC)
__getattr__, __dir__ = lazy_exports(__name__, _PUBLIC)
