"""Where a recording goes: a file, a running viewer (gRPC), or a viewer spawned for it.

Every destination is checked before anything is written, so that bad input costs nothing: a
`--save` path must be a `.rrd` name in an existing folder, and a viewer address must accept a
connection (a closed port would otherwise only show when the recording is flushed, after the
work). A file is written under a temporary name beside its target (`.<name>.<random>.tmp`, what
the run-folder code knows as an atomic writer's) and renamed into place once complete, so an
interrupted or killed command never leaves half a recording under the real name.

A machine without a viewer binary or a display cannot spawn one; then the recording is saved
next to the run instead and the user is told so on stderr, rather than failing the command.
"""

from __future__ import annotations

import os
import secrets
import shutil
import socket
import sys
from pathlib import Path
from urllib.parse import urlsplit

import rerun as rr

from ..config.errors import InputError

APPLICATION_ID = "dragval"
VIEW_FILE = "view.rrd"
DEFAULT_PORT = 9876
# a viewer across a network answers well within this; an unreachable host is not worth more
REACH_TIMEOUT_S = 3.0
VIEWER_FIX = ("start a viewer (`rerun`, or `rerun --serve-web` on a machine without a display) "
              "and give the address it prints, host:port")


class ViewerLost(InputError):
    """The viewer stopped taking the recording (closed, or its address went away)."""


def spawn_unavailable_reason() -> str | None:
    """Why a viewer cannot be spawned here, or None when it can."""
    if shutil.which("rerun") is None:
        return "no Rerun viewer binary (`rerun`) on the PATH"
    if sys.platform.startswith("linux") and not (os.environ.get("DISPLAY")
                                                  or os.environ.get("WAYLAND_DISPLAY")):
        return "no display (DISPLAY and WAYLAND_DISPLAY are unset)"
    return None


def grpc_url(address: str) -> str:
    """A viewer address as Rerun wants it: `host:port` (or a bare port) becomes
    rerun+http://host:port/proxy; full rerun+http(s):// URLs pass through."""
    if "://" in address:
        return address
    host, _, port = address.rpartition(":")
    return f"rerun+http://{host or '127.0.0.1'}:{port or DEFAULT_PORT}/proxy"


def check_viewer(address: str, field: str) -> str:
    """The gRPC URL of `address` once something accepts a connection there."""
    url = grpc_url(address)
    try:
        parts = urlsplit(url)
        host = parts.hostname
        port = parts.port or (DEFAULT_PORT if parts.scheme.endswith("+http") else 443)
    except ValueError:
        host = None
    if not host:
        raise InputError(field, f"{address!r:.80} is not a viewer address",
                         "give host:port, e.g. 127.0.0.1:9876, or rerun+http://host:port/proxy")
    try:
        socket.create_connection((host, port), timeout=REACH_TIMEOUT_S).close()
    except OSError as exc:
        raise InputError(field, f"no Rerun viewer answers at {host}:{port} "
                                f"({exc.strerror or exc})", VIEWER_FIX) from None
    return url


def check_save(path: Path) -> Path:
    """A `--save` target: a .rrd name in a folder that exists (an existing file is replaced)."""
    path = Path(path)
    if path.is_dir():
        raise InputError("--save", f"'{path}' is a folder",
                         f"give a file in it, e.g. {path / 'run.rrd'}")
    if path.suffix != ".rrd":
        raise InputError("--save", f"'{path}' does not end in .rrd",
                         "give a file name ending in .rrd")
    if not path.parent.is_dir():
        raise InputError("--save", f"folder '{path.parent}' does not exist",
                         "create it first, or save into an existing folder")
    return path


