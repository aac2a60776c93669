"""`dragval nightly`: every scenario of a folder run, compared with its baseline, summarised.

A scenario whose run folder already holds a result with the same cache key is not recomputed,
and an interrupted scenario resumes its finished satellites (replay's partial folders), so a
nightly killed at any point finishes only what was left when it is started again. The summary
(Markdown, JUnit XML and JSON in the output folder) is written at the end, each file atomically,
so a summary on disk always describes one whole nightly.

    summary = run_nightly(Path("scenarios"), Path("runs/nightly"), tags=["nightly"])
"""

from __future__ import annotations

import logging
import math
import sys
import time
import traceback
import xml.etree.ElementTree as ET
from contextlib import contextmanager
from dataclasses import dataclass, field
from datetime import datetime, timezone
from importlib import metadata
from pathlib import Path

from ..config.errors import InputError, warn
from ..config.scenario import Scenario, load_scenario
from ..config.timeutil import iso_utc
from ..orekit import runtime
from ..planners.adapters import PlanResult, check_planner
from ..runs.folder import DamagedRun, check_plain_name, load_run
from ..runs.pipeline import run_scenario
from ..runs.progress import Progress
from ..runs.replay import check_scenario, run_key
from ..runs.storage import write_bytes_atomic, write_json_atomic, write_text_atomic
from . import baseline

SUMMARY_MD = "summary.md"
SUMMARY_XML = "summary.junit.xml"
SUMMARY_JSON = "summary.json"


@dataclass
class Selected:
    path: Path
    scenario: Scenario
    base: Path
    plan: PlanResult | None = None  # when checking the planner meant solving it

    @property
    def sat_days(self) -> float:
        s = self.scenario
        return len(s.fleet.members()) * len(s.truth.density) * s.duration_days


def _in_file(path: Path, exc: InputError) -> InputError:
    """The same error, naming the scenario file: a nightly reads many."""
    where = exc.field if exc.field == str(path) else f"{path}: {exc.field}"
    return InputError(where, exc.problem, exc.fix)


def select(directory: Path, tags: list[str] | None = None, *,
           allow_large: bool = False) -> list[Selected]:
    """Every scenario YAML in `directory` (not recursive), checked as `dragval validate` would,
    keeping those with one of `tags` (all when None). Any bad file stops the nightly before
    anything is computed: a half-run nightly would hide it among the results."""
    directory = Path(directory)
    if not directory.is_dir():
        raise InputError("SCENARIO_DIR", f"'{directory}' is not a folder",
                         "give the folder holding the scenario YAML files")
    chosen: list[Selected] = []
    for path in sorted(p for p in directory.iterdir() if p.suffix in (".yaml", ".yml")):
        try:
            scenario, base = load_scenario(path)
            if scenario.monte_carlo is not None or scenario.operations is not None:
                if tags is None or set(tags) & set(scenario.tags):
                    # a nightly compares one deterministic run with its baseline
                    warn(f"{path.name}: skipped (an ensemble or a closed loop: `dragval tables "
                         "robustness` / `closed-loop` regenerate those)")
                continue
            if tags is None or set(tags) & set(scenario.tags):
                check_plain_name(scenario.name, "name")
                plan = check_planner(scenario)
                check_scenario(scenario, base, allow_large=allow_large)
                chosen.append(Selected(path, scenario, base, plan))
        except InputError as exc:
            raise _in_file(path, exc) from None
    names: dict[str, Path] = {}
    for item in chosen:
        if item.scenario.name in names:
            raise InputError(f"{item.path}: name", f"'{item.scenario.name}' is also the name in "
                             f"{names[item.scenario.name]}", "give every scenario its own name: "
                             "it names the run folder and the baseline")
        names[item.scenario.name] = item.path
    if not chosen:
        wanted = f" tagged {' or '.join(tags)}" if tags else ""
        raise InputError("SCENARIO_DIR", f"'{directory}' has no scenario{wanted}",
                         "check the folder and --tag")
    return chosen


