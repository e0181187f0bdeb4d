"""Point-to-point moves with Ruckig: rest-to-rest, jerk-limited, time-synchronised.

The move runs on four coordinates that Ruckig synchronises: the three position coordinates of
P and the angle θ along the SO(3) geodesic R(θ) = R₀ exp(θ k̂) from the start to the goal
orientation (so orientation is never interpolated as Euler angles). ω = θ̇ R₀k̂, α = θ̈ R₀k̂.
Ruckig limits live in pose space; cable limits and tensions do not, so the move is checked at
the pipeline's check rate against every cable limit (speed, acceleration, jerk), the length range and the
tension margin, and the pose-space limits are scaled down until it passes.
No intermediate waypoints (the community edition sends those to a remote server) and no Ruckig
position limits (silently ignored there): positions are checked here.
"""

from __future__ import annotations

import numpy as np

from ..base.units import DIVISOR_FLOOR, TIME_EPS_S
from ..model.limits import Limits
from ..model.rig import Rig
from .path import PathSample, PosePath
from .scaling import jerk_for_phases

#: Lever arm that turns cable limits into angular limits for the first try [m/rad].
ANGULAR_LEVER_M = 0.6
#: Pose-space limits shrink by this factor per failed check.
SCALE_STEP = 0.8
MAX_TRIES = 30
#: A rotation smaller than this is none: the move keeps its orientation [rad].
ZERO_ROTATION_RAD = 1e-12


def _exp(k: np.ndarray, theta: np.ndarray) -> np.ndarray:
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    th = theta[:, None, None]
    return np.eye(3) + np.sin(th) * K + (1 - np.cos(th)) * (K @ K)


#: Relative step of the difference that gives a Ruckig move's jerk (one-sided at its ends).
JERK_STEP_S = 1e-5


class PtpPath(PosePath):
    """A Ruckig rest-to-rest move, parameterised by its own time (s = t)."""

    def __init__(self, p0, R0, p1, R1, *, v, a, j, min_duration: float | None = None):
        import ruckig

        self.p0, self.R0 = np.asarray(p0, float), np.asarray(R0, float)
        self.k, phi = _axis_angle(self.R0, R1)
        self.k_base = self.R0 @ self.k
        inp = ruckig.InputParameter(4)
        inp.current_position = [*self.p0, 0.0]
        inp.current_velocity = [0.0] * 4
        inp.current_acceleration = [0.0] * 4
        inp.target_position = [*np.asarray(p1, float), phi]
        inp.target_velocity = [0.0] * 4
        inp.target_acceleration = [0.0] * 4
        inp.max_velocity = [v[0]] * 3 + [v[1]]
        inp.max_acceleration = [a[0]] * 3 + [a[1]]
        inp.max_jerk = [j[0]] * 3 + [j[1]]
        if min_duration:
            inp.minimum_duration = float(min_duration)
        self.traj = ruckig.Trajectory(4)
        res = ruckig.Ruckig(4).calculate(inp, self.traj)
        if res not in (ruckig.Result.Working, ruckig.Result.Finished):
            raise ValueError(f"Ruckig could not plan the move: {res}")
        self.s_end = float(self.traj.duration)
        self.pieces = 7  # the phases of a jerk-limited profile
        # what it is built from: its content key, and how a copy is rebuilt (Ruckig's calculation
        # is deterministic; its Trajectory cannot be pickled)
        self.key = ("ptp", self.p0, self.R0, np.asarray(p1, float), np.asarray(R1, float), tuple(map(float, v)), tuple(map(float, a)),
                    tuple(map(float, j)), None if not min_duration else float(min_duration))

    @property
    def planned_from(self) -> tuple:
        """`ptp_key` of the move: its poses and requested duration (not the limits it met)."""
        _, p0, R0, p1, R1, _, _, _, min_duration = self.key
        return ptp_key(p0, R0, p1, R1, min_duration)

    def __reduce__(self):
        _, p0, R0, p1, R1, v, a, j, min_duration = self.key
        return (_rebuilt_ptp, (p0, R0, p1, R1, v, a, j, min_duration))

    def _states(self, s: np.ndarray) -> np.ndarray:
        """Ruckig's (position, velocity, acceleration) of [x, y, z, φ] at times s: (..., 3, 4),
        the same numbers as its `Trajectory.at_time` (`ruckig_states`), for all times at once."""
        return ruckig_states(self.traj, s.ravel()).reshape(s.shape + (3, 4))

    def evaluate(self, s: np.ndarray, *, third: bool = False) -> PathSample:
        s = np.clip(np.asarray(s, dtype=float), 0.0, self.s_end)
        pos, vel, acc = np.moveaxis(self._states(s), -2, 0)
        R = self.R0 @ _exp(self.k, pos[..., 3].ravel()).reshape(s.shape + (3, 3))
        dddp = ddw = None
        if third:  # Ruckig's jerk is piecewise constant: the central difference of its exact acceleration
            h = JERK_STEP_S * max(self.s_end, 1.0)
            sp, sm = np.minimum(s + h, self.s_end), np.maximum(s - h, 0.0)
            jerk = (self._states(sp)[..., 2, :] - self._states(sm)[..., 2, :]) / np.maximum(sp - sm, DIVISOR_FLOOR)[..., None]
            dddp, ddw = jerk[..., :3], jerk[..., 3:4] * self.k_base
        return PathSample(s=s, p=pos[..., :3], dp=vel[..., :3], ddp=acc[..., :3], R=R,
                          w=vel[..., 3:4] * self.k_base, dw=acc[..., 3:4] * self.k_base, dddp=dddp, ddw=ddw)


