"""Layer 3, paths and timing: pose paths q(s), the physical limits in canonical form, the
TOPP-RA and jerk-limited stages, time scalings s(t) as values, and Ruckig PTP moves.
"""
