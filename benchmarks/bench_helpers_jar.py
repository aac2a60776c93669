"""The shipped helpers jar against helpers compiled by the machine's javac (issue #16 item 1).

    .venv/bin/python benchmarks/bench_helpers_jar.py [--pairs 3] [--plain] [--scenario FILE]

Runs ``dragval run scenarios/demo.yaml`` in interleaved pairs, one with the Java helpers
compiled from the sources by javac into a fresh cache (``DRAGVAL_HELPERS_JAR=none``), one as a
pip-only machine sees it: ``DRAGVAL_NO_JAVAC=1`` and a PATH without any javac, so the shipped
jar is all there is. The order alternates between pairs so drift in the machine's load does not
favour either. Each run's propagation time is its manifest's ``wall_s`` (the JVM start, data
loading and helper compile come before it; the javac side is compiled before the first pair);
beside it the CPU time (user + system) of the whole ``dragval run`` process, which other jobs on
the machine disturb less. The manifest's ``runtime.helpers`` must say "javac" and "jar". ``--plain`` adds one run with neither (``DRAGVAL_HELPERS_JAR=none`` and no
javac), for the speed-up the helpers give. Prints one line per run, then the ratios jar/javac
of each pair and the load average (the shared 2-core VM moves single runs by 10-30 %).
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DRAGVAL = Path(sys.executable).with_name("dragval")


def path_without_javac() -> str:
    """The PATH minus every folder holding a javac (the venv's own bin stays first)."""
    keep = [str(DRAGVAL.parent)] + [d for d in os.environ.get("PATH", "").split(os.pathsep)
                                    if d and not (Path(d) / "javac").exists()]
    path = os.pathsep.join(dict.fromkeys(keep))
    assert shutil.which("javac", path=path) is None, path
    return path


def same_classes(cache: Path) -> str:
    """Whether the class files javac wrote into `cache` are the shipped jar's, byte for byte."""
    import zipfile

    from validation.orekit import runtime

    with zipfile.ZipFile(runtime.JVM_SOURCES / runtime.JAR_NAME) as z:
        shipped = {n: z.read(n) for n in z.namelist() if n.endswith(".class")}
    compiled = {p.name: p.read_bytes() for p in cache.rglob("*.class")}
    return "are" if compiled == shipped else "differ from"


def run(kind: str, scenario: Path, tmp: Path, k: int) -> dict:
    env = dict(os.environ)
    if kind == "javac":
        env.update(DRAGVAL_HELPERS_JAR="none", XDG_CACHE_HOME=str(tmp / "cache"))
        env.pop("DRAGVAL_NO_JAVAC", None)
    else:
        env.update(DRAGVAL_NO_JAVAC="1", PATH=path_without_javac())
        if kind == "plain":
            env["DRAGVAL_HELPERS_JAR"] = "none"
        else:
            env.pop("DRAGVAL_HELPERS_JAR", None)
    out = tmp / f"{kind}{k}"
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    done = subprocess.run([str(DRAGVAL), "run", str(scenario), "--out", str(out)], env=env,
                          capture_output=True, text=True, cwd=ROOT)
    if done.returncode != 0:
        raise SystemExit(f"{kind} run failed:\n{done.stderr[-2000:]}")
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu_s = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    manifest = json.loads((out / "manifest.json").read_text())
    want = {"javac": "javac", "jar": "jar", "plain": "none"}[kind]
    got = manifest["runtime"].get("helpers")
    if got != want:
        raise SystemExit(f"{kind} run used helpers {got!r}, not {want!r}")
    load = os.getloadavg()[0]
    print(f"{kind:5s} {manifest['wall_s']:7.2f} s propagating {cpu_s:7.2f} s CPU  helpers={got} "
          f"{manifest['runtime']['helpers_digest'] or '-'}  load {load:.1f}", flush=True)
    shutil.rmtree(out)
    return {"kind": kind, "wall_s": manifest["wall_s"], "cpu_s": cpu_s, "load": load,
            "digest": manifest["runtime"]["helpers_digest"]}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--pairs", type=int, default=3)
    parser.add_argument("--plain", action="store_true", help="add one run without helpers")
    parser.add_argument("--scenario", type=Path, default=ROOT / "scenarios" / "demo.yaml")
    parser.add_argument("--json", type=Path, help="also write the runs here")
    args = parser.parse_args(argv)
    if shutil.which("javac") is None:
        raise SystemExit("bench_helpers_jar: needs a javac on the PATH for the javac side")
    rows, ratios, cpu_ratios = [], [], []
    with tempfile.TemporaryDirectory() as tmp:
        compile_first = dict(os.environ, XDG_CACHE_HOME=str(Path(tmp) / "cache"))
        compile_first.pop("DRAGVAL_NO_JAVAC", None)
        subprocess.run([sys.executable, "-c", "from validation.orekit import runtime; "
                        "assert runtime._compile_helpers()"], env=compile_first, check=True)
        print(f"javac's class files {same_classes(Path(tmp) / 'cache')} the jar's", flush=True)
        for k in range(args.pairs):
            order = ("javac", "jar") if k % 2 == 0 else ("jar", "javac")
            pair = {kind: run(kind, args.scenario, Path(tmp), k) for kind in order}
            rows += pair.values()
            ratios.append(pair["jar"]["wall_s"] / pair["javac"]["wall_s"])
            cpu_ratios.append(pair["jar"]["cpu_s"] / pair["javac"]["cpu_s"])
        if args.plain:
            rows.append(run("plain", args.scenario, Path(tmp), 0))
    print("jar/javac per pair: " + ", ".join(f"{r:.3f}" for r in ratios)
          + f"; median {statistics.median(ratios):.3f}")
    print("CPU jar/javac per pair: " + ", ".join(f"{r:.3f}" for r in cpu_ratios)
          + f"; median {statistics.median(cpu_ratios):.3f}")
    if args.plain:
        helped = statistics.median(r["wall_s"] for r in rows if r["kind"] != "plain")
        print(f"plain/helpers: {rows[-1]['wall_s'] / helped:.2f}")
    if args.json:
        args.json.write_text(json.dumps({"runs": rows, "ratios": ratios, "cpu_ratios": cpu_ratios},
                                        indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
