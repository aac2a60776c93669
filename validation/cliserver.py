"""A warm `dragval` server: one process that has paid the start-up, serving many commands.

A fresh `dragval run` pays for the Python imports, the JVM's start, the Orekit data and the JIT's
warm-up: ~4x the same replay in a process that has run one (reports/benchmarks.md, "Cold
start"), and Java caches no compiled code between processes. `dragval server start` leaves one
such process behind: it starts the JVM with both compilers, warms them on a small built-in
scenario and waits on a Unix socket. `dragval run`, `validate`, `compare`, `export` and `tables`
then find it and run inside it, through the same `cli.main` as in their own process, their
output streamed back and their exit status theirs. Results are the same bits (Java 17+
arithmetic is strict whatever the JIT compiled; tests/test_cliserver.py compares a run's
trajectories byte for byte), and the manifest says `runtime.served`.

The socket is named by what the server cannot change once started and a command's result
depends on: the Python, the package's code (`config.provenance.code_digest`), the installed
packages (the times of sys.path's folders) and the environment the JVM's start reads
(`KEY_ENV`). A client whose key differs finds no socket and runs in its own process, as without
a server; so does one that finds the server busy (no command waits behind another) and one with
DRAGVAL_SERVER=0. The server runs one command at a time and exits after `--idle-minutes` without
one (default 60) or on `dragval server stop`. ^C or SIGTERM on the client interrupts its command
as in its own process (finished pieces are on disk, the next run resumes them); the server then
exits, because a propagation inside the JVM can only be abandoned with its process. Its files
(socket, state, log) are in ~/.cache/dragval/server, readable by its user alone.

Standard library only at import: the client side runs before the CLI imports anything heavy.
"""

from __future__ import annotations

import _thread
import contextlib
import hashlib
import io
import json
import os
import queue
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
import traceback
from pathlib import Path
from typing import Callable

SERVED = ("run", "validate", "compare", "export", "tables")
# what a started JVM and its Orekit data keep (runtime.start reads them once)
KEY_ENV = ("OREKIT_DATA", "DRAGVAL_HELPERS_JAR", "DRAGVAL_NO_JAVAC", "DRAGVAL_JVM_ARGS",
           "DRAGVAL_AOT", "DRAGVAL_JIT", "XDG_CACHE_HOME", "PYTHONPATH", "JAVA_HOME")
SERVER_ENV = "DRAGVAL_SERVER"  # "0" / "off": every command in its own process
IDLE_MINUTES = 60.0
REPLY_TIMEOUT_S = 10.0  # the acceptor answers at once; this bounds a wedged server
START_TIMEOUT_S = 300.0  # JVM start and the warm-up, on a loaded machine
POLL_S = 0.5
MAX_SOCKET_PATH = 107  # bytes of an AF_UNIX path on Linux (sun_path[108], NUL-terminated)


def server_dir() -> Path:
    from .config.cache import cache_dir

    return cache_dir("server")


def server_key() -> str:
    """The digest a client and its server must share (module docstring)."""
    from .config.provenance import code_digest

    paths = {}
    for entry in sys.path[1:]:  # [0] is the script's folder or the cwd, not an install
        with contextlib.suppress(OSError):
            paths[entry] = os.stat(entry or ".").st_mtime_ns
    facts = {"python": sys.executable, "version": sys.version, "code": code_digest(),
             "paths": paths, "env": {k: os.environ.get(k) for k in KEY_ENV}}
    return hashlib.sha256(json.dumps(facts, sort_keys=True).encode()).hexdigest()[:16]


def socket_path(key: str | None = None) -> Path:
    return server_dir() / f"{key or server_key()}.sock"


def _send(conn: socket.socket, message: dict) -> None:
    conn.sendall((json.dumps(message) + "\n").encode())


class _Lines:
    """JSON messages, one a line, from a socket."""

    def __init__(self, conn: socket.socket):
        self._file = conn.makefile("rb")

    def next(self) -> dict | None:
        line = self._file.readline()
        return json.loads(line) if line.strip() else None


