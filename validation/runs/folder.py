"""The run folder: its file names, its key, its owner, and loading it back.

The contract every writer obeys (README, "Run folders"):

* a run writes only inside folders it created: `<out>/`, its staging folder `<out>.partial/` and
  the lock file `.<out>.lock` beside them;
* an `--out` that exists is used only when it is a dragval run folder of the same scenario
  (every file in it has a name dragval writes); anything else is refused before any work;
* run names are plain file names; one process writes a run folder at a time (`RunLock`);
* a result that fails to load is recomputed, with one warning line.

An ensemble's run folder (validation.ensemble) holds ENSEMBLE_WRITTEN instead of trajectories
(load_run refuses it as incomplete); its figures/ holds ENSEMBLE_FIGURE names.
"""

from __future__ import annotations

import dataclasses
import errno
import fcntl
import json
import os
import re
import stat
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from ..config.errors import InputError, warn
from .figures import FIGURES_DIR, is_figure_name
from .storage import TMP_NAME as _TMP
from .storage import write_json_atomic

if TYPE_CHECKING:  # imported where frames are read: the run-folder check (check_out) needs none,
    import pandas as pd  # and the CLI makes it before the JVM boots (cli._checked)

TRAJECTORIES = "trajectories.parquet"
METRICS = "metrics.json"
RESOLVED = "scenario.resolved.yaml"
MANIFEST = "manifest.json"
PLANNED_SCHEDULE = "planned_schedule.parquet"
PLANNED_TRAJECTORY = "planned_trajectory.parquet"
VIEW = "view.rrd"
COMPARISON = "comparison.parquet"  # planned beside achieved separations, per case and pair
COMPARISON_CSV = "comparison.csv"  # the summary per case (runs.comparison.SUMMARY_COLUMNS)
COMPARISON_MD = "comparison.md"

# An ensemble's run folder (validation.ensemble): its scores per member instead of trajectories
ENSEMBLE = "ensemble.parquet"  # per member x case x satellite: dispersed inputs and scores
ENSEMBLE_SERIES = "ensemble_series.parquet"  # per member: separations and altitude every 6 h
ENSEMBLE_MD = "ensemble.md"  # percentiles and the probability of meeting the target

# A closed loop's (validation.operations): every replan, and the schedule the loop commanded
REPLANS = "replans.parquet"  # per replan: snapshot, density scale, verdict, plan (REPLAN_COLUMNS)
FLOWN_SCHEDULE = "flown_schedule.parquet"  # per case: satellite, start_utc, end_utc, area_m2

REQUIRED = (TRAJECTORIES, METRICS, RESOLVED, MANIFEST)  # what load_run needs (any version's)
WRITTEN = REQUIRED + (COMPARISON, COMPARISON_CSV, COMPARISON_MD)  # what every run commits
ENSEMBLE_WRITTEN = (ENSEMBLE, ENSEMBLE_SERIES, ENSEMBLE_MD, RESOLVED, MANIFEST)  # every ensemble
CLOSED_LOOP_WRITTEN = WRITTEN + (REPLANS, FLOWN_SCHEDULE)  # every closed-loop run
CLOSED_LOOP_ENSEMBLE_WRITTEN = ENSEMBLE_WRITTEN + (REPLANS,)  # every closed-loop ensemble
RUN_FILES = frozenset(WRITTEN + ENSEMBLE_WRITTEN + CLOSED_LOOP_WRITTEN
                      + (PLANNED_SCHEDULE, PLANNED_TRAJECTORY, VIEW))
FIGURES = FIGURES_DIR  # the one subfolder: PNGs of runs.figures (planned beside achieved)
# and of an ensemble (validation.ensemble.outputs): fan charts and the final-error histogram
ENSEMBLE_FIGURE = re.compile(
    r"^(?:fan_(?:separations|altitude)|hist_final_error)_[a-z0-9_-]{1,60}\.png$")

# storage.write_*_atomic stages `<dir>/.<name>.<random>.tmp`; a SIGKILL can leave one behind.
_PLAIN = re.compile(r"^[A-Za-z0-9_][A-Za-z0-9_.-]{0,99}$")
_RESERVED_SUFFIXES = (".partial", ".lock", ".tmp")


def is_tmp_of(name: str, allowed: frozenset[str] | set[str]) -> bool:
    """Whether `name` is an atomic writer's temporary file for one of the `allowed` names."""
    m = _TMP.match(name)
    return bool(m) and m.group("name") in allowed


