"""Rerun view of a run: the fleet in 3D (km, GCRF, UTC) beside separations, altitude, area,
density and, when given, planned phases and accumulated utility.

    from validation.view import log_run, view, Streamer
    view("runs/demo", save=Path("demo.rrd"))                       # a finished run
    replay(scenario, base, out, on_piece=streamer.on_piece)          # streaming while it runs
"""

from .command import add_run_options, register, streamer_from_args
from .recording import Utility, log_case, log_run
from .session import open_stream, view
from .stream import Streamer

__all__ = ["log_run", "log_case", "view", "open_stream", "Streamer", "Utility", "register",
           "add_run_options", "streamer_from_args"]
