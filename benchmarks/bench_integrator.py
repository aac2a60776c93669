"""Integrator speed/accuracy frontier for the default truth model.

    .venv/bin/python benchmarks/bench_integrator.py [--days 10] [--model nrlmsise00]

One satellite with a high-drag day, full truth model (10x10, SRP with conical shadow, Sun, Moon,
drag). For each integrator setting: steps per day, CPU time and the position error after
`--days` against a tight reference (Cartesian, 1e-5 m, max step 30 s). Writes
reports/benchmarks/integrator.json.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from validation import runtime  # noqa: E402
from validation.atmosphere import build_atmosphere, weather_step_s  # noqa: E402
from validation.forces import environment  # noqa: E402
from validation.replay import propagate_satellite  # noqa: E402
from validation.scenario import parse_scenario  # noqa: E402
from validation.schedule import resolve_profiles  # noqa: E402

SETTINGS = [
    ("cartesian", 1.0, 300.0), ("cartesian", 1e-3, 300.0), ("cartesian", 1e-2, 1000.0),
    ("equinoctial", 1.0, 300.0), ("equinoctial", 1e-2, 3000.0), ("equinoctial", 1e-3, 3000.0),
    ("equinoctial", 1e-4, 3000.0), ("equinoctial", 1e-5, 3000.0),
]
REFERENCE = ("cartesian", 1e-5, 30.0)


def doc(days, model, orbit_type, tol, max_step):
    density = {"mode": "constant"} if model == "constant" else {"mode": "variable", "model": model}
    return {"name": "frontier", "epoch": "2014-02-11T00:00:00Z", "duration_days": days,
            "sample_step_s": 86400.0,
            "fleet": {"count": 1, "orbit": {"altitude_km": 400, "inclination_deg": 51.6}},
            "schedule": {"kind": "intervals", "intervals": [
                {"satellite": 0, "start_utc": "2014-02-12T00:00:00Z", "end_utc": "2014-02-13T00:00:00Z"}]},
            "truth": {"density": density, "integrator": {"orbit_type": orbit_type,
                                                         "position_tolerance_m": tol, "max_step_s": max_step}}}


def run(days, model, setting, env):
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

    sc = parse_scenario(doc(days, model, *setting))
    (profile,) = resolve_profiles(sc, ROOT)
    atm = build_atmosphere(sc.truth.density[0], env.earth)
    count = Count()
    t0 = time.process_time()
    rows = propagate_satellite(sc, 0, profile, atm, env, step_handlers=[count],
                               weather_step_s=weather_step_s(sc.truth.density[0]))
    return rows[-1, 2:5], count.n / days, time.process_time() - t0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--days", type=float, default=10.0)
    ap.add_argument("--model", default="nrlmsise00")
    args = ap.parse_args()
    runtime.start()
    env = environment()
    run(2, args.model, SETTINGS[0], env)  # JIT warm-up
    ref, ref_steps, ref_cpu = run(args.days, args.model, REFERENCE, env)
    rows = []
    for setting in SETTINGS:
        pos, steps, cpu = run(args.days, args.model, setting, env)
        rows.append({"orbit_type": setting[0], "position_tolerance_m": setting[1], "max_step_s": setting[2],
                     "steps_per_day": steps, "cpu_ms_per_day": 1e3 * cpu / args.days,
                     "error_m": float(np.linalg.norm(pos - ref))})
        print(rows[-1], flush=True)
    out = ROOT / "reports" / "benchmarks" / "integrator.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"days": args.days, "model": args.model, "reference": REFERENCE,
                               "reference_steps_per_day": ref_steps, "rows": rows,
                               "command": "python benchmarks/bench_integrator.py " + " ".join(sys.argv[1:])},
                              indent=2) + "\n")


if __name__ == "__main__":
    main()