def check_plain_name(name: str, field: str) -> str:
    """A run name is a plain file name: no path separators, not `.` or `..`, not hidden, and not
    one of the names dragval gives its own staging files."""
    if not _PLAIN.match(name) or name.endswith(_RESERVED_SUFFIXES):
        raise InputError(field, f"{name!r:.60} is not a plain file name",
                         "use letters, digits and ._- (not starting with '.' or '-', at most 100 "
                         "characters, not ending in .partial/.lock/.tmp)")
    return name


def default_out(scenario_name: str) -> Path:
    return Path("runs") / check_plain_name(scenario_name, "name")


def check_out(out: Path, scenario_name: str) -> None:
    """Refuse `out` unless it is new, empty, or a dragval run folder of scenario `scenario_name`;
    its staging folder, when there, must hold only what dragval writes. Nothing is written."""
    out = Path(out)
    check_plain_name(scenario_name, "name")
    check_plain_name(out.name, "--out")
    fix = "give a new folder, or the run folder of this scenario"
    above = next((p for p in out.absolute().parents if p.exists() or p.is_symlink()), None)
    if above is not None and not above.is_dir():
        raise InputError("--out", f"'{out}' cannot be made: '{above}' is not a folder", fix)
    if out.is_symlink() or (out.exists() and not out.is_dir()):
        raise InputError("--out", f"not a dragval run folder: '{out}' is "
                         f"{'a symbolic link' if out.is_symlink() else 'a file'}", fix)
    if out.is_dir():
        names = {p.name for p in _entries(out)}  # (empty if another writer just replaced it)
        foreign = _foreign_in_run(out)
        if foreign or (names and MANIFEST not in names):
            raise InputError("--out", f"not a dragval run folder: '{out}' holds "
                             f"{', '.join(repr(n)[1:-1] for n in foreign[:3]) or 'no manifest.json'}"
                             f"{' …' if len(foreign) > 3 else ''}", fix)
        if names:
            owner = _manifest_scenario(out)
            if owner is not None and owner != scenario_name:
                raise InputError("--out", f"'{out}' is the run folder of scenario {owner!r:.60}, "
                                 f"not of {scenario_name!r}", fix)
    staging = out.with_name(out.name + ".partial")
    if staging.is_symlink() or (staging.exists() and not staging.is_dir()):
        raise InputError("--out", f"'{staging}' is not dragval's staging folder", "move it away")
    if staging.is_dir():
        foreign = PartialRun.foreign_entries(staging)
        if foreign:
            raise InputError("--out", f"'{staging}' holds files dragval did not write "
                             f"({', '.join(foreign[:3])}{' …' if len(foreign) > 3 else ''})",
                             "move them away; dragval keeps only its own pieces there")


def _manifest_scenario(out: Path) -> str | None:
    """The scenario a run folder belongs to; None when its manifest is unreadable (a damaged
    folder of ours, recomputed)."""
    try:
        return str(json.loads((out / MANIFEST).read_text())["scenario"])
    except (OSError, ValueError, KeyError, TypeError):
        return None


# --- the key ------------------------------------------------------------------------------------

@dataclass(frozen=True)
class RunKey:
    """Everything a run's bits depend on. Stored in the manifest as its fields, compared as
    fields: two runs are interchangeable exactly when their keys are equal."""

    scenario_digest: str
    dragval_version: str
    code_digest: str
    orekit_version: str
    data_fingerprint: str
    helpers: str  # which Java helper set propagated: they change the bits ("java" | "none")
    schedule_digest: str | None = None  # a schedule replacing the scenario's own (a planner's)
    inputs_digest: str | None = None  # the files the scenario names (Scenario.input_files)

    def as_dict(self) -> dict:
        return dataclasses.asdict(self)

    @classmethod
    def from_manifest(cls, manifest: dict) -> "RunKey | None":
        fields = manifest.get("run_key")
        try:
            return cls(**fields) if isinstance(fields, dict) else None
        except TypeError:  # a manifest of another dragval version: not comparable
            return None

    def same_scenario_run(self, other: "RunKey | None") -> bool:
        """`other` is a run of this key's scenario with the same code, data and helpers. A
        planned run's key adds the planned schedule's digest; the scenario and code determine it,
        so a cache hit need not plan again to prove itself."""
        return other is not None and dataclasses.replace(other, schedule_digest=None) == \
            dataclasses.replace(self, schedule_digest=None)

    def text(self) -> str:
        """A short, stable name for reports and summaries (not parsed back)."""
        import hashlib

        blob = json.dumps(self.as_dict(), sort_keys=True).encode()
        return hashlib.sha256(blob).hexdigest()[:16]


# --- one writer per folder ----------------------------------------------------------------------