def _ask(message: dict, path: Path | None = None, timeout_s: float = REPLY_TIMEOUT_S):
    """(socket, reader, first reply) of `message` sent to the server at `path`; None when no
    server answers there."""
    path = path or socket_path()
    if len(os.fsencode(path)) > MAX_SOCKET_PATH or not path.exists():
        return None
    conn = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    try:
        conn.settimeout(timeout_s)
        conn.connect(str(path))
        _send(conn, message)
        lines = _Lines(conn)
        reply = lines.next()
    except (OSError, ValueError):
        conn.close()
        return None
    if reply is None:
        conn.close()
        return None
    conn.settimeout(None)
    return conn, lines, reply


def _reply(message: dict, path: Path | None = None, timeout_s: float = REPLY_TIMEOUT_S):
    """The server's one reply to `message` (the connection closed); None when none answers."""
    asked = _ask(message, path, timeout_s)
    if asked is None:
        return None
    asked[0].close()
    return asked[2]


def _own_folder(path: Path) -> None:
    """The servers' folder, created readable by its user alone."""
    path.mkdir(parents=True, exist_ok=True)
    os.chmod(path, 0o700)


# --- the client ----------------------------------------------------------------------------------

def _command(argv: list[str]) -> str | None:
    return next((a for a in argv if not a.startswith("-")), None)


def forward(argv: list[str]) -> int | None:
    """Run `dragval argv` in a warm server if one of this key is idle: its exit status; None
    when the command should run in this process (no server, busy, not a served command,
    DRAGVAL_SERVER=0, --help)."""
    if os.environ.get(SERVER_ENV, "").strip().lower() in ("0", "off", "no", "false"):
        return None
    if _command(argv) not in SERVED or any(a in ("-h", "--help") for a in argv):
        return None
    if not any(server_dir().glob("*.sock")):  # no server at all: no key to compute (~0.1 s)
        return None
    env = dict(os.environ)
    if sys.stdout.isatty():
        env.setdefault("COLUMNS", str(shutil.get_terminal_size().columns))
    request = {"op": "command", "argv": list(argv), "cwd": os.getcwd(), "env": env,
               "tty": {"out": sys.stdout.isatty(), "err": sys.stderr.isatty()}}
    asked = _ask(request)
    if asked is None or not asked[2].get("accepted"):
        if asked is not None:
            asked[0].close()
        return None
    conn, lines, _ = asked

    def relay(signum, frame):  # the command is interrupted in the server, as it would be here
        with contextlib.suppress(OSError):
            _send(conn, {"signal": signum})

    previous = {s: signal.signal(s, relay) for s in (signal.SIGINT, signal.SIGTERM)}
    reader_gone = False
    try:
        while True:
            message = lines.next()
            if message is None:
                print("dragval: error: the server ended before the command did "
                      f"(its log: {server_dir() / 'server.log'})", file=sys.stderr)
                return 1
            if "exit" in message:
                return 128 + signal.SIGPIPE if reader_gone else int(message["exit"])
            stream = sys.stdout if "out" in message else sys.stderr
            try:
                stream.write(message.get("out", message.get("err", "")))
                stream.flush()
            except BrokenPipeError:
                # `dragval run ... | head`: the reader left. The command finishes in the server
                # (its folder whole), the rest of its output is dropped, the status says so.
                os.dup2(os.open(os.devnull, os.O_WRONLY), stream.fileno())
                reader_gone = True
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)
        conn.close()


# --- the server ----------------------------------------------------------------------------------

