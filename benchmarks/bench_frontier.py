"""Integrator frontier after 71 days (issue #18 item 4): the cheapest setting that meets 0.01°.

    .venv/bin/python benchmarks/bench_frontier.py [--quick] [--model constant|nrlmsise00|jb2008 ...]
    .venv/bin/python benchmarks/bench_frontier.py --report    # markdown tables from the JSON
    .venv/bin/python benchmarks/bench_frontier.py --variants [NAME ...] --model constant  # SRP / switches off

One satellite, 400 km, 51.6°, from 2014-02-11, the full truth model (10 x 10 EIGEN-6S, SRP with
conical shadow, Sun, Moon, drag), a drag schedule that switches 10 times (SCHEDULE), 600 s
sampling, 71 days. Each integrator setting (SETTINGS: DormandPrince853, DormandPrince54,
HighamHall54, Gragg-Bulirsch-Stoer, Adams-Moulton from the schema; Hipparchus's Luther and
classical Runge-Kutta built here for contrast) x orbit type x tolerance is run against a tight
reference of the same case (bench_integrator.REFERENCE, cross-checked by Cartesian DP853 1e-8 m). Reported per
setting: steps and force evaluations per day, the propagating thread's CPU per satellite-day
(time.thread_time around the propagation; the process's beside it), and the error after 71 days
in position (m) and in argument of latitude (osculating and Eckstein-Hechler mean, degrees, the
largest over the run and the final). Target: 0.01° (~1.2 km along track at 400 km).

`--quick` runs 10 days and five settings (a smoke test of the script, not the frontier).
Writes reports/benchmarks/frontier71.json (merged per density model, so models can run in
separate processes). With `--only KIND[:ORBIT_TYPE] ...` the new rows are merged into the model's
stored ones (a row of the same setting replaced), provided the stored reference took the same
steps and evaluations (the runs are deterministic, so it is the same reference).
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

import bench_integrator as bi  # noqa: E402

from validation.config.scenario import parse_scenario  # noqa: E402
from validation.orekit import runtime  # noqa: E402
from validation.orekit.forces import environment  # noqa: E402
from validation.orekit.sampling import COLUMNS  # noqa: E402

OUT_JSON = ROOT / "reports" / "benchmarks" / "frontier71.json"
TARGET_DEG = 0.01
DAYS = 71.0
SAMPLE_STEP_S = 600.0
DP853, GBS, AM = "dormand_prince_853", "gragg_bulirsch_stoer", "adams_moulton"


def _interval(start_day: float, end_day: float) -> dict:
    from datetime import datetime, timedelta, timezone

    t0 = datetime(2014, 2, 11, tzinfo=timezone.utc)
    iso = lambda d: (t0 + timedelta(days=d)).strftime("%Y-%m-%dT%H:%M:%SZ")  # noqa: E731
    return {"satellite": 0, "start_utc": iso(start_day), "end_utc": iso(end_day)}


# Five high-drag spans (10 switches), short and long, early and late, none on a day boundary:
# each switch is a discontinuity the integrator must step over (scheduled drag ends steps).
SPANS_DAYS = ((1.0, 3.0), (12.3, 12.8), (25.1, 26.2), (40.6, 40.9), (55.2, 57.4))
SCHEDULE = [_interval(a, b) for a, b in SPANS_DAYS]

# Integrators the schema does not name, built here: (kind, orbit_type, tolerance or fixed step
# in s, max step). Adaptive ones take Orekit's default tolerances for the position tolerance,
# as propagation.integrator does; fixed-step ones (Luther 6th order, classical RK4) take the
# step in the tolerance slot. DormandPrince54 and HighamHall54 were built here for the first
# frontier (2026-12-17) with the same classes and tolerances; they are schema types since.
EXTRA = ("luther", "classical_rk4", "adams_bashforth")

SETTINGS = (
    [(DP853, "equinoctial", t, 3000.0) for t in (3e-3, 1e-3, 5e-4, 3e-4, 2e-4, 1e-4, 3e-5, 1e-5, 1e-6)]
    + [(DP853, "cartesian", 1e-3, 300.0), (DP853, "cartesian", 1e-5, 3000.0),
       (DP853, "cartesian", 1e-6, 3000.0)]
    + [(GBS, "equinoctial", t, 3000.0) for t in (1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 1e-5)]
    + [(GBS, "cartesian", 1e-5, 3000.0), (GBS, "cartesian", 1e-6, 3000.0)]
    + [(AM, "equinoctial", t, 3000.0) for t in (1e-3, 1e-4)]
    + [("dormand_prince_54", "equinoctial", t, 3000.0) for t in (1e-3, 1e-4, 1e-5)]
    + [("higham_hall_54", "equinoctial", t, 3000.0) for t in (1e-4, 1e-5)]
    + [("luther", "equinoctial", h, 3000.0) for h in (60.0, 120.0, 180.0, 300.0)]
    + [("classical_rk4", "equinoctial", h, 3000.0) for h in (30.0, 60.0)]
)
QUICK = [(DP853, "equinoctial", 1e-4, 3000.0), (DP853, "equinoctial", 1e-3, 3000.0),
         (GBS, "equinoctial", 1e-4, 3000.0), ("dormand_prince_54", "equinoctial", 1e-4, 3000.0),
         ("luther", "equinoctial", 120.0, 3000.0)]
DEFAULT = (DP853, "equinoctial", 1e-4, 3000.0)
# A second, independent tight run: the reference's own error is at most their difference.
REFERENCE_CHECK = (DP853, "cartesian", 1e-8, 10.0)


def _extra_factory(kind: str, value: float):
    """A factory (settings, orbit) -> Hipparchus integrator for one of EXTRA."""

    def make(settings, orbit):
        from org.hipparchus.ode.nonstiff import (
            AdamsBashforthIntegrator,
            ClassicalRungeKuttaIntegrator,
            LutherIntegrator,
        )
        from org.orekit.propagation import ToleranceProvider

        from validation.orekit.propagation import _orbit_type, position_angle

        if kind == "luther":
            return LutherIntegrator(float(value))
        if kind == "classical_rk4":
            return ClassicalRungeKuttaIntegrator(float(value))
        tol = ToleranceProvider.getDefaultToleranceProvider(float(value)).getTolerances(
            orbit, _orbit_type(settings), position_angle())
        steps = (settings.min_step_s, settings.max_step_s, tol[0], tol[1])
        return AdamsBashforthIntegrator(settings.adams_steps, *steps)

    return make


# The truth model without one of its non-smooth parts, to find which one slows the convergence
# (`--variants`): the eclipses (SRP's conical shadow: steps end at its four boundaries an orbit)
# or the drag switches (steps end at each). "no_shadow": SRP on, its occulting Earth shrunk to
# a 1 m sphere (never in shadow, no eclipse events). "orekit_shadow" / "orekit_switches": the
# same physics integrated as Orekit does, without the helpers' resolved penumbra
# (helpers.conical_flux) or latched drag spans (helpers.scheduled_drag).
VARIANTS = {"full": {}, "orekit_shadow": {"resolved_penumbra": False},
            "orekit_switches": {"latched_switches": False},
            "orekit_both": {"resolved_penumbra": False, "latched_switches": False},
            "no_srp": {"srp": False}, "no_shadow": {"shadow": False},
            "no_switches": {"switches": False}, "neither": {"srp": False, "switches": False},
            # steps across the space weather's jumps as before 2026-12-24
            # (bench_integrator.steps_across_weather_jumps), and everything as Orekit integrates it
            "orekit_weather": {"stopped_weather": False},
            "orekit_all": {"resolved_penumbra": False, "latched_switches": False,
                           "stopped_weather": False}}
VARIANT_TOLERANCES = (1e-4, 1e-5, 1e-6)


def scenario(days: float, model: str, setting, variant: str = "full"):
    kind, orbit_type, value, max_step = setting
    schema_kind = DP853 if kind in EXTRA else kind  # the factory replaces it
    tol = 1e-4 if kind in ("luther", "classical_rk4") else value
    parts = VARIANTS[variant]
    intervals = [_interval(a, b) for a, b in SPANS_DAYS if b < days] if parts.get("switches", True) else []
    doc = bi.doc(days, model, schema_kind, orbit_type, tol, max_step, intervals=intervals,
                 sample_step_s=SAMPLE_STEP_S)
    if not parts.get("srp", True):
        doc["truth"]["srp"] = {"enabled": False}
    return parse_scenario(doc)


def propagate(days: float, model: str, setting, env, variant: str = "full"):
    import functools

    import validation.orekit.forces as forces
    from validation.orekit import helpers as jvm_helpers

    factory = _extra_factory(setting[0], setting[2]) if setting[0] in EXTRA else None
    parts, flux = VARIANTS[variant], jvm_helpers.conical_flux
    patches = []  # (module, name, replacement)
    if not parts.get("shadow", True):  # the same flux and detectors, an occulting sphere of 1 m
        patches.append((forces, "srp_force", functools.partial(forces.srp_force, occulting_radius_m=1.0)))
    if not parts.get("resolved_penumbra", True):  # Orekit's flux model: no integrator to attach
        patches.append((jvm_helpers, "conical_flux", lambda *args: flux(*args[:-1], None)))
    if not parts.get("latched_switches", True):  # Orekit's TimeSpanDragForce
        patches.append((jvm_helpers, "scheduled_drag", lambda *args: None))
    weather = (contextlib.nullcontext() if parts.get("stopped_weather", True)
               else bi.steps_across_weather_jumps(bi))
    kept = [(module, name, getattr(module, name)) for module, name, _ in patches]
    for module, name, value in patches:
        setattr(module, name, value)
    try:
        with weather:
            return bi.propagate(scenario(days, model, setting, variant), env, factory)
    finally:
        for module, name, value in kept:
            setattr(module, name, value)


def measure_variants(model: str, days: float, env, names=()) -> dict:
    """DP853 equinoctial at VARIANT_TOLERANCES in each of VARIANTS (or those `names`), each
    against its own reference (bench_integrator.REFERENCE in the same variant)."""
    out = {"load_average_start": os.getloadavg(), "tolerances_m": list(VARIANT_TOLERANCES)}
    t_start = time.time()
    for variant in names or VARIANTS:
        ref, ref_stats = propagate(days, model, bi.REFERENCE, env, variant)
        rows = [row(bi.REFERENCE, days, ref, ref_stats, None)]
        for tol in VARIANT_TOLERANCES:
            setting = (DP853, "equinoctial", tol, 3000.0)
            got, stats = propagate(days, model, setting, env, variant)
            rows.append(row(setting, days, got, stats, ref))
            print(model, variant, rows[-1], flush=True)
        out[variant] = rows
    out["load_average_end"] = os.getloadavg()
    out["wall_s"] = time.time() - t_start
    return out


def variants_report(d: dict) -> list[str]:
    """Markdown: evaluations per day and the 71-day error per variant and tolerance."""
    lines = ["| truth model | reference evaluations/day | " + " | ".join(
        f"DP853 {t:g} m: evaluations/day, pos. error (m), max Δu (°)" for t in d["tolerances_m"]) + " |",
        "|---|---|" + "---|" * len(d["tolerances_m"])]
    for variant in VARIANTS:
        if variant not in d:
            continue
        ref, *rows = d[variant]
        cells = [f"{r['evaluations_per_day']:,.0f}, {r['error_m']:.3g}, {r['max_arglat_osc_error_deg']:.2g}"
                 for r in rows]
        lines.append(f"| {variant.replace('_', ' ')} | {ref['evaluations_per_day']:,.0f} | " + " | ".join(cells) + " |")
    return lines


def _wrap_deg(rad: np.ndarray) -> np.ndarray:
    return np.degrees((rad + np.pi) % (2 * np.pi) - np.pi)


def errors(rows: np.ndarray, ref: np.ndarray) -> dict:
    """Errors of `rows` against `ref` (same sample times): position (m) and argument of latitude
    (deg), final and the largest over the run."""
    pos = np.linalg.norm(rows[:, 2:5] - ref[:, 2:5], axis=1)
    out = {"error_m": float(pos[-1]), "max_error_m": float(pos.max())}
    for name in ("arglat_osc_rad", "arglat_mean_rad"):
        k = COLUMNS.index(name)
        du = np.abs(_wrap_deg(rows[:, k] - ref[:, k]))
        label = name.replace("_rad", "")
        out[f"{label}_error_deg"] = float(du[-1])
        out[f"max_{label}_error_deg"] = float(du.max())
    return out


def row(setting, days, rows, stats, ref) -> dict:
    kind, orbit_type, value, max_step = setting
    fixed = kind in ("luther", "classical_rk4")
    out = {"integrator": kind, "orbit_type": orbit_type,
           "position_tolerance_m": None if fixed else value, "fixed_step_s": value if fixed else None,
           "max_step_s": None if fixed else max_step,
           "steps_per_day": stats["steps"] / days, "evaluations_per_day": stats["evaluations"] / days,
           "thread_cpu_ms_per_day": 1e3 * stats["thread_cpu_s"] / days,
           "process_cpu_ms_per_day": 1e3 * stats["process_cpu_s"] / days}
    if ref is not None:
        if len(rows) != len(ref):
            out["failed"] = f"{len(rows)} samples, reference {len(ref)}"
        else:
            out.update(errors(rows, ref))
            out["meets_target"] = out["max_arglat_osc_error_deg"] <= TARGET_DEG
    return out


def frontier(rows: list[dict]) -> list[dict]:
    """The Pareto set: no other setting is both cheaper (evaluations per day) and more accurate
    (largest argument-of-latitude error)."""
    ok = [r for r in rows if "max_arglat_osc_error_deg" in r]
    return [r for r in ok if not any(
        o is not r and o["evaluations_per_day"] <= r["evaluations_per_day"]
        and o["max_arglat_osc_error_deg"] < r["max_arglat_osc_error_deg"] for o in ok)]


def measure(model: str, days: float, settings, env, check: bool = True) -> dict:
    t_start = time.time()
    load = os.getloadavg()
    bi.propagate(scenario(2, model, DEFAULT), env)  # JIT warm-up
    ref, ref_stats = propagate(days, model, bi.REFERENCE, env)
    print(model, "reference", ref_stats, flush=True)
    out = {"model": model, "days": days, "sample_step_s": SAMPLE_STEP_S, "schedule": SCHEDULE,
           "reference": list(bi.REFERENCE), "reference_row": row(bi.REFERENCE, days, ref, ref_stats, None),
           "load_average_start": load, "rows": []}
    if check:
        rows, stats = propagate(days, model, REFERENCE_CHECK, env)
        out["reference_check"] = row(REFERENCE_CHECK, days, rows, stats, ref)
        print(model, "check", out["reference_check"], flush=True)
    for setting in settings:
        try:
            rows, stats = propagate(days, model, setting, env)
        except Exception as exc:  # an integrator that cannot finish is a frontier point too
            r = {"integrator": setting[0], "orbit_type": setting[1], "value": setting[2],
                 "failed": str(exc).splitlines()[0][:300]}
        else:
            r = row(setting, days, rows, stats, ref)
            r["default"] = setting == DEFAULT
        out["rows"].append(r)
        print(model, r, flush=True)
    summarise(out)
    out["load_average_end"] = os.getloadavg()
    out["wall_s"] = time.time() - t_start
    return out


def summarise(out: dict) -> None:
    """The frontier and the cheapest settings meeting the target, from out["rows"]."""
    out["frontier"] = [_label(r) for r in frontier(out["rows"])]
    meeting = [r for r in out["rows"] if r.get("meets_target")]
    if meeting:
        out["cheapest_meeting_target_by_evaluations"] = _label(min(meeting, key=lambda r: r["evaluations_per_day"]))
        out["cheapest_meeting_target_by_thread_cpu"] = _label(min(meeting, key=lambda r: r["thread_cpu_ms_per_day"]))


def merge(stored: dict, new: dict) -> dict:
    """`new`'s rows into `stored` (a setting measured again replaces its old row); refuses when
    the two references differ, since the errors would then be against different truths."""
    keys = ("steps_per_day", "evaluations_per_day")
    if any(stored["reference_row"][k] != new["reference_row"][k] for k in keys):
        raise SystemExit(f"bench_frontier: the stored {new['model']} reference differs from this "
                         "run's (steps or evaluations): run the whole model again, without --only")
    fresh = {_label(r) for r in new["rows"]}
    merged = dict(stored)
    merged["rows"] = [r for r in stored["rows"] if _label(r) not in fresh] + new["rows"]
    merged.setdefault("merged_runs", []).append(
        {k: new[k] for k in ("command", "load_average_start", "load_average_end", "wall_s")})
    summarise(merged)
    return merged


def _label(r: dict) -> str:
    if r.get("fixed_step_s"):
        value = f"{r['fixed_step_s']:g} s fixed"
    else:  # a failed row has only the setting's value
        value = f"{r.get('position_tolerance_m', r.get('value')):g} m"
    return f"{r['integrator']} {r['orbit_type']} {value}"


def report(path: Path) -> str:
    data = json.loads(path.read_text())
    lines = []
    for model, d in data["models"].items():
        if "rows" not in d:  # variants only
            lines += [f"Without parts of the truth model ({model}, `--variants`):", ""]
            lines += variants_report(d["variants"]) + [""]
            continue
        load = [d.get(k, [float("nan")])[0] for k in ("load_average_start", "load_average_end")]
        lines += [f"### {model}, {d['days']:g} days (load {load[0]:.1f} → {load[1]:.1f})", "",
                  "| integrator | state | tol (m) / fixed step | steps/day | evaluations/day | "
                  "thread CPU ms/day | process CPU ms/day | pos. error (m) | max Δu osc (°) | "
                  "max Δu mean (°) | ≤ 0.01° |", "|---|---|---|---|---|---|---|---|---|---|---|"]
        front = set(d.get("frontier", []))
        check = [d["reference_check"]] if "reference_check" in d else []
        for r in check + d["rows"]:
            if "evaluations_per_day" not in r or "max_arglat_osc_error_deg" not in r:
                lines.append(f"| {r['integrator']} | {r['orbit_type']} | {r.get('value', '')} | "
                             f"failed: {r.get('failed', '')} |||||||")
                continue
            name = r["integrator"] + (" (default)" if r.get("default") else "") + \
                (" (reference check)" if check and r is check[0] else "")
            if _label(r) in front:
                name = f"**{name}**"
            value = f"{r['fixed_step_s']:g} s" if r.get("fixed_step_s") else f"{r['position_tolerance_m']:g}"
            lines.append(
                f"| {name} | {r['orbit_type']} | {value} | {r['steps_per_day']:.0f} | "
                f"{r['evaluations_per_day']:,.0f} | {r['thread_cpu_ms_per_day']:.0f} | "
                f"{r['process_cpu_ms_per_day']:.0f} | {r['error_m']:.1f} | "
                f"{r['max_arglat_osc_error_deg']:.5f} | {r['max_arglat_mean_error_deg']:.5f} | "
                f"{'yes' if r['meets_target'] else 'no'} |")
        if "variants" in d:
            lines += ["", f"Without parts of the truth model ({model}, `--variants`):", ""]
            lines += variants_report(d["variants"])
        lines += ["", f"Cheapest meeting 0.01° by evaluations: "
                      f"{d.get('cheapest_meeting_target_by_evaluations')}; by thread CPU: "
                      f"{d.get('cheapest_meeting_target_by_thread_cpu')}. Frontier (bold): "
                      f"{'; '.join(d.get('frontier', []))}.", ""]
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="10 days, five settings")
    ap.add_argument("--model", nargs="*", default=["constant", "nrlmsise00"])
    ap.add_argument("--out", default=str(OUT_JSON))
    ap.add_argument("--report", action="store_true", help="print the markdown tables of --out")
    ap.add_argument("--only", nargs="*", help="only these integrator kinds (KIND or "
                    "KIND:ORBIT_TYPE), merged into the stored rows of the model")
    ap.add_argument("--no-check", action="store_true", help="skip the second tight run (REFERENCE_CHECK)")
    ap.add_argument("--variants", nargs="*", metavar="VARIANT",
                    help="only DP853 equinoctial without SRP, drag switches or the helpers' "
                         "integration of them (VARIANTS, or those named: merged into the stored "
                         "ones), each against its own reference; stored beside the model's rows")
    args = ap.parse_args()
    out = Path(args.out)
    if args.report:
        print(report(out))
        return
    bi.MIN_STEP_S = 1e-6  # Adams-Moulton's restarts need steps below the scenario default of 1 ms
    days = 10.0 if args.quick else DAYS
    settings = QUICK if args.quick else SETTINGS
    if args.only:
        settings = [s for s in settings if s[0] in args.only or f"{s[0]}:{s[1]}" in args.only]
    runtime.start()
    env = environment()
    command = "python benchmarks/bench_frontier.py " + " ".join(sys.argv[1:])
    for model in args.model:
        if args.variants is not None:
            result = measure_variants(model, days, env, args.variants)
        else:
            result = measure(model, days, settings, env, check=not args.no_check)
        result["command"] = command
        # read just before writing: another model's run may have written meanwhile
        data = json.loads(out.read_text()) if out.exists() else {"models": {}}
        data["target_deg"] = TARGET_DEG
        if args.variants:  # named: merged into the stored ones
            stored = data["models"].setdefault(model, {}).setdefault("variants", {})
            stored.update({k: v for k, v in result.items() if k in VARIANTS})
            stored.update({k: v for k, v in result.items() if k not in VARIANTS})
        elif args.variants is not None:
            data["models"].setdefault(model, {})["variants"] = result
        elif args.only and model in data["models"]:
            data["models"][model] = merge(data["models"][model], result)
        else:  # a full run replaces the rows, not the variants beside them
            kept = data["models"].get(model, {}).get("variants")
            data["models"][model] = result if kept is None else {**result, "variants": kept}
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(json.dumps(data, indent=2) + "\n")


if __name__ == "__main__":
    main()
