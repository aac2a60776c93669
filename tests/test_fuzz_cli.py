"""Fuzzing whole command lines: generated scenarios under generated options, in a folder that
also holds a user's files. Whatever is drawn, `dragval` exits 0 or 2 without a traceback, and
writes nothing outside the run folder it was given (nothing at all when it exits 2).

The default suite draws FUZZ_EXAMPLES (200) command lines; `DRAGVAL_FUZZ_EXAMPLES=1200 pytest
tests/test_fuzz_cli.py` is the long run quoted in reports/reliability.md.
"""

import contextlib
import copy
import io
import os
import tempfile
from pathlib import Path

import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from test_fuzz_scenarios import documents, mutated_documents

from validation.cli import main
from validation.config.scenario import parse_scenario
from validation.runs.folder import load_run
from validation.runs.size import estimate

FUZZ_EXAMPLES = int(os.environ.get("DRAGVAL_FUZZ_EXAMPLES", "200"))
MAX_RUN_SAT_DAYS = 0.1  # valid scenarios bigger than this are validated, not flown

FAST = {  # a seed whose valid mutations fly in well under a second
    "name": "fast", "epoch": "2014-02-11T00:00:00Z", "duration_days": 0.02, "sample_step_s": 600,
    "fleet": {"count": 1, "orbit": {"altitude_km": 400}},
    "truth": {"gravity": {"degree": 2, "order": 0}, "srp": {"enabled": False},
              "third_bodies": {"sun": False, "moon": False}, "density": {"mode": "constant"}},
    "execution": {"threads": 1},
}

outs = st.one_of(st.none(), st.sampled_from([
    "o", "runs/x", "deep/er/o", "foreign", "file.txt", ".", "..", "", "o/", "./o", "foreign/o",
    "file.txt/o", "-o", ".hidden", "o.partial", "runs", "scenario.yaml", "/", "//"]),
    # relative only: an absolute --out is the user's choice of place, and would be the machine's
    st.text(alphabet="ab./-_ \n", min_size=1, max_size=8).filter(lambda t: not t.startswith("/")))
threads = st.one_of(st.none(), st.sampled_from(["1", "2", "0", "-1", "100000", "x", "", "1.5"]))


@st.composite
def command_lines(draw):
    if draw(st.integers(0, 3)) == 0:  # the common case, so that runs really fly and commit
        argv = ["run", "scenario.yaml"] + draw(st.sampled_from([[], ["--out", "o"],
                                                                ["--out", "deep/er/o"],
                                                                ["--threads", "1"]]))
        return "mapping", copy.deepcopy(FAST), argv
    if draw(st.booleans()):
        form, content = "mapping", draw(mutated_documents_of_fast())
    else:
        form, content = draw(documents)
    argv = [draw(st.sampled_from(["run", "validate"])), "scenario.yaml"]
    out, n_threads = draw(outs), draw(threads)
    if out is not None:
        argv += ["--out", out]
    if n_threads is not None:
        argv += ["--threads", n_threads]
    if draw(st.booleans()):
        argv.append("--yes-large")
    if draw(st.integers(0, 9)) == 0:
        argv.append(draw(st.sampled_from(["--bogus", "extra", "--out"])))
    return form, content, argv


def mutated_documents_of_fast():
    return st.one_of(st.just(copy.deepcopy(FAST)),
                     mutated_documents().map(lambda d: {**FAST, **{k: v for k, v in d.items()
                                                                  if k in ("schedule", "spacecraft")}}))


def _tree(root: Path) -> dict[str, bytes | None]:
    return {str(p.relative_to(root)): (None if p.is_dir() else p.read_bytes())
            for p in sorted(root.rglob("*"))}


def _workspace(root: Path) -> None:
    (root / "foreign").mkdir()
    (root / "foreign" / "thesis.tex").write_text("a user's file")
    (root / "file.txt").write_text("a user's file")
    (root / "runs" / "sibling").mkdir(parents=True)
    (root / "runs" / "sibling" / "notes.md").write_text("another run")


def _small_enough(form, content) -> bool:
    if form != "mapping":
        return True
    try:
        return estimate(parse_scenario(copy.deepcopy(content))).sat_days <= MAX_RUN_SAT_DAYS
    except Exception:  # invalid: the command will say so
        return True


COUNTS = {"command_lines": 0, "exit_0": 0, "exit_2": 0, "runs_committed": 0}


def _check(form, content, argv) -> None:
    if argv[0] == "run" and not _small_enough(form, content):
        argv = ["validate", *argv[1:]]
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        _workspace(root)
        path = root / "scenario.yaml"
        if form == "bytes":
            path.write_bytes(content)
        else:
            path.write_text(content if form == "text" else yaml.safe_dump(content, sort_keys=False))
        before = _tree(root)
        out, err = io.StringIO(), io.StringIO()
        cwd = os.getcwd()
        os.chdir(root)
        try:
            with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
                try:
                    code = main(list(argv))
                except SystemExit as exc:  # argparse: usage line and exit 2
                    code = exc.code
        finally:
            os.chdir(cwd)
        after = _tree(root)
        COUNTS["command_lines"] += 1
        assert code in (0, 2), (argv, code, err.getvalue())
        assert "Traceback" not in err.getvalue(), (argv, err.getvalue())
        COUNTS[f"exit_{code}"] += 1
        if code == 2 or argv[0] == "validate":
            assert after == before, (argv, sorted(set(after) ^ set(before)))
            return
        run_dir = root / (argv[argv.index("--out") + 1] if "--out" in argv else
                          f"runs/{yaml.safe_load(path.read_text())['name']}")
        load_run(run_dir)
        COUNTS["runs_committed"] += 1
        inside = str(run_dir.resolve().relative_to(root.resolve()))
        changed = {k for k in set(before) | set(after) if before.get(k, 0) != after.get(k, 0)}
        parents = {str(p) for p in Path(inside).parents}
        stray = [c for c in changed if not (c == inside or c.startswith(inside + "/")
                                            or c in parents)]
        assert not stray, (argv, stray)


def test_command_lines_exit_0_or_2_and_write_only_their_run_folder(orekit):
    COUNTS.update(command_lines=0, exit_0=0, exit_2=0, runs_committed=0)

    @settings(max_examples=FUZZ_EXAMPLES, deadline=None, database=None,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
    @given(command_lines())
    def check(example):
        _check(*example)

    check()
    print(f"fuzzed command lines: {COUNTS}")
    assert COUNTS["command_lines"] >= FUZZ_EXAMPLES * 0.9, COUNTS
    assert COUNTS["exit_2"] > 0 and COUNTS["runs_committed"] > 0, COUNTS
