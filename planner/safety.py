"""Rider and machine safety beyond the cable limits: what the rider feels, the motion-sickness
dose, cable interference, floor and ceiling (issue 6). Pure functions over sample arrays, used
by `planner.verify`; the rig file's `safety` section configures them (`SafetyFile`), a ride may
only tighten it (`SafetyOverride`).

Rider frame: the rider sits at `rider_point_m` in {P} facing +x, +y to the left, +z up (the
platform axes). G = Rᵀ (a_point − g) / g₀ (g₀ the standard 9.80665 m/s²), so a rider at rest reads
(0, 0, g/g₀) ≈ (0, 0, +1) g.
"""

from __future__ import annotations

from typing import Annotated

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, model_validator

from .transforms import accelerations_of_points, dot, norms

G0 = 9.80665
Vec3 = Annotated[list[float], Field(min_length=3, max_length=3)]
Entry = Annotated[list[float], Field(min_length=2, max_length=2)]


class _Frozen(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")


def _default_envelope() -> dict[str, dict[str, list[list[float]]]]:
    return {
        "x": {"max": [[0.0, 1.0], [0.2, 0.7], [2.0, 0.5]], "min": [[0.0, -1.0], [0.2, -0.7], [2.0, -0.5]]},
        "y": {"max": [[0.0, 0.8], [0.2, 0.6], [2.0, 0.4]], "min": [[0.0, -0.8], [0.2, -0.6], [2.0, -0.4]]},
        "z": {"max": [[0.0, 2.0], [0.2, 1.8], [2.0, 1.5]], "min": [[0.0, 0.0], [0.2, 0.2], [2.0, 0.5]]},
    }


class AxisEnvelope(_Frozen):
    """Allowed G on one rider axis versus duration: each [d, g] of `max` means G may exceed g
    for at most d seconds at a time (d = 0: never); `min` likewise for G below g."""

    max: list[Entry]
    min: list[Entry]

    @model_validator(mode="after")
    def _valid(self) -> AxisEnvelope:
        for side in (self.max, self.min):
            if not side or any(d < 0 for d, _ in side) or not any(d == 0 for d, _ in side):
                raise ValueError("each side needs entries [duration_s ≥ 0, g], one of them with duration 0 (never beyond)")
        return self


class BoxFile(_Frozen):
    center_m: Vec3 = Field(default=[0.0, 0.0, 0.2], description="cockpit box centre in {P} [m]")
    half_extents_m: Vec3 = Field(default=[0.2, 0.2, 0.2], description="half sizes along the {P} axes [m]")


class SafetyFile(_Frozen):
    """Rider envelope, motion-sickness dose and interference settings of a rig (all have defaults)."""

    rider_point_m: Vec3 = Field(default=[0.0, 0.0, 0.35], description="rider reference point (head) in {P} [m]")
    envelope: dict[str, AxisEnvelope] = Field(default_factory=lambda: {k: AxisEnvelope(**v) for k, v in _default_envelope().items()})
    onset_max_g_s: float = Field(default=8.0, gt=0, description="largest |dG/dt| on any rider axis [g/s]")
    msdv_max_m_s15: float = Field(default=30.0, gt=0, description="ISO 2631-1 motion-sickness dose value limit per axis [m/s^1.5]")
    body_box: BoxFile = Field(default_factory=BoxFile, description="the cockpit body in {P}, a box")
    clearance_m: float = Field(default=0.02, ge=0, description="least distance between cables, and cables and the body [m]")
    attachment_exclusion_m: float = Field(default=0.1, ge=0, description="cable length next to its attachment not checked against the body [m]")
    floor_z_m: float | None = Field(default=None, description="floor height in {B} (default: the lowest anchor) [m]")
    ceiling_z_m: float | None = Field(default=None, description="ceiling height in {B} (default: the highest anchor) [m]")
    max_ride_envelope_scale: float = Field(default=1.0, gt=0, description="rides may scale the envelope up to this (1: only tighten)")


class SafetyOverride(_Frozen):
    """Per-ride safety settings: only tighter than the rig's (unless the rig allows more)."""

    rider_point_m: Vec3 | None = None
    envelope_scale: float | None = Field(default=None, gt=0, description="scale of the G deviations from rest (0, 0, 1) allowed")
    onset_max_g_s: float | None = Field(default=None, gt=0)
    msdv_max_m_s15: float | None = Field(default=None, gt=0)
    clearance_m: float | None = Field(default=None, ge=0)


def effective_safety(rig: SafetyFile, ride: SafetyOverride | None) -> tuple[SafetyFile, float]:
    """The rig's settings with a ride's tightening applied, and the envelope scale. Raises
    ValueError naming the field that would loosen the rig's settings."""
    if ride is None:
        return rig, 1.0
    scale = 1.0 if ride.envelope_scale is None else ride.envelope_scale
    if scale > rig.max_ride_envelope_scale:
        raise ValueError(f"safety.envelope_scale: {scale} would loosen the rig's envelope (the rig allows up to {rig.max_ride_envelope_scale})")
    for name, looser in (("onset_max_g_s", lambda a, b: a > b), ("msdv_max_m_s15", lambda a, b: a > b), ("clearance_m", lambda a, b: a < b)):
        v = getattr(ride, name)
        if v is not None and looser(v, getattr(rig, name)):
            raise ValueError(f"safety.{name}: {v} would loosen the rig's {getattr(rig, name)}")
    data = rig.model_dump() | ride.model_dump(exclude_none=True, exclude={"envelope_scale"})
    env = {
        ax: {side: [[d, (1.0 if ax == "z" else 0.0) + scale * (g - (1.0 if ax == "z" else 0.0))] for d, g in getattr(e, side)]
             for side in ("max", "min")}
        for ax, e in rig.envelope.items()
    }
    data["envelope"] = env
    return SafetyFile.model_validate(data), scale


# ----------------------------------------------------------------------------- rider


def rider_g_from_samples(R, omega, a, alpha, point, gravity=9.81):
    """Specific force at the rider point in the rider (platform) frame [g], (K, 3).
    R: (K, 3, 3) platform rotations; a, alpha, omega (K, 3) of P in {B}."""
    f = accelerations_of_points(a, alpha, omega, R @ np.asarray(point, dtype=float)) - np.array([0.0, 0.0, -gravity])
    return np.einsum("kji,kj->ki", R, f) / G0


def longest_runs(mask: np.ndarray, h: float) -> tuple[float, int]:
    """Longest run of True in a 1-D mask [s] (runs of n samples last n·h) and where it starts."""
    if not mask.any():
        return 0.0, -1
    m = np.concatenate([[False], mask, [False]]).astype(np.int8)
    d = np.diff(m)
    starts, ends = np.flatnonzero(d == 1), np.flatnonzero(d == -1)
    k = int(np.argmax(ends - starts))
    return float((ends[k] - starts[k]) * h), int(starts[k])


def envelope_violations(G: np.ndarray, envelope: dict[str, AxisEnvelope], h: float) -> list[dict]:
    """Every (axis, side, entry) of the envelope with the longest time beyond it: a list of
    {axis, side, g, allowed_s, longest_s, start_index, worst_g}."""
    out = []
    for i, ax in enumerate("xyz"):
        for side in ("max", "min"):
            for d, g in getattr(envelope[ax], side):
                beyond = G[:, i] > g if side == "max" else G[:, i] < g
                longest, k = longest_runs(beyond, h)
                worst = float(G[:, i].max() if side == "max" else G[:, i].min())
                out.append({"axis": ax, "side": side, "g": float(g), "allowed_s": float(d), "longest_s": longest, "start_index": k,
                            "worst_g": worst})
    return out


# ----------------------------------------------------------------------------- ISO 2631-1


#: The dose is filtered at this rate (block means of the samples): Wf has no gain above ~2 Hz,
#: and second-order sections at 1 kHz with 0.06 Hz corners would be needlessly stiff.
MSDV_RATE_HZ = 50.0


def wf_weighting(rate_hz: float) -> np.ndarray:
    """ISO 2631-1 frequency weighting Wf (motion sickness) as digital second-order sections
    (scipy's sos layout, (4, 6)): band limits 0.08 / 0.63 Hz (2nd-order Butterworth), a-v
    transition f4 = 0.25 Hz (Q 0.86), upward step f5 = 0.0625 Hz (Q 0.80) / f6 = 0.1 Hz
    (Q 0.80); each analog section by the bilinear transform s = 2 f_s (z − 1)/(z + 1)."""
    k = 2.0 * rate_hz
    rows = []
    for b, a in _wf_sections():
        b, a = np.pad(b, (3 - len(b), 0)), np.pad(a, (3 - len(a), 0))
        B = np.array([b[0] * k * k + b[1] * k + b[2], 2 * (b[2] - b[0] * k * k), b[0] * k * k - b[1] * k + b[2]])
        A = np.array([a[0] * k * k + a[1] * k + a[2], 2 * (a[2] - a[0] * k * k), a[0] * k * k - a[1] * k + a[2]])
        rows.append(np.r_[B, A] / A[0])
    return np.array(rows)


def _wf_sections() -> list[tuple[np.ndarray, np.ndarray]]:
    """Wf's analog second-order sections (b, a) in s [rad/s], highest power first."""
    w = {k: 2 * np.pi * f for k, f in {"1": 0.08, "2": 0.63, "4": 0.25, "5": 0.0625, "6": 0.1}.items()}
    q1, q4, q5, q6 = 1 / np.sqrt(2), 0.86, 0.80, 0.80
    hp = ([1.0, 0.0, 0.0], [1.0, w["1"] / q1, w["1"] ** 2])
    lp = ([w["2"] ** 2], [1.0, w["2"] / q1, w["2"] ** 2])
    tr = ([w["4"] ** 2], [1.0, w["4"] / q4, w["4"] ** 2])
    st = ([1.0, w["5"] / q5, w["5"] ** 2], [1.0, w["6"] / q6, w["6"] ** 2])
    return [(np.array(nb), np.array(na)) for nb, na in (hp, lp, tr, st)]


def wf_analog():
    """Wf as an analog transfer function (b, a) in s [rad/s]."""
    b, a = np.array([1.0]), np.array([1.0])
    for nb, na in _wf_sections():
        b, a = np.polymul(b, nb), np.polymul(a, na)
    return b, a


#: Zero padding of the FFT filtering [s]: the weighting's impulse response has decayed far
#: below e⁻³⁰ after this long (slowest poles: the 0.08 Hz high-pass, time constant ≈ 2.8 s).
FILTER_TAIL_S = 120.0


def sos_filter(sos: np.ndarray, x: np.ndarray, rate_hz: float) -> np.ndarray:
    """The causal filter `sos` applied along axis 0 from rest (zero initial state), as scipy's
    `sosfilt`, computed as a linear convolution by FFT: the signal is zero-padded by
    FILTER_TAIL_S, so the wrap-around is below e⁻³⁰ of the response."""
    n = x.shape[0]
    N = 1 << int(np.ceil(np.log2(n + int(FILTER_TAIL_S * rate_hz) + 1)))
    z = np.exp(-2j * np.pi * np.arange(N // 2 + 1) / N)  # z⁻¹ on the FFT grid
    H = np.prod([(r[0] + r[1] * z + r[2] * z * z) / (r[3] + r[4] * z + r[5] * z * z) for r in sos], axis=0)
    return np.fft.irfft(np.fft.rfft(x, N, axis=0) * H.reshape(-1, *([1] * (x.ndim - 1))), N, axis=0)[:n]


def msdv_from_accelerations(acc: np.ndarray, rate_hz: float) -> np.ndarray:
    """ISO 2631-1 motion-sickness dose value per column, MSDV = (∫ a_w² dt)^½ [m/s^1.5], a_w the
    Wf-weighted acceleration (K, m) [m/s²]."""
    step = max(1, int(round(rate_hz / MSDV_RATE_HZ)))
    n = (acc.shape[0] // step) * step
    x = acc[:n].reshape(-1, step, acc.shape[1]).mean(axis=1) if step > 1 else acc
    fs = rate_hz / step
    aw = sos_filter(wf_weighting(fs), x - x[:1], fs)  # from the resting value (no step)
    return np.sqrt(np.sum(aw**2, axis=0) / fs)


# ----------------------------------------------------------------------------- geometry


def segment_distances(p1, q1, p2, q2) -> np.ndarray:
    """Closest distances between segments [p1, q1] and [p2, q2], batched (..., 3) → (...)
    (Ericson, Real-Time Collision Detection §5.1.9, with the degenerate cases)."""
    d1, d2, r = q1 - p1, q2 - p2, p1 - p2
    a = dot(d1, d1)
    e = dot(d2, d2)
    f = dot(d2, r)
    c = dot(d1, r)
    b = dot(d1, d2)
    den = a * e - b * b
    eps = 1e-14
    with np.errstate(divide="ignore", invalid="ignore"):
        s = np.where(den > eps * np.maximum(a * e, eps), np.clip((b * f - c * e) / den, 0.0, 1.0), 0.0)
        t = np.where(e > eps, (b * s + f) / e, 0.0)
        s = np.where(t < 0, np.where(a > eps, np.clip(-c / a, 0, 1), 0.0), np.where(t > 1, np.where(a > eps, np.clip((b - c) / a, 0, 1), 0.0), s))
        t = np.clip(t, 0.0, 1.0)
        # a point for the second segment: t = 0 and the nearest point of the first
        s = np.where(e > eps, s, np.where(a > eps, np.clip(-c / a, 0.0, 1.0), 0.0))
    diff = (p1 + s[..., None] * d1) - (p2 + t[..., None] * d2)
    return norms(diff)


def point_box_distances(x: np.ndarray, center, half) -> np.ndarray:
    """Distance from points (..., 3) to an axis-aligned box (0 inside)."""
    d = np.maximum(np.abs(x - np.asarray(center)) - np.asarray(half), 0.0)
    return norms(d)


def segment_box_distances(p: np.ndarray, q: np.ndarray, center, half) -> np.ndarray:
    """Least distance from segments [p, q] (..., 3) to an axis-aligned box, exactly.

    Along the segment the squared distance is a convex piecewise quadratic whose pieces start
    where a coordinate crosses a face plane (≤ 6 points). The minimum is at an end, at a
    crossing, or at the stationary point of a piece (computed from the faces active there)."""
    c, h = np.asarray(center, dtype=float), np.asarray(half, dtype=float)
    lo, hi = c - h, c + h
    e = q - p
    with np.errstate(divide="ignore", invalid="ignore"):
        tc = np.concatenate([(lo - p) / e, (hi - p) / e], axis=-1)  # where the face planes are crossed
    tc = np.clip(np.where(np.isfinite(tc), tc, 0.0), 0.0, 1.0)
    ts = np.sort(np.concatenate([np.zeros(p.shape[:-1] + (1,)), np.ones(p.shape[:-1] + (1,)), tc], axis=-1), axis=-1)
    a, b = ts[..., :-1], ts[..., 1:]
    xm = p[..., None, :] + (0.5 * (a + b))[..., None] * e[..., None, :]  # piece midpoints (..., 7, 3)
    bound = np.where(xm > hi, hi, np.where(xm < lo, lo, np.nan))  # the faces the piece is outside of
    act = np.isfinite(bound)
    ee = np.where(act, e[..., None, :], 0.0)
    num = dot(ee, np.where(act, bound - p[..., None, :], 0.0))
    den = dot(ee, ee)
    with np.errstate(divide="ignore", invalid="ignore"):
        tstar = np.clip(np.where(den > 0, num / den, a), a, b)
    t = np.concatenate([ts, tstar], axis=-1)
    return point_box_distances(p[..., None, :] + t[..., None] * e[..., None, :], c, h).min(axis=-1)


def cable_body_distances(p: np.ndarray, q: np.ndarray, center, half, threshold: float | None = None) -> np.ndarray:
    """`segment_box_distances` where it can matter; elsewhere the distance to the box centre,
    an upper bound of the exact value (which is at least that bound minus the box's
    circumradius). Without `threshold` "can matter" means "can be the smallest", so min and
    argmin are exact; with it, "can be ≤ threshold", so every comparison with it is exact."""
    c, h = np.asarray(center, dtype=float), np.asarray(half, dtype=float)
    e = q - p
    tc = np.clip(dot(c - p, e) / np.maximum(dot(e, e), 1e-300), 0.0, 1.0)
    upper = norms(p + tc[..., None] * e - c)  # the centre is inside the box
    lower = upper - np.linalg.norm(h)
    out = upper.copy()
    near = lower <= (upper.min() if threshold is None else threshold)
    out[near] = segment_box_distances(p[near], q[near], c, h)
    return out


#: Samples between the exact evaluations of `coherent_minimum` (the rest are bounded).
COHERENCE_STRIDE = 16


def coherent_minimum(distance, moves, K: int, m: int, stride: int = COHERENCE_STRIDE) -> np.ndarray:
    """Distances (K, m) along a sampled motion with exact minimum and argmin, at a fraction of
    the cost of computing them all.

    `distance(k, j)` is the exact distance of entry j at sample k (index arrays of one shape);
    `moves(k0)` (K, m) bounds how much each distance can differ between sample k and sample
    k0[k]. For a segment's distance to a fixed convex set, or to another segment, the largest
    endpoint displacement (summed over the two segments) is such a bound: the distance is
    1-Lipschitz in it. Exact values at every `stride`-th sample (and the last), then exactly
    wherever d(k0) − moves does not clear the least exact value: the minimum and where it is
    are exact; every other entry is a lower bound of its own value that lies above it."""
    D = np.unique(np.r_[np.arange(0, K, stride), K - 1])
    pos = np.minimum(np.rint(np.arange(K) / stride).astype(int), D.size - 1)  # nearest exact sample
    exact = distance(np.repeat(D[:, None], m, axis=1), np.broadcast_to(np.arange(m), (D.size, m)))
    out = exact[pos] - moves(D[pos])
    out[D] = exact
    need = out <= exact.min()
    need[D] = False
    kk, jj = np.nonzero(need)
    if kk.size:
        out[kk, jj] = distance(kk, jj)
    return out


def displacements(x: np.ndarray, k0: np.ndarray) -> np.ndarray:
    """|x[k] − x[k0[k]]| over the last axis: (K, ..., 3) → (K, ...)."""
    return norms(x - x[k0])


def cable_pairs(anchors: np.ndarray, attachments: np.ndarray, tol: float = 1e-9) -> list[tuple[int, int]]:
    """Cable pairs that can touch away from their ends: pairs sharing an anchor or an
    attachment point meet there by construction and are left out."""
    n = anchors.shape[0]
    return [(i, j) for i in range(n) for j in range(i + 1, n)
            if np.linalg.norm(anchors[i] - anchors[j]) > tol and np.linalg.norm(attachments[i] - attachments[j]) > tol]


def safety_checks(chk, sf: SafetyFile, *, h, R, p, P, d, L, omega, a, alpha, anchors, attach, gravity) -> dict:
    """Add the rider, dose and interference checks to a verification `chk` (planner.verify's
    check list); returns the per-axis figures for the report. P (K, n, 3) are the platform
    attachment points in {B}, d = anchors − P and L = |d| (what verification already has)."""
    G = rider_g_from_samples(R, omega, a, alpha, sf.rider_point_m, gravity)
    viol = envelope_violations(G, sf.envelope, h)
    out: dict = {"rider_point_m": list(sf.rider_point_m), "peak_g": {}, "msdv_m_s15": {}}
    for i, ax in enumerate("xyz"):
        rows = [r for r in viol if r["axis"] == ax]
        worst = max(rows, key=lambda r: r["longest_s"] - r["allowed_s"])
        excess = worst["longest_s"] - worst["allowed_s"] if worst["longest_s"] > 0 else -worst["allowed_s"] - h
        beyond = "above" if worst["side"] == "max" else "below"
        k = worst["start_index"] if worst["start_index"] >= 0 else int(np.argmax(np.abs(G[:, i] - (1.0 if ax == "z" else 0.0))))
        out["peak_g"][ax] = [float(G[:, i].min()), float(G[:, i].max())]
        chk.add(f"rider_g{ax}", excess, 0.0, "s", k=k,
                what=f"rider G{ax} at the rider point: G {beyond} {worst['g']:g} g for {worst['longest_s']:.3f} s "
                     f"(allowed {worst['allowed_s']:g} s; range {G[:, i].min():.3f}…{G[:, i].max():.3f} g); excess time")
    onset = np.abs(np.gradient(G, h, axis=0))
    k, c = np.unravel_index(int(np.argmax(onset)), onset.shape)
    chk.add("rider_onset", onset[k, c], sf.onset_max_g_s, "g/s", k=int(k), what=f"rider G onset |dG/dt| (axis {'xyz'[c]})")
    ms = msdv_from_accelerations(G * G0, 1.0 / h)
    for i, ax in enumerate("xyz"):
        out["msdv_m_s15"][ax] = float(ms[i])
        chk.add(f"msdv_{ax}", ms[i], sf.msdv_max_m_s15, "m/s^1.5", what=f"ISO 2631-1 motion-sickness dose value, {ax} axis (Wf)")
    # interference: cable–cable, cable–body, body–floor/ceiling
    gap = interference_distances(sf, anchors, attach, R, p, P=P, d=d, L=L)
    if gap["pairs"]:
        I, J = np.array(gap["pairs"]).T
        dcc = gap["cable_cable"]
        k, m = np.unravel_index(int(np.argmin(dcc)), dcc.shape)
        out["cable_cable_min_m"] = float(dcc[k, m])
        chk.add("cable_cable_clearance", dcc[k, m], sf.clearance_m, "m", kind="min", k=int(k),
                what=f"least distance between cables {I[m] + 1} and {J[m] + 1}")
    dcb = gap["cable_body"]
    k, c = np.unravel_index(int(np.argmin(dcb)), dcb.shape)
    out["cable_body_min_m"] = float(dcb[k, c])
    chk.add("cable_body_clearance", dcb[k, c], sf.clearance_m, "m", kind="min", k=int(k), cable=int(c) + 1,
            what="least distance between a cable and the cockpit body")
    lo_k, hi_k = int(np.argmin(gap["floor"])), int(np.argmin(gap["ceiling"]))
    chk.add("floor_clearance", gap["floor"][lo_k], sf.clearance_m, "m", kind="min", k=lo_k, what=f"cockpit (box and attachments) above the floor (z = {gap['floor_z']:g} m)")
    chk.add("ceiling_clearance", gap["ceiling"][hi_k], sf.clearance_m, "m", kind="min", k=hi_k, what=f"cockpit (box and attachments) below the ceiling (z = {gap['ceiling_z']:g} m)")
    return out


def floor_and_ceiling(sf: SafetyFile, anchors: np.ndarray) -> tuple[float, float]:
    """Floor and ceiling heights in {B} [m]: as set, else the lowest and highest anchor."""
    return (float(anchors[:, 2].min()) if sf.floor_z_m is None else sf.floor_z_m,
            float(anchors[:, 2].max()) if sf.ceiling_z_m is None else sf.ceiling_z_m)


def interference_distances(sf: SafetyFile, anchors, attach, R, p, *, P=None, d=None, L=None, body_threshold: float | None = None) -> dict:
    """Clearances of K poses (R (K, 3, 3), p (K, 3) of P in {B}) [m]:
    "cable_cable" (K, pairs) between the `cable_pairs`, "cable_body" (K, n) from each cable
    (less its `attachment_exclusion_m`) to the body box, "floor" and "ceiling" (K) from the box
    corners and the attachment points (the cockpit and its fittings). Without `body_threshold`
    the poses are a sampled motion and the two distance arrays are exact in their minimum and
    its place (`coherent_minimum`); with it every pose is on its own, the cable–cable
    distances are exact and the cable–body ones wherever they can be ≤ the threshold.
    P (K, n, 3) attachment points in {B}, d = anchors − P and L = |d| are computed unless given."""
    if P is None:
        P = attach @ np.swapaxes(R, -1, -2) + p[:, None, :]
    if d is None:
        d = anchors[None] - P
    if L is None:
        L = norms(d)
    pairs = cable_pairs(anchors, attach)
    out: dict = {"pairs": pairs}
    # along a track (no threshold) only the least distances matter: `coherent_minimum`
    along = body_threshold is None
    K = P.shape[0]
    if pairs:
        I, J = np.array(pairs).T
        if along:  # the anchors stay put: a pair's distance moves at most as far as its two attachments
            out["cable_cable"] = coherent_minimum(
                lambda k, j: segment_distances(anchors[I[j]], P[k, I[j]], anchors[J[j]], P[k, J[j]]),
                lambda k0: (dP := displacements(P, k0))[:, I] + dP[:, J], K, len(pairs))
        else:
            B = np.broadcast_to(anchors, P.shape)
            out["cable_cable"] = segment_distances(B[:, I], P[:, I], B[:, J], P[:, J])
    box = sf.body_box
    d_P = d @ R  # the cables in {P}, from their attachments (Rᵀ d per cable)
    start = attach[None] + (np.minimum(sf.attachment_exclusion_m, L) / L)[..., None] * d_P
    far = attach[None] + d_P  # the anchors in {P}
    if along:
        out["cable_body"] = coherent_minimum(
            lambda k, j: segment_box_distances(far[k, j], start[k, j], box.center_m, box.half_extents_m),
            lambda k0: np.maximum(displacements(far, k0), displacements(start, k0)), K, attach.shape[0])
    else:
        out["cable_body"] = cable_body_distances(far, start, box.center_m, box.half_extents_m, body_threshold)
    corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * np.asarray(box.half_extents_m) + np.asarray(box.center_m)
    zc = np.concatenate([corners @ R[:, 2, :, None] + p[:, None, 2:3], P[..., 2:3]], axis=1)[..., 0]  # box corners, attachments
    out["floor_z"], out["ceiling_z"] = floor_and_ceiling(sf, anchors)
    out["floor"] = zc.min(axis=1) - out["floor_z"]
    out["ceiling"] = out["ceiling_z"] - zc.max(axis=1)
    return out
