"""Physical constants and the tolerances shared by several layers, named with their units."""

from __future__ import annotations

GRAVITY_M_S2 = 9.81
#: Two points closer than this are "the same point" in rig validation [m].
POINT_TOL_M = 1e-6

G0 = 9.80665
