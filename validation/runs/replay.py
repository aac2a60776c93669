"""Replay a scenario's drag schedule for the whole fleet in Orekit.

Library API (a notebook calls these directly; the CLI is a thin layer over them):

    scenario, base = load_scenario("scenarios/demo.yaml")
    run_dir = replay(scenario, base, out=Path("runs/demo"))
    run = load_run(run_dir)          # trajectories, manifest, metrics
"""

from __future__ import annotations

import json
import platform
import threading
import time
from dataclasses import dataclass
from datetime import datetime, timezone
from importlib import metadata
from pathlib import Path
from typing import Callable

import numpy as np
import pandas as pd

from ..config.errors import InputError, warn
from ..config.provenance import code_digest
from ..config.scenario import PlannerSchedule, Scenario
from ..config.schedule import AreaProfile, resolve_profiles
from ..config.timeutil import iso_utc, to_absolute_date, utc_timestamps
from ..orekit import runtime
from ..orekit.atmosphere import build_atmosphere
from ..orekit.forces import Environment, environment
from ..orekit.propagation import build_propagator, initial_orbit
from ..orekit.sampling import COLUMNS, make_sampler, sampler_values
from ..orekit.space_weather import WeatherGrid, check_coverage, weather_grid, weather_jumps
from ..orekit.spec import DensitySpec
from .figures import import_matplotlib
from .folder import (
    MANIFEST,
    PLANNED_TRAJECTORY,
    RESOLVED,
    RUN_FILES,
    TRAJECTORIES,
    PartialRun,
    RunKey,
    RunLock,
    check_out,
    write_comparison,
)
from .progress import interruptible_result, worker_pool
from .size import check_resources, samples_per_satellite
from .specs import (
    check_initial_states,
    density_specs,
    force_model_spec,
    member_orbit,
    spacecraft_spec,
)
from .storage import (
    read_parquet_pieces,
    write_json_atomic,
    write_parquet_atomic,
    write_parquet_atomic_behind,
    write_yaml_atomic,
)


def check_scenario(scenario: Scenario, base: Path, intervals=None, *,
                   allow_large: bool = False) -> list[AreaProfile]:
    """Every check a run makes before propagating, including those that need Orekit data."""
    check_resources(scenario, allow_large)
    profiles = resolve_profiles(scenario, base, intervals)
    runtime.start()
    check_initial_states(scenario, base)
    for k, density in enumerate(density_specs(scenario, base)):
        check_coverage(density, scenario.epoch_utc, scenario.end_utc, f"truth.density[{k}]")
    return profiles


def run_key(scenario: Scenario, base: Path, intervals=None) -> RunKey:
    """What a result depends on: the resolved scenario (and a schedule that replaces its own),
    the contents of the files it names (read from its folder `base`), the code, the Orekit data
    and which Java helpers propagate."""
    import hashlib

    from ..config.scenario import input_file

    rt = runtime.start()
    schedule = inputs = None
    if intervals is not None:
        text = json.dumps([iv.model_dump(mode="json") for iv in intervals], sort_keys=True)
        schedule = hashlib.sha256(text.encode()).hexdigest()[:16]
    files = scenario.input_files()
    if files:
        digest = hashlib.sha256()
        for field, name in sorted(files.items()):
            digest.update(f"{field}\0{name}\0".encode())
            digest.update(input_file(name, base, field, "input").read_bytes())
        inputs = digest.hexdigest()[:16]
    return RunKey(scenario_digest=scenario.digest(), dragval_version=metadata.version("dragval"),
                  code_digest=code_digest(), orekit_version=rt.orekit_version,
                  data_fingerprint=rt.data_fingerprint,
                  helpers="java" if rt.compiled_helpers else "none", schedule_digest=schedule,
                  inputs_digest=inputs)