class RunLock:
    """An exclusive lock on a run folder, held while a process writes it.

    The lock is `flock` on `.<name>.lock` beside the folder, so it dies with its process (even
    by SIGKILL). The holder removes the file before unlocking; a process that opened the old
    file then finds the path gone or a new file there, and tries again.
    """

    _held: "set[RunLock]" = set()  # so an interrupted command can let go before os._exit

    def __init__(self, out: Path):
        out = Path(out)
        self.path = out.with_name(f".{out.name}.lock")
        self.out = out
        self._fd: int | None = None

    @classmethod
    def release_all(cls) -> None:
        for lock in list(cls._held):
            lock.release()

    def acquire(self) -> "RunLock":
        self.path.parent.mkdir(parents=True, exist_ok=True)
        while True:
            fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError as exc:
                os.close(fd)
                if exc.errno not in (errno.EWOULDBLOCK, errno.EAGAIN):
                    raise
                raise InputError("--out", f"'{self.out}' is being written by process "
                                 f"{self._holder()}", "wait for that run to finish, or choose "
                                 "another --out") from None
            try:
                same = os.fstat(fd).st_ino == os.stat(self.path).st_ino
            except FileNotFoundError:
                same = False
            if same:
                os.ftruncate(fd, 0)
                os.write(fd, f"{os.getpid()}\n".encode())
                self._fd = fd
                self._held.add(self)
                return self
            os.close(fd)  # the holder removed it while we waited: lock the new file

    def _holder(self) -> str:
        try:
            return self.path.read_text().strip() or "unknown"
        except OSError:
            return "unknown"

    def release(self) -> None:
        if self._fd is None:
            return
        try:
            self.path.unlink()
        except FileNotFoundError:
            pass
        os.close(self._fd)
        self._fd = None
        self._held.discard(self)

    def __enter__(self) -> "RunLock":
        return self.acquire()

    def __exit__(self, *exc) -> None:
        self.release()


# --- reading a run back -------------------------------------------------------------------------

class DamagedRun(InputError):
    """A run folder whose files exist but do not load (truncated, garbage)."""


@dataclass
class Run:
    path: Path
    trajectories: pd.DataFrame
    manifest: dict
    metrics: dict
    scenario: dict

    def case(self, label: str) -> pd.DataFrame:
        return self.trajectories[self.trajectories["case"] == label]

    @property
    def key(self) -> RunKey | None:
        return RunKey.from_manifest(self.manifest)


def load_run(path: str | Path) -> Run:
    """A finished run folder. A missing or incomplete one is an InputError; one whose files do
    not load is a DamagedRun (an InputError), which callers that own the folder recompute."""
    import yaml

    path = Path(path)
    if not path.is_dir():
        raise InputError("RUN_DIR", f"'{path}' is not a folder", "give a folder written by `dragval run`")
    missing = [n for n in REQUIRED if not (path / n).is_file()]
    if missing:
        raise InputError("RUN_DIR", f"'{path}' is incomplete (missing {', '.join(missing)})",
                         "rerun `dragval run` on the scenario; it resumes unfinished work")
    try:
        manifest = json.loads((path / MANIFEST).read_text())
        metrics = json.loads((path / METRICS).read_text())
        scenario = yaml.safe_load((path / RESOLVED).read_text())
        import pandas as pd

        trajectories = pd.read_parquet(path / TRAJECTORIES)
        if not all(isinstance(x, dict) for x in (manifest, metrics, scenario)):
            raise ValueError("not a mapping")
    except Exception as exc:  # pyarrow, json and yaml each raise their own kinds
        raise DamagedRun("RUN_DIR", f"'{path}' is damaged ({type(exc).__name__})",
                         "rerun `dragval run` on the scenario; it recomputes the folder") from None
    return Run(path, trajectories, manifest, metrics, scenario)


# --- staging ---------------------------------------------------------------------------------

