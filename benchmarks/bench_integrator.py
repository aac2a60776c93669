"""Integrator speed/accuracy frontier for the default truth model.

    .venv/bin/python benchmarks/bench_integrator.py [--days 10] [--model nrlmsise00]

One satellite with a high-drag day, full truth model (10x10, SRP with conical shadow, Sun, Moon,
drag). For each integrator setting: steps per day, CPU time and the position error after
`--days` against a tight reference (REFERENCE: equinoctial, 1e-9 m). Integrators:
DormandPrince853, Adams-Moulton and Gragg-Bulirsch-Stoer. Writes reports/benchmarks/integrator.json.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from validation.config.scenario import parse_scenario  # noqa: E402
from validation.config.schedule import resolve_profiles  # noqa: E402
from validation.config.timeutil import to_absolute_date  # noqa: E402
from validation.orekit import (
    propagation,  # noqa: E402
    runtime,  # noqa: E402
)
from validation.orekit.atmosphere import build_atmosphere  # noqa: E402
from validation.orekit.forces import environment  # noqa: E402
from validation.orekit.propagation import integrator as make_integrator  # noqa: E402
from validation.orekit.space_weather import weather_grid  # noqa: E402
from validation.runs.replay import propagate_satellite  # noqa: E402
from validation.runs.specs import density_spec  # noqa: E402

# The space weather's step ends before 2026-12-24 (reset events only, steps across the jumps)
_OLD_WEATHER_STEP_S = {"nrlmsise00": 10800.0, "dtm2000": 10800.0, "jb2008": 3600.0}


@contextlib.contextmanager
def steps_across_weather_jumps(module):
    """Inside: the space weather's jumps integrated as before 2026-12-24, for comparisons: reset
    events on each model's old grid (3 h for CSSI's, 1 h for JB2008) and no stops before them.
    `module` is the one whose `weather_grid` the propagation calls (runs.replay, or this one)."""
    from validation.orekit import helpers as jvm_helpers
    from validation.orekit.space_weather import WeatherGrid

    def old_grid(density):
        step = _OLD_WEATHER_STEP_S.get(density.model)
        return WeatherGrid(step) if step else None

    kept = jvm_helpers.stop_at, module.weather_grid
    jvm_helpers.stop_at, module.weather_grid = (lambda *args, **kwargs: False), old_grid
    try:
        yield
    finally:
        jvm_helpers.stop_at, module.weather_grid = kept


DP853 = "dormand_prince_853"
SETTINGS = [
    (DP853, "cartesian", 1.0, 300.0), (DP853, "cartesian", 1e-3, 300.0), (DP853, "cartesian", 1e-2, 1000.0),
    (DP853, "equinoctial", 1.0, 300.0), (DP853, "equinoctial", 1e-2, 3000.0),
    (DP853, "equinoctial", 1e-3, 3000.0), (DP853, "equinoctial", 1e-4, 3000.0),
    (DP853, "equinoctial", 1e-5, 3000.0),
    (DP853, "equinoctial", 1e-6, 3000.0),
] + [("adams_moulton", "equinoctial", tol, 3000.0) for tol in (1e-3, 1e-4, 1e-5)] \
  + [("gragg_bulirsch_stoer", "equinoctial", tol, 3000.0) for tol in (1e-2, 1e-3, 1e-4, 1e-5)] \
  + [("gragg_bulirsch_stoer", "cartesian", 1e-4, 300.0), (DP853, "cartesian", 1e-5, 30.0)]
MIN_STEP_S = 1e-6  # Adams-Moulton's restarts need steps below the scenario default of 1 ms
# Converged: 0.04 m from Cartesian DP853 1e-8 m / 10 s after 71 days in the full constant-density
# model (measured 2026-12-24). The reference before it, Cartesian 1e-6 m / 30 s, was 0.6 m from
# its checks after 10 days but 91 m off after 71: its steps skipped the penumbra
# (jvm/DragvalConicalFlux.java).
REFERENCE = (DP853, "equinoctial", 1e-9, 3000.0)


HIGH_DRAG_DAY = [{"satellite": 0, "start_utc": "2014-02-12T00:00:00Z", "end_utc": "2014-02-13T00:00:00Z"}]


def doc(days, model, kind, orbit_type, tol, max_step, intervals=HIGH_DRAG_DAY, sample_step_s=86400.0):
    density = {"mode": "constant"} if model == "constant" else {"mode": "variable", "model": model}
    return {"name": "frontier", "epoch": "2014-02-11T00:00:00Z", "duration_days": days,
            "sample_step_s": sample_step_s,
            "fleet": {"count": 1, "orbit": {"altitude_km": 400, "inclination_deg": 51.6}},
            "schedule": {"kind": "intervals", "intervals": intervals},
            "truth": {"density": density, "integrator": {"type": kind, "orbit_type": orbit_type,
                                                         "position_tolerance_m": tol, "max_step_s": max_step,
                                                         "min_step_s": MIN_STEP_S}}}


def propagate(sc, env, factory=None):
    """Propagate the one satellite of scenario `sc`: its sampled rows (sampling.COLUMNS) and
    {"steps", "evaluations", "thread_cpu_s", "process_cpu_s"}. `factory(settings, orbit)`, when
    given, builds the integrator in place of propagation.integrator (integrators the schema does
    not name). Thread CPU is the propagating thread's alone (JPype runs Java on the calling
    thread), robust on a shared machine; process CPU adds the JVM's JIT and GC threads."""
    from jpype import JImplements, JOverride
    from org.orekit.propagation.sampling import OrekitStepHandler

    @JImplements(OrekitStepHandler)
    class Count:
        def __init__(self):
            self.n = 0

        @JOverride
        def init(self, s0, t):
            pass

        @JOverride
        def handleStep(self, interpolator):
            self.n += 1

        @JOverride
        def finish(self, s):
            pass

    (profile,) = resolve_profiles(sc, ROOT)
    # as a run builds it (replay._case_atmosphere): the tabulated Sun, the weather table
    start = to_absolute_date(sc.epoch_utc)
    span = (start, start.shiftedBy(sc.duration_days * 86400.0), env.utc)
    atm = build_atmosphere(density_spec(sc.truth.density[0]), env.earth, sun=env.sun, span=span)
    count = Count()
    built = []
    make = factory or make_integrator

    def keep(settings, orbit):
        built.append(make(settings, orbit))
        return built[-1]

    propagation.integrator = keep  # to read its evaluation counter afterwards
    try:
        t0, p0 = time.thread_time(), time.process_time()
        rows = propagate_satellite(sc, 0, profile, atm, env, step_handlers=[count],
                                   weather=weather_grid(density_spec(sc.truth.density[0])))
        cpu, pcpu = time.thread_time() - t0, time.process_time() - p0
    finally:
        propagation.integrator = make_integrator
    (integ,) = built
    evaluations = integ.getEvaluations()
    if hasattr(integ, "getStarterIntegrator"):  # Adams: the restarts after events run on this
        evaluations += integ.getStarterIntegrator().getEvaluations()
    return rows, {"steps": count.n, "evaluations": int(evaluations), "thread_cpu_s": cpu,
                  "process_cpu_s": pcpu}


