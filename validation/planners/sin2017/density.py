"""Simplified Harris-Priester density used by Sin et al. 2017 and its 2018 recreation.

Only the minimum ("low solar activity") column of the Harris-Priester table is used and there is
no diurnal bulge, so density depends on altitude alone. Between table rows the density is
exponential, i.e. ln(rho) is linear in altitude; below the first and above the last row the
nearest segment's scale height is extrapolated (the planners never leave 400-500 km, but a
plant or a bisection may probe further).
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import numpy as np

TABLE_PATH = Path(__file__).with_name("harris_priester_min_max.csv")

# The table is in g/km^3; 1 g/km^3 = 1e-3 kg / 1e9 m^3.
_G_PER_KM3_TO_KG_PER_M3 = 1e-12


@lru_cache(maxsize=1)
def table() -> tuple[np.ndarray, np.ndarray]:
    """(altitude_m, rho_min_kg_m3) rows of the shipped table, read-only arrays."""
    data = np.genfromtxt(TABLE_PATH, delimiter=",", names=True)
    altitude_m = data["altitude_km"] * 1e3
    rho = data["rho_min_g_per_km3"] * _G_PER_KM3_TO_KG_PER_M3
    if np.any(np.diff(altitude_m) <= 0) or np.any(np.diff(rho) >= 0):
        raise ValueError(f"{TABLE_PATH.name}: altitudes must increase and densities decrease")
    altitude_m.setflags(write=False)
    rho.setflags(write=False)
    return altitude_m, rho


@lru_cache(maxsize=1)
def log_density_knots() -> tuple[np.ndarray, np.ndarray]:
    """(altitude_m, ln rho) knots: the model is exactly piecewise-linear in these.

    Symbolic back ends (CasADi) build their density from these knots so that every planner uses
    the same table and the same interpolation rule.
    """
    altitude_m, rho = table()
    log_rho = np.log(rho)
    log_rho.setflags(write=False)
    return altitude_m, log_rho


def _segment(altitude_m):
    """(i, h_i, rho_i, H_i): the table segment each altitude falls in and its scale height."""
    h_tab, rho_tab = table()
    h = np.asarray(altitude_m, dtype=float)
    i = np.clip(np.searchsorted(h_tab, h, side="right") - 1, 0, len(h_tab) - 2)
    scale_height_m = (h_tab[i + 1] - h_tab[i]) / np.log(rho_tab[i] / rho_tab[i + 1])
    return h, h_tab[i], rho_tab[i], scale_height_m


def density_kg_m3(altitude_m):
    """Density at geometric altitude(s) above the spherical Earth, kg/m^3.

    Segment i is the one whose lower row is the largest table altitude h_i <= h;
    rho = rho_i exp(-(h - h_i) / H_i) with H_i = (h_{i+1} - h_i) / ln(rho_i / rho_{i+1}).
    """
    h, h_i, rho_i, scale_height_m = _segment(altitude_m)
    return rho_i * np.exp(-(h - h_i) / scale_height_m)


def scale_height_m(altitude_m):
    """Density scale height H_i of the segment holding each altitude (m)."""
    return _segment(altitude_m)[3]
