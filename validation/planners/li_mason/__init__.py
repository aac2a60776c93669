"""Li & Mason 2014 planners: Taylor model, utilities, lifetime fit, SBB and optimal control."""

from ...config.lazy import lazy_exports

# Imported on first use (validation.config.lazy): the replay layer imports this package's
# modules without paying for scipy.optimize, scipy.integrate and CasADi's planners.
_PUBLIC = {
    "LifetimeModel": (".lifetime", "LifetimeModel"),
    "fit_lifetime": (".lifetime", "fit_lifetime"),
    "SolverFailure": (".optimal_control", "SolverFailure"),
    "solve_optimal_control": (".optimal_control", "solve_optimal_control"),
    "plan_sbb": (".sbb", "plan_sbb"),
    "Plan": (".schedule", "Plan"),
    "planned_timeseries": (".schedule", "planned_timeseries"),
    "schedule_dataframe": (".schedule", "schedule_dataframe"),
    "ConstantDensity": (".taylor", "ConstantDensity"),
    "ExponentialDensity": (".taylor", "ExponentialDensity"),
    "PhasingProblem": (".taylor", "PhasingProblem"),
    "Spacecraft": (".taylor", "Spacecraft"),
    "propagate": (".taylor", "propagate"),
    "HyperbolicTangentUtility": (".utility", "HyperbolicTangentUtility"),
    "InverseParabolicUtility": (".utility", "InverseParabolicUtility"),
    "LinearUtility": (".utility", "LinearUtility"),
    "total_utility": (".utility", "total_utility"),
}

__all__ = list(_PUBLIC)
__getattr__, __dir__ = lazy_exports(__name__, _PUBLIC)
