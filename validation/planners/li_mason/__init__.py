"""Li & Mason 2014 planners: Taylor model, utilities, lifetime fit, SBB and optimal control."""

from ...config.lazy import lazy_exports, names_in

# Imported on first use (validation.config.lazy): the replay layer imports this package's
# modules without paying for scipy.optimize, scipy.integrate and CasADi's planners.
_PUBLIC = names_in({
    ".lifetime": ("LifetimeModel", "fit_lifetime"),
    ".optimal_control": ("SolverFailure", "solve_optimal_control"),
    ".sbb": ("plan_sbb",),
    ".schedule": ("Plan", "planned_timeseries", "schedule_dataframe"),
    ".taylor": ("ConstantDensity", "ExponentialDensity", "PhasingProblem", "Spacecraft",
                "propagate"),
    ".utility": ("HyperbolicTangentUtility", "InverseParabolicUtility", "LinearUtility",
                 "total_utility"),
})

__all__ = list(_PUBLIC)
__getattr__, __dir__ = lazy_exports(__name__, _PUBLIC)
