"""Geometric pose paths q(s): what the platform passes through, independent of timing.

Every path answers `evaluate(s)` with the pose and its derivatives with respect to the path
parameter s, batched over s (shape (N,)):

    p (N, 3), dp, ddp           position of P in {B} and its s-derivatives [m, m/s-unit, ...]
    R (N, 3, 3)                 orientation of {P} in {B}
    w, dw (N, 3)                angular "velocity" per unit ṡ and its s-derivative, in {B}

and `evaluate(s, third=True)` adds dddp and ddw, the next derivatives (in closed form; a Ruckig
move, whose jerk is piecewise constant, differences its exact acceleration).

so along a timing s(t): v = dp ṡ, a = dp s̈ + ddp ṡ², ω = w ṡ, α = w s̈ + dw ṡ².
Orientation lives on SO(3): keyframe runs interpolate unit quaternions (sign-aligned, splined
component-wise, renormalised: a smooth curve on S³), never Euler angles.
"""

from __future__ import annotations

import threading
from collections import OrderedDict
from dataclasses import dataclass

import numpy as np

from ..physics.transforms import hemisphere_aligned, quaternions_from_rotations, rotations_from_euler_zyx, rotations_from_quaternions

#: Metres of path length per radian of rotation in the chord-length parameterisation.
ROTATION_LENGTH_M_PER_RAD = 0.5


@dataclass(frozen=True)
class PathSample:
    s: np.ndarray
    p: np.ndarray
    dp: np.ndarray
    ddp: np.ndarray
    R: np.ndarray
    w: np.ndarray
    dw: np.ndarray
    dddp: np.ndarray | None = None  # third derivatives, with evaluate(s, third=True)
    ddw: np.ndarray | None = None

    @property
    def T(self) -> np.ndarray:
        from ..physics.transforms import transforms_from_rotations

        return transforms_from_rotations(self.R, self.p)

    def take(self, idx) -> PathSample:
        """The samples at `idx` (an index array or slice)."""
        return PathSample(*(None if (x := getattr(self, f)) is None else x[idx] for f in ("s", "p", "dp", "ddp", "R", "w", "dw", "dddp", "ddw")))


class PosePath:
    """Abstract geometric path on s ∈ [0, s_end]; `pieces` is how many smooth pieces it has
    (what a check must resolve)."""

    s_end: float
    pieces: int = 1

    def content_key(self):
        """What the path is built from (its content-addressed cache key, `planner.base.cache`)."""
        key = getattr(self, "key", None)
        if key is None:
            from ..base.cache import Uncacheable

            raise Uncacheable(type(self).__qualname__)
        return key

    def evaluate(self, s: np.ndarray, *, third: bool = False) -> PathSample:  # pragma: no cover - interface
        raise NotImplementedError


