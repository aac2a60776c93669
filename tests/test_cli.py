"""The command line behaves (issue #16 item 5): `--version`, progress on a terminal and off
it, the help of every option, the exit codes in `--help`, Ctrl-C, lifetime-fit's folder."""

import argparse
import copy
import io
import os
import re
import signal
import subprocess
import sys
import time
from importlib import metadata
from pathlib import Path

import pytest
import yaml
from conftest import BASE_SCENARIO, ROOT, restore_sigint

from validation import cli
from validation.config.errors import InputError
from validation.reports import lifetime_fit
from validation.runs import progress as progress_mod
from validation.runs.progress import Pace, Progress

LINE = re.compile(r"^(?P<label>[^:]+): +(?P<pct>\d+)% (?P<done>[\d.]+)/(?P<total>[\d.]+) sat-days "
                  r"(after|done in) (?P<elapsed>[\d:]+)(, (?P<rate>[\d.e+]+) sat-days/min)?"
                  r"(, ETA (?P<eta>[\d:]+))?$")


def _seconds(clock: str) -> int:
    s = 0
    for part in clock.split(":"):
        s = 60 * s + int(part)
    return s


def _scenario(path: Path, **changes) -> Path:
    doc = copy.deepcopy(BASE_SCENARIO)
    doc.update(changes)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(yaml.safe_dump(doc))
    return path


def _env(**extra) -> dict:
    env = {k: v for k, v in os.environ.items() if k != progress_mod.EVERY_ENV}
    env.update(extra)
    return env


# --- --version, help, exit codes -----------------------------------------------------------

def test_version_names_dragval_orekit_java_and_the_data():
    proc = subprocess.run([sys.executable, "-m", "validation", "--version"], capture_output=True,
                          text=True, cwd=ROOT, timeout=120)
    assert proc.returncode == 0, proc.stderr
    lines = proc.stdout.splitlines()
    assert lines[0] == f"dragval {metadata.version('dragval')}"
    assert re.match(r"Orekit \d+\.\d+.* \(orekit-jpype [\d.]+\), Java \d+", lines[1]), lines
    assert re.match(r"Orekit data: .+, fingerprint [0-9a-f]{16} \(", lines[2]), lines
    assert len(lines) == 3


def _walk(parser: argparse.ArgumentParser, name: str = "dragval"):
    """(command, action) for every option and argument of every command; a group of
    subcommands yields each subcommand's line in the list, whose help must say what it does."""
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            yield from ((name, a) for a in action._choices_actions)
            for sub, p in action.choices.items():
                yield from _walk(p, f"{name} {sub}")
        else:
            yield name, action


def test_every_option_of_every_command_has_help_stating_its_default():
    actions = list(_walk(cli.build_parser()))
    commands = {name for name, _ in actions}
    assert {"dragval validate", "dragval tables", "dragval lifetime-fit", "dragval run",
            "dragval nightly"} <= commands
    missing = [f"{name} {a.option_strings or a.dest}" for name, a in actions
               if not (a.help and a.help.strip())]
    assert not missing
    quiet = [f"{name} {a.option_strings or a.dest}" for name, a in actions
             if a.default not in (None, False, argparse.SUPPRESS)
             and "%(default)" not in a.help and str(a.default) not in a.help]
    assert not quiet


def test_help_names_the_exit_codes():
    text = cli.build_parser().format_help()
    for code in ("0", "1", "2", "130", "141", "143"):
        assert re.search(rf"^  {code} +\S", text, re.M), text


# --- lifetime-fit's folder -----------------------------------------------------------------

def test_lifetime_fit_writes_under_runs_unless_told(tmp_path, capsys):
    assert lifetime_fit.DEFAULT_OUT == Path("runs") / "lifetime_fit"
    args = cli.build_parser().parse_args(["lifetime-fit"])
    assert args.out is None  # resolved by the command, so that the parser imports nothing heavy
    with pytest.raises(SystemExit):
        cli.build_parser().parse_args(["lifetime-fit", "--help"])
    assert f"(default: {lifetime_fit.DEFAULT_OUT})" in " ".join(capsys.readouterr().out.split())
    args = cli.build_parser().parse_args(["lifetime-fit", "--out", str(tmp_path / "fit")])
    assert Path(args.out) == tmp_path / "fit"


def test_help_names_the_library_defaults_the_commands_resolve(capsys):
    from validation.ops import baseline

    for argv, default in ((["nightly"], baseline.DEFAULT_DIR),
                          (["baseline", "accept"], baseline.DEFAULT_DIR),
                          (["baseline", "accept"], f"{baseline.DEFAULT_TOLERANCE:g}")):
        with pytest.raises(SystemExit):
            cli.build_parser().parse_args([*argv, "--help"])
        assert f"(default: {default})" in " ".join(capsys.readouterr().out.split()), argv


