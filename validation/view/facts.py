"""What the view needs to know about a run besides its table: cases, fleet, areas, period.

Read either from a finished run (manifest and resolved scenario) or, for streaming, from the
scenario before any satellite has been propagated.
"""

from __future__ import annotations

from dataclasses import dataclass

from .earth import WGS84_A_KM, orbital_period_s


@dataclass(frozen=True)
class ViewFacts:
    cases: list[str]
    names: list[str]
    area_nominal_m2: float
    area_max_m2: float
    period_s: float          # nominal orbital period: how long a trail is

    @classmethod
    def from_run(cls, run) -> "ViewFacts":
        return cls._from_doc(run.scenario, list(run.manifest["cases"]),
                             list(run.manifest["satellites"]))

    @classmethod
    def from_scenario(cls, scenario) -> "ViewFacts":
        return cls._from_doc(scenario.resolved_dict(), [d.label for d in scenario.truth.density],
                             [m.name for m in scenario.fleet.members()])

    @classmethod
    def _from_doc(cls, doc: dict, cases: list[str], names: list[str]) -> "ViewFacts":
        orbit = doc["fleet"]["orbit"]
        # the scenario's own convention: a = equatorial radius + altitude
        sma_km = orbit.get("semi_major_axis_km") or WGS84_A_KM + orbit["altitude_km"]
        craft = doc["spacecraft"]
        return cls(cases=cases, names=names, area_nominal_m2=float(craft["area_nominal_m2"]),
                   area_max_m2=float(craft["area_max_m2"]), period_s=orbital_period_s(sma_km))
