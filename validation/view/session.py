"""Where a recording goes: a file, a running viewer (gRPC), or a viewer spawned for it.

A machine without a viewer binary or a display cannot spawn one; then the recording is saved
next to the run instead and the user is told so on stderr, rather than failing the command.
"""

from __future__ import annotations

import os
import shutil
import sys
from pathlib import Path

import rerun as rr

APPLICATION_ID = "dragval"
VIEW_FILE = "view.rrd"
DEFAULT_PORT = 9876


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


def open_stream(name: str, *, save: Path | None, connect: str | None, spawn: bool,
                fallback: Path) -> tuple[rr.RecordingStream, Path | None]:
    """A recording stream with its sinks attached, and the file it writes (if any). With no sink
    asked for, or a spawn that cannot happen, it writes `fallback`."""
    rec = rr.RecordingStream(APPLICATION_ID)
    rec.send_recording_name(name)
    sinks = []
    if spawn:
        reason = spawn_unavailable_reason()
        if reason is None:
            rec.spawn(port=DEFAULT_PORT, connect=False)
            sinks.append(rr.GrpcSink(grpc_url(f"127.0.0.1:{DEFAULT_PORT}")))
        else:
            print(f"dragval: cannot spawn a Rerun viewer ({reason}); saving {fallback} instead "
                  f"(open it with `rerun {fallback}`)", file=sys.stderr)
            save = save or fallback
    if connect:
        sinks.append(rr.GrpcSink(grpc_url(connect)))
    if save is None and not sinks:
        save = fallback
    if save is not None:
        Path(save).parent.mkdir(parents=True, exist_ok=True)
        sinks.append(rr.FileSink(str(save)))
    rec.set_sinks(*sinks)
    return rec, (Path(save) if save is not None else None)


def close_stream(rec: rr.RecordingStream) -> None:
    """Flush everything and end the file (footer) or connection."""
    rec.flush()
    rec.disconnect()


def view(run_dir: str | Path, *, save: Path | None = None, connect: str | None = None,
         spawn: bool = False, cases: list[str] | None = None, decimate: int = 1,
         rotate_earth: bool = True, planned=None, utility=None) -> Path | None:
    """Send the finished run in `run_dir` to a file, a viewer, or both; returns the file written.
    With nowhere to send it (or no viewer to spawn) the file is `<run_dir>/view.rrd`."""
    from ..replay import load_run
    from .recording import log_run

    run = load_run(run_dir)          # InputError for a missing or incomplete folder
    rec, written = open_stream(run.manifest.get("scenario", Path(run_dir).name), save=save,
                               connect=connect, spawn=spawn, fallback=Path(run_dir) / VIEW_FILE)
    try:
        log_run(run, rec, decimate, cases=cases, planned=planned, utility=utility,
                rotate_earth=rotate_earth)
    finally:
        close_stream(rec)
    return written
