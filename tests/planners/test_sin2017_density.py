"""Simplified Harris-Priester lookup against the shipped table and exponential interpolation."""

import csv
import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from validation.planners.sin2017.density import TABLE_PATH, density_kg_m3

SHARED_TABLE = Path(__file__).resolve().parents[3] / "shared" / "reference" / "harris-priester-min-max.csv"


def _rows(path):
    with open(path, newline="") as f:
        return [(float(r["altitude_km"]), float(r["rho_min_g_per_km3"])) for r in csv.DictReader(f)]


ROWS = _rows(TABLE_PATH)


@pytest.mark.skipif(not SHARED_TABLE.exists(), reason="shared reference not mounted")
def test_shipped_table_is_the_reference_copy():
    assert TABLE_PATH.read_bytes() == SHARED_TABLE.read_bytes()


def test_table_rows_reproduced_exactly():
    h_m = np.array([h * 1e3 for h, _ in ROWS])
    expected = np.array([rho * 1e-12 for _, rho in ROWS])  # g/km^3 -> kg/m^3
    got = density_kg_m3(h_m)
    # the last row is reached from the segment below it, through one exp(): a few ulp
    np.testing.assert_allclose(got, expected, rtol=1e-14, atol=0)
    assert float(density_kg_m3(475e3)) == pytest.approx(
        0.7701e-12 * (0.5474 / 0.7701) ** (15 / 20), rel=1e-14)


@settings(max_examples=200, deadline=None)
@given(i=st.integers(0, len(ROWS) - 2), frac=st.floats(0, 1, exclude_max=True))
def test_interpolation_is_geometric_between_rows(i, frac):
    (h0, r0), (h1, r1) = ROWS[i], ROWS[i + 1]
    h = (h0 + frac * (h1 - h0)) * 1e3
    expected = r0 ** (1 - frac) * r1 ** frac * 1e-12  # ln(rho) linear in h
    assert float(density_kg_m3(h)) == pytest.approx(expected, rel=1e-12)


def test_monotone_decreasing_on_a_fine_grid():
    h = np.linspace(100e3, 1000e3, 90_001)
    rho = density_kg_m3(h)
    assert np.all(np.diff(rho) < 0)


def test_scale_height_extrapolates_beyond_the_table():
    (h0, r0), (h1, r1) = ROWS[-2], ROWS[-1]
    scale_m = (h1 - h0) * 1e3 / math.log(r0 / r1)
    assert float(density_kg_m3(h1 * 1e3 + 50e3)) == pytest.approx(r1 * 1e-12 * math.exp(-50e3 / scale_m), rel=1e-12)
