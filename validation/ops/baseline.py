"""Baselines: the accepted value of every nightly metric, the drift allowed and why.

`reports/baselines/<scenario>.yaml` is a list of {metric, value, tolerance, why}. Only
`accept` writes it, from a finished run somebody has looked at; the nightly runner only reads
it, so a regression can never quietly become the new normal.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import yaml
from pydantic import BaseModel, ConfigDict, Field, TypeAdapter, ValidationError

from ..config.errors import InputError
from ..config.scenario import _from_validation_error, read_yaml
from ..runs.folder import load_run
from ..runs.storage import write_text_atomic

DEFAULT_DIR = Path("reports/baselines")
# The same scenario, code and data give the same bits, so the default only absorbs platform
# noise; anything wider is a decision and belongs in `why`.
DEFAULT_TOLERANCE = 1e-6


class Entry(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)

    metric: str = Field(..., min_length=1)
    value: float
    tolerance: float = Field(..., ge=0, description="largest |run − value| that still passes")
    why: str = Field(..., min_length=1)


_ENTRIES = TypeAdapter(list[Entry])


def flat_metrics(case_metrics: dict) -> dict[str, float]:
    """A run's metrics.json on one level, `<case>.<metric>[.<pair or satellite>]` → value, so
    every number, including ones added to metrics.summary later, gets a baseline."""
    flat: dict[str, float] = {}

    def walk(prefix: str, node) -> None:
        if isinstance(node, dict):
            for key, value in node.items():
                walk(f"{prefix}.{key}" if prefix else str(key), value)
        else:
            flat[prefix] = float(node)

    walk("", case_metrics)
    return flat


def path_for(directory: Path, scenario: str) -> Path:
    return Path(directory) / f"{scenario}.yaml"


_FIX = "fix it, or delete it and run `dragval baseline accept RUN_DIR`"


def load(path: Path) -> dict[str, Entry]:
    """The baseline at `path` by metric; empty when there is none yet."""
    if not path.exists():  # a folder in its place is a mistake, not "no baseline yet"
        return {}
    document = read_yaml(path, "baseline YAML", prefix=f"{path} ", syntax_fix=_FIX)
    if not isinstance(document, (list, type(None))):
        raise InputError(str(path), "must be a YAML list of {metric, value, tolerance, why}", _FIX)
    try:
        entries = _ENTRIES.validate_python(document or [])
    except ValidationError as exc:
        err = _from_validation_error(exc)
        raise InputError(f"{path} {err.field}", err.problem,
                         "each entry needs metric, value, tolerance >= 0 and why") from None
    by_metric: dict[str, Entry] = {}
    for k, entry in enumerate(entries):
        if entry.metric in by_metric:
            raise InputError(f"{path} [{k}].metric", f"repeats '{entry.metric}'",
                             "keep one entry per metric")
        by_metric[entry.metric] = entry
    return by_metric


@dataclass(frozen=True)
class Check:
    """One metric of one run against its baseline."""

    metric: str
    value: float | None
    baseline: float | None
    tolerance: float | None
    why: str | None
    status: str  # ok | regression | new (no baseline yet) | missing (baseline, not in the run)

    @property
    def drift(self) -> float | None:
        return None if self.value is None or self.baseline is None else self.value - self.baseline

    @property
    def failed(self) -> bool:
        return self.status in ("regression", "missing")

    def describe(self) -> str:
        if self.status == "missing":
            return f"{self.metric} is missing from the run (baseline {self.baseline:.10g})"
        return (f"{self.metric} = {self.value:.10g}, baseline {self.baseline:.10g}, drift "
                f"{self.drift:+.3g} beyond tolerance {self.tolerance:.3g}")


def compare(values: dict[str, float], entries: dict[str, Entry]) -> list[Check]:
    checks = []
    for metric, value in values.items():
        entry = entries.get(metric)
        if entry is None:
            checks.append(Check(metric, value, None, None, None, "new"))
            continue
        # written so that a NaN metric fails: every comparison with NaN is false
        within = abs(value - entry.value) <= entry.tolerance
        checks.append(Check(metric, value, entry.value, entry.tolerance, entry.why,
                            "ok" if within else "regression"))
    checks += [Check(m, None, e.value, e.tolerance, e.why, "missing")
               for m, e in entries.items() if m not in values]
    return checks


def accept(run_dir: Path, directory: Path = DEFAULT_DIR, *,
           tolerance_default: float = DEFAULT_TOLERANCE, why: str | None = None) -> tuple[Path, dict]:
    """Make the finished run at `run_dir` the baseline of its scenario.

    Tolerances and reasons already in the baseline are kept (they were chosen by someone);
    only values move. `why`, when given, replaces the reason of every entry. Returns the
    baseline path and the metrics added, changed and removed.
    """
    run = load_run(run_dir)
    scenario = run.manifest["scenario"]
    path = path_for(directory, scenario)
    old = load(path)
    values = flat_metrics(run.metrics)
    bad = [m for m, v in values.items() if not math.isfinite(v)]
    if bad:
        raise InputError(f"{run_dir} metric {bad[0]}", f"is {values[bad[0]]}, not a number a "
                         "baseline can hold", "fix the run before accepting it")
    source = (f"accepted from run of {run.manifest['finished_utc']} (dragval "
              f"{run.manifest['dragval_version']}, Orekit {run.manifest['runtime']['orekit_version']})")
    entries = []
    for metric, value in values.items():
        kept = old.get(metric)
        entries.append(Entry(metric=metric, value=value,
                             tolerance=kept.tolerance if kept else tolerance_default,
                             why=why or (kept.why if kept else source)))
    header = (f"# Baseline of scenario '{scenario}' for `dragval nightly`: a run passes when "
              f"|metric - value| <= tolerance.\n# Written by `dragval baseline accept`; edit "
              f"tolerance and why by hand, accept a new run to move values.\n")
    write_text_atomic(path, header + yaml.safe_dump([e.model_dump() for e in entries],
                                                    sort_keys=False))
    changes = {
        "added": [m for m in values if m not in old],
        "changed": [m for m in values if m in old and old[m].value != values[m]],
        "removed": [m for m in old if m not in values],
    }
    return path, changes