class _Stream:
    """A command's stdout or stderr, sent to its client as it is written. A client gone (killed)
    drops the rest: the command is interrupted as by SIGTERM meanwhile (`Server._command`)."""

    encoding, errors = "utf-8", "strict"

    def __init__(self, conn: socket.socket, field: str, tty: bool, lock: threading.Lock):
        self._conn, self._field, self._tty, self._lock = conn, field, tty, lock

    def write(self, text: str) -> int:
        if text:
            with self._lock, contextlib.suppress(OSError):
                _send(self._conn, {self._field: text})
        return len(text)

    def flush(self) -> None:
        pass

    def isatty(self) -> bool:
        return self._tty

    def writable(self) -> bool:
        return True

    def writelines(self, lines) -> None:
        for line in lines:
            self.write(line)

    def fileno(self) -> int:
        raise io.UnsupportedOperation("a served command's stream is a socket's messages")


@contextlib.contextmanager
def _context(env: dict, cwd: str):
    saved_env, saved_cwd = dict(os.environ), os.getcwd()
    os.environ.clear()
    os.environ.update(env)
    os.chdir(cwd)
    try:
        yield
    finally:
        os.chdir(saved_cwd)
        os.environ.clear()
        os.environ.update(saved_env)


def _exit_code(exc: SystemExit) -> int:
    if exc.code is None or isinstance(exc.code, int):
        return exc.code or 0
    print(exc.code, file=sys.stderr)
    return 1


