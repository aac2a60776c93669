"""Drag schedules: piecewise-constant drag area per satellite, in seconds since the epoch."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .errors import InputError
from .scenario import CsvSchedule, Interval, IntervalSchedule, Scenario, read_schedule_csv
from .timeutil import parse_utc

# Planners work in floating point; an area a hair outside the bounds is the bound.
_AREA_SLACK = 1e-9


@dataclass(frozen=True)
class AreaProfile:
    """Area `areas_m2[k]` holds on [switch_s[k], switch_s[k+1]); before switch_s[0] the nominal
    area holds. `switch_s` is strictly increasing and every entry is a real change of area."""

    nominal_m2: float
    switch_s: tuple[float, ...]
    areas_m2: tuple[float, ...]

    def area_at(self, t_s: np.ndarray) -> np.ndarray:
        """Area at each instant; at a switch instant the new area already holds."""
        values = np.concatenate([[self.nominal_m2], self.areas_m2])
        return values[np.searchsorted(np.asarray(self.switch_s), t_s, side="right")]


def _intervals(scenario: Scenario, base: Path) -> list[Interval]:
    sched = scenario.schedule
    if isinstance(sched, IntervalSchedule):
        return list(sched.intervals)
    if isinstance(sched, CsvSchedule):
        return read_schedule_csv(sched.file, base)
    return []


def intervals_from_frame(frame) -> list[Interval]:
    """Intervals from a planner's schedule table (columns satellite, start_utc, end_utc, area_m2)."""
    return [Interval(satellite=int(r.satellite), start_utc=str(r.start_utc), end_utc=str(r.end_utc),
                     area_m2=float(r.area_m2)) for r in frame.itertuples(index=False)]


def resolve_profiles(scenario: Scenario, base: Path,
                     intervals: list[Interval] | None = None) -> list[AreaProfile]:
    """One area profile per fleet member, checked against the fleet, the run span and the areas.

    `intervals` replaces the scenario's own schedule (a planner's output)."""
    members = [s.name for s in scenario.fleet.members()]
    own = [scenario.spacecraft_of(k) for k in range(len(members))]
    duration_s = scenario.duration_days * 86400.0
    epoch = scenario.epoch_utc
    per_sat: list[list[tuple[float, float, float]]] = [[] for _ in members]
    for k, iv in enumerate(_intervals(scenario, base) if intervals is None else intervals):
        field = f"schedule.intervals[{k}]"
        if isinstance(iv.satellite, int):
            if not 0 <= iv.satellite < len(members):
                raise InputError(f"{field}.satellite", f"index {iv.satellite} is not in the fleet",
                                 f"use 0 … {len(members) - 1} or a satellite name")
            idx = iv.satellite
        elif iv.satellite in members:
            idx = members.index(iv.satellite)
        else:
            raise InputError(f"{field}.satellite", f"'{iv.satellite}' is not a fleet member",
                             f"use one of {members[:5]}{' …' if len(members) > 5 else ''}")
        start = (parse_utc(iv.start_utc) - epoch).total_seconds()
        end = (parse_utc(iv.end_utc) - epoch).total_seconds()
        if end <= start:
            raise InputError(f"{field}.end_utc", "is not after start_utc", "swap or correct the times")
        if start < 0 or end > duration_s + 1e-6:
            raise InputError(f"{field}", f"[{iv.start_utc}, {iv.end_utc}] leaves the run span",
                             "keep intervals between epoch and epoch + duration_days")
        sc = own[idx]
        area = sc.area_max_m2 if iv.area_m2 is None else iv.area_m2
        if area < sc.area_nominal_m2 * (1 - _AREA_SLACK) or area > sc.area_max_m2 * (1 + _AREA_SLACK):
            raise InputError(f"{field}.area_m2", f"{area} m² is outside [{sc.area_nominal_m2}, "
                             f"{sc.area_max_m2}]", "use an area between the nominal and maximum")
        per_sat[idx].append((start, end, min(max(area, sc.area_nominal_m2), sc.area_max_m2)))
    return [_profile(own[i].area_nominal_m2, spans, members[i]) for i, spans in enumerate(per_sat)]


def _profile(nominal: float, spans: list[tuple[float, float, float]], name: str) -> AreaProfile:
    spans.sort()
    for (s0, e0, _), (s1, _, _) in zip(spans, spans[1:]):
        if s1 < e0:
            raise InputError("schedule", f"intervals of {name} overlap at {s1:.0f} s after the epoch",
                             "make each satellite's intervals disjoint")
    switches: list[float] = []
    areas: list[float] = []
    current = nominal

    def change(t: float, area: float) -> None:
        nonlocal current
        if area == current:
            return
        if switches and switches[-1] == t:
            switches.pop(), areas.pop()
            current = areas[-1] if areas else nominal
            if area == current:
                return
        switches.append(t)
        areas.append(area)
        current = area

    for start, end, area in spans:
        change(start, area)
        change(end, nominal)
    return AreaProfile(nominal, tuple(switches), tuple(areas))


def dispersed_profile(profile: AreaProfile, *, factor: float = 1.0, high_drag_scale: float = 1.0,
                      multipliers: tuple[float, ...] = (), step_s: float = 86400.0,
                      end_s: float = float("inf")) -> AreaProfile:
    """The effective drag area of a dispersed satellite (validation.ensemble): at time t,
    factor x m_j x (A_nom + high_drag_scale x (A(t) - A_nom)), with m_j = multipliers[j] on
    [j step_s, (j + 1) step_s) (the last one holds on) and A(t) this profile's area.

    Drag is isotropic, its acceleration proportional to rho C_D A, so a C_D scale or a density
    multiplier may as well scale the area: the Orekit drag force, C_D and the density model stay
    as they are. A multiplier boundary is a switch (an integrator step end, so it changes bits):
    one is added only where the multiplier changes, and none at or after `end_s`; a factor,
    scale and multipliers of exactly 1 return this profile's own numbers (a zero dispersion is
    the plain replay, bit for bit)."""
    nominal = profile.nominal_m2
    mult = tuple(multipliers) or (1.0,)

    def authority(area: float) -> float:
        return area if high_drag_scale == 1 else nominal + high_drag_scale * (area - nominal)

    def at(t: float) -> float:
        j = min(int(t // step_s), len(mult) - 1)
        area = float(profile.area_at(np.array([t]))[0])
        return authority(area) * (factor * mult[j])

    grid = [j * step_s for j in range(1, len(mult)) if j * step_s < end_s and mult[j] != mult[j - 1]]
    switches: list[float] = []
    areas: list[float] = []
    start = nominal * (factor * mult[0])  # what holds before the first switch
    current = start
    for t in sorted(set(profile.switch_s) | set(grid)):
        area = at(t)
        if area != current:
            switches.append(t)
            areas.append(area)
            current = area
    return AreaProfile(start, tuple(switches), tuple(areas))
