"""The `operations` scenario block: how a closed loop flies the planner on the truth.

Operators replan from orbit determination (Planet re-solves its drag schedules from OD; CYGNSS
replans with NRLMSISE-00 and forecast space weather). This block says how often the planner
replans, how wrong the state it sees is, how late a new schedule reaches the satellites, and
which density it plans with. `validation.operations.loop.run_closed_loop` flies it.
"""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator

from .strict import Strict

_Strict = Strict  # the blocks' shared strictness (config.strict)


class Navigation(_Strict):
    """Orbit-determination error on the state the planner sees: independent Gaussian errors per
    replan and satellite in the orbit's radial / along-track / cross-track frame (1 sigma)."""

    radial_sigma_m: float = Field(0.0, ge=0, le=100_000, description=(
        "radial 1-sigma error, 0 ... 100 km; enters as an error of the mean semi-major axis"))
    along_track_sigma_m: float = Field(0.0, ge=0, le=1_000_000, description=(
        "along-track 1-sigma error, 0 ... 1000 km; enters as an error of the mean argument of "
        "latitude (sigma / a rad)"))
    cross_track_sigma_m: float = Field(0.0, ge=0, le=100_000, description=(
        "cross-track 1-sigma error, 0 ... 100 km; moves the orbit plane, which no in-plane "
        "planner models: drawn (so the streams stay aligned) and recorded, not used"))
    seed: int = Field(0, ge=0, le=2**63 - 1, description="seed of the error streams, 0 ... 2^63 - 1")
    fit_window_h: float = Field(0.0, ge=0, le=240, description=(
        "orbit determination's trailing window, 0 ... 240 h: the mean semi-major axis is "
        "fitted to every sampled fix in it (each with its own errors) around the planner's "
        "predicted decay; 0: the one fix at the replanning instant"))
    fit_angles: bool = Field(False, description=(
        "with a fit window, fit the window's along-track fixes too: the satellites' angles "
        "advance by their mean-motion differences, which measures their semi-major-axis "
        "differences without the fixes' short-period terms, about twice as well "
        "(operations.navigation.fit_sma_angles)"))


class AssumedDensity(_Strict):
    """The planner keeps its paper model's density."""

    kind: Literal["assumed"] = Field(description="the planner's own density model, unscaled")


class EstimatedDensity(_Strict):
    """The planner's density scaled by the ratio of the fleet's observed decay of mean
    semi-major axis over a trailing window to what the planner's model predicts for it
    (`operations.estimate`): a ballistic-coefficient / density-scale estimate."""

    kind: Literal["estimated"] = Field(description="the planner's density times a fitted scale")
    window_days: float = Field(3.0, gt=0, le=60, description=(
        "trailing window of the decay fit, 0 ... 60 days (before a full window has passed, "
        "whatever has)"))
    minimum_days: float = Field(1.0, gt=0, le=60, description=(
        "decay observed before the first estimate, 0 ... 60 days; before it the planner's "
        "density holds"))
    per_satellite: bool = Field(False, description=(
        "also fit each satellite's own low-drag factor and high-drag authority to its decay "
        "since deployment, jointly with the air of every day between fixes "
        "(operations.estimate.fit_drag_history), and plan each satellite with them (Li & "
        "Mason optimal control, Sin 2017 LP and MPC)"))
    margin_window_days: float | None = Field(None, gt=0, le=60, description=(
        "the trailing window through the arrival margin (operations.arrival_margin_days), "
        "0 ... 60 days, not shorter than minimum_days; default window_days. The margin's "
        "replans look a few days ahead at most: a short window plans them with the last "
        "day's air, where a longer one lags a change of the air by days"))

    @model_validator(mode="after")
    def _minimum_within_window(self):
        if self.minimum_days > self.window_days:
            raise ValueError("minimum_days is longer than window_days; give minimum_days <= "
                             "window_days")
        if self.margin_window_days is not None and self.minimum_days > self.margin_window_days:
            raise ValueError("minimum_days is longer than margin_window_days; give "
                             "minimum_days <= margin_window_days")
        return self