def _qmul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Hamilton product of [x, y, z, w] quaternions, batched."""
    ax, ay, az, aw = np.moveaxis(a, -1, 0)
    bx, by, bz, bw = np.moveaxis(b, -1, 0)
    return np.stack(
        [
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
            aw * bw - ax * bx - ay * by - az * bz,
        ],
        axis=-1,
    )


def _dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.sum(a * b, axis=-1, keepdims=True)


def _qconj(q: np.ndarray) -> np.ndarray:
    return q * np.array([-1.0, -1.0, -1.0, 1.0])


#: Paths `SplinePath.shared` keeps built in this process (a recompile's unchanged runs).
SHARED_PATHS = 512
_shared: OrderedDict = OrderedDict()
_shared_lock = threading.Lock()


class SplinePath(PosePath):
    """Quintic spline through poses at knots s_k (C⁴ inside).

    ends="rest": first and second derivatives vanish at both ends (an authored run timed s = t
    starts and ends at rest); ends="free": second and third derivatives vanish (the timing law
    brings the platform to rest; a nonzero tangent keeps TOPP-RA well conditioned).
    """

    @classmethod
    def shared(cls, knots: np.ndarray, positions: np.ndarray, rotations: np.ndarray, ends: str = "free") -> SplinePath:
        """The path of these exact inputs as built before in this process (the last
        SHARED_PATHS of them), else built now: a path is never changed once built, so equal
        inputs may share one (fitting a run's splines costs milliseconds a recompile need not
        pay again)."""
        from ..base.cache import fingerprint

        key = fingerprint(cls.__qualname__, ends, np.asarray(knots, dtype=float), np.asarray(positions, dtype=float),
                          np.asarray(rotations, dtype=float))
        with _shared_lock:
            path = _shared.get(key)
            if path is not None:
                _shared.move_to_end(key)
                return path
        path = cls(knots, positions, rotations, ends)
        with _shared_lock:
            _shared[key] = path
            while len(_shared) > SHARED_PATHS:
                _shared.popitem(last=False)
        return path

    def __init__(self, knots: np.ndarray, positions: np.ndarray, rotations: np.ndarray, ends: str = "free"):
        from scipy.interpolate import make_interp_spline

        knots = np.asarray(knots, dtype=float)
        if knots.ndim != 1 or knots.size < 2 or np.any(np.diff(knots) <= 0):
            raise ValueError("knots must increase")
        q = hemisphere_aligned(quaternions_from_rotations(np.asarray(rotations, dtype=float)))  # shortest arcs between keyframes
        if ends == "rest":
            bc = ([(1, 0.0), (2, 0.0)], [(1, 0.0), (2, 0.0)])
        elif ends == "free":
            bc = ([(2, 0.0), (3, 0.0)], [(2, 0.0), (3, 0.0)])
        else:
            raise ValueError(ends)

        def fit(y):
            dim = y.shape[1]
            zero = np.zeros(dim)
            b = tuple([(o, zero) for o, _ in side] for side in bc)
            return make_interp_spline(knots, y, k=5, bc_type=b)

        self._pos = fit(np.asarray(positions, dtype=float))
        self._quat = fit(q)
        self._dpos = [self._pos.derivative(k) for k in (1, 2, 3)]
        self._dquat = [self._quat.derivative(k) for k in (1, 2, 3)]
        self.knots = knots
        self.s_end = float(knots[-1])
        self.pieces = knots.size - 1
        self.ends = ends
        #: what the path is built from (equal keys, equal paths)
        self.key = ("spline", ends, knots, np.asarray(positions, dtype=float), np.asarray(rotations, dtype=float))

    def evaluate(self, s: np.ndarray, *, third: bool = False) -> PathSample:
        s = np.clip(np.asarray(s, dtype=float), 0.0, self.s_end)
        qt = self._quat(s)
        qt1, qt2 = (d(s) for d in self._dquat[:2])
        # q = q̃/n, n = |q̃|, differentiated using q·q = 1, q·q′ = 0, q·q″ = −|q′|², q·q‴ = −3 q′·q″
        n = np.linalg.norm(qt, axis=-1, keepdims=True)
        q = qt / n
        n1 = _dot(q, qt1)
        q1 = (qt1 - n1 * q) / n
        n2 = _dot(q, qt2) + n * _dot(q1, q1)
        q2 = (qt2 - n2 * q - 2 * n1 * q1) / n
        qc = _qconj(q)
        w = 2 * _qmul(q1, qc)[..., :3]
        dw = 2 * _qmul(q2, qc)[..., :3]  # q1 ⊗ q1* is real
        dddp = ddw = None
        if third:
            qt3 = self._dquat[2](s)
            n3 = _dot(q, qt3) + 3 * n1 * _dot(q1, q1) + 3 * n * _dot(q1, q2)
            q3 = (qt3 - n3 * q - 3 * n2 * q1 - 3 * n1 * q2) / n
            ddw = 2 * (_qmul(q3, qc) + _qmul(q2, _qconj(q1)))[..., :3]  # q2 ⊗ q1* + q1 ⊗ q2* is real
            dddp = self._dpos[2](s)
        return PathSample(
            s=s, p=self._pos(s), dp=self._dpos[0](s), ddp=self._dpos[1](s), R=rotations_from_quaternions(q), w=w, dw=dw,
            dddp=dddp, ddw=ddw,
        )


class SampledPath(SplinePath):
    """A sampled pose track (`planner.model.ride.SamplesMotion`) timed s = t: the quintic spline
    at rest at both ends through the samples at t_k = k / rate. Its smooth pieces are the sample
    intervals, short and alike, so the checks that no timing can fix resolve it with
    CHECK_POINTS_PER_SAMPLE positions per interval (`path_points`) rather than per keyframe piece.

    The spline interpolates: quantisation noise ε in the samples shows as jerk ≈ 30 ε rate³
    (0.1 µm at 100 Hz: 3 m/s³), so write the poses to that precision."""

    CHECK_POINTS_PER_SAMPLE = 4

    def __init__(self, rate_hz: float, positions: np.ndarray, rotations: np.ndarray):
        n = len(positions)
        super().__init__(np.arange(n) / float(rate_hz), positions, rotations, ends="rest")
        self.rate_hz = float(rate_hz)
        self.path_points = self.CHECK_POINTS_PER_SAMPLE * (n - 1)
        self.key = ("samples",) + self.key[1:]


def chord_knots(positions: np.ndarray, rotations: np.ndarray) -> np.ndarray:
    """Cumulative chord length [m] of poses: |Δp| + ρ |Δθ| with ρ = ROTATION_LENGTH_M_PER_RAD."""
    dp = np.linalg.norm(np.diff(positions, axis=0), axis=-1)
    rel = np.einsum("nji,njk->nik", rotations[:-1], rotations[1:])
    ang = np.arccos(np.clip((np.trace(rel, axis1=-2, axis2=-1) - 1) / 2, -1.0, 1.0))
    return np.concatenate([[0.0], np.cumsum(dp + ROTATION_LENGTH_M_PER_RAD * ang)])


def pose_steps(positions: np.ndarray, rotations: np.ndarray) -> np.ndarray:
    """The steps |Δp| + ρ |Δθ| [m] between consecutive poses, as `chord_knots` sums them, but
    with θ = atan2(sin θ, cos θ) of the relative rotation: exact near zero, where the arccos of
    its trace puts up to ~2e-8 rad between two equal rotations (its rounding, 1e-8 m of chord).
    What decides whether two poses are one (POSE_EPS_M); `chord_knots` keeps the arccos, whose
    knots only parameterize a path."""
    dp = np.linalg.norm(np.diff(positions, axis=0), axis=-1)
    rel = np.einsum("nji,njk->nik", rotations[:-1], rotations[1:])
    sin = 0.5 * np.linalg.norm(np.stack([rel[:, 2, 1] - rel[:, 1, 2], rel[:, 0, 2] - rel[:, 2, 0], rel[:, 1, 0] - rel[:, 0, 1]], axis=-1), axis=-1)
    cos = 0.5 * (np.trace(rel, axis1=-2, axis2=-1) - 1)
    return dp + ROTATION_LENGTH_M_PER_RAD * np.arctan2(sin, cos)


def _envelope(tau: np.ndarray, duration: float, ramp: float) -> tuple[np.ndarray, ...]:
    """C³ envelope and its first three derivatives: 0 → 1 over [0, ramp], 1 → 0 over the last ramp.

    Septic smoothstep 35x⁴ − 84x⁵ + 70x⁶ − 20x⁷ (zero 1st–3rd derivatives at both ends).
    """

    def step(x):
        x = np.clip(x, 0.0, 1.0)
        e = x**4 * (35 - 84 * x + 70 * x**2 - 20 * x**3)
        e1 = 140 * x**3 * (1 - x) ** 3
        e2 = 420 * x**2 * (1 - x) ** 2 * (1 - 2 * x)
        e3 = 840 * x * (1 - x) * (1 - 5 * x + 5 * x**2)
        return e, e1, e2, e3

    a = step(tau / ramp)
    b = step((duration - tau) / ramp)
    inner = (tau > ramp) & (tau < duration - ramp)
    return tuple(np.where(tau <= ramp, a[k] / ramp**k, np.where(inner, float(k == 0), (-1) ** k * b[k] / ramp**k)) for k in range(4))


class SinePath(PosePath):
    """The canned sine motion of `planner.model.ride.SineMotion`, parameterised by its own time.

    Pose coordinates θ(τ) = start + e(τ) A ∘ (sin(ω τ + φ) − sin φ) in [x, y, z, α, β, γ]
    (metres, radians): the paper's §5.3 motion. Euler rates map to the angular velocity by
    ω = α̇ ẑ + β̇ Rz(α) ŷ + γ̇ Rz(α) Ry(β) x̂ (Z-Y-X).
    """

    def __init__(self, start: np.ndarray, amplitude: np.ndarray, omega: np.ndarray, phase: np.ndarray, duration: float, ramp: float):
        self.start = np.asarray(start, dtype=float)
        self.A = np.asarray(amplitude, dtype=float)
        self.om = np.asarray(omega, dtype=float)
        self.ph = np.asarray(phase, dtype=float)
        self.duration = float(duration)
        self.ramp = float(ramp)
        self.s_end = self.duration
        #: half periods of the fastest coordinate, and the two ramps
        self.pieces = int(np.ceil(self.duration * float(np.abs(self.om).max()) / np.pi)) + 2
        #: what the path is built from (equal keys, equal paths)
        self.key = ("sine", self.duration, self.ramp, self.start, self.A, self.om, self.ph)

    def coordinates(self, s: np.ndarray):
        """(τ, θ, θ′, θ″, θ‴) at s: the pose coordinates and their derivatives."""
        tau = np.clip(np.asarray(s, dtype=float), 0.0, self.duration)[..., None]
        e, e1, e2, e3 = (x[..., None] for x in _envelope(tau[..., 0], self.duration, self.ramp))
        arg = self.om * tau + self.ph
        f = self.A * (np.sin(arg) - np.sin(self.ph))
        f1 = self.A * self.om * np.cos(arg)
        f2 = -self.A * self.om**2 * np.sin(arg)
        f3 = -(self.om**2) * f1
        th = self.start + e * f
        th1 = e1 * f + e * f1
        th2 = e2 * f + 2 * e1 * f1 + e * f2
        th3 = e3 * f + 3 * e2 * f1 + 3 * e1 * f2 + e * f3
        return tau[..., 0], th, th1, th2, th3

    def evaluate(self, s: np.ndarray, *, third: bool = False) -> PathSample:
        tau, th, th1, th2, th3 = self.coordinates(s)
        al, be = th[..., 3], th[..., 4]
        ca, sa, cb, sb = np.cos(al), np.sin(al), np.cos(be), np.sin(be)
        z = np.zeros_like(al)
        e1 = np.stack([z, z, z + 1.0], axis=-1)
        e2 = np.stack([-sa, ca, z], axis=-1)
        e3 = np.stack([ca * cb, sa * cb, -sb], axis=-1)
        de2_da = np.stack([-ca, -sa, z], axis=-1)
        de3_da = np.stack([-sa * cb, ca * cb, z], axis=-1)
        de3_db = np.stack([-ca * sb, -sa * sb, -cb], axis=-1)
        d = th1[..., 3:]
        dd = th2[..., 3:]
        w = d[..., :1] * e1 + d[..., 1:2] * e2 + d[..., 2:3] * e3
        a0, a1, a2 = d[..., :1], d[..., 1:2], d[..., 2:3]  # α′, β′, γ′
        b0, b1, b2 = dd[..., :1], dd[..., 1:2], dd[..., 2:3]
        de3 = a0 * de3_da + a1 * de3_db  # (e3)′
        dw = b0 * e1 + b1 * e2 + b2 * e3 + a1 * a0 * de2_da + a2 * de3
        ddw = None
        if third:
            c0, c1, c2 = (th3[..., 3 + k : 4 + k] for k in range(3))
            de2_aa = np.stack([sa, -ca, z], axis=-1)
            de3_aa = np.stack([-ca * cb, -sa * cb, z], axis=-1)
            de3_ab = np.stack([sa * sb, -ca * sb, z], axis=-1)
            de3_bb = np.stack([-ca * cb, -sa * cb, sb], axis=-1)
            dde3 = b0 * de3_da + b1 * de3_db + a0 * (a0 * de3_aa + a1 * de3_ab) + a1 * (a0 * de3_ab + a1 * de3_bb)  # (e3)″
            ddw = (c0 * e1 + c1 * e2 + c2 * e3 + (2 * b1 * a0 + a1 * b0) * de2_da + a1 * a0 * a0 * de2_aa
                   + 2 * b2 * de3 + a2 * dde3)
        return PathSample(s=tau, p=th[..., :3], dp=th1[..., :3], ddp=th2[..., :3], R=rotations_from_euler_zyx(th[..., 3:]), w=w, dw=dw,
                          dddp=th3[..., :3] if third else None, ddw=ddw)


class StationaryPath(PosePath):
    """A hold: one pose for `duration` seconds (s = t)."""

    def __init__(self, position: np.ndarray, rotation: np.ndarray, duration: float):
        self.position = np.asarray(position, dtype=float)
        self.rotation = np.asarray(rotation, dtype=float)
        self.s_end = float(duration)
        self.key = ("hold", self.position, self.rotation, self.s_end)

    def evaluate(self, s: np.ndarray, *, third: bool = False) -> PathSample:
        s = np.asarray(s, dtype=float)
        n = s.shape
        z = np.zeros(n + (3,))
        return PathSample(
            s=s, p=np.broadcast_to(self.position, n + (3,)).copy(), dp=z, ddp=z.copy(),
            R=np.broadcast_to(self.rotation, n + (3, 3)).copy(), w=z.copy(), dw=z.copy(),
            dddp=z.copy() if third else None, ddw=z.copy() if third else None,
        )
