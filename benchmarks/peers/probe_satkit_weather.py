"""Which space-weather entries satkit's propagator reads: change one entry of the table at a time
and see whether a half-day NRLMSISE-00 propagation moves (reports/benchmarks.md, "Against peers").

satkit's documentation says "F10.7, Ap" and its source at the mirrored commit read the adjusted
flux of the day before; the installed wheel is what the benchmark runs, so this asks it directly.

    .venv/bin/python benchmarks/peers/probe_satkit_weather.py
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import case  # noqa: E402
import tool_satkit  # noqa: E402

KEYS = ("F10.7_OBS", "F10.7_ADJ", "F10.7_OBS_CENTER81", "F10.7_ADJ_CENTER81", "F10.7_OBS_LAST81",
        "AP_AVG", "AP1", "AP4", "AP8")
DAYS = ("2014-02-10", "2014-02-11")  # the day before the epoch, the epoch's day


def initial_state() -> list[float]:
    """dragval's GCRF state at t = 0 (tests/test_peers_benchmark.py checks it is)."""
    mu, _ = case.gravity_constants()
    a = 6378137.0 + 400e3
    v = math.sqrt(mu / a)
    i = math.radians(51.6)
    return [a, 0.0, 0.0, 0.0, v * math.cos(i), v * math.sin(i)]


def main() -> int:
    why = tool_satkit.available()
    if why:
        print(f"skipped: satkit: {why}")
        return 0
    prop = tool_satkit.Propagator(1.0)
    sk, table = prop.sk, prop.table
    rows = table.splitlines()
    head = rows[0].split(",")
    x0 = initial_state()

    def moved(day: str, key: str) -> float:
        edited = []
        for row in rows:
            f = row.split(",")
            if f[0] == day:
                f[head.index(key)] = "250" if key.startswith("AP") else "300.0"
            edited.append(",".join(f))
        sk.spaceweather.init_from_bytes(("\n".join(edited) + "\n").encode())
        try:
            return math.dist(prop.propagate(x0, "nrlmsise00", "best", 0.5)[:3], base[:3])
        finally:
            sk.spaceweather.init_from_bytes(table.encode())

    base = prop.propagate(x0, "nrlmsise00", "best", 0.5)
    print(f"satkit {tool_satkit.version()}: |dr| after 12 h when one table entry is raised "
          f"(F10.7 to 300, Ap to 250)")
    for day in DAYS:
        for key in KEYS:
            print(f"  {day} {key:20s} {moved(day, key):9.1f} m")
    return 0


if __name__ == "__main__":
    sys.exit(main())
