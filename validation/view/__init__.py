"""Rerun view of a run, one tab per density case: the fleet in 3D (km, GCRF, UTC) beside
separations, mean altitude, area and density; for a planned run (a planner scenario's folder)
also the planned ghosts and planned separations, and, when given, accumulated utility.

    from validation.view import log_run, view, Streamer
    view("runs/demo", save=Path("demo.rrd"))                       # a finished run
    replay(scenario, base, out, on_piece=streamer.on_piece)          # streaming while it runs

Names are loaded on first use: the CLI registers `dragval view` on every start, and importing
Rerun costs most of a second that `dragval schema` should not pay.
"""

import os
from importlib import import_module

# Rerun's gRPC client logs every failed (re)connection on stderr, several lines per lost viewer;
# dragval reports a lost or unreachable viewer itself, in one line. Rerun reads RUST_LOG once, when
# it is first imported, which in dragval is always after this package (its modules are lazy).
os.environ.setdefault("RUST_LOG", "warn,re_grpc_client=off,re_sdk::recording_stream=off")

_WHERE = {
    "add_run_options": "command", "register": "command", "streamer_from_args": "command",
    "Utility": "recording", "log_case": "recording", "log_run": "recording",
    "open_stream": "session", "view": "session",
    "Streamer": "stream",
}

__all__ = sorted(_WHERE)


def __getattr__(name: str):
    if name not in _WHERE:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(import_module(f".{_WHERE[name]}", __name__), name)
