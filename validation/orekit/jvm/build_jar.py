"""Build ``dragval-helpers.jar``, the Java helpers shipped in the package (run after editing a
``.java`` here; tests/test_helpers_jar.py fails until you do):

    .venv/bin/python validation/orekit/jvm/build_jar.py            # rewrite the jar
    .venv/bin/python validation/orekit/jvm/build_jar.py --check    # exit 1 if it would change

It compiles every ``*.java`` of this folder with ``javac --release 17`` against the jars of the
installed orekit-jpype (runtime.javac_command, the command a runtime compile uses) and writes
the class files with Python's zipfile: entries sorted, every timestamp 1980-01-01, fixed
permissions, so the same sources and javac give the same bytes. ``META-INF/dragval-helpers.json``
records ``digest`` (runtime.helpers_digest: sources, compile inputs, release), which the runtime
compares with its own to decide whether the jar stands for the sources beside it, and, for the
reader, the jars compiled against and the javac version. Needs a JDK 17 or later.
"""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path

from validation.orekit import runtime

STAMP = (1980, 1, 1, 0, 0, 0)  # the zip format's earliest date: no build time in the bytes


def _entry(name: str) -> zipfile.ZipInfo:
    info = zipfile.ZipInfo(name, STAMP)
    info.compress_type = zipfile.ZIP_DEFLATED
    info.external_attr = 0o644 << 16
    info.create_system = 3  # unix, whatever the building machine
    return info


def build(out: Path) -> dict:
    """Compile and write the jar to `out`; its build record."""
    javac = shutil.which("javac")
    if javac is None:
        raise SystemExit("build_jar: no javac on the PATH (install a JDK 17 or later)")
    version = subprocess.run([javac, "-version"], capture_output=True, text=True)
    sources, jars = runtime.helper_sources(), runtime._orekit_jars()
    record = {
        "digest": runtime.helpers_digest(sources, jars),
        "sources_digest": runtime.sources_digest(sources),
        "release": runtime.RELEASE,
        "compiled_against": runtime.compile_inputs(jars),
        "javac": (version.stdout + version.stderr).strip(),
        "sources": [p.name for p in sources],
    }
    with tempfile.TemporaryDirectory() as tmp:
        classes = Path(tmp)
        result = subprocess.run(runtime.javac_command(javac, classes, sources, jars),
                                capture_output=True, text=True)
        if result.returncode != 0:
            raise SystemExit(f"build_jar: javac failed:\n{result.stderr}{result.stdout}")
        files = sorted(p for p in classes.rglob("*") if p.is_file())
        partial = out.with_name(out.name + ".partial")
        with zipfile.ZipFile(partial, "w", compresslevel=9) as z:
            z.writestr(_entry("META-INF/MANIFEST.MF"),
                       "Manifest-Version: 1.0\r\nCreated-By: dragval build_jar.py\r\n\r\n")
            z.writestr(_entry(runtime.JAR_RECORD), json.dumps(record, indent=1, sort_keys=True) + "\n")
            for p in files:
                z.writestr(_entry(p.relative_to(classes).as_posix()), p.read_bytes())
        partial.replace(out)
    return record


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", type=Path, default=runtime.JVM_SOURCES / runtime.JAR_NAME)
    parser.add_argument("--check", action="store_true",
                        help="build into a temporary file; exit 1 if it differs from --out")
    args = parser.parse_args(argv)
    if not args.check:
        record = build(args.out)
        print(f"{args.out}: helpers {record['digest']} ({record['javac']}, --release {record['release']})")
        return 0
    with tempfile.TemporaryDirectory() as tmp:
        fresh = Path(tmp) / runtime.JAR_NAME
        build(fresh)
        same = args.out.is_file() and fresh.read_bytes() == args.out.read_bytes()
    print(f"{args.out}: {'up to date' if same else 'differs from a fresh build'}")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
