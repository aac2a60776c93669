"""The Java helpers shipped as a jar (issue #16 item 1): the jar stands for the sources beside
it, a machine without javac uses it, a javac recompiles when the sources changed, and every way
of ending up with plain Orekit is one warning line naming the cause."""

import json
import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest
import yaml
from conftest import BASE_SCENARIO, ROOT

from validation.orekit import runtime

JAR = runtime.JVM_SOURCES / runtime.JAR_NAME
REBUILD = "rebuild it: .venv/bin/python validation/orekit/jvm/build_jar.py"


def _no_javac_env(**extra) -> dict:
    """The environment of a pip-only machine: no javac anywhere on the PATH."""
    path = os.pathsep.join(d for d in [str(Path(sys.executable).parent), *os.environ["PATH"].split(os.pathsep)]
                           if d and not (Path(d) / "javac").exists())
    assert shutil.which("javac", path=path) is None
    env = {k: v for k, v in os.environ.items() if k != "DRAGVAL_HELPERS_JAR"}
    return {**env, "PATH": path, "DRAGVAL_NO_JAVAC": "1", **extra}


def _sources_copy(tmp_path: Path, monkeypatch) -> Path:
    """jvm/ copied (sources and jar) and made the runtime's, with its own compile cache."""
    folder = tmp_path / "jvm"
    shutil.copytree(runtime.JVM_SOURCES, folder, ignore=shutil.ignore_patterns("*.py", "__pycache__"))
    monkeypatch.setattr(runtime, "JVM_SOURCES", folder)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    monkeypatch.delenv("DRAGVAL_HELPERS_JAR", raising=False)
    return folder


def test_shipped_jar_was_built_from_these_sources():
    """Fails when a .java is edited (or added, or the Orekit jars change) without rebuilding."""
    record = runtime.read_jar_record(JAR)
    assert record["sources_digest"] == runtime.sources_digest(), f"the jar is stale; {REBUILD}"
    assert record["digest"] == runtime.helpers_digest(), f"the Orekit jars changed; {REBUILD}"
    assert record["release"] == runtime.RELEASE
    with zipfile.ZipFile(JAR) as z:
        classes = set(z.namelist())
    assert {f"{p.stem}.class" for p in runtime.helper_sources()} <= classes
    assert runtime._jar_problem(JAR, runtime.helpers_digest()) is None


def test_an_edited_source_makes_the_jar_stale_and_javac_recompiles(tmp_path, monkeypatch, capsys):
    """One byte more in one source (a trailing newline: the class files do not change): without
    javac the jar is refused with one warning line; with javac the sources are compiled into the
    cache, and those class files are the jar's, byte for byte, when it is the javac that built
    the jar."""
    folder = _sources_copy(tmp_path, monkeypatch)
    digest = runtime.helpers_digest()
    assert runtime._find_helpers() == ("jar", digest, folder / runtime.JAR_NAME)
    with open(folder / "DragvalWeather.java", "a") as f:
        f.write("\n")
    assert runtime.helpers_digest() != digest

    monkeypatch.setenv("DRAGVAL_NO_JAVAC", "1")
    assert runtime._find_helpers() == ("none", "", None)
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 1, err
    assert err[0].startswith("dragval: warning: the Java helpers are off: dragval-helpers.jar was built "
                             f"from other sources than {folder}/*.java (rebuild it")
    assert "DRAGVAL_NO_JAVAC is set; using plain Orekit" in err[0]

    javac = shutil.which("javac")
    if javac is None:
        pytest.skip("no javac here to recompile")
    monkeypatch.delenv("DRAGVAL_NO_JAVAC")
    source, new_digest, cache = runtime._find_helpers()
    assert (source, new_digest) == ("javac", runtime.helpers_digest())
    assert cache == tmp_path / "cache" / "dragval" / "jvm" / new_digest
    assert capsys.readouterr().err == ""
    record = runtime.read_jar_record(folder / runtime.JAR_NAME)
    version = subprocess.run([javac, "-version"], capture_output=True, text=True)
    if (version.stdout + version.stderr).strip() != record["javac"]:
        return  # another javac may write other (equally valid) bytes
    with zipfile.ZipFile(folder / runtime.JAR_NAME) as z:
        shipped = {n: z.read(n) for n in z.namelist() if n.endswith(".class")}
    compiled = {p.name: p.read_bytes() for p in cache.glob("*.class")}
    assert compiled == shipped