@dataclass
class Result:
    name: str
    file: str
    run_dir: str
    run: str  # cached | computed | resumed | error
    cache_key: str
    checks: list[baseline.Check] = field(default_factory=list)
    error: str | None = None
    sat_days_computed: float = 0.0
    sat_days_resumed: float = 0.0
    wall_s: float = 0.0
    comparison: dict = field(default_factory=dict)  # case -> metrics.json's `comparison`

    @property
    def verdict(self) -> str:
        if self.error is not None:
            return "error"
        if any(c.failed for c in self.checks):
            return "fail"
        return "new" if all(c.status == "new" for c in self.checks) else "pass"


class _Progress:
    """One progress over the whole nightly: scenarios done in the label, satellite-days in the
    count; cached scenarios and resumed satellites count as done, not towards the rate."""

    def __init__(self, items: list[Selected]):
        self.count = len(items)
        self.done = 0
        self.before = 0.0  # satellite-days of the scenarios already through
        self.fresh = True  # the next report is a scenario's first: its resumed work
        self.reporter = Progress(self._label(), total=sum(i.sat_days for i in items))

    def _label(self) -> str:
        return f"nightly {self.done}/{self.count} scenarios"

    def within(self, done: float, total: float) -> None:
        if self.fresh:
            self.fresh = False
            self.reporter.skip_to(self.before + done)
        else:
            self.reporter(self.before + done, self.reporter.pace.total)

    def finished(self, item: Selected) -> None:
        self.done += 1
        self.before += item.sat_days
        self.fresh = True
        self.reporter.set_label(self._label())
        self.reporter.skip_to(self.before)

    def close(self) -> None:
        self.reporter.close()


def _finished_run(out: Path):
    try:
        return load_run(out)
    except DamagedRun as exc:
        warn(f"{exc.problem}: recomputing it")
        return None
    except InputError:
        return None  # nothing there yet: only a whole result can be a cache hit


def _run_one(item: Selected, out: Path, entries: dict[str, baseline.Entry], threads: int | None,
             executor, progress: _Progress, allow_large: bool) -> Result:
    scenario = item.scenario
    run_dir = out / scenario.name  # a plain name: select() checked it
    key = run_key(scenario, item.base)
    result = Result(scenario.name, str(item.path), str(run_dir), "cached", key.text())
    wall0 = time.perf_counter()
    try:
        run = _finished_run(run_dir)
        if run is None or not key.same_scenario_run(run.key):
            run_scenario(scenario, item.base, run_dir, progress=progress.within, threads=threads,
                         executor=executor, allow_large=allow_large, plan=item.plan)
            run = load_run(run_dir)
            result.sat_days_computed = run.manifest["sat_days_computed"]
            result.sat_days_resumed = run.manifest["sat_days_resumed"]
            result.run = "resumed" if result.sat_days_resumed else "computed"
        result.checks = baseline.compare(baseline.flat_metrics(run.metrics), entries)
        result.comparison = {case: m["comparison"] for case, m in run.metrics.items()
                             if isinstance(m, dict) and "comparison" in m}
    except InputError as exc:
        raise _in_file(item.path, exc) from None
    except Exception as exc:  # one broken scenario must not hide the others' results
        traceback.print_exc(file=sys.stderr)
        result.run = "error"
        result.error = f"{type(exc).__name__}: {exc}".splitlines()[0]
    result.wall_s = time.perf_counter() - wall0
    return result


@contextmanager
def _quiet(name: str):
    # Some library puts a handler on the root logger, so distributed's INFO chatter (each
    # worker starting and stopping) would otherwise fill the nightly log.
    logger = logging.getLogger(name)
    level = logger.level
    logger.setLevel(logging.WARNING)
    try:
        yield
    finally:
        logger.setLevel(level)


@contextmanager
def dask_client(address: str | None):
    """A distributed.Client for `--dask`: a scheduler address, or `local` for a cluster on
    this machine; None gives None (local threads)."""
    if address is None:
        yield None
        return
    from distributed import Client, LocalCluster

    if address == "local":
        # Processes, because each worker needs its own JVM. Everything on loopback: the
        # scheduler's HTTP server (health routes, no dashboard) takes a free port there rather
        # than 8787, which another engineer's cluster may hold.
        with _quiet("distributed"), LocalCluster(
                n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                dashboard_address="127.0.0.1:0", scheduler_kwargs={"dashboard": False}) as cluster, \
                Client(cluster) as client:
            yield client
        return
    try:
        client = Client(address, timeout="10s")
    except (OSError, TimeoutError, ValueError) as exc:
        raise InputError("--dask", f"cannot reach a Dask scheduler at '{address}' ({exc})",
                         "give the address of a running scheduler, or 'local'") from None
    with client:
        yield client