def test_the_parser_and_help_import_no_library_layer():
    """`dragval --help` and every command's parsing stay light: the library (pandas, scipy,
    pydantic, the JVM) loads only in the command that needs it (it was 1.2 s for every command
    while the parser imported reports.lifetime_fit)."""
    code = ("import sys; from validation import cli; cli.build_parser(); "
            "print(sorted(m for m in ('pandas', 'scipy', 'pydantic', 'jpype', 'matplotlib', "
            "'validation.config.scenario', 'validation.runs.replay', 'validation.orekit', "
            "'validation.reports', 'validation.ops.nightly') if m in sys.modules))")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          cwd=ROOT, check=True)
    assert done.stdout.strip() == "[]", done.stdout


def test_lifetime_fit_refuses_a_foreign_folder_before_any_decay_run(tmp_path, capsys):
    report = tmp_path / "li_mason_2014"
    report.mkdir()
    (report / "README.md").write_text("mine")
    (report / lifetime_fit.FIT_JSON).write_text("{}")
    assert cli.main(["lifetime-fit", "--out", str(report)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "not a lifetime-fit folder" in err[0] and "README.md" in err[0]
    assert (report / "README.md").read_text() == "mine"
    (tmp_path / "file").write_text("x")
    with pytest.raises(InputError, match="is a file"):
        lifetime_fit.check_out(tmp_path / "file")
    # new, empty, or its own files (and what an interrupted atomic write leaves) are fine
    own = tmp_path / "own"
    assert lifetime_fit.check_out(own) == own
    own.mkdir()
    (own / lifetime_fit.FIT_FIGURE).write_bytes(b"png")
    (own / f".{lifetime_fit.FIT_JSON}.x1y2.tmp").write_text("")
    lifetime_fit.check_out(own)


# --- the ETA and the plain-line cadence, on a synthetic clock ---------------------------------

class Clock:
    def __init__(self):
        self.t = 1000.0

    def __call__(self):
        return self.t


def test_the_eta_waits_for_the_warm_up_and_uses_only_the_rate_since():
    pace = Pace(1000.0)
    pace.observe(0.0, 0.0)
    pace.observe(10.0, 10.0)  # 1 %/10 s: the JVM compiling
    assert not pace.warmed_up and pace.eta_s() is None
    assert pace.rate_per_s() == pytest.approx(1.0)  # the rate is shown, since the start
    pace.observe(20.0, 20.0)  # 20 s: warmed up, but no rate since yet
    assert pace.warmed_up and pace.eta_s() is None
    pace.observe(30.0, 120.0)  # 10 sat-days/s since the warm-up
    assert pace.rate_per_s() == pytest.approx(10.0)
    assert pace.eta_s() == pytest.approx((1000 - 120) / 10.0)  # not 880 / (120 / 30) = 220 s
    assert "ETA 1:28" in pace.stats() and "600 sat-days/min" in pace.stats()


def test_five_percent_ends_the_warm_up_before_20_s():
    pace = Pace(100.0)
    pace.observe(0.0, 0.0)
    pace.observe(2.0, 4.9)
    assert not pace.warmed_up
    pace.observe(3.0, 5.0)
    assert pace.warmed_up
    pace.observe(5.0, 15.0)
    assert pace.eta_s() == pytest.approx(85.0 / 5.0)


def test_resumed_and_cached_work_is_done_but_not_in_the_rate():
    pace = Pace(100.0)
    pace.observe(0.0, 60.0)  # a resumed run's first report: 60 sat-days from an earlier one
    pace.observe(20.0, 62.0)
    pace.observe(30.0, 72.0)
    assert pace.eta_s() == pytest.approx(28.0 / 1.0)
    pace.skip_to(31.0, 90.0)  # a cached scenario
    pace.observe(32.0, 91.0)
    assert pace.rate_per_s() == pytest.approx(11.0 / 12.0)


def test_a_new_phase_starts_afresh():
    pace = Pace()
    pace.observe(0.0, 0.0, 10.0)
    pace.observe(30.0, 10.0, 10.0)
    pace.observe(31.0, 0.0, 20.0)  # tables: the next scenario
    assert pace.phase == 1 and not pace.warmed_up and pace.eta_s() is None


def _run(progress: Progress, clock: Clock, total: float, seconds: float, step_s: float = 0.5,
         warmup_s: float = 0.0, rate: float | None = None):
    """Report like replay's poller: every `step_s`, the work done at a steady rate after a
    slow `warmup_s`."""
    rate = rate or total / seconds
    t = 0.0
    while True:
        done = min(total, rate * max(t - warmup_s, 0.0) + 0.02 * min(t, warmup_s))
        progress(done, total)
        if done >= total:
            break
        t += step_s
        clock.t += step_s


def test_plain_lines_at_a_steady_cadence_with_an_eta_after_warm_up():
    clock, out = Clock(), io.StringIO()
    progress = Progress("demo", stream=out, clock=clock, every_s=30.0)
    assert progress._bar is None  # a StringIO is no terminal
    _run(progress, clock, total=1000.0, seconds=600.0, warmup_s=10.0)
    progress.close()
    lines = out.getvalue().splitlines()
    parsed = [LINE.match(ln) for ln in lines]
    assert all(parsed), lines
    times = [_seconds(m["elapsed"]) for m in parsed]
    assert times[0] == 30 and all(b - a >= 30 for a, b in zip(times, times[1:]))
    done = [float(m["done"]) for m in parsed]
    assert all(b - a >= 99.9 for a, b in zip(done[1:-1], done[2:-1])), lines  # 10 % steps
    assert 10 <= len(lines) <= 12 and parsed[-1]["pct"] == "100" and "done in" in lines[-1]
    # every ETA from the rate since the warm-up: the truth, not the 44 min of issue #16
    for m in parsed[:-1]:
        left = (1000.0 - float(m["done"])) / (1000.0 / 600.0)
        assert m["eta"] is not None and abs(_seconds(m["eta"]) - left) <= 1, m.group(0)
        assert float(m["rate"]) == pytest.approx(100.0, rel=0.01)


def test_no_eta_in_the_lines_before_warm_up():
    clock, out = Clock(), io.StringIO()
    progress = Progress("slow", stream=out, clock=clock, every_s=1.0)
    _run(progress, clock, total=100.0, seconds=1000.0, step_s=0.5)  # 5 % takes 50 s
    parsed = [LINE.match(ln) for ln in out.getvalue().splitlines()]
    assert [_seconds(m["elapsed"]) for m in parsed[:4]] == [1, 11, 21, 31]  # 10 s apart at most
    assert [m["eta"] is not None for m in parsed[:4]] == [False, False, True, True]
    assert all(m["rate"] for m in parsed[1:])


def test_a_run_shorter_than_the_interval_prints_nothing():
    clock, out = Clock(), io.StringIO()
    progress = Progress("demo", stream=out, clock=clock, every_s=30.0)
    _run(progress, clock, total=10.0, seconds=25.0)
    progress.close()
    assert out.getvalue() == ""


def test_a_slow_run_still_prints_every_ten_intervals():
    clock, out = Clock(), io.StringIO()
    progress = Progress("slow", stream=out, clock=clock, every_s=30.0)
    _run(progress, clock, total=100.0, seconds=3000.0, step_s=5.0)  # 1 % a half-minute
    lines = out.getvalue().splitlines()
    times = [_seconds(LINE.match(ln)["elapsed"]) for ln in lines]
    assert times[:3] == [30, 330, 630]


def test_an_interrupted_run_adds_no_line_on_close():
    clock, out = Clock(), io.StringIO()
    progress = Progress("demo", stream=out, clock=clock, every_s=1.0)
    for t in range(5):
        progress(t, 10.0)
        clock.t += 1.0
    before = out.getvalue()
    assert before
    progress.close()  # replay raised KeyboardInterrupt: work left, no "done" line
    assert out.getvalue() == before


def test_an_ensembles_lines_count_its_members_in_its_own_unit():
    clock, out = Clock(), io.StringIO()
    progress = Progress("mc", stream=out, clock=clock, every_s=1.0, unit="member loops")
    progress.members(3, 10)  # three resumed
    for t in range(3, 11):
        progress(float(t), 10.0)
        if t < 10:
            progress.members(t + 1, 10)
        clock.t += 1.0
    progress.close()
    lines = out.getvalue().splitlines()
    assert lines[0].startswith("mc: 4/10 members:") and " member loops " in lines[0]
    assert "sat-days" not in out.getvalue()
    assert lines[-1].startswith("mc: 10/10 members: 100% 10.0/10.0 member loops done in")


def test_the_interval_comes_from_the_environment(monkeypatch):
    monkeypatch.setenv(progress_mod.EVERY_ENV, "2.5")
    assert Progress("x", stream=io.StringIO()).every_s == 2.5
    monkeypatch.setenv(progress_mod.EVERY_ENV, "soon")
    with pytest.raises(InputError, match=progress_mod.EVERY_ENV):
        Progress("x", stream=io.StringIO())
    monkeypatch.delenv(progress_mod.EVERY_ENV)
    assert Progress("x", stream=io.StringIO()).every_s == progress_mod.EVERY_S == 30.0


def test_the_terminal_bar_shows_no_eta_until_warm_up():
    clock, out = Clock(), io.StringIO()
    progress = Progress("demo", stream=out, clock=clock, bar=True)
    progress(0.0, 100.0)
    clock.t += 3.0
    progress(0.1, 100.0)
    assert "ETA ?" in out.getvalue().split("\r")[-1]
    clock.t += 20.0
    progress(2.0, 100.0)  # warmed up at 20 s
    clock.t += 10.0
    progress(12.0, 100.0)  # 1 sat-day/s since: 88 s left
    assert "ETA 1:28" in out.getvalue().split("\r")[-1]
    progress.close()


# --- the real commands: progress off a terminal, Ctrl-C ------------------------------------

def test_dragval_run_prints_progress_lines_off_a_terminal(tmp_path):
    # long enough for the progress poller (every 0.5 s) to see the run between its start and
    # its end on a fast idle machine: 4 days (8 sat-days) once ran in under a second
    scenario = _scenario(tmp_path / "p.yaml", name="p", duration_days=30, sample_step_s=600)
    proc = subprocess.run([sys.executable, "-m", "validation", "run", str(scenario), "--out",
                           str(tmp_path / "p")], capture_output=True, text=True, cwd=tmp_path,
                          env=_env(**{progress_mod.EVERY_ENV: "0.2"}), timeout=300)
    assert proc.returncode == 0, proc.stderr
    lines = [ln for ln in proc.stderr.splitlines() if ln.startswith("p: ")]
    parsed = [LINE.match(ln) for ln in lines]
    assert len(lines) >= 2 and all(parsed), proc.stderr
    assert parsed[-1]["pct"] == "100" and "done in" in lines[-1]
    assert all(m["total"] == "60.0" for m in parsed)
    for m in parsed:  # an ETA only after 5 % or 20 s
        assert m["eta"] is None or int(m["pct"]) >= 5 or _seconds(m["elapsed"]) >= 20, m.group(0)
    assert "\r" not in proc.stderr and "%|" not in proc.stderr  # no bar off a terminal


def test_ctrl_c_in_a_nightly_prints_one_line_and_exits_130(tmp_path):
    # 2 × 10 years: several minutes of propagation, far longer than the waits below
    _scenario(tmp_path / "scenarios" / "long.yaml", name="long", duration_days=3650,
              sample_step_s=3600)
    out = tmp_path / "nightly"
    proc = subprocess.Popen([sys.executable, "-m", "validation", "nightly", "scenarios", "--out",
                             str(out), "--baselines", str(tmp_path / "baselines")], cwd=tmp_path,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env=_env(**{progress_mod.EVERY_ENV: "0.5"}), preexec_fn=restore_sigint)
    err = ""
    try:
        while not LINE.match(err.rsplit("\n", 2)[-2] if err.count("\n") else ""):
            line = proc.stderr.readline()  # until a progress line: propagating
            assert line, err
            err += line
        time.sleep(1)
        proc.send_signal(signal.SIGINT)
        sent = time.monotonic()
        code = proc.wait(timeout=60)
        # at once, not when the running satellites finish (the JVM's SIGINT handler only
        # sets Python's flag: a wait without a timeout never saw it)
        assert time.monotonic() - sent < 20
    finally:
        if proc.poll() is None:
            proc.kill()
    err += proc.stderr.read()
    assert code == 130, err
    lines = [ln for ln in err.splitlines() if ln.strip() and not LINE.match(ln)]
    assert lines == ["dragval: interrupted; finished pieces are kept and the next run resumes "
                     "them"], err
    assert (out / "long.partial" / "key.json").is_file()  # resumable
    assert not (out / "summary.json").exists()


# --- pipes (signals: tests/test_run_folder.py) ---------------------------------------------

def test_a_reader_that_leaves_early_gets_no_traceback():
    proc = subprocess.Popen([sys.executable, "-m", "validation", "schema"], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, env=_env())
    proc.stdout.close()  # before dragval writes: its first write meets a closed pipe
    code = proc.wait(timeout=60)
    err = proc.stderr.read().decode()
    assert code == 141 and "Traceback" not in err and "BrokenPipe" not in err, (code, err)