def _without_record(path: Path) -> None:
    with zipfile.ZipFile(path, "w") as z:
        z.writestr("DragvalSampler.class", b"")


@pytest.mark.parametrize("make, cause", [
    (lambda p: p.write_bytes(b"not a zip"), "{bad} is not a helpers jar (BadZipFile: File is not a zip file)"),
    (_without_record, "{bad} is not a helpers jar (KeyError:"),
    (lambda p: None, "there is no {bad} and"),
], ids=["not-a-zip", "no-record", "missing"])
def test_an_unusable_jar_without_javac_is_one_warning_line(tmp_path, monkeypatch, capsys, make, cause):
    bad = tmp_path / "bad.jar"
    make(bad)
    monkeypatch.setenv("DRAGVAL_HELPERS_JAR", str(bad))
    monkeypatch.setenv("DRAGVAL_NO_JAVAC", "1")
    assert runtime._find_helpers() == ("none", "", None)
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 1, err
    assert err[0].startswith("dragval: warning: the Java helpers are off: " + cause.format(bad=bad)), err[0]
    assert err[0].endswith("and DRAGVAL_NO_JAVAC is set; using plain Orekit and the Python sampler "
                           "instead (same numbers, ~3.5x slower)")


def test_a_pip_only_machine_replays_with_the_shipped_jar(tmp_path):
    """`dragval run` with no javac on the PATH: the manifest names the jar's helper set and the
    run key the same "java" set a compile gives; nothing is warned."""
    scenario = tmp_path / "tiny.yaml"
    doc = dict(BASE_SCENARIO, duration_days=0.05, fleet=dict(BASE_SCENARIO["fleet"], count=1),
               schedule={"kind": "nominal"})
    scenario.write_text(yaml.safe_dump(doc))
    done = subprocess.run([str(Path(sys.executable).with_name("dragval")), "run", str(scenario),
                           "--out", str(tmp_path / "run")], env=_no_javac_env(), cwd=ROOT,
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert "warning" not in done.stderr, done.stderr
    manifest = json.loads((tmp_path / "run" / "manifest.json").read_text())
    rt = manifest["runtime"]
    assert (rt["helpers"], rt["helpers_path"]) == ("jar", str(JAR))
    assert rt["helpers_digest"] == runtime.read_jar_record(JAR)["digest"]
    assert rt["compiled_helpers"] and manifest["sampler"] == "java"
    assert manifest["run_key"]["helpers"] == "java"


def test_a_jar_whose_classes_do_not_load_is_one_warning_line(tmp_path):
    """The right record but a broken class (as a jar compiled against an incompatible Orekit
    would fail: a LinkageError): every class is loaded at start, so this is one warning line
    and plain Orekit, not a failed replay."""
    broken = tmp_path / runtime.JAR_NAME
    with zipfile.ZipFile(JAR) as src, zipfile.ZipFile(broken, "w") as dst:
        for name in src.namelist():
            dst.writestr(name, b"\xca\xfe\xba\xbe junk" if name == "DragvalWeather.class" else src.read(name))
    code = ("from validation.orekit import runtime; rt = runtime.start(); "
            "print(rt.helpers, rt.compiled_helpers, repr(rt.helpers_digest))")
    done = subprocess.run([sys.executable, "-c", code], env=_no_javac_env(DRAGVAL_HELPERS_JAR=str(broken)),
                          cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert done.stdout.split() == ["none", "False", "''"]
    err = done.stderr.splitlines()
    assert len(err) == 1, err
    assert err[0].startswith(f"dragval: warning: the Java helpers in {broken} do not load (DragvalWeather: ")
    assert err[0].endswith("; using plain Orekit and the Python sampler instead (same numbers, ~3.5x slower)")
