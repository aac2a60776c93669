"""The warm server (validation.cliserver): a command runs in it only when its environment is the
server's, and then as in its own process: the same bits, the same exit status and messages, the
same run-folder contract; a busy server sends a command to its own process; ^C on the client
interrupts its command and ends the server."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from validation import cliserver

TINY = """\
name: tiny
epoch: "2014-02-11T00:00:00Z"
duration_days: {days}
sample_step_s: 600
fleet: {{count: 1, orbit: {{altitude_km: {altitude_km}, inclination_deg: 51.6}}}}
truth:
  density: {{mode: variable, model: nrlmsise00}}
execution: {{threads: 1}}
"""


def test_no_server_no_forwarding(monkeypatch, tmp_path):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    monkeypatch.delenv(cliserver.SERVER_ENV, raising=False)
    assert cliserver.forward(["run", "x.yaml"]) is None  # no socket
    path = cliserver.socket_path()
    path.parent.mkdir(parents=True)
    path.write_text("")  # a dead server's leftover: not a socket anyone answers on
    assert cliserver.forward(["run", "x.yaml"]) is None
    assert not list((tmp_path / "dragval" / "server").glob("*.json"))


def test_the_key_names_the_environment_the_jvm_start_reads(monkeypatch):
    for name in cliserver.KEY_ENV:
        monkeypatch.delenv(name, raising=False)
    key = cliserver.server_key()
    assert cliserver.server_key() == key
    for name in ("OREKIT_DATA", "DRAGVAL_JIT", "DRAGVAL_JVM_ARGS", "DRAGVAL_HELPERS_JAR"):
        monkeypatch.setenv(name, "x")
        assert cliserver.server_key() != key, name
        monkeypatch.delenv(name)
    monkeypatch.setenv("SOME_OTHER_VARIABLE", "x")  # passed to the command, not in the key
    assert cliserver.server_key() == key


def _env(tmp_path, **extra):
    env = {k: v for k, v in os.environ.items() if k != "PYTEST_CURRENT_TEST"}
    env.update(XDG_CACHE_HOME=str(tmp_path / "cache"), **extra)
    env.pop(cliserver.SERVER_ENV, None)
    return env


def _dragval(args, env, cwd, **kw):
    return subprocess.run([sys.executable, "-m", "validation", *args], env=env, cwd=cwd,
                          capture_output=True, text=True, timeout=600, **kw)


def _manifest(folder: Path) -> dict:
    return json.loads((folder / "manifest.json").read_text())


def _as_a_background_job():
    """`preexec_fn`: SIGINT ignored, as a shell without job control starts `cmd &` (and so
    `nohup dragval server start &`, or a suite run that way); the server inherits it."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)


@pytest.fixture
def server(tmp_path):
    env = _env(tmp_path)
    # started as a background job: a client's ^C must still reach its served command
    started = _dragval(["server", "start", "--no-warm-up", "--idle-minutes", "3"], env, tmp_path,
                       preexec_fn=_as_a_background_job)
    assert started.returncode == 0, started.stderr
    yield env
    _dragval(["server", "stop"], env, tmp_path)


def test_a_served_run_is_the_run_of_its_own_process(server, tmp_path):
    (tmp_path / "tiny.yaml").write_text(TINY.format(days=0.25, altitude_km=400))
    served = _dragval(["run", "tiny.yaml", "--out", "runs/served"], server, tmp_path)
    assert served.returncode == 0, served.stderr
    assert "0.25 sat-days computed" in served.stdout
    own = _dragval(["run", "tiny.yaml", "--out", "runs/own"], {**server, "DRAGVAL_SERVER": "0"},
                   tmp_path)
    assert own.returncode == 0, own.stderr
    assert _manifest(tmp_path / "runs/served")["runtime"]["served"] is True
    assert _manifest(tmp_path / "runs/own")["runtime"]["served"] is False
    assert (tmp_path / "runs/served/trajectories.parquet").read_bytes() == \
        (tmp_path / "runs/own/trajectories.parquet").read_bytes()

    # bad input: one line naming the field, exit 2, nothing written, and the server serves on
    (tmp_path / "bad.yaml").write_text(TINY.format(days=-1, altitude_km=400))
    bad = _dragval(["run", "bad.yaml", "--out", "runs/bad"], server, tmp_path)
    assert bad.returncode == 2
    assert bad.stderr.strip().splitlines() == [bad.stderr.strip()]
    assert "duration_days" in bad.stderr
    assert not (tmp_path / "runs/bad").exists()
    status = _dragval(["server", "status"], server, tmp_path)
    assert status.returncode == 0 and "2 commands" in status.stdout  # served and bad


def test_busy_goes_to_its_own_process_and_interrupt_ends_the_server(server, tmp_path):
    # far longer than the run beside it takes on a loaded machine (a 1000-day run once ended
    # as the interrupt came), and no re-entry (400 km in 2014 comes down within a year)
    (tmp_path / "long.yaml").write_text(TINY.format(days=3650, altitude_km=800))
    (tmp_path / "tiny.yaml").write_text(TINY.format(days=0.25, altitude_km=400))
    long = subprocess.Popen([sys.executable, "-m", "validation", "run", "long.yaml", "--out",
                             "runs/long"], env=server, cwd=tmp_path, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 300
    while not (tmp_path / "runs/long.partial").exists() and time.monotonic() < deadline:
        time.sleep(0.2)
    assert (tmp_path / "runs/long.partial").exists(), "the served run did not start"
    busy = _dragval(["run", "tiny.yaml", "--out", "runs/beside"], server, tmp_path)
    assert busy.returncode == 0, busy.stderr
    assert _manifest(tmp_path / "runs/beside")["runtime"]["served"] is False
    assert long.poll() is None, long.communicate()[1]

    long.send_signal(signal.SIGINT)
    out, err = long.communicate(timeout=120)
    assert long.returncode == 130, err
    assert "interrupted" in err
    assert not (tmp_path / "runs/long").exists()  # not finished: only the staging folder
    deadline = time.monotonic() + 60
    socket_dir = tmp_path / "cache" / "dragval" / "server"
    while list(socket_dir.glob("*.sock")) and time.monotonic() < deadline:
        time.sleep(0.2)
    assert not list(socket_dir.glob("*.sock")), "the server lives on"
    assert not (tmp_path / "runs/.long.lock").exists()  # the folder's lock let go
