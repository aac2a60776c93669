"""What the package's own code is, as a digest: results are keyed by it (the run key) and a
warm server by it (`validation.cliserver`). Standard library only: the CLI's client side
computes it before it imports anything heavy."""

from __future__ import annotations

import functools
import hashlib
from pathlib import Path

PACKAGE = Path(__file__).parents[1]  # validation/: every layer


@functools.lru_cache(maxsize=1)
def code_digest() -> str:
    """Digest of the package's own source: a code change invalidates cached results.

    Computed once per process, so a long run (or a server) keys its results by the code it
    loaded."""
    h = hashlib.sha256()
    for p in sorted(PACKAGE.rglob("*")):
        if p.suffix in (".py", ".java", ".csv") and "__pycache__" not in p.parts:
            h.update(str(p.relative_to(PACKAGE)).encode())
            h.update(p.read_bytes())
    return h.hexdigest()[:16]


__all__ = ["code_digest"]
