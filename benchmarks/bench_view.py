"""Rerun logging benchmark: a 105-satellite, 71-day fleet at 60 s cadence (10.7 M samples).

    .venv/bin/python benchmarks/bench_view.py [--sats 105] [--days 71] [--step-s 60]
                                              [--decimate 1 10] [--repeat 2]

The fleet is synthetic (circular orbits drifting apart under a one-interval-per-satellite drag
schedule), in the exact run-table format of trajectories.parquet, so nothing is propagated. Times
`validation.view.log_run` into a .rrd file: the reshape of the table, the send calls and the
flush to disk, and reports the recording size. Writes reports/benchmarks/view.json and view.md.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import tempfile
import time
from datetime import datetime, timezone
from importlib import metadata
from pathlib import Path

import numpy as np
import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from validation.runs.folder import Run  # noqa: E402
from validation.view import log_run  # noqa: E402
from validation.view.earth import MU_EARTH_KM3_S2, WGS84_A_KM  # noqa: E402
from validation.view.session import close_stream, open_stream  # noqa: E402

OUT_JSON = ROOT / "reports" / "benchmarks" / "view.json"
OUT_MD = ROOT / "reports" / "benchmarks" / "view.md"
EPOCH = pd.Timestamp("2014-02-11T00:00:00Z")
AREA_NOMINAL_M2, AREA_MAX_M2 = 0.0371, 0.225


def synthetic_run(n_sats: int, days: float, step_s: float, case: str = "constant") -> Run:
    """A run with the columns replay writes. Satellite k flies maximum area for a share of the
    first days and so decays faster and drifts ahead; circular orbits, J2-like RAAN drift."""
    t = np.arange(int(np.floor(days * 86400 / step_s + 1e-9)) + 1) * step_s
    k = np.arange(n_sats)
    high_until_s = 86400.0 * days / 10.0 * (1.0 - k / n_sats)          # (N,)
    area = np.where(t[None, :] < high_until_s[:, None], AREA_MAX_M2, AREA_NOMINAL_M2)  # (N, T)
    decay_km_s = 2e-6 * area / AREA_NOMINAL_M2                          # altitude loss rate
    sma = WGS84_A_KM + 400.0 - np.cumsum(decay_km_s * step_s, axis=1)
    n_rad_s = np.sqrt(MU_EARTH_KM3_S2 / sma ** 3)
    u = np.cumsum(n_rad_s * step_s, axis=1) - n_rad_s[:, :1] * step_s
    raan = np.radians(-5.0) * t[None, :] / 86400.0
    inc = np.radians(51.6)
    cu, su, cO, sO = np.cos(u), np.sin(u), np.cos(raan), np.sin(raan)
    x = sma * (cO * cu - sO * su * np.cos(inc))
    y = sma * (sO * cu + cO * su * np.cos(inc))
    z = sma * su * np.sin(inc)
    speed = np.sqrt(MU_EARTH_KM3_S2 / sma)
    vx = speed * (-cO * su - sO * cu * np.cos(inc))
    vy = speed * (-sO * su + cO * cu * np.cos(inc))
    vz = speed * cu * np.sin(inc)
    lat_term = 10.0 * np.sin(u) ** 2                                    # geodetic swing, km
    n_t = len(t)

    def flat(a):
        return np.ascontiguousarray(a).reshape(-1)

    names = np.array([f"sat{j}" for j in k])
    table = pd.DataFrame({
        # tiling datetime64 values, not Timestamps: 10⁷ Python objects would take a minute
        "time_utc": pd.DatetimeIndex(np.tile(np.datetime64(EPOCH.tz_localize(None), "ns")
                                             + (t * 1e9).astype("int64").astype("timedelta64[ns]"),
                                             n_sats)).tz_localize("UTC"),
        "elapsed_s": np.tile(t, n_sats),
        "case": case,
        "satellite": np.repeat(names, n_t),
        "sat_index": np.repeat(k.astype(np.int32), n_t),
        "x_m": flat(x * 1e3), "y_m": flat(y * 1e3), "z_m": flat(z * 1e3),
        "vx_m_s": flat(vx * 1e3), "vy_m_s": flat(vy * 1e3), "vz_m_s": flat(vz * 1e3),
        "altitude_km": flat(sma - WGS84_A_KM - lat_term),
        "sma_km": flat(sma), "sma_mean_km": flat(sma), "ecc": 0.0,
        "inc_deg": 51.6, "raan_deg": flat(np.degrees(raan) % 360.0 + 0 * k[:, None]),
        "arglat_osc_deg": flat(np.degrees(u) % 360.0), "arglat_mean_deg": flat(np.degrees(u) % 360.0),
        "area_m2": flat(area),
        "density_kg_m3": flat(2.5e-12 * (1.0 + 0.3 * np.sin(2 * np.pi * t / 86400.0)) + 0 * k[:, None]),
    })
    doc = {"fleet": {"orbit": {"altitude_km": 400.0, "semi_major_axis_km": None}},
           "spacecraft": {"area_nominal_m2": AREA_NOMINAL_M2, "area_max_m2": AREA_MAX_M2}}
    manifest = {"scenario": "bench-view", "cases": [case], "satellites": names.tolist()}
    return Run(Path("synthetic"), table, manifest, {}, doc)


def time_logging(run: Run, decimate: int, out: Path) -> dict:
    """Wall time, and CPU time of the whole process (Rerun encodes on its own threads): on a
    shared machine the wall time carries other jobs' load, the CPU time hardly does."""
    t0, cpu0 = time.perf_counter(), time.process_time()
    rec, _ = open_stream("bench-view", save=out, connect=None, spawn=False, fallback=out)
    log_run(run, rec, decimate)
    t_sent = time.perf_counter()
    close_stream(rec)
    t_done, cpu_done = time.perf_counter(), time.process_time()
    return {"decimate": decimate, "send_s": round(t_sent - t0, 3),
            "flush_s": round(t_done - t_sent, 3), "total_s": round(t_done - t0, 3),
            "cpu_s": round(cpu_done - cpu0, 3), "rrd_mb": round(out.stat().st_size / 1e6, 1),
            "load_average_1min": round(os.getloadavg()[0], 2)}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sats", type=int, default=105)
    parser.add_argument("--days", type=float, default=71.0)
    parser.add_argument("--step-s", type=float, default=60.0)
    parser.add_argument("--decimate", type=int, nargs="+", default=[1, 10])
    parser.add_argument("--repeat", type=int, default=2, help="runs per decimation; the best is kept")
    parser.add_argument("--no-write", action="store_true", help="print only; leave reports/ alone")
    args = parser.parse_args()

    t0 = time.perf_counter()
    run = synthetic_run(args.sats, args.days, args.step_s)
    build_s = time.perf_counter() - t0
    samples = len(run.trajectories)
    print(f"synthetic table: {args.sats} satellites x {samples // args.sats} samples = {samples:,} rows "
          f"({build_s:.1f} s to build, not timed below)", flush=True)
    results = []
    with tempfile.TemporaryDirectory() as tmp:
        for decimate in args.decimate:
            runs = [time_logging(run, decimate, Path(tmp) / f"d{decimate}_{r}.rrd")
                    for r in range(args.repeat)]
            for r in runs:
                print(f"  decimate {decimate}: {r['total_s']:.2f} s "
                      f"(send {r['send_s']:.2f} s, flush {r['flush_s']:.2f} s; CPU {r['cpu_s']:.2f} s; "
                      f"load {r['load_average_1min']}), {r['rrd_mb']:.0f} MB", flush=True)
            best = min(runs, key=lambda r: r["total_s"])
            results.append({**best, "all_total_s": [r["total_s"] for r in runs],
                            "all_load_average_1min": [r["load_average_1min"] for r in runs]})

    command = ".venv/bin/python benchmarks/bench_view.py " + " ".join(sys.argv[1:])
    report = {
        "what": "validation.view.log_run of a synthetic run table into a .rrd file",
        "command": command.strip(),
        "date_utc": datetime.now(timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
        "sats": args.sats, "days": args.days, "step_s": args.step_s, "samples": samples,
        "rerun_sdk": metadata.version("rerun-sdk"),
        "host": {"machine": platform.machine(), "cpus": os.cpu_count(),
                 "load_average_1min": round(os.getloadavg()[0], 2)},
        "results": results,
    }
    if not args.no_write:
        OUT_JSON.parent.mkdir(parents=True, exist_ok=True)
        OUT_JSON.write_text(json.dumps(report, indent=2) + "\n")
        OUT_MD.write_text(markdown(report))
        print(f"wrote {OUT_JSON.relative_to(ROOT)} and {OUT_MD.relative_to(ROOT)}")
    return 0


def markdown(report: dict) -> str:
    rows = "\n".join(
        f"| {r['decimate']} | {r['total_s']:.2f} | {r['send_s']:.2f} | {r['flush_s']:.2f} | "
        f"{r['cpu_s']:.2f} | {r['rrd_mb']:.0f} | {', '.join(f'{v:.2f}' for v in r['all_total_s'])} | "
        f"{', '.join(f'{v:.1f}' for v in r['all_load_average_1min'])} |"
        for r in report["results"])
    return f"""# Rerun logging benchmark

`validation.view.log_run` of a synthetic run table ({report['sats']} satellites ×
{report['days']:g} days at {report['step_s']:g} s = {report['samples']:,} satellite-samples, one
density case) into a `.rrd` file: positions (one Points3D entity, {report['sats']} points per
row), trails, Earth rotation, and successive
separations, mean altitude, area and density (one Scalars entity per quantity, a column per
satellite or pair). Times include reshaping the table and the flush to disk; building the
synthetic table is not timed. CPU is the whole process's (Rerun encodes on its own threads).
rerun-sdk {report['rerun_sdk']}, {report['host']['cpus']} cores shared with other jobs (1-min load
average after each run in the last column), {report['date_utc']}.

```bash
{report['command']}
```

| decimate | wall (s), best | send (s) | flush (s) | CPU (s) | .rrd (MB) | every run (s) | load at each |
|---|---|---|---|---|---|---|---|
{rows}

`decimate N` keeps every N-th sample (`dragval view --decimate N`); drag-area switches keep their
exact instants whatever N.
"""


if __name__ == "__main__":
    sys.exit(main())