class Recording(rr.RecordingStream):
    """A recording stream that knows the file it writes (under a temporary name until `close`)
    and the viewer it feeds, with the option that named it, for messages."""

    def __init__(self, name: str, viewer_field: str):
        super().__init__(APPLICATION_ID)
        self.send_recording_name(name)
        self.file: Path | None = None
        self.partial: Path | None = None
        self.viewer: str | None = None
        self.viewer_field = viewer_field

    def attach(self, sinks: list, file: Path | None, field: str) -> None:
        """Start sending to `sinks`, and to `file` (under its temporary name) when given; `field`
        names the file in errors."""
        if file is not None:
            self.file = Path(file)
            self.partial = self.file.with_name(f".{self.file.name}.{secrets.token_hex(6)}.tmp")
            sinks.append(rr.FileSink(str(self.partial)))
        try:
            self.set_sinks(*sinks)
        except RuntimeError as exc:       # the file sink creates its file here
            self.discard()
            raise InputError(field, f"cannot write '{self.file}' ({exc})",
                             "choose a folder you can write to") from None

    def close(self, into: Path | None = None) -> Path | None:
        """Flush and end the recording; the file, when there is one, goes to `into` (default
        `self.file`), and that path is returned. A viewer that stopped taking the recording
        raises ViewerLost, and then no file is kept either: the command as a whole failed."""
        try:
            self.flush()
        except RuntimeError as exc:
            self.discard()
            if self.viewer is None:
                raise
            raise ViewerLost(self.viewer_field, f"the Rerun viewer at {self.viewer} stopped taking "
                                                f"the recording ({exc})",
                             "keep the viewer open until dragval ends; `dragval view RUN_DIR` "
                             "sends a finished run again") from None
        self.disconnect()
        if self.partial is None:
            return None
        target = Path(into or self.file)
        os.replace(self.partial, target)
        self.partial = None
        return target

    def discard(self) -> None:
        """End the recording and delete its file: what a failed or interrupted command does."""
        self.disconnect()
        if self.partial is not None:
            self.partial.unlink(missing_ok=True)
            self.partial = None


def open_stream(name: str, *, save: Path | None, connect: str | None, spawn: bool,
                fallback: Path, viewer_field: str = "--connect") -> tuple[Recording, Path | None]:
    """A recording stream with its sinks attached, and the file it will write (if any). With no
    sink asked for, or a spawn that cannot happen, it writes `fallback`. `viewer_field` names
    the option that gave the viewer, in errors."""
    save = check_save(save) if save is not None else None
    url = check_viewer(connect, viewer_field) if connect else None
    file_field = "--save" if save is not None else str(fallback.parent)
    rec = Recording(name, viewer_field)
    sinks = []
    if spawn:
        reason = spawn_unavailable_reason()
        if reason is None:
            rec.spawn(port=DEFAULT_PORT, connect=False)
            rec.viewer = grpc_url(f"127.0.0.1:{DEFAULT_PORT}")
            sinks.append(rr.GrpcSink(rec.viewer))
        else:
            print(f"dragval: cannot spawn a Rerun viewer ({reason}); saving {fallback} instead "
                  f"(open it with `rerun {fallback}`)", file=sys.stderr)
            save = save or fallback
    if url:
        rec.viewer = url
        sinks.append(rr.GrpcSink(url))
    if save is None and not sinks:
        save = fallback
    if save is not None and save == fallback:
        fallback.parent.mkdir(parents=True, exist_ok=True)   # runs/ before the first run
    rec.attach(sinks, save, file_field)
    return rec, rec.file


def close_stream(rec: Recording) -> Path | None:
    """Flush everything, end the connection and put the file in place (see Recording.close)."""
    return rec.close()


def view(run_dir: str | Path, *, save: Path | None = None, connect: str | None = None,
         spawn: bool = False, cases: list[str] | None = None, decimate: int = 1,
         rotate_earth: bool = True, planned=None, utility=None) -> Path | None:
    """Send the finished run in `run_dir` to a file, a viewer, or both; returns the file written.
    With nowhere to send it (or no viewer to spawn) the file is `<run_dir>/view.rrd`. `planned`
    defaults to the run folder's plan (recording.log_run)."""
    from ..runs.folder import load_run
    from .facts import ViewFacts
    from .recording import chosen_cases, log_run

    run = load_run(run_dir)          # InputError for a missing or incomplete folder
    chosen_cases(ViewFacts.from_run(run).cases, cases)   # before any file exists
    rec, _ = open_stream(run.manifest.get("scenario", Path(run_dir).name), save=save,
                         connect=connect, spawn=spawn, fallback=Path(run_dir) / VIEW_FILE,
                         viewer_field="--connect" if connect else "viewer")
    try:
        log_run(run, rec, decimate, cases=cases, planned=planned, utility=utility,
                rotate_earth=rotate_earth)
    except BaseException:
        rec.discard()
        raise
    return rec.close()
