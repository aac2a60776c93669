"""Errors a user can act on.

Every mistake in the user's input becomes one `InputError` naming the field and the fix; the CLI
prints it on one line and exits with status 2.
"""

from __future__ import annotations

import sys


class InputError(Exception):
    """Bad input: names the offending field and how to fix it."""

    exit_code = 2

    def __init__(self, field: str, problem: str, fix: str | None = None):
        self.field = field
        self.problem = problem
        self.fix = fix
        super().__init__(self.one_line())

    def one_line(self) -> str:
        text = f"{self.field}: {self.problem}"
        if self.fix:
            text += f" (fix: {self.fix})"
        # one line whatever the input echoed into it (a YAML key may hold a newline)
        return text.replace("\r", "\\r").replace("\n", "\\n")


class OrekitDataError(InputError):
    """The Orekit data source is missing or unreadable."""


class InfeasiblePlan(InputError):
    """A planner proved that the requested target cannot be met."""


def warn(message: str) -> None:
    """One line on stderr: what dragval did on the user's behalf (recomputed, skipped, ...)."""
    print(f"dragval: warning: {message}", file=sys.stderr, flush=True)