def run_nightly(directory: Path, out: Path, *, tags: list[str] | None = None,
                baselines: Path = baseline.DEFAULT_DIR, dask: str | None = None,
                threads: int | None = None, allow_large: bool = False) -> dict:
    """Run the selected scenarios into `out/<name>/`, compare them with their baselines and
    write the summary files into `out`; returns the summary (what summary.json holds)."""
    started = datetime.now(timezone.utc)
    items = select(directory, tags, allow_large=allow_large)
    # read before computing anything: a malformed baseline should not cost a night's runs
    entries = {i.scenario.name: baseline.load(baseline.path_for(baselines, i.scenario.name))
               for i in items}
    out = Path(out)
    results = []
    with dask_client(dask) as executor:
        progress = _Progress(items)
        try:
            for item in items:
                results.append(_run_one(item, out, entries[item.scenario.name], threads,
                                        executor, progress, allow_large))
                progress.finished(item)
        finally:
            progress.close()
    failed = [r for r in results if r.verdict in ("fail", "error")]
    summary = {
        "verdict": "fail" if failed else "pass",
        "exit_status": 1 if failed else 0,
        "started_utc": iso_utc(started),
        "finished_utc": iso_utc(datetime.now(timezone.utc)),
        "scenario_dir": str(directory),
        "tags": tags,
        "out": str(out),
        "baselines": str(baselines),
        "executor": f"dask {dask}" if dask else f"threads ({threads or 'per scenario'})",
        "dragval_version": metadata.version("dragval"),
        "runtime": runtime.start().as_dict(),
        "scenarios": [_result_dict(r) for r in results],
    }
    write_summary(out, summary)
    return summary


def _result_dict(r: Result) -> dict:
    return {
        "name": r.name, "file": r.file, "run_dir": r.run_dir, "run": r.run, "verdict": r.verdict,
        "cache_key": r.cache_key, "error": r.error, "wall_s": r.wall_s,
        "sat_days_computed": r.sat_days_computed, "sat_days_resumed": r.sat_days_resumed,
        "comparison": r.comparison,
        "counts": {s: sum(c.status == s for c in r.checks)
                   for s in ("ok", "new", "regression", "missing")},
        "metrics": [{"metric": c.metric, "status": c.status, "value": c.value,
                     "baseline": c.baseline, "drift": c.drift, "tolerance": c.tolerance,
                     "why": c.why, "failure": c.describe() if c.failed else None}
                    for c in r.checks],
    }


# --- summary writers: each renders the summary dict, so the three files cannot disagree ---

def write_summary(out: Path, summary: dict) -> None:
    write_text_atomic(out / SUMMARY_MD, markdown(summary))
    write_bytes_atomic(out / SUMMARY_XML, junit_xml(summary))
    # last: the JSON is what tools read, so it appears only beside the other two
    write_json_atomic(out / SUMMARY_JSON, summary)


def _num(x: float | None, spec: str = ".10g") -> str:
    if x is None:
        return "—"
    return "NaN" if math.isnan(x) else format(x, spec)


def _cell(text) -> str:
    return str(text if text is not None else "").replace("|", "\\|").replace("\n", " ")