def _table(values: np.ndarray, scenario: Scenario, case: str, sat_index: int, name: str,
           profile: AreaProfile) -> pd.DataFrame:
    col = {c: values[:, k] for k, c in enumerate(COLUMNS)}
    deg = np.degrees
    return pd.DataFrame({
        "time_utc": pd.to_datetime(utc_timestamps(scenario.epoch_utc, col["elapsed_s"],
                                                  col["utc_minus_tai_s"])).tz_localize("UTC"),
        "elapsed_s": col["elapsed_s"],
        "case": case,
        "satellite": name,
        "sat_index": np.int32(sat_index),
        "x_m": col["x_m"], "y_m": col["y_m"], "z_m": col["z_m"],
        "vx_m_s": col["vx_m_s"], "vy_m_s": col["vy_m_s"], "vz_m_s": col["vz_m_s"],
        "altitude_km": col["altitude_m"] / 1e3,
        "sma_km": col["sma_m"] / 1e3,
        "sma_mean_km": col["sma_mean_m"] / 1e3,
        "ecc": col["ecc"],
        "inc_deg": deg(col["inc_rad"]),
        "raan_deg": np.mod(deg(col["raan_rad"]), 360.0),
        "arglat_osc_deg": np.mod(deg(col["arglat_osc_rad"]), 360.0),
        "arglat_mean_deg": np.mod(deg(col["arglat_mean_rad"]), 360.0),
        "area_m2": profile.area_at(col["elapsed_s"]),
        "density_kg_m3": col["density_kg_m3"],
    })


def propagate_satellite(scenario: Scenario, sat_index: int, profile: AreaProfile, atmosphere,
                        env: Environment, *, step_handlers=(), on_sampler=None,
                        weather: WeatherGrid | None = None,
                        stop_altitude_m: float | None = None, density_scale: float = 1.0,
                        base: Path | None = None, initial_state=None) -> np.ndarray:
    """Propagate one fleet member over the run span; rows of `sampling.COLUMNS`.

    `atmosphere` None means no drag. `step_handlers` are extra Orekit step handlers (tests use
    them to see where integrator steps end); `on_sampler` receives the sampler before the
    propagation starts, so progress can be read while it runs. `weather` is the density model's
    grid of jumps (space_weather.weather_grid), where steps end. `stop_altitude_m` ends the propagation
    when the geodetic altitude falls through it (decay runs); the rows end there.
    `density_scale` multiplies the density the drag sees (DensitySpec.scale). `base`, the
    scenario folder, is where an initial state's OEM file is read. `initial_state` (an
    OrbitSpec or CartesianStateSpec) replaces the member's own (an ensemble's dispersed state).
    """
    with runtime.jpype_lock:
        prop, sampler, end = _propagator(scenario, sat_index, profile, atmosphere, env, step_handlers,
                                         on_sampler, weather, stop_altitude_m, density_scale,
                                         base, initial_state)
    # In parallel with the other threads: its argument's class is wrapped already and matches
    # exactly, so JPype needs no conversion hints here (runtime.jpype_lock says why that matters).
    prop.propagate(end)
    with runtime.jpype_lock:
        return sampler_values(sampler)


def _propagator(scenario: Scenario, sat_index: int, profile: AreaProfile, atmosphere,
                env: Environment, step_handlers, on_sampler, weather, stop_altitude_m,
                density_scale, base, initial_state=None):
    """propagate_satellite's propagator with its sampler and handlers, and the end date."""
    rt = runtime.start()
    epoch = to_absolute_date(scenario.epoch_utc)
    duration_s = scenario.duration_days * 86400.0
    n_rows = samples_per_satellite(scenario)
    state = initial_state if initial_state is not None else member_orbit(scenario, sat_index, base)
    orbit = initial_orbit(state, epoch, env)
    end = epoch.shiftedBy(duration_s)
    prop = build_propagator(force_model_spec(scenario.truth),
                            spacecraft_spec(scenario.spacecraft_of(sat_index)),
                            orbit, profile, atmosphere, env,
                            lambda t_s: epoch.shiftedBy(float(t_s)), end_s=duration_s,
                            density_scale=density_scale,
                            jumps=weather_jumps(weather, epoch, end) if weather else ())
    sampler = make_sampler(rt.compiled_helpers, epoch, env.inertial, env.earth, atmosphere, env.utc,
                           n_rows, scenario.truth.gravity.degree)
    prop.getMultiplexer().add(float(scenario.sample_step_s), sampler)
    for handler in step_handlers:
        prop.getMultiplexer().add(handler)
    if stop_altitude_m is not None:
        from org.orekit.propagation.events import AltitudeDetector
        from org.orekit.propagation.events.handlers import StopOnDecreasing

        prop.addEventDetector(AltitudeDetector(float(stop_altitude_m), env.earth)
                              .withHandler(StopOnDecreasing()))
    if on_sampler is not None:
        on_sampler(sampler)
    return prop, sampler, end


