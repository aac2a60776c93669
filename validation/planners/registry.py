"""The planner methods a scenario may name and the options each accepts.

This module imports no planner and no scenario, so `config/scenario.py` (the method names), the
adapters in `adapters.py` / `sin2017/adapter.py` and `adapters.ADAPTERS` (method -> plan and
check functions) can all import it without an import cycle; nothing registers itself on import.
What a plan returns, `PlanResult`, lives in `plan.py` (not imported here: it needs pandas, and
every command reads this module through the scenario schema).

Every option has a type and a range. The ranges are generous but keep each planner inside what
it was measured to handle (reasons beside each), so `dragval validate` refuses what would crash
or exhaust `dragval run`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..config.errors import InputError

LI_MASON_METHODS = ("li-mason-optimal", "li-mason-sbb")
SIN2017_METHODS = ("sin2017-lp", "sin2017-mpc", "sin2017-nlp")
PLANNER_METHODS = LI_MASON_METHODS + SIN2017_METHODS


@dataclass(frozen=True)
class Option:
    """One planner option: its default, type (int, float, str or bool) and admissible values."""

    default: int | float | str | bool
    kind: type
    low: float | None = None
    high: float | None = None
    low_open: bool = False  # low itself is excluded
    choices: tuple[str, ...] = ()

    def describe(self) -> str:
        if self.kind is bool:
            return "true or false"
        if self.choices:
            return "one of " + ", ".join(self.choices)
        what = "a whole number" if self.kind is int else "a number"
        return f"{what} in {'(' if self.low_open else '['}{self.low:g}, {self.high:g}]"

    def check(self, name: str, value):
        """The value converted to `kind`, or an InputError naming planner.options.<name>."""
        bad = InputError(f"planner.options.{name}", f"is {_excerpt(value)}, not {self.describe()}",
                         f"give {name} as {self.describe()} (default {self.default})")
        if self.kind is str:
            if not isinstance(value, str) or value not in self.choices:
                raise bad
            return value
        if self.kind is bool:
            # YAML true/false only: 0/1 or "yes" would hide a typo in a physics switch
            if not isinstance(value, bool):
                raise bad
            return value
        # bool is an int to Python but never a count or a tolerance
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise bad
        if self.kind is int:
            if value != int(value):
                raise bad
            value = int(value)
        value = self.kind(value)
        if value < self.low or value > self.high or (self.low_open and value == self.low):
            raise bad
        return value


def _excerpt(value, limit: int = 24) -> str:
    text = repr(value)
    return text if len(text) <= limit else text[:limit - 3] + "..."


# Planning-model corrections (issue #17 item 3; equations and sources in `corrections.py` and
# reports/planning_model.md), both families, default off so the paper reproductions stay as
# published:
# - corotating_atmosphere: drag with the orbit-averaged along-track factor of the velocity
#   relative to the co-rotating air, F = (1 - eps)^2 M(beta^2) (0.922 at 400 km, 51.6 deg);
#   Sin 2017 already carry the first-order (1 - eps)^2 and gain M(beta^2).
# - j2_drift: the argument of latitude advances at the J2 secular rate n g(a) (Vallado Eqs 9-41,
#   9-42, e = 0), so the drift per unit of semi-major axis is (dn/da) G(a).
# - j2_mean_start: the planner starts from the J2 mean semi-major axis of the scenario's
#   osculating circular orbit, a - (3/2) J2 R_E^2 / a sin^2 i cos 2u (Kozai 1959), not from the
#   osculating one (6.0 km lower at 400 km, 51.6 deg, u = 0; 9.6 km at 475 km polar).
PLANNING_MODEL_OPTIONS = {
    "corotating_atmosphere": Option(False, bool),
    "j2_drift": Option(False, bool),
    "j2_mean_start": Option(False, bool),
}

# Li & Mason: n_intervals is the optimal-control grid (IPOPT's problem grows as n_sat x
# n_intervals; the paper's 150 solves in ~15 s, 5000 is far past any accuracy gain) and step_s
# the Taylor step (the paper's one orbit, 5550 s; below a minute the SBB root solves take hours,
# above a day the first-order step no longer follows the decay). rk4_substeps are IPOPT's RK4
# steps per interval (the paper's plans use 2; more only tighten the objective's quadrature).
LI_MASON_OPTIONS = {
    "n_intervals": Option(150, int, 10, 5000),
    "rk4_substeps": Option(2, int, 1, 64),
    "step_s": Option(5550.0, float, 60.0, 86400.0),
    **PLANNING_MODEL_OPTIONS,
}

# Sin 2017: eps_theta_deg is the terminal spacing tolerance (the ring spacing itself is 360/N);
# eps_omega_rad_s the terminal rate tolerance: the paper's 1e-18, down to 1e-19 where the LP's
# row weighting still resolves it (1e-21 is exceeded in HiGHS's own answer), up to 1e-6 rad/s,
# the size of the rate deviations themselves (a wider bound constrains nothing).
# lp_method: the HiGHS methods scipy's linprog offers.
SIN2017_OPTIONS = {
    "eps_theta_deg": Option(0.1, float, 0.0, 180.0, low_open=True),
    "eps_omega_rad_s": Option(1e-18, float, 1e-19, 1e-6),
    "lp_method": Option("highs", str, choices=("highs", "highs-ds", "highs-ipm")),
    **PLANNING_MODEL_OPTIONS,
}

METHOD_OPTIONS = {**{m: LI_MASON_OPTIONS for m in LI_MASON_METHODS},
                  **{m: SIN2017_OPTIONS for m in SIN2017_METHODS}}


def planner_options(method: str, given: dict) -> dict:
    """The method's options with defaults filled in, each checked against its type and range."""
    allowed = METHOD_OPTIONS[method]
    for key in given:
        if key not in allowed:
            raise InputError(f"planner.options.{str(key)[:40]}", f"is not an option of {method}",
                             f"use one of {sorted(allowed)}")
    return {name: opt.check(name, given[name]) if name in given else opt.default
            for name, opt in allowed.items()}


# Both families model circular orbits: e = 0.01 already swings a 400 km orbit by +-68 km, about
# one density scale height, which neither planner sees.
MAX_ECCENTRICITY = 0.01


def check_circular(orbit, model: str) -> None:
    """Refuse an orbit too eccentric for a circular-orbit planner model."""
    if orbit.eccentricity > MAX_ECCENTRICITY:
        raise InputError("fleet.orbit.eccentricity",
                         f"is {orbit.eccentricity:g}; {model} holds for circular orbits, "
                         f"eccentricity 0-{MAX_ECCENTRICITY:g}",
                         f"use an eccentricity of at most {MAX_ECCENTRICITY:g} or an explicit schedule")


def horizon_days(scenario) -> float:
    """The planning horizon, which the replay must cover (the plan's intervals reach its end)."""
    days = scenario.planner.horizon_days or scenario.duration_days
    if days > scenario.duration_days + 1e-9:
        raise InputError("planner.horizon_days", "is longer than duration_days",
                         "replay at least as long as the planning horizon")
    return days
