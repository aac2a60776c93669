"""What a run will produce (rows, bytes, satellite-days), known from its scenario before
anything is imported that a run needs: the CLI reads it to pick the JVM's compilers before it
boots the JVM (runtime.expect_work, runtime.boot)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..config.errors import InputError
from ..config.scenario import Scenario

# What one trajectory row costs, rounded up from the demo run (144,010 rows): 140 B in
# trajectories.parquet, 177 B in a DataFrame; assembling holds the pieces and their
# concatenation at once, hence about twice that in memory.
BYTES_PER_ROW_DISK = 150
BYTES_PER_ROW_MEMORY = 400
MAX_ROWS = 30_000_000  # ~12 GB in memory while assembling; beyond it only with allow_large


@dataclass(frozen=True)
class Estimate:
    """What a run will produce, known before it starts."""

    rows: int
    sat_days: float

    @property
    def disk_bytes(self) -> int:
        return self.rows * BYTES_PER_ROW_DISK

    @property
    def memory_bytes(self) -> int:
        return self.rows * BYTES_PER_ROW_MEMORY

    def line(self) -> str:
        return (f"{self.rows:,} rows (~{_size(self.disk_bytes)} on disk, "
                f"~{_size(self.memory_bytes)} in memory), {self.sat_days:,.6g} satellite-days")


def _size(n: float) -> str:
    for unit in ("B", "kB", "MB", "GB"):
        if n < 1000:
            return f"{n:.0f} {unit}" if unit == "B" else f"{n:.3g} {unit}"
        n /= 1000
    return f"{n:.3g} TB"


def samples_per_satellite(scenario: Scenario) -> int:
    return math.floor(scenario.duration_days * 86400.0 / scenario.sample_step_s + 1e-9) + 1


def estimate(scenario: Scenario) -> Estimate:
    cases, sats = len(scenario.truth.density), len(scenario.fleet.members())
    return Estimate(cases * sats * samples_per_satellite(scenario),
                    cases * sats * scenario.duration_days)


def check_resources(scenario: Scenario, allow_large: bool = False) -> Estimate:
    """The run's size; beyond MAX_ROWS an InputError unless `allow_large`."""
    est = estimate(scenario)
    if est.rows > MAX_ROWS and not allow_large:
        raise InputError("scenario", f"would produce {est.line()}, above the limit of "
                         f"{MAX_ROWS:,} rows", "raise sample_step_s, shorten duration_days or "
                         "fly fewer satellites, or pass --yes-large")
    return est