def run(days, model, setting, env):
    rows, stats = propagate(parse_scenario(doc(days, model, *setting)), env)
    return rows[-1, 2:5], stats["steps"] / days, stats["evaluations"] / days, stats["process_cpu_s"]


def main():
    global MIN_STEP_S
    ap = argparse.ArgumentParser()
    ap.add_argument("--days", type=float, default=10.0)
    ap.add_argument("--model", default="nrlmsise00")
    ap.add_argument("--out", default=str(ROOT / "reports" / "benchmarks" / "integrator.json"))
    ap.add_argument("--types", nargs="*", help="only these integrator types (default: all)")
    ap.add_argument("--min-step", type=float, default=MIN_STEP_S, help="min_step_s of every setting")
    args = ap.parse_args()
    MIN_STEP_S = args.min_step
    runtime.start()
    env = environment()
    run(2, args.model, SETTINGS[0], env)  # JIT warm-up
    ref, ref_steps, _, _ = run(args.days, args.model, REFERENCE, env)
    rows = []
    for setting in SETTINGS:
        if args.types and setting[0] not in args.types:
            continue
        try:
            pos, steps, evaluations, cpu = run(args.days, args.model, setting, env)
        except Exception as exc:  # an integrator that cannot finish is a frontier point too
            rows.append({"integrator": setting[0], "orbit_type": setting[1],
                         "position_tolerance_m": setting[2], "max_step_s": setting[3],
                         "failed": str(exc).splitlines()[0]})
            print(rows[-1], flush=True)
            continue
        rows.append({"integrator": setting[0], "orbit_type": setting[1], "position_tolerance_m": setting[2],
                     "max_step_s": setting[3], "steps_per_day": steps, "evaluations_per_day": evaluations,
                     "cpu_ms_per_day": 1e3 * cpu / args.days, "error_m": float(np.linalg.norm(pos - ref))})
        print(rows[-1], flush=True)
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"days": args.days, "model": args.model, "min_step_s": MIN_STEP_S, "reference": REFERENCE,
                               "reference_steps_per_day": ref_steps, "rows": rows,
                               "command": "python benchmarks/bench_integrator.py " + " ".join(sys.argv[1:])},
                              indent=2) + "\n")


if __name__ == "__main__":
    main()
