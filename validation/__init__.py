"""dragval: what does a differential-drag schedule really achieve? Replay it in Orekit.

Library API for notebooks:

    from validation import load_scenario, replay, load_run, metrics
"""

from . import metrics
from .replay import load_run, replay
from .scenario import load_scenario

__all__ = ["load_scenario", "replay", "load_run", "metrics"]