class PartialRun:
    """The staging folder `<out>.partial/` of one run, keyed so that stale pieces are never reused.

    `key.json` holds the RunKey; `pieces/` one finished satellite each (kept across
    interruptions); `result/` the run folder being assembled, renamed to `<out>` by `commit`, so
    nothing else that lies in the staging folder can end up in the result. Only files of these
    names are ever deleted; anything else stops the run (folder.check_out).
    """

    KEY = "key.json"
    _OLD_KEY = "key.txt"  # dragval 0.1 staging folders
    PIECES = "pieces"
    RESULT = "result"
    REPLACED = "replaced"

    def __init__(self, out: Path, key: RunKey, scenario_name: str):
        self.out = Path(out)
        self.dir = self.out.with_name(self.out.name + ".partial")
        self.key = key
        self.scenario_name = scenario_name
        check_out(self.out, scenario_name)  # again, now that this process holds the lock
        if self.dir.is_dir() and self._stored_key() != key.as_dict():
            self._remove_ours()
        (self.dir / self.PIECES).mkdir(parents=True, exist_ok=True)
        if not (self.dir / self.KEY).exists():
            write_json_atomic(self.dir / self.KEY, key.as_dict())

    @classmethod
    def foreign_entries(cls, folder: Path) -> list[str]:
        """Entries of a staging folder that dragval did not write.

        Another process may be writing the folder meanwhile (`check_out` runs before the lock):
        an entry that vanishes while it is read (a temporary file renamed, `result/` committed)
        was dragval's, not a user's."""
        foreign = []
        for p in _entries(folder):
            kind = _kind(p)
            if kind == "file" and (p.name in (cls.KEY, cls._OLD_KEY) or is_tmp_of(p.name, {cls.KEY})):
                continue
            if kind == "dir" and p.name == cls.PIECES:
                foreign += [f"{p.name}/{q.name}" for q in _entries(p)
                            if (k := _kind(q)) is not None and (k != "file" or not cls._is_piece(q.name))]
                continue
            if kind == "dir" and p.name in (cls.RESULT, cls.REPLACED):
                foreign += [f"{p.name}/{n}" for n in _foreign_in_run(p)]
                continue
            if kind is not None:
                foreign.append(p.name)
        return sorted(repr(n)[1:-1] for n in foreign)

    @staticmethod
    def _is_piece(name: str) -> bool:
        """A finished piece (`<case>__<k>.parquet`) or the temporary file of one being written."""
        being_written = _TMP.match(name)
        if being_written:
            return being_written.group("name").endswith(".parquet")
        return name.endswith(".parquet") and not name.startswith(".")

    def _stored_key(self) -> dict | None:
        try:
            return json.loads((self.dir / self.KEY).read_text())
        except (OSError, ValueError):
            return None

    def _remove_ours(self) -> None:
        """Delete what dragval wrote in the staging folder; leave (and name) anything else."""
        _remove_files(self.dir / self.PIECES, self._is_piece)
        for sub in (self.RESULT, self.REPLACED):
            _remove_run(self.dir / sub)
        _remove_files(self.dir, lambda n: n in (self.KEY, self._OLD_KEY) or is_tmp_of(n, {self.KEY}))
        if self.dir.exists():
            warn(f"left '{self.dir}': it holds files dragval did not write")

    @property
    def result_dir(self) -> Path:
        return self.dir / self.RESULT

    def piece(self, name: str) -> Path:
        return self.dir / self.PIECES / f"{name}.parquet"

    def finished_pieces(self) -> set[str]:
        folder = self.dir / self.PIECES
        return {p.stem for p in folder.glob("*.parquet")} if folder.exists() else set()

    def unfinished(self, keys, pieces, sound, what: str) -> list:
        """The `keys` (members, cases) still to compute: those without any of their pieces
        (`pieces(key)`: the names), and those whose pieces are not `sound(key)` (truncated,
        garbage, someone else's), which are deleted, warned about in one line and recomputed."""
        done = self.finished_pieces()
        todo, damaged = [], []
        for key in keys:
            names = pieces(key)
            if not any(n in done for n in names):
                todo.append(key)
            elif not sound(key):
                damaged.append(key)
                todo.append(key)
                for n in names:
                    self.piece(n).unlink(missing_ok=True)
        if damaged:
            warn(f"{len(damaged)} damaged {what}(s) in '{self.dir}' (e.g. {what} {damaged[0]}) "
                 "are recomputed")
        return todo

    def start_result(self) -> Path:
        """An empty result folder (what an earlier, interrupted assembly left is dropped)."""
        _remove_run(self.result_dir)
        self.result_dir.mkdir(parents=True, exist_ok=True)
        return self.result_dir

    def commit(self, written: tuple[str, ...] = WRITTEN) -> Path:
        """Move the assembled run into place, replacing an older result of the same scenario;
        `written` are the files it must hold (ENSEMBLE_WRITTEN for an ensemble)."""
        missing = [n for n in written if not (self.result_dir / n).is_file()]
        if missing:  # a bug in the writer, never a user's doing: keep everything for a look
            raise RuntimeError(f"refusing to commit {self.out}: {', '.join(missing)} not written")
        check_out(self.out, self.scenario_name)  # a user may have put files there meanwhile
        replaced = self.dir / self.REPLACED
        _remove_run(replaced)
        if self.out.exists():
            os.replace(self.out, replaced)
        os.replace(self.result_dir, self.out)
        self._remove_ours()
        return self.out


