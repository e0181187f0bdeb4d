"""Physical constants and the tolerances shared by several layers, named with their units."""

from __future__ import annotations

#: Default gravitational acceleration of a rig [m/s²] (the paper's value).
GRAVITY_M_S2 = 9.81
#: Standard gravity [m/s²]: the unit g of rider accelerations.
G0 = 9.80665
#: Two points closer than this are "the same point" (rig validation, shared attachments,
#: cables that meet at an end) [m].
POINT_TOL_M = 1e-6
#: Two instants closer than this are the same instant [s].
TIME_EPS_S = 1e-9
#: Two poses whose chord length (|Δp| + 0.5 m/rad · |Δθ|) is below this are the same pose [m].
POSE_EPS_M = 1e-9
#: Singular values below this make a matrix rank-deficient (structure matrices, triangles of
#: attachment points) [the matrix's units: 1 and m].
RANK_TOL = 1e-9
#: Determinants of small Gram matrices below this are singular.
SINGULAR_DET = 1e-12
#: The smallest divisor used where a quantity may be exactly zero (no physical meaning).
DIVISOR_FLOOR = 1e-300
