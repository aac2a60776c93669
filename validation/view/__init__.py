"""Rerun view of a run: the fleet in 3D (km, GCRF, UTC) beside separations, mean altitude, area,
density and, when given, planned phases and accumulated utility.

    from validation.view import log_run, view, Streamer
    view("runs/demo", save=Path("demo.rrd"))                       # a finished run
    replay(scenario, base, out, on_piece=streamer.on_piece)          # streaming while it runs

Names are loaded on first use: the CLI registers `dragval view` on every start, and importing
Rerun costs most of a second that `dragval schema` should not pay.
"""

from importlib import import_module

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
