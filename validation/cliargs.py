"""Argument types shared by the `dragval` subcommands: argparse reports a bad value as
`dragval <cmd>: error: argument --x: ...` with exit status 2, before anything runs."""

from __future__ import annotations

import argparse
import math

MAX_THREADS = 64  # as execution.threads in the scenario schema


def threads(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r:.40} is not a whole number") from None
    if not 1 <= value <= MAX_THREADS:
        raise argparse.ArgumentTypeError(f"must be between 1 and {MAX_THREADS}")
    return value


def tolerance(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r:.40} is not a number") from None
    if not (math.isfinite(value) and value >= 0):
        raise argparse.ArgumentTypeError("must be a finite number >= 0")
    return value


def add_yes_large(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--yes-large", action="store_true",
                        help="run even beyond the size limit (30 million trajectory rows, "
                             "~12 GB in memory while the run folder is assembled)")
