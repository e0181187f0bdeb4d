"""What the rider feels along a path, in the timing's canonical forms.

The specific force at the rider point (r = R ρ from P, ρ in {P}) along a path q(s) with
u = s̈, x = ṡ² is affine in (u, x):

    f = a_point − g = A u + B x + C,   A = p′ + w × r,   B = p″ + w′ × r + w × (w × r),
    C = (0, 0, g),                     G = Rᵀ f / g₀  [g, rider axes = platform axes],

so its bounds are TOPP-RA constraints (`v = G`, `F v ≤ g`: the envelope's levels per axis and
side) and node rows of the jerk-limited stage. Its rate, with Ṙᵀ = −Rᵀ [ω]×, ω = w ṡ,
A′ = B and B′ = p‴ + w″ × r + 2 w′ × (w × r) + w × (w′ × r) + w × (w × (w × r)), is

    dG/dt = ṡ Rᵀ [A u_s + (3 B − w × A) u + (B′ − w × B) x − w × C] / g₀,   u_s = du/ds,

the third-order form of a rate row (with a constant term r_c): the onset limit of the
jerk-limited stage. The verifier computes G from the samples with its own code.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from ..base.arrays import cross
from ..base.units import G0
from .path import PathSample, PosePath


@dataclass(frozen=True)
class RiderLimits:
    """The rider envelope as the timing plans it: the rider point ρ (3,) in {P} [m], gravity
    [m/s²], the levels of G per axis that hold for any duration, lo (3,) ≤ G ≤ hi (3,) [g], and
    the onset limit |dG/dt| ≤ onset_max [g/s]. `next_lo`, `next_hi` (3,) [g]: just inside the
    envelope's next levels beyond those (STATIC_HEADROOM_G short of them; the levels themselves
    where there is none), which bound G with `hurry` where a level was moved to the path's own
    static G (`rider_canonical_from_path`): a timing that keeps the moved level there may dwell
    beyond the sustained one longer than the envelope allows, one that may go up to the next
    level passes sooner."""

    point: np.ndarray
    gravity: float
    lo: np.ndarray
    hi: np.ndarray
    onset_max: float
    next_lo: np.ndarray | None = None
    next_hi: np.ndarray | None = None
    hurry: bool = False

    @classmethod
    def from_safety(cls, safety, gravity: float) -> RiderLimits:
        """From a rig's `planner.model.safety.SafetyFile`: on each axis and side the tightest
        level of its envelope (beyond the others only for their allowed time, beyond this one
        never), so a timing within them meets every entry at any duration."""
        env = safety.envelope
        hi = np.array([min(g for _, g in env[ax].max) for ax in "xyz"])
        lo = np.array([max(g for _, g in env[ax].min) for ax in "xyz"])
        next_hi = np.array([min((g - STATIC_HEADROOM_G for _, g in env[ax].max if g - STATIC_HEADROOM_G > h), default=h)
                            for ax, h in zip("xyz", hi)])
        next_lo = np.array([max((g + STATIC_HEADROOM_G for _, g in env[ax].min if g + STATIC_HEADROOM_G < h), default=h)
                            for ax, h in zip("xyz", lo)])
        return cls(point=np.asarray(safety.rider_point_m, dtype=float), gravity=float(gravity), lo=lo, hi=hi,
                   onset_max=float(safety.onset_max_g_s), next_lo=next_lo, next_hi=next_hi)

    def hurrying(self) -> RiderLimits | None:
        """These limits with `hurry`, or None where that bounds nothing more (no next level)."""
        if self.hurry or self.next_hi is None or (np.array_equal(self.next_hi, self.hi) and np.array_equal(self.next_lo, self.lo)):
            return None
        return replace(self, hurry=True)


def specific_force_terms_from_path(ps: PathSample, rider: RiderLimits, *, third: bool = False) -> tuple[np.ndarray, ...]:
    """(A, B, C) (N, 3) in {B} [m/s² per unit of u, x, 1]: f = A u + B x + C at the rider point;
    with `third` also A × w and B′ = dB/ds (the sample must carry dddp, ddw)."""
    r = ps.R @ rider.point
    wxr = cross(ps.w, r)
    A = ps.dp + wxr
    dwxr = cross(ps.dw, r)
    B = ps.ddp + dwxr + cross(ps.w, wxr)
    C = np.broadcast_to(np.array([0.0, 0.0, rider.gravity]), A.shape)
    if not third:
        return A, B, C
    B1 = ps.dddp + cross(ps.ddw, r) + 2 * cross(ps.dw, wxr) + cross(ps.w, dwxr) + cross(ps.w, cross(ps.w, wxr))
    return A, B, C, B1


def _in_rider_frame(R: np.ndarray, f: np.ndarray) -> np.ndarray:
    return np.einsum("kji,kj->ki", R, f) / G0


def rider_canonical_from_path(ps: PathSample, rider: RiderLimits):
    """The rider envelope in canonical form at path samples: (a, b, c) (N, 3) with
    G = a u + b x + c, and (F, g) (N, 6, 3), (N, 6): lo ≤ G ≤ hi. Where the path's own static
    G (c) is beyond a level, that level is moved to it (the pose itself is the author's choice:
    a held one is checked before any timing, a passed one by the envelope's durations), and
    with `rider.hurry` up to just below the envelope's next level there (`RiderLimits`)."""
    A, B, C = specific_force_terms_from_path(ps, rider)
    a, b, c = (_in_rider_frame(ps.R, x) for x in (A, B, C))
    hi = np.maximum(rider.hi, c + STATIC_HEADROOM_G)
    lo = np.minimum(rider.lo, c - STATIC_HEADROOM_G)
    if rider.hurry:  # where the level was moved: up to (just below) the next one
        hi = np.where(hi > rider.hi, np.maximum(hi, rider.next_hi), hi)
        lo = np.where(lo < rider.lo, np.minimum(lo, rider.next_lo), lo)
    F = np.broadcast_to(np.concatenate([np.eye(3), -np.eye(3)]), (c.shape[0], 6, 3))
    return a, b, c, F, np.concatenate([hi, -lo], axis=1)


#: Where the path's static G is already beyond a planned level, the level leaves this much room
#: around it [g] (the timing must still be able to move there).
STATIC_HEADROOM_G = 0.02


def onset_rows_from_path(ps: PathSample, rider: RiderLimits) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The onset as rate rows (N, 3) per rider axis [g/s per ṡ]: dG/dt = ṡ (r_us u_s + r_u u +
    r_x x + r_c); the sample must carry its third derivatives."""
    A, B, C, B1 = specific_force_terms_from_path(ps, rider, third=True)
    R = ps.R
    return (_in_rider_frame(R, A), _in_rider_frame(R, 3 * B - cross(ps.w, A)), _in_rider_frame(R, B1 - cross(ps.w, B)),
            _in_rider_frame(R, -cross(ps.w, C)))


def rider_from_sample(ps: PathSample, sd: np.ndarray, sdd: np.ndarray, sddd: np.ndarray, rider: RiderLimits) -> tuple[np.ndarray, np.ndarray]:
    """G (K, 3) [g] and dG/dt (K, 3) [g/s] at the rider point from a path sample with its
    third derivatives and the timing's ṡ, s̈, s⃛ there."""
    A, B, C, B1 = specific_force_terms_from_path(ps, rider, third=True)
    G = _in_rider_frame(ps.R, A * sdd[:, None] + B * (sd**2)[:, None] + C)
    w = ps.w
    rate = A * sddd[:, None] + (3 * B - cross(w, A)) * (sd * sdd)[:, None] + (B1 - cross(w, B)) * (sd**3)[:, None] - cross(w, C) * sd[:, None]
    return G, _in_rider_frame(ps.R, rate)


def rider_at_times(path: PosePath, scaling, t: np.ndarray, rider: RiderLimits) -> tuple[np.ndarray, np.ndarray]:
    """G (K, 3) [g] and dG/dt (K, 3) [g/s] at the rider point of a timed path at times t."""
    s, sd, sdd = scaling.at_time(t)
    return rider_from_sample(path.evaluate(s, third=True), sd, sdd, scaling.jerk_at(t), rider)