_process_env: dict = {}


def _shared(key, make):
    """One Environment / Atmosphere per process, shared by its threads (all thread-safe)."""
    with runtime.jpype_lock:  # building them goes through JPype too
        if key not in _process_env:
            _process_env[key] = make()
        return _process_env[key]


def _case_atmosphere(scenario: Scenario, density: DensitySpec, env: Environment):
    """One atmosphere per density case and run span, shared by the case's satellites: the
    space-weather caches are thread-safe, and the weather table covers the span."""
    start = to_absolute_date(scenario.epoch_utc)
    end = start.shiftedBy(scenario.duration_days * 86400.0)
    key = ("atm", density, scenario.epoch_utc, scenario.duration_days)
    return _shared(key, lambda: build_atmosphere(density, env.earth, sun=env.sun,
                                                 span=(start, end, env.utc)))


def shared_environment(scenario: Scenario) -> Environment:
    """The process's frame tree for the scenario's epoch (forces.environment says why one)."""
    return _shared(("env", scenario.epoch_utc), environment)


def satellite_table(scenario: Scenario, base: Path, density: DensitySpec, sat_index: int,
                    profile: AreaProfile, *, initial_state=None, on_sampler=None) -> pd.DataFrame:
    """One satellite of one density case as a trajectory table, with this process's shared
    environment and the case's shared atmosphere (no data loaded twice in a process)."""
    env = shared_environment(scenario)
    atm = _case_atmosphere(scenario, density, env)
    values = propagate_satellite(scenario, sat_index, profile, atm, env, on_sampler=on_sampler,
                                 weather=weather_grid(density), density_scale=density.scale,
                                 base=Path(base), initial_state=initial_state)
    name = scenario.fleet.members()[sat_index].name
    return _table(values, scenario, density.label, sat_index, name, profile)


def compute_piece(scenario_doc: dict, base: str, case: str, sat_index: int,
                  intervals: list | None = None, adjust=None) -> pd.DataFrame:
    """One satellite of one density case as a trajectory table, from plain arguments.

    This is what a remote worker (Dask) runs: it starts its own JVM and rebuilds everything
    from the resolved scenario, so it gives the same bits as the local threads. `adjust`
    (picklable) maps (scenario, sat_index, profile, base) to the (profile, initial state or
    None) to fly instead: an ensemble member's dispersions.
    """
    scenario = Scenario.model_validate(scenario_doc)
    profiles = resolve_profiles(scenario, Path(base), intervals)
    runtime.start()
    density = next(d for d in density_specs(scenario, Path(base)) if d.label == case)
    profile, state = profiles[sat_index], None
    if adjust is not None:
        profile, state = adjust(scenario, sat_index, profile, Path(base))
    return satellite_table(scenario, Path(base), density, sat_index, profile, initial_state=state)


@dataclass
class _Task:
    case: str
    density: DensitySpec
    sat_index: int
    name: str
    piece: str


class _Progress:
    """Satellite-days done, read from the samplers' row counters (no Python in the hot loop)."""

    def __init__(self, total_sat_days: float, step_s: float, callback):
        self.total = total_sat_days
        self.step_days = step_s / 86400.0
        self.callback = callback
        self.done_days = 0.0
        self.running: dict[str, object] = {}
        self.lock = threading.Lock()

    def report(self):
        with self.lock:
            live = sum(max(s.size() - 1, 0) for s in self.running.values()) * self.step_days
            value = min(self.done_days + live, self.total)
        if self.callback:
            self.callback(value, self.total)


