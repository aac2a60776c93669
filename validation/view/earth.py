"""The Earth for a GCRF scene: WGS84 ellipsoid, a graticule, and its rotation (GMST).

The rotation is GMST about the GCRF z axis (IAU 1982 expression, UT1 taken as UTC), without
precession-nutation or polar motion: the drawn Earth is off by ~0.2° in 2014 (precession since
J2000), fine for seeing where a satellite is, not for geolocation.
"""

from __future__ import annotations

import numpy as np

from ..config.constants import EARTH_MU_M3_S2, WGS84_EQUATORIAL_RADIUS_M

WGS84_A_KM = WGS84_EQUATORIAL_RADIUS_M / 1e3
WGS84_F = 1.0 / 298.257223563
WGS84_B_KM = WGS84_A_KM * (1.0 - WGS84_F)
MU_EARTH_KM3_S2 = EARTH_MU_M3_S2 / 1e9

_J2000_UTC = np.datetime64("2000-01-01T12:00:00", "ns")


def gmst_rad(time_utc: np.ndarray) -> np.ndarray:
    """Greenwich mean sidereal angle at UTC instants (datetime64), in [0, 2π)."""
    d = (np.asarray(time_utc, dtype="datetime64[ns]") - _J2000_UTC).astype("int64") / 86400e9
    t = d / 36525.0
    deg = 280.46061837 + 360.98564736629 * d + 0.000387933 * t ** 2 - t ** 3 / 38710000.0
    return np.radians(np.mod(deg, 360.0))


def z_rotation_quaternions_xyzw(angle_rad: np.ndarray) -> np.ndarray:
    half = 0.5 * np.asarray(angle_rad, dtype=float)
    zeros = np.zeros_like(half)
    return np.stack([zeros, zeros, np.sin(half), np.cos(half)], axis=-1)


def graticule_strips_km(step_deg: float = 30.0, points: int = 73,
                        lift: float = 1.002) -> list[np.ndarray]:
    """Meridians and parallels every `step_deg` on the ellipsoid (Earth-fixed), slightly lifted
    so they are not hidden inside the solid surface; without them a rotating ellipsoid looks still."""
    strips = []
    lat_line = np.radians(np.linspace(-90.0, 90.0, points))
    for lon in np.radians(np.arange(0.0, 360.0, step_deg)):
        strips.append(_surface_km(lat_line, np.full_like(lat_line, lon), lift))
    lon_line = np.radians(np.linspace(0.0, 360.0, 2 * points))
    for lat in np.radians(np.arange(-90.0 + step_deg, 90.0, step_deg)):
        strips.append(_surface_km(np.full_like(lon_line, lat), lon_line, lift))
    return strips


def _surface_km(lat_rad: np.ndarray, lon_rad: np.ndarray, lift: float) -> np.ndarray:
    """Points on the ellipsoid surface (parametric latitude), scaled by `lift`."""
    return lift * np.stack([WGS84_A_KM * np.cos(lat_rad) * np.cos(lon_rad),
                            WGS84_A_KM * np.cos(lat_rad) * np.sin(lon_rad),
                            WGS84_B_KM * np.sin(lat_rad)], axis=-1)


def orbital_period_s(sma_km: float) -> float:
    return float(2.0 * np.pi * np.sqrt(sma_km ** 3 / MU_EARTH_KM3_S2))