class Server:
    """One command at a time on the main thread (signals interrupt it there); an acceptor thread
    answers every connection at once: status, busy, or the command handed over."""

    def __init__(self, path: Path, idle_s: float, command: Callable[[list[str]], int],
                 terminated: type[BaseException]):
        self.path, self.idle_s = path, idle_s
        self.command, self.terminated = command, terminated  # cli.main and its SIGTERM
        self.started = time.time()
        self.served = 0
        self.state = "starting"
        self.stop_requested = False
        self._busy = threading.Lock()
        self._work: queue.Queue = queue.Queue()
        self._listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)

    def status(self) -> dict:
        return {"pid": os.getpid(), "state": self.state, "served": self.served,
                "started": self.started, "idle_minutes": self.idle_s / 60.0,
                "socket": str(self.path), "log": str(self.path.parent / "server.log")}

    def bind(self) -> None:
        if len(os.fsencode(self.path)) > MAX_SOCKET_PATH:
            raise SystemExit(f"dragval: error: the server's socket path {self.path} is longer "
                             f"than {MAX_SOCKET_PATH} bytes (fix: a shorter XDG_CACHE_HOME)")
        _own_folder(self.path.parent)
        if _reply({"op": "status"}, self.path, timeout_s=2.0) is not None:
            raise SystemExit(f"dragval: a server of this key is running already ({self.path})")
        self.path.unlink(missing_ok=True)  # a dead server's (this folder is the servers' own)
        self._listener.bind(str(self.path))
        self._listener.listen(8)
        threading.Thread(target=self._accept, name="dragval-server-accept", daemon=True).start()

    def _accept(self) -> None:
        while True:
            try:
                conn, _ = self._listener.accept()
            except OSError:
                return
            try:
                conn.settimeout(REPLY_TIMEOUT_S)
                lines = _Lines(conn)
                request = lines.next() or {}
                op = request.get("op")
                if op == "status":
                    _send(conn, self.status())
                elif op in ("command", "stop") and self.state == "ready" and \
                        self._busy.acquire(blocking=False):
                    conn.settimeout(None)
                    self._work.put((conn, lines, request))
                    continue
                else:
                    _send(conn, {"busy": True, **self.status()})
            except (OSError, ValueError):
                pass
            conn.close()

    def warm_up(self) -> None:
        """One small run of both density modes, before the first client."""
        from .orekit import runtime

        work = Path(tempfile.mkdtemp(prefix="dragval-server-"))
        try:
            (work / "warm.yaml").write_text(runtime.AOT_TRAINING_SCENARIO)
            with open(os.devnull, "w") as null, contextlib.redirect_stdout(null), \
                    contextlib.redirect_stderr(null):
                self.command(["run", str(work / "warm.yaml"), "--out", str(work / "run")])
        finally:
            shutil.rmtree(work, ignore_errors=True)

    def serve(self, warm: bool = True) -> None:
        from .orekit import runtime

        try:
            runtime.expect_work(float("inf"))  # many runs to come: C1 and C2 (runtime.jit_mode)
            runtime.start()
            if warm:
                self.warm_up()
            runtime.mark_served()
            self.state = "ready"
            idle_until = time.monotonic() + self.idle_s
            while True:
                try:
                    # short waits: a signal taken by a JVM thread wakes no long one (a SIGTERM to
                    # an idle server would wait out the idle time; runs.progress does the same)
                    conn, lines, request = self._work.get(timeout=POLL_S)
                except queue.Empty:
                    if time.monotonic() > idle_until:
                        return
                    continue
                try:
                    if request.get("op") == "stop":
                        _send(conn, {"stopped": True, **self.status()})
                        return
                    self._command(conn, lines, request)
                finally:
                    conn.close()
                    self._busy.release()
                    idle_until = time.monotonic() + self.idle_s
        finally:
            self.close()

    def close(self) -> None:
        self.state = "stopping"
        with contextlib.suppress(OSError):
            self._listener.close()
        self.path.unlink(missing_ok=True)

    def _command(self, conn: socket.socket, lines: _Lines, request: dict) -> None:
        lock = threading.Lock()
        done, interrupted = threading.Event(), threading.Event()

        def watch():  # the client's ^C or SIGTERM, or the client gone: the same as in its process
            while not done.is_set():
                try:
                    message = lines.next()
                except (OSError, ValueError):
                    message = None
                if done.is_set():
                    return
                signum = (message or {}).get("signal", signal.SIGTERM)
                interrupted.set()
                _thread.interrupt_main(int(signum))
                if message is None:
                    return

        _send(conn, {"accepted": True})
        self.served += 1
        tty = request.get("tty", {})
        out = _Stream(conn, "out", bool(tty.get("out")), lock)
        err = _Stream(conn, "err", bool(tty.get("err")), lock)
        threading.Thread(target=watch, name="dragval-server-watch", daemon=True).start()
        try:
            with _context(request["env"], request["cwd"]), contextlib.redirect_stdout(out), \
                    contextlib.redirect_stderr(err):
                try:
                    code = self.command(list(request["argv"]))
                except SystemExit as exc:  # argparse's usage errors and --version
                    code = _exit_code(exc)
                except KeyboardInterrupt as exc:  # outside cli.main's own handler
                    terminated = isinstance(exc, self.terminated)
                    code = 128 + (signal.SIGTERM if terminated else signal.SIGINT)
                except Exception:  # noqa: BLE001 - as an uncaught error in its own process
                    traceback.print_exc()
                    code = 1
        finally:
            done.set()
        with lock, contextlib.suppress(OSError):
            _send(conn, {"exit": int(code)})
        if interrupted.is_set() or self.stop_requested:
            # the JVM's propagation threads may still run (cli.main: they cannot be stopped);
            # the process that holds them goes, as the command's own process would
            from .runs.folder import RunLock

            RunLock.release_all()
            self.close()
            os._exit(int(code))


def _serve(args, command, terminated) -> int:
    """`dragval server serve`: a server in the foreground (`start` runs this detached)."""
    server = Server(socket_path(), args.idle_minutes * 60.0, command, terminated)

    def on_sigterm(signum, frame):  # `dragval server stop` of a busy server, or a client's
        server.stop_requested = True  # SIGTERM relayed (interrupt_main needs a handler)
        raise terminated()

    signal.signal(signal.SIGTERM, on_sigterm)
    # A server started from a background job (`nohup ... &`, a script) inherits SIGINT ignored,
    # and interrupt_main, by which a client's ^C reaches its command, does nothing for an
    # ignored signal: the command ran on to its end.
    signal.signal(signal.SIGINT, signal.default_int_handler)
    server.bind()
    try:
        server.serve(warm=not args.no_warm_up)
    except KeyboardInterrupt:  # SIGTERM or ^C to the server itself, idle
        server.close()
    return 0