def ruckig_states(traj, t: np.ndarray) -> np.ndarray:
    """(position, velocity, acceleration) of every degree of freedom of a Ruckig trajectory of one
    section that starts within its limits (no brake profile) at times t (n,) [s]: (n, 3, dofs).
    Ruckig's own `Trajectory.at_time` computation, vectorised: the phase of each time by
    upper bound on the phases' cumulative durations, then its constant-jerk integration in the
    same order of operations; a time past a degree of freedom's own profile (or the trajectory's
    end) keeps its last state at constant acceleration. Falls back to `at_time` per time
    where a profile brakes first."""
    t = np.asarray(t, dtype=float)
    profiles = traj.profiles
    if len(profiles) != 1 or any(p.brake.duration > 0.0 for p in profiles[0]):
        return np.array([traj.at_time(float(x)) for x in t]).reshape(t.shape + (3, len(profiles[0])))
    out = np.empty(t.shape + (3, len(profiles[0])))
    end = t >= traj.duration
    for dof, p in enumerate(profiles[0]):
        t_sum = np.cumsum(p.t)
        P, V, A, J = (np.asarray(x, dtype=float) for x in (p.p, p.v, p.a, [*p.j, 0.0]))
        k = np.where(end | (t >= t_sum[-1]), 7, np.searchsorted(t_sum, t, side="right"))
        dt = t - np.where(k > 0, t_sum[np.maximum(k - 1, 0)], 0.0)
        p0, v0, a0, j = P[k], V[k], A[k], J[k]
        out[:, 0, dof] = p0 + dt * (v0 + dt * (a0 / 2 + dt * j / 6))
        out[:, 1, dof] = v0 + dt * (a0 + dt * j / 2)
        out[:, 2, dof] = a0 + dt * j
    return out


def _axis_angle(R0, R1) -> tuple[np.ndarray, float]:
    """The unit axis k (in R0's frame; x for no rotation) and angle φ [rad] with R1 = R0 exp(φ k̂)."""
    from scipy.spatial.transform import Rotation

    rv = Rotation.from_matrix(np.asarray(R0, float).T @ np.asarray(R1, float)).as_rotvec()
    phi = float(np.linalg.norm(rv))
    return (rv / phi if phi > ZERO_ROTATION_RAD else np.array([1.0, 0.0, 0.0])), phi