def _entries(folder: Path) -> list[Path]:
    try:
        return list(folder.iterdir())
    except FileNotFoundError:
        return []


def _kind(path: Path) -> str | None:
    """"file", "dir", "other" (a symbolic link, a device...) or None when it no longer exists."""
    try:
        mode = path.lstat().st_mode
    except FileNotFoundError:
        return None
    return "file" if stat.S_ISREG(mode) else "dir" if stat.S_ISDIR(mode) else "other"


def _is_run_file(name: str) -> bool:
    return name in RUN_FILES or is_tmp_of(name, RUN_FILES)


def _is_figure(name: str) -> bool:
    if is_figure_name(name, temporary=True):
        return True
    m = _TMP.match(name)
    return bool(ENSEMBLE_FIGURE.match(m.group("name") if m else name))


def _foreign_in_run(folder: Path) -> list[str]:
    """Entries of a run folder that dragval did not write: anything but regular files of
    RUN_FILES (or their temporary files) and a FIGURES folder of figure files."""
    foreign = []
    for p in _entries(folder):
        kind = _kind(p)
        if kind == "file" and _is_run_file(p.name):
            continue
        if kind == "dir" and p.name == FIGURES:
            foreign += [f"{FIGURES}/{q.name}" for q in _entries(p)
                        if (k := _kind(q)) is not None and (k != "file" or not _is_figure(q.name))]
            continue
        if kind is not None:
            foreign.append(p.name)
    return sorted(repr(n)[1:-1] for n in foreign)


def _remove_run(folder: Path) -> None:
    """Remove what dragval writes in a run folder (its figures too), then the folder if empty."""
    _remove_files(folder / FIGURES, _is_figure)
    _remove_files(folder, _is_run_file)


def _remove_files(folder: Path, ours) -> None:
    """Remove the files `ours(name)` accepts from `folder`, then the folder if it is empty."""
    if not folder.is_dir():
        return
    for p in folder.iterdir():
        if p.is_file() and not p.is_symlink() and ours(p.name):
            p.unlink()
    try:
        folder.rmdir()
    except OSError:
        pass  # not empty: foreign files stay where they are


def load_planned(path: str | Path) -> pd.DataFrame | None:
    """A run folder's planned trajectory (planners.plan schema); None without a plan."""
    from ..planners.plan import check_planned_trajectory

    file = Path(path) / PLANNED_TRAJECTORY
    import pandas as pd

    return check_planned_trajectory(pd.read_parquet(file)) if file.is_file() else None


def write_comparison(folder: Path, trajectories: pd.DataFrame, scenario, planned: pd.DataFrame | None):
    """The run's scores into a run folder being assembled: METRICS (per case, the final
    achieved values of runs.metrics and, under `comparison`, planned beside achieved),
    COMPARISON (separations per case, pair and sample), COMPARISON_CSV and COMPARISON_MD (the
    summary per case), and FIGURES (runs.figures: planned dashed, achieved solid). A run
    without a plan gets the achieved half, and says so."""
    from . import metrics
    from .comparison import case_metrics, compare_scenario, summary_lines
    from .figures import write_figures
    from .storage import write_parquet_atomic, write_text_atomic

    comparison = compare_scenario(trajectories, scenario, planned)
    rows = {row["case"]: row for row in comparison.summary.to_dict("records")}
    write_json_atomic(folder / METRICS, {
        case: {**metrics.summary(group), "comparison": case_metrics(rows[case])}
        for case, group in trajectories.groupby("case", sort=False)})
    write_parquet_atomic(folder / COMPARISON, comparison.separations)
    write_text_atomic(folder / COMPARISON_CSV, comparison.summary.to_csv(index=False))
    lines = [f"# {scenario.name}: planned beside achieved", "",
             "Planned is the planner's own model; achieved the Orekit replay (separations of "
             "successive satellites, mean argument of latitude)." if planned is not None else
             "No plan: the schedule was given, so only the achieved half is scored.", ""]
    lines += [f"* {line}" for line in summary_lines(comparison.summary)]
    write_text_atomic(folder / COMPARISON_MD, "\n".join(lines) + "\n")
    write_figures(folder / FIGURES, comparison, trajectories, planned, prune=True)
    return comparison


def rebuild_comparison(path: Path) -> Path:
    """Write a finished run folder's scores (metrics.json and the comparison files) again from
    its own trajectories, plan and resolved scenario (a newer comparison, or files a user
    deleted), under the folder's lock."""
    from ..config.scenario import parse_scenario

    run = load_run(path)
    with RunLock(run.path):
        write_comparison(run.path, run.trajectories, parse_scenario(run.scenario), load_planned(run.path))
    return run.path