def replay(scenario: Scenario, base: Path, out: Path, *,
           progress: Callable[[float, float], None] | None = None,
           on_piece: Callable[[pd.DataFrame], None] | None = None,
           threads: int | None = None, executor=None, intervals=None,
           extra_tables: dict[str, pd.DataFrame] | None = None,
           allow_large: bool = False) -> Path:
    """Propagate every satellite in every density case and write the run folder `out`.

    `progress(done_sat_days, total_sat_days)` is called about twice a second; `on_piece(frame)`
    with each satellite's finished trajectory table (same columns as trajectories.parquet), from
    a worker thread, so a viewer can stream the fleet while it is being replayed.

    `executor`: anything with `submit(fn, *args)` returning futures (a Dask `Client`, a
    `ProcessPoolExecutor`); satellites then run there via `compute_piece` instead of in local
    threads, and progress advances per finished satellite.

    `out` must be new, empty or this scenario's run folder (folder.check_out); it is locked
    while this process writes it. A run beyond MAX_ROWS needs `allow_large`.
    """
    out = Path(out)
    if isinstance(scenario.schedule, PlannerSchedule) and intervals is None:
        # its own schedule is empty: flown as it is, every satellite would stay at nominal area
        raise InputError("schedule", "is {kind: planner}: replay needs the planned intervals",
                         "call run_scenario (it plans, then replays) or pass intervals=")
    check_out(out, scenario.name)
    profiles = check_scenario(scenario, base, intervals, allow_large=allow_large)
    with RunLock(out):
        staging = PartialRun(out, run_key(scenario, base, intervals), scenario.name)
        tasks = [_Task(d.label, d, k, m.name, f"{d.label}__{k:04d}")
                 for d in density_specs(scenario, base) for k, m in enumerate(scenario.fleet.members())]
        todo = _unfinished(staging, tasks, samples_per_satellite(scenario))
        started = datetime.now(timezone.utc)
        wall0 = time.perf_counter()
        workers = threads or scenario.execution.threads
        _propagate(scenario, base, staging, tasks, todo, profiles, progress=progress,
                   on_piece=on_piece, workers=workers, executor=executor, intervals=intervals)
        timing = {"started_utc": iso_utc(started), "wall_s": time.perf_counter() - wall0,
                  "threads": workers}
        _assemble(scenario, staging, tasks, len(todo), timing, extra_tables or {})
        return staging.commit()


def _unfinished(staging: PartialRun, tasks: list[_Task], rows: int) -> list[_Task]:
    """The tasks without a sound finished piece. A piece that does not load or is not the
    satellite its name says (truncated, garbage, copied) is deleted and recomputed."""
    done = staging.finished_pieces()
    damaged = [t for t in tasks if t.piece in done and not _sound_piece(staging.piece(t.piece), t, rows)]
    for t in damaged:
        staging.piece(t.piece).unlink()
    if damaged:
        warn(f"{len(damaged)} damaged piece(s) in '{staging.dir}' (e.g. {damaged[0].piece}) "
             "are recomputed")
    return [t for t in tasks if t.piece not in done or t in damaged]


def _sound_piece(path: Path, task: _Task, rows: int) -> bool:
    try:
        frame = pd.read_parquet(path)
        return (len(frame) == rows and bool((frame["case"] == task.case).all())
                and bool((frame["sat_index"] == task.sat_index).all())
                and bool((frame["satellite"] == task.name).all()))
    except Exception:  # pyarrow raises several kinds for a damaged file
        return False


def _import_figures() -> None:
    """The figures' imports (~0.4 s in a fresh process) while Java propagates and Python only
    waits; then out of the cyclic collector's sight, or JPype's collection after every Java one
    walks matplotlib's objects for the rest of the run (6 s of CPU over the 105 x 71-day
    replay)."""
    import_matplotlib()
    runtime.freeze_python_heap()