def ptp_key(p0, R0, p1, R1, requested: float | None) -> tuple:
    """What a PTP move between two poses is planned from, as `PtpPath.planned_from` gives it."""
    return ("ptp", *(np.asarray(x, dtype=float) for x in (p0, R0, p1, R1)), None if not requested else float(requested))


def _rebuilt_ptp(p0, R0, p1, R1, v, a, j, min_duration) -> PtpPath:
    return PtpPath(p0, R0, p1, R1, v=v, a=a, j=j, min_duration=min_duration)


class PtpInfeasible(ValueError):
    """No PTP move within the limits: the message says why; `minimum_s` is the shortest move
    that meets them when a requested duration was too short (else None)."""

    def __init__(self, message: str, minimum_s: float | None = None):
        super().__init__(message)
        self.minimum_s = minimum_s


def plan_ptp(rig: Rig, limits: Limits, check, p0, R0, p1, R1, *, limit_fraction: float, requested: float | None = None,
             jerk_scale: float = 1.0, min_phase_s: float = 0.0, screen=None):
    """The fastest verified PTP move (or the move lasting `requested` seconds), its jerk within
    `jerk_scale` of what the limits allow (less: longer jerk phases), and with `min_phase_s` low
    enough that the jerk phases of its longest coordinate last at least that long.

    `check(path) -> list of violations` (empty when the move meets the cable limits, jerk
    included, the lengths and the tension margin); `screen(path)`, when given, some of its
    violations at a fraction of its cost (tried first). The pose-space limits are scaled alike by
    SCALE_STEP until the move passes, then each raised again as far as it passes (`_raised`).
    Returns (path, (speed, acceleration, jerk) scales, tries); raises `PtpInfeasible`.
    """
    f = limit_fraction
    v = (f * limits.cable_speed_max_m_s, f * limits.cable_speed_max_m_s / ANGULAR_LEVER_M)
    a = (f * limits.cable_accel_max_m_s2, f * limits.cable_accel_max_m_s2 / ANGULAR_LEVER_M)
    fj = f * jerk_scale
    j = (fj * limits.cable_jerk_max_m_s3, fj * limits.cable_jerk_max_m_s3 / ANGULAR_LEVER_M)
    if min_phase_s > 0.0:  # (the longest position coordinate's distance, and the angle's)
        d = float(np.abs(np.asarray(p1, float) - np.asarray(p0, float)).max())
        phi = _axis_angle(R0, R1)[1]
        j = (jerk_for_phases(j[0], a[0], v[0], d, min_phase_s), jerk_for_phases(j[1], a[1], v[1], phi, min_phase_s))

    def move(sc: tuple[float, float, float]) -> PtpPath:
        return PtpPath(p0, R0, p1, R1, v=[x * sc[0] for x in v], a=[x * sc[1] for x in a], j=[x * sc[2] for x in j],
                       min_duration=requested)

    def problems_of(p: PtpPath) -> list:  # (the screen first: where it finds any, the check is not run)
        return list(screen(p) if screen else ()) or list(check(p))

    scale = 1.0
    last = None
    failed: set[tuple[float, float, float]] = set()
    for tries in range(1, MAX_TRIES + 1):
        path = move((scale,) * 3)
        if requested is not None and path.s_end > requested + TIME_EPS_S:
            raise PtpInfeasible(f"needs at least {path.s_end:.3f} s within the limits (asked {requested:.3f} s)", path.s_end)
        problems = problems_of(path)
        if not problems:
            if scale < 1.0 and requested is None:  # (a requested duration is met at any passing scale)
                return _raised(move, lambda p: _passes(p, problems_of), path, scale, tries, failed)
            return path, (scale,) * 3, tries
        last = problems[0]
        failed.add((scale,) * 3)
        scale *= SCALE_STEP
    raise PtpInfeasible(f"no PTP move within the limits after {MAX_TRIES} tries: {last}")


