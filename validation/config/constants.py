"""Physical constants used outside Orekit, each written once.

They are Orekit's own values (`org.orekit.utils.Constants`, tests/test_physics.py checks it), so
an altitude, a planner's orbit and the truth model's Earth agree to the bit.
"""

WGS84_EQUATORIAL_RADIUS_M = 6378137.0  # WGS-84 a (NIMA TR8350.2); Constants.WGS84_EARTH_EQUATORIAL_RADIUS
EARTH_MU_M3_S2 = 3.986004418e14  # WGS-84 GM (EGM96); Constants.WGS84_EARTH_MU