def markdown(summary: dict) -> str:
    rt = summary["runtime"]
    lines = [
        f"# Nightly validation: {summary['verdict'].upper()}",
        "",
        f"{summary['started_utc']} → {summary['finished_utc']}; dragval "
        f"{summary['dragval_version']}, Orekit {rt['orekit_version']}, Java {rt['java_version']}, "
        f"data {rt['data_fingerprint']}; scenarios from `{summary['scenario_dir']}`"
        + (f" tagged {', '.join(summary['tags'])}" if summary["tags"] else "")
        + f"; baselines from `{summary['baselines']}`; {summary['executor']}.",
        "",
        "A metric passes when |run − baseline| ≤ tolerance; *new* metrics have no baseline yet "
        "(accept one with `dragval baseline accept RUN_DIR`), *missing* ones are in the baseline "
        "but not in the run.",
        "",
        "| scenario | run | verdict | ok | new | regression | missing | sat-days computed | "
        "sat-days resumed | wall s |",
        "|---|---|---|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for s in summary["scenarios"]:
        n = s["counts"]
        lines.append(f"| {s['name']} | {s['run']} | **{s['verdict']}** | {n['ok']} | {n['new']} | "
                     f"{n['regression']} | {n['missing']} | {s['sat_days_computed']:g} | "
                     f"{s['sat_days_resumed']:g} | {s['wall_s']:.1f} |")
    for s in summary["scenarios"]:
        lines += ["", f"## {s['name']}: {s['verdict']}", "",
                  f"`{s['file']}` → `{s['run_dir']}`", ""]
        if s["error"]:
            lines += [f"Run failed: {_cell(s['error'])}", ""]
        lines += _comparison_table(s.get("comparison") or {})
        lines += ["| metric | value | baseline | drift | tolerance | status | why |",
                  "|---|---:|---:|---:|---:|---|---|"]
        for m in s["metrics"]:
            status = f"**{m['status']}**" if m["failure"] else m["status"]
            lines.append(f"| `{m['metric']}` | {_num(m['value'])} | {_num(m['baseline'])} | "
                         f"{_num(m['drift'], '+.3g')} | {_num(m['tolerance'], '.3g')} | {status} | "
                         f"{_cell(m['why'])} |")
    return "\n".join(lines) + "\n"


# the columns of the planned-beside-achieved table: metrics.json key, heading
_SIDES = (("utility_deg_days", "utility deg·d"), ("final_error_max_deg", "final error max deg"),
          ("final_error_rms_deg", "final error rms deg"),
          ("time_to_target_days", "on target after d"), ("altitude_spent_km", "altitude spent km"))


def _comparison_table(comparison: dict) -> list[str]:
    """Planned beside achieved per case (runs.comparison.case_metrics), '—' where a side has
    no number (no plan, no target, never on target)."""
    if not comparison:
        return []
    lines = ["| case | target deg | window d | side | " + " | ".join(h for _, h in _SIDES) + " |",
             "|---|---:|---:|---|" + "---:|" * len(_SIDES)]
    for case, c in comparison.items():
        for side in ("planned", "achieved"):
            if side == "planned" and not c.get("has_plan"):
                continue
            values = c.get(side, {})
            lines.append(f"| {case} | {_num(c.get('target_deg'), 'g')} | "
                         f"{_num(c.get('window_days'), 'g')} | {side} | "
                         + " | ".join(_num(values.get(k), ".6g") for k, _ in _SIDES) + " |")
    return lines + [""]


def junit_xml(summary: dict) -> bytes:
    """One testsuite per scenario, one testcase per metric (new ones skipped: nothing to check
    yet), plus a `run` testcase holding the error when the run itself failed."""
    root = ET.Element("testsuites", name="dragval nightly")
    totals = dict.fromkeys(("tests", "failures", "errors", "skipped"), 0)
    for s in summary["scenarios"]:
        suite = ET.SubElement(root, "testsuite", name=s["name"], time=f"{s['wall_s']:.3f}",
                              timestamp=summary["started_utc"])
        props = ET.SubElement(suite, "properties")
        for key in ("file", "run_dir", "run", "cache_key"):
            ET.SubElement(props, "property", name=key, value=str(s[key]))
        counts = dict.fromkeys(totals, 0)
        if s["error"]:
            case = ET.SubElement(suite, "testcase", classname=f"nightly.{s['name']}", name="run")
            ET.SubElement(case, "error", message=s["error"], type="run")
            counts["tests"] += 1
            counts["errors"] += 1
        for m in s["metrics"]:
            case = ET.SubElement(suite, "testcase", classname=f"nightly.{s['name']}",
                                 name=m["metric"])
            counts["tests"] += 1
            if m["failure"]:
                ET.SubElement(case, "failure", message=m["failure"], type=m["status"])
                counts["failures"] += 1
            elif m["status"] == "new":
                ET.SubElement(case, "skipped", message="no baseline yet")
                counts["skipped"] += 1
        for key, value in counts.items():
            suite.set(key, str(value))
            totals[key] += value
    for key, value in totals.items():
        root.set(key, str(value))
    ET.indent(root)
    return ET.tostring(root, encoding="utf-8", xml_declaration=True) + b"\n"