class Operations(_Strict):
    """Closed-loop operations: replan every `replan_every_days` from navigation, with the new
    schedule in force `latency_h` after the state it was planned from."""

    replan_every_days: float = Field(1.0, gt=0, le=365, description=(
        "replanning cadence, 0 ... 365 days; a whole number of sample steps"))
    navigation: Navigation = Field(default_factory=Navigation,
                                   description="errors of the state the planner sees")
    latency_h: float = Field(0.0, ge=0, le=240, description=(
        "command latency, 0 ... 240 h: a new schedule applies from the next contact, this long "
        "after its navigation state; shorter than the cadence"))
    predict_latency: bool = Field(False, description=(
        "plan from the state predicted at the command time (the navigation state flown on over "
        "the latency with the schedule in force and the estimated drag) rather than from the "
        "navigation state itself (Li & Mason only: a Sin 2017 replan covers whole days)"))
    density: AssumedDensity | EstimatedDensity = Field(
        default_factory=lambda: AssumedDensity(kind="assumed"), discriminator="kind",
        description="the density the planner replans with: assumed or estimated")
    arrival_margin_days: float = Field(0.0, ge=0, le=60, description=(
        "the planner aims to arrive this long before the horizon end, 0 ... 60 whole days, and "
        "holds the target (replanning) through it, so that the last days' corrections are small"))
    margin_replan_every_days: float | None = Field(None, gt=0, le=365, description=(
        "replanning cadence through the arrival margin (from the early arrival to the horizon "
        "end), not longer than replan_every_days and a whole number of sample steps; default: "
        "replan_every_days"))
    margin_hold: bool = Field(False, description=(
        "through the arrival margin, each replan asks for the target at the next replan's "
        "command (a hold re-arrived every margin cadence), so the fleet stays on target and "
        "the last replan's correction is small; a replan that cannot re-arrive by then plans "
        "to the horizon end. Off: every margin replan plans to the horizon end"))
    calibration_h: float = Field(0.0, ge=0, le=240, description=(
        "hours each satellite flies its maximum area before the first plan, 0 ... 240 h, not "
        "longer than the cadence: the even-numbered satellites from the deployment, the others "
        "from the first replan instant, the first plan from the second; the per-satellite fit "
        "(density.per_satellite) then sees each satellite's high-drag authority from its own "
        "decay in the first days, not when a plan first flies it high"))

    truth_after_horizon_days: float | None = Field(None, ge=1, le=365, description=(
        "days the truth flies on past the horizon end (where a verdict moved it: the end it "
        "moved to), at least 1 (the scores read the free day after it), then stops: an "
        "ensemble's members reach their dates at different times, and truth flown after one's "
        "scores is spent for nothing; a whole number of sample steps. Default: to the "
        "scenario's duration_days"))

    @model_validator(mode="after")
    def _whole_margin(self):
        if abs(self.arrival_margin_days - round(self.arrival_margin_days)) > 1e-9:
            raise ValueError(f"arrival_margin_days is {self.arrival_margin_days:g}; give whole days")
        return self

    @model_validator(mode="after")
    def _latency_within_cadence(self):
        if self.latency_h >= self.replan_every_days * 24.0:
            raise ValueError("latency_h is not shorter than replan_every_days; a schedule would "
                             "arrive after the next replan (lower latency_h)")
        if self.margin_replan_every_days is not None:
            if self.margin_replan_every_days > self.replan_every_days:
                raise ValueError("margin_replan_every_days is longer than replan_every_days; "
                                 "the margin's cadence is the finer one (lower it)")
            if self.latency_h >= self.margin_replan_every_days * 24.0:
                raise ValueError("latency_h is not shorter than margin_replan_every_days; a "
                                 "schedule would arrive after the next replan (lower latency_h)")
        return self

    @model_validator(mode="after")
    def _margin_settings_need_a_margin(self):
        window = getattr(self.density, "margin_window_days", None)
        for name, given in (("margin_hold", self.margin_hold),
                            ("density.margin_window_days", window is not None)):
            if given and self.arrival_margin_days == 0:
                raise ValueError(f"{name} acts through the arrival margin, and "
                                 "arrival_margin_days is 0 (give it whole days, or drop "
                                 f"{name})")
        return self

    @model_validator(mode="after")
    def _calibration_needs_the_fit(self):
        if self.calibration_h > 0:
            if not getattr(self.density, "per_satellite", False):
                raise ValueError("calibration_h measures each satellite's authority for the "
                                 "per-satellite fit, which is off (set density: {kind: "
                                 "estimated, per_satellite: true}, or drop calibration_h)")
            if self.calibration_h > self.replan_every_days * 24.0:
                raise ValueError("calibration_h is longer than replan_every_days; the first "
                                 "plan comes at the first replan after it (shorten it)")
        return self

    @property
    def margin_cadence_days(self) -> float:
        """The cadence through the arrival margin: `margin_replan_every_days`, else the cadence."""
        return self.margin_replan_every_days or self.replan_every_days


__all__ = ["Operations", "Navigation", "AssumedDensity", "EstimatedDensity"]
