"""Li & Mason 2014 planners: Taylor model, utilities, lifetime fit, SBB and optimal control."""

from .lifetime import LifetimeModel, fit_lifetime
from .optimal_control import SolverFailure, solve_optimal_control
from .sbb import plan_sbb
from .schedule import Plan, planned_timeseries, schedule_dataframe
from .taylor import ConstantDensity, ExponentialDensity, PhasingProblem, Spacecraft, propagate
from .utility import HyperbolicTangentUtility, InverseParabolicUtility, LinearUtility, total_utility

__all__ = ["LifetimeModel", "fit_lifetime", "SolverFailure", "solve_optimal_control", "plan_sbb",
           "Plan", "planned_timeseries", "schedule_dataframe", "ConstantDensity", "ExponentialDensity", "PhasingProblem", "Spacecraft",
           "propagate", "HyperbolicTangentUtility", "InverseParabolicUtility", "LinearUtility",
           "total_utility"]
