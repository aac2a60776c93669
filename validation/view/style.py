"""Colours: drag mode for satellites in 3D, a stable hue per satellite for the plots."""

from __future__ import annotations

import colorsys

import numpy as np

NOMINAL_RGBA = np.array([80, 170, 255, 255], dtype=np.uint8)    # minimum area: blue
MAXIMUM_RGBA = np.array([255, 110, 40, 255], dtype=np.uint8)    # maximum area: orange
PLANNED_RGBA = np.array([255, 255, 255, 140], dtype=np.uint8)   # ghosts: translucent white
EARTH_RGBA = np.array([30, 60, 110, 255], dtype=np.uint8)
GRATICULE_RGBA = np.array([120, 160, 200, 120], dtype=np.uint8)


def drag_colours(area_m2: np.ndarray, nominal_m2: float, max_m2: float) -> np.ndarray:
    """RGBA per sample: nominal blue, maximum-area orange, blended for areas in between
    (schedules may fly intermediate areas)."""
    span = max_m2 - nominal_m2
    frac = np.zeros_like(area_m2, dtype=float) if span <= 0 else (area_m2 - nominal_m2) / span
    frac = np.clip(frac, 0.0, 1.0)[..., None]
    mixed = NOMINAL_RGBA * (1.0 - frac) + MAXIMUM_RGBA * frac
    return np.round(mixed).astype(np.uint8)


def satellite_palette(n: int) -> np.ndarray:
    """n distinguishable RGBA colours; golden-ratio hue steps keep neighbours apart for any n."""
    hues = (np.arange(n) * 0.618033988749895) % 1.0
    rgb = [colorsys.hsv_to_rgb(h, 0.65, 0.95) for h in hues]
    return np.concatenate([np.round(np.array(rgb).reshape(n, 3) * 255),
                           np.full((n, 1), 255)], axis=1).astype(np.uint8)