#: A scale raised after the move first passed is settled when the failing and the passing
#: scale are this close (relative): a move of one cable's acceleration limit loosened by more
#: lasts no longer than before, to about half of this.
RAISE_REL = 0.004
#: Steps of SCALE_STEP below the common scale that one kind of limit alone is tried at (measured:
#: a random PTP move whose jerk alone passed at 0.82 of the common scale's).
KIND_STEPS = 2


def _passes(path: PtpPath, problems_of) -> bool:
    """Whether a move raised after the first that passed has no `problems_of` (the screen's,
    else the check's): a check that refuses its path outright (lengths, interference: an
    InfeasibleError) is a fail here, since the move that passed stands."""
    from ..base.errors import InfeasibleError

    try:
        return not problems_of(path)
    except InfeasibleError:
        return False


def _raised(move, passes, path: PtpPath, scale: float, tries: int, failed: set) -> tuple[PtpPath, tuple[float, float, float], int]:
    """The move that passed at `scale` (every pose-space limit scaled alike, after the scale
    above it failed), with its limits raised again as far as the check passes: scaling all three
    alike slows the move by up to 1/SCALE_STEP more than what failed needs, and loosening one
    cable limit could then lengthen a move (measured: a cable acceleration limit raised from 6 to
    7 m/s² lengthened a PTP move from 0.93 s to 1.02 s: its first try failed where the tighter
    limit's passed, and the next one scaled all three).

    First one kind at a time (speed, acceleration, jerk): that kind at `scale` (or up to
    KIND_STEPS steps of SCALE_STEP below), the others as the limits allow, and where that
    passes, its scale raised toward 1 (`_bisect`); the fastest of these and the move that passed
    wins. A loosened limit is such a kind: its move comes back to within RAISE_REL of the
    tighter limit's. Where no single kind passes, the three are raised in turn from `scale`.
    `passes(path)`: whether a move passes the check. `failed`: the scales already tried that
    failed (not planned again). Returns (path, (speed, acceleration, jerk) scales, tries)."""
    best, single = (path, (scale,) * 3), False
    for k in range(3):
        for down in range(KIND_STEPS + 1):  # (that kind alone may need a little less than all three alike did)
            at = tuple(scale * SCALE_STEP**down if i == k else 1.0 for i in range(3))
            trial = move(at)
            tries += 1
            if passes(trial):
                break
            failed.add(at)
        else:
            continue
        trial, at, n = _bisect(move, passes, trial, at, k, failed)
        tries += n
        single = True
        if trial.s_end < best[0].s_end:
            best = (trial, at)
    if not single:
        at = (scale,) * 3
        for k in range(3):
            path, at, n = _bisect(move, passes, path, at, k, failed)
            tries += n
        best = (path, at)
    return best[0], best[1], tries


def _bisect(move, passes, path: PtpPath, at: tuple, k: int, failed: set) -> tuple[PtpPath, tuple, int]:
    """The passing move `path` at scales `at`, with scale k raised toward 1 as far as `passes`, to RAISE_REL (1 first: often that kind of limit never bound); (path, scales, tries)."""
    lo, hi, mid = at[k], 1.0, 1.0
    tries = 0
    while hi > lo * (1.0 + RAISE_REL):
        trial_at = tuple(mid if i == k else x for i, x in enumerate(at))
        trial = None if trial_at in failed else move(trial_at)
        tries += trial is not None
        if trial is None or not passes(trial):
            hi = mid
            failed.add(trial_at)
        else:
            lo, path = mid, trial
        mid = float(np.sqrt(lo * hi))
    return path, tuple(lo if i == k else x for i, x in enumerate(at)), tries