# --- `dragval server start | stop | status | serve` --------------------------------------------

def _cmd_server(args, command, terminated) -> int:
    if args.action == "serve":
        return _serve(args, command, terminated)
    path = socket_path()
    running = _reply({"op": "status"}, path)
    if args.action == "status":
        if running is None:
            print(f"dragval: no server for this environment ({path.name})")
            return 3
        age = (time.time() - running["started"]) / 60.0
        print(f"dragval server: pid {running['pid']}, {running['state']}, {running['served']} "
              f"commands in {age:.0f} min, exits after {running['idle_minutes']:g} min idle; "
              f"log {running['log']}")
        return 0
    if args.action == "stop":
        if running is None:
            print("dragval: no server to stop")
            return 0
        stopped = _reply({"op": "stop"}, path)
        if stopped is None or not stopped.get("stopped"):
            # busy: SIGTERM interrupts its command as a client's ^C would
            os.kill(int(running["pid"]), signal.SIGTERM)
        deadline = time.monotonic() + 30.0
        while path.exists() and time.monotonic() < deadline:
            time.sleep(0.1)
        print(f"dragval: server {running['pid']} stopped")
        return 0
    if running is not None:
        print(f"dragval: a server is running already (pid {running['pid']}, {running['state']})")
        return 0
    _own_folder(path.parent)
    log = path.parent / "server.log"
    argv = [sys.executable, "-m", "validation", "server", "serve", "--idle-minutes",
            str(args.idle_minutes), *(["--no-warm-up"] if args.no_warm_up else [])]
    with open(log, "ab") as sink:
        child = subprocess.Popen(argv, stdin=subprocess.DEVNULL, stdout=sink, stderr=sink,
                                 cwd=path.parent, start_new_session=True)
    print(f"dragval: starting a server (pid {child.pid})"
          + ("" if args.no_warm_up else ", warming up on a 2-day run"), file=sys.stderr, flush=True)
    deadline = time.monotonic() + START_TIMEOUT_S
    while time.monotonic() < deadline:
        if child.poll() is not None:
            print(f"dragval: error: the server exited with status {child.returncode}; its log: "
                  f"{log}", file=sys.stderr)
            return 1
        if (_reply({"op": "status"}, path, timeout_s=2.0) or {}).get("state") == "ready":
            print(f"dragval: server ready (pid {child.pid}); `dragval run` and the other "
                  f"Orekit commands now run in it; it exits after {args.idle_minutes:g} min "
                  "idle or on `dragval server stop`")
            return 0
        time.sleep(0.2)
    print(f"dragval: error: the server did not get ready in {START_TIMEOUT_S:.0f} s; its log: "
          f"{log}", file=sys.stderr)
    return 1


def register(subparsers, command: Callable[[list[str]], int],
             terminated: type[BaseException]) -> None:
    """`dragval server`; `command` runs a command line in this process (cli.main), `terminated`
    is the exception its SIGTERM raises (the CLI's, so that this module needs none of it)."""
    p = subparsers.add_parser(
        "server", help="keep a warm JVM for later commands: start | stop | status",
        description="A process that has started the JVM and loaded Orekit serves later `run`, "
                    "`validate`, `compare`, `export` and `tables` commands of the same "
                    "environment, each in its turn, without their start-up cost (~4x a warm "
                    "replay for a short run). DRAGVAL_SERVER=0 runs a command in its own process.")
    p.add_argument("action", choices=("start", "stop", "status", "serve"),
                   help="start one (returns when it is ready), stop it, say whether one runs "
                        "(exit 3: none), or serve in the foreground (what start detaches)")
    p.add_argument("--idle-minutes", type=float, default=IDLE_MINUTES,
                   help="exit after this long without a command (default %(default)s)")
    p.add_argument("--no-warm-up", action="store_true",
                   help="skip the 2-day warm-up run (the first commands compile the JIT's code)")
    p.set_defaults(func=lambda args: _cmd_server(args, command, terminated))
