"""Where dragval keeps what it builds for its user, outside any run folder: the compiled Java
helpers, the JVM's ahead-of-time cache, the warm server's socket. $XDG_CACHE_HOME/dragval,
else ~/.cache/dragval (the XDG base-directory convention). Standard library only."""

from __future__ import annotations

import os
from pathlib import Path


def cache_dir(*parts: str) -> Path:
    """The user cache folder of dragval, or the subfolder `parts` of it (not created here)."""
    root = Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "dragval"
    return root.joinpath(*parts)


__all__ = ["cache_dir"]
