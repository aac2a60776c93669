"""Command-line glue: `dragval view RUN_DIR ...` and `dragval run --rerun [ADDRESS]`.

The lead's cli.py calls `register(subparsers)` and, for `run`, `add_run_options(parser)` then
`streamer_from_args(args, scenario, out)`; errors are InputError, which cli.main turns into one
line on stderr and exit status 2. Rerun is imported only when a command uses it.
"""

from __future__ import annotations

import argparse
from pathlib import Path

SPAWN = "spawn"     # `--rerun` without an address


def _positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        value = 0
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected a whole number >= 1, got {text!r}")
    return value


def register(subparsers) -> argparse.ArgumentParser:
    p = subparsers.add_parser(
        "view", help="show a finished run in Rerun (3D fleet, separations, altitude, area, density)",
        description="Send a run folder to Rerun: spawn a viewer (default), save a .rrd, or stream "
                    "to a running viewer. Without a viewer binary or a display the recording is "
                    "saved as RUN_DIR/view.rrd.")
    p.add_argument("run_dir", metavar="RUN_DIR", help="a folder written by `dragval run`")
    p.add_argument("--save", metavar="FILE.rrd", type=Path, help="write the recording to this file")
    p.add_argument("--connect", metavar="ADDRESS",
                   help="a running viewer: host:port or rerun+http://host:port/proxy")
    p.add_argument("--case", metavar="LABEL", action="append",
                   help="only this density case (repeatable; default: all)")
    p.add_argument("--decimate", metavar="N", type=_positive_int, default=1,
                   help="keep every N-th sample (default 1: all)")
    p.add_argument("--fixed-earth", action="store_true",
                   help="do not turn the Earth with GMST (it turns by default)")
    p.set_defaults(func=cmd_view)
    return p


def cmd_view(args) -> int:
    from .session import view

    spawn = not (args.save or args.connect)
    written = view(args.run_dir, save=args.save, connect=args.connect, spawn=spawn,
                   cases=args.case, decimate=args.decimate, rotate_earth=not args.fixed_earth)
    targets = [str(t) for t in (written, args.connect) if t]
    print(f"{args.run_dir}: sent to {' and '.join(targets) if targets else 'the spawned viewer'}")
    return 0


def add_run_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--rerun", metavar="ADDRESS", nargs="?", const=SPAWN,
                        help="stream each satellite to Rerun as it finishes: a spawned viewer, "
                             "or the viewer at ADDRESS (host:port); without a display the "
                             "recording is saved as <out>/view.rrd")
    parser.add_argument("--rerun-decimate", metavar="N", type=_positive_int, default=1,
                        help="keep every N-th sample in the stream (default 1)")


def streamer_from_args(args, scenario, out: Path):
    """The streamer `--rerun` asks for, or None; the viewer address is checked here, before the
    run starts. Pass `on_piece` to replay, then call `close(run_dir)`; after a failed or
    interrupted replay `close()` (a recording meant for <out>/view.rrd is then discarded)."""
    address = getattr(args, "rerun", None)
    if address is None:
        return None
    from .session import VIEW_FILE, open_stream
    from .stream import Streamer

    out = Path(out)
    # the run folder only exists once committed: the recording is written beside it under a
    # hidden temporary name (Recording) and close() renames it into the folder
    fallback = out.parent / f"{out.name}.{VIEW_FILE}"
    rec, saved = open_stream(scenario.name, save=None, connect=None if address == SPAWN else address,
                             spawn=address == SPAWN, fallback=fallback, viewer_field="--rerun")
    return Streamer.from_scenario(scenario, rec, decimate=getattr(args, "rerun_decimate", 1),
                                  into_run=saved == fallback)