def _propagate(scenario: Scenario, base: Path, staging: PartialRun, tasks: list[_Task],
               todo: list[_Task], profiles: list[AreaProfile], *, progress, on_piece, workers: int,
               executor, intervals) -> None:
    """Run the unfinished tasks, locally on `workers` threads or on `executor`; each finished
    satellite is written to its piece at once."""
    # One frame tree per epoch (forces.environment): its interpolation grid is anchored at the
    # epoch whatever ran before in this process, the same as on a fresh Dask worker.
    env = shared_environment(scenario)
    tracker = _Progress(len(tasks) * scenario.duration_days, scenario.sample_step_s, progress)
    tracker.done_days = (len(tasks) - len(todo)) * scenario.duration_days
    for density in density_specs(scenario, base):  # built here, once, before the threads start
        _case_atmosphere(scenario, density, env)

    def finish(task: _Task, frame: pd.DataFrame) -> None:
        write_parquet_atomic(staging.piece(task.piece), frame)
        if on_piece is not None:
            on_piece(frame)
        with tracker.lock:
            tracker.running.pop(task.piece, None)
            tracker.done_days += scenario.duration_days

    def work(task: _Task) -> None:
        def track(sampler):
            with tracker.lock:
                tracker.running[task.piece] = sampler

        finish(task, satellite_table(scenario, base, task.density, task.sat_index,
                                     profiles[task.sat_index], on_sampler=track))

    stop = threading.Event()

    def poll():
        tracker.report()  # at once: the resumed work, before any is computed, is the baseline
        while not stop.wait(0.5):
            tracker.report()

    poller = threading.Thread(target=poll, daemon=True)
    poller.start()
    threading.Thread(target=_import_figures, name="dragval-import", daemon=True).start()
    try:
        if executor is None:
            with worker_pool(workers, "dragval-prop") as pool:
                for future in [pool.submit(work, t) for t in todo]:
                    interruptible_result(future)
        else:
            doc = scenario.resolved_dict()
            futures = [(t, executor.submit(compute_piece, doc, str(base), t.case, t.sat_index,
                                           intervals))
                       for t in todo]
            for task, future in futures:
                finish(task, future.result())
    finally:
        stop.set()
        poller.join()
    tracker.report()


def manifest_head(scenario: Scenario, staging: PartialRun, rt, timing: dict) -> dict:
    """What every manifest.json starts with (a replay's, an ensemble's): versions, the run key,
    the host, the timings and what was flown."""
    return {
        "dragval_version": metadata.version("dragval"),
        "scenario": scenario.name,
        "scenario_digest": scenario.digest(),
        "cache_key": staging.key.text(),
        "run_key": staging.key.as_dict(),
        "runtime": rt.as_dict(),
        "python": platform.python_version(),
        "host": {"machine": platform.machine(), "cpus": __import__("os").cpu_count()},
        **timing,
        "finished_utc": iso_utc(datetime.now(timezone.utc)),
        "cases": [d.label for d in scenario.truth.density],
        "satellites": [m.name for m in scenario.fleet.members()],
    }


def _assemble(scenario: Scenario, staging: PartialRun, tasks: list[_Task], computed: int,
              timing: dict, extra_tables: dict[str, pd.DataFrame]) -> None:
    """Write the run folder's files into the staging result folder from the finished pieces."""
    rt = runtime.start()
    result = staging.start_result()
    traj = read_parquet_pieces([staging.piece(t.piece) for t in tasks])
    # the largest file is written while the comparison and the figures are computed (~0.7 s
    # of a 105 x 71-day run's serial end)
    wait_trajectories = write_parquet_atomic_behind(result / TRAJECTORIES, traj)
    try:
        write_yaml_atomic(result / RESOLVED, scenario.resolved_dict())
        for name, table in extra_tables.items():
            if name not in RUN_FILES:  # the next run would take the folder for a user's
                raise ValueError(f"{name} is not a run-folder file name (folder.RUN_FILES)")
            write_parquet_atomic(result / name, table)
        write_comparison(result, traj, scenario, extra_tables.get(PLANNED_TRAJECTORY))
    finally:
        wait_trajectories()  # never leave a writer behind in the staging folder
    days = scenario.duration_days
    wall_s = timing["wall_s"]
    write_json_atomic(result / MANIFEST, {
        **manifest_head(scenario, staging, rt, timing),
        "sample_step_s": scenario.sample_step_s,
        "rows": int(len(traj)),
        "sat_days_total": len(tasks) * days,
        "sat_days_computed": computed * days,
        "sat_days_resumed": (len(tasks) - computed) * days,
        "ms_per_sat_day_wall": 1e3 * wall_s / (computed * days) if computed else None,
        "sampler": "java" if rt.compiled_helpers else "python",
        "jvm_helpers": bool(rt.compiled_helpers),
    })
