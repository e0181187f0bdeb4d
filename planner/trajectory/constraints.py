"""Physical limits reduced to the solvers' canonical forms (../shared/design/STYLE.md: one form between physics and solver).

Along a path q(s) with u = s̈ and x = ṡ², every limit becomes, per grid point i,

    a_i u + b_i x + c_i = v,     F_i v ≤ g_i.

Producers here: cable speed and acceleration (exact, because the TOPP-RA path *is* the nine
cable lengths L(s), `CablePath`) and tension feasibility with full rigid-body dynamics: the
required wrench is affine in (u, x), w = A u + B x + C, and v = S⁺ w lies in the tension-margin
polytope of `planner.physics.feasibility`. The timing stages consume these arrays and knows nothing
about cables.
"""

from __future__ import annotations

import numpy as np

from ..base.arrays import cross, dot
from ..base.units import DIVISOR_FLOOR
from ..model.rig import Rig
from ..physics.feasibility import facets_from_structure_matrices
from ..physics.kinematics import cable_vectors_from_rotations, lengths_from_cable_vectors, structure_matrices_from_transforms
from ..physics.statics import pseudo_inverses, required_wrenches
from .path import PathSample, PosePath
from .rider import RiderLimits, onset_rows_from_path, rider_canonical_from_path


def cable_derivatives_from_path(rig: Rig, ps: PathSample, *, third: bool = False, geometry: bool = False) -> tuple[np.ndarray, ...]:
    """(L, dL/ds, d²L/ds²), each (N, n), from a path sample; with `third` also d³L/ds³ (the
    sample must carry dddp and ddw); with `geometry` then also the unit vectors û (N, 3, n)
    from attachment to anchor and r = R a_i (N, 3, n), the structure matrix's ingredients.

    P_i′ = p′ + w × r_i, P_i″ = p″ + w′ × r_i + w × (w × r_i), r_i = R a_i,
    P_i‴ = p‴ + w″ × r_i + 2 w′ × (w × r_i) + w × (P_i″ − p″);
    L′ = −û·P′, L″ = −û·P″ + |P′⊥|²/L with P′⊥ = P′ − (û·P′) û,
    L‴ = −û·P‴ + 3 P′⊥·P″/L + 3 (û·P′) |P′⊥|²/L².
    """
    d, r = cable_vectors_from_rotations(rig, ps.R, ps.p)  # (N, 3, n): vectors along axis 1
    L = lengths_from_cable_vectors(d)
    u = d / L[:, None, :]
    w = ps.w[:, :, None]
    wxr = cross(w, r, axis=1)
    P1 = ps.dp[:, :, None] + wxr
    r2 = cross(ps.dw[:, :, None], r, axis=1) + cross(w, wxr, axis=1)  # r_i″
    P2 = ps.ddp[:, :, None] + r2
    uP1 = dot(u, P1, axis=1)
    L1 = -uP1
    perp2 = dot(P1, P1, axis=1) - uP1**2  # |P′⊥|²
    uP2 = dot(u, P2, axis=1)
    L2 = -uP2 + perp2 / L
    out: tuple[np.ndarray, ...] = (L, L1, L2)
    if third:
        P3 = ps.dddp[:, :, None] + cross(ps.ddw[:, :, None], r, axis=1) + 2 * cross(ps.dw[:, :, None], wxr, axis=1) + cross(w, r2, axis=1)
        out += (-dot(u, P3, axis=1) + 3 * (dot(P1, P2, axis=1) - uP1 * uP2) / L + 3 * uP1 * perp2 / L**2,)
    return out + (u, r) if geometry else out


def cable_jerk_terms_from_path(rig: Rig, path: PosePath, s: np.ndarray, *, with_sample: bool = False) -> tuple:
    """(L, L′, L″, L‴) at path positions s, each (N, n), from the path's third derivatives, and
    with `with_sample` also the `PathSample` at s."""
    ps = path.evaluate(np.asarray(s, dtype=float), third=True)
    L, L1, L2, L3 = cable_derivatives_from_path(rig, ps, third=True)
    return (L, L1, L2, L3, ps) if with_sample else (L, L1, L2, L3)


#: The path speeds and the shares of the acceleration left at each that
#: `path_rate_limits_from_path` tries (from the highest speed the cables allow down to 1e-6 of it).
RATE_LIMIT_SPEEDS = np.geomspace(1.0, 1e-6, 43)
RATE_LIMIT_ACCEL_SHARES = (0.95, 0.7, 0.5, 0.3, 0.15, 0.05, 0.01)


def path_rate_limits_from_path(rig: Rig, path: PosePath, speed: float, accel: float, jerk: float, n_points: int) -> tuple[float, float, float]:
    """Bounds (v, a, j) on ṡ, |s̈|, |s⃛| that keep every cable's speed, acceleration and jerk
    along `path` within `speed`, `accel`, `jerk` at n_points + 1 uniform path positions: with
    the cables' worst m₁ = |L′|, m₂ = |L″|, m₃ = |L‴| there, m₁ v ≤ V, m₂ v² + m₁ a ≤ A and
    m₃ v³ + 3 m₂ v a + m₁ j ≤ J (the chain rule, every term at its worst). Of the (v, a) of
    RATE_LIMIT_SPEEDS × RATE_LIMIT_ACCEL_SHARES (j the rest of the jerk), the one whose
    rest-to-rest profile over the path is the shortest (on a short, bent path the terms in v
    take most of the jerk). No tensions: the caller checks the timing. Raises TimingFailed when
    none leaves any jerk."""
    from .canonical import TimingFailed
    from .scaling import SmoothTimeScaling

    _, L1, L2, L3 = cable_jerk_terms_from_path(rig, path, np.linspace(0.0, path.s_end, n_points + 1))
    m1, m2, m3 = (max(float(np.abs(x).max()), DIVISOR_FLOOR) for x in (L1, L2, L3))
    best, best_T = None, np.inf
    for v in min(speed / m1, float(np.sqrt(accel / m2))) * RATE_LIMIT_SPEEDS:
        for share in RATE_LIMIT_ACCEL_SHARES:
            a = share * (accel - m2 * v**2) / m1
            j = (jerk - m3 * v**3 - 3 * m2 * v * a) / m1
            if a > 0 and j > 0:
                T = SmoothTimeScaling.rest_to_rest(path.s_end, v, a, j).duration
                if T < best_T:
                    best, best_T = (float(v), float(a), float(j)), T
    if best is None:
        raise TimingFailed("no path speed leaves the cables any jerk")
    return best


def time_derivatives(f1: np.ndarray, f2: np.ndarray, sd: np.ndarray, sdd: np.ndarray,
                     f3: np.ndarray | None = None, sddd: np.ndarray | None = None) -> tuple[np.ndarray, ...]:
    """The chain rule through s(t): from the s-derivatives f', f'' (and f''') of a quantity
    (K, ...) and ṡ, s̈ (and s⃛) (K,) its time derivatives f' ṡ, f' s̈ + f'' ṡ² (and
    f' s⃛ + 3 f'' ṡ s̈ + f''' ṡ³)."""
    shape = (-1,) + (1,) * (f1.ndim - 1)
    sd, sdd = sd.reshape(shape), sdd.reshape(shape)
    out = (f1 * sd, f1 * sdd + f2 * sd**2)
    if f3 is None:
        return out
    return out + (f1 * sddd.reshape(shape) + 3 * f2 * sd * sdd + f3 * sd**3,)


def cable_rates_at_times(rig: Rig, path: PosePath, scaling, t: np.ndarray, *, with_sample: bool = False) -> tuple:
    """Lengths and exact cable speed, acceleration and jerk (K, n) of a timed path at times t
    (`time_derivatives` of L(s(t))); with `with_sample` also the `PathSample` at s(t) and ṡ, s̈."""
    s, sd, sdd = scaling.at_time(t)
    L, L1, L2, L3, ps = cable_jerk_terms_from_path(rig, path, s, with_sample=True)
    rates = (L, *time_derivatives(L1, L2, sd, sdd, L3, scaling.jerk_at(t)))
    return rates + (ps, sd, sdd) if with_sample else rates


def wrench_coefficients_from_path(rig: Rig, ps: PathSample, external: np.ndarray | float = 0.0):
    """(A, B, C), each (N, 6): the wrench the cables must supply is w = A s̈ + B ṡ² + C."""
    T = ps.T
    A = required_wrenches(rig, T, omega=0.0, acc=ps.dp, alpha=ps.w, gravity=False)
    B = required_wrenches(rig, T, omega=ps.w, acc=ps.ddp, alpha=ps.dw, gravity=False)
    C = required_wrenches(rig, T, external=external)
    return A, B, C


class _Cache:
    def __init__(self):
        self.key = None
        self.value = None


def _toppra():
    from .toppra_import import import_toppra

    tc = import_toppra().constraint  # (heavy: imported only when timing is needed)
    from toppra.interpolator import AbstractGeometricPath

    return tc, AbstractGeometricPath


def make_cable_path(rig: Rig, path: PosePath):
    """The nine cable lengths L(s) as a toppra geometric path (analytic derivatives)."""
    _, AbstractGeometricPath = _toppra()

    class CablePath(AbstractGeometricPath):
        def __init__(self):
            self.pose_path = path
            self._cache = _Cache()

        def _eval(self, s):
            s = np.atleast_1d(np.asarray(s, dtype=float))
            key = (s.shape, s.tobytes())
            if self._cache.key != key:
                self._cache.key = key
                self._cache.value = cable_derivatives_from_path(rig, path.evaluate(s))
            return self._cache.value

        def __call__(self, path_positions, order=0):
            scalar = np.isscalar(path_positions)
            out = self._eval(path_positions)[order]
            return out[0] if scalar else out

        @property
        def dof(self):
            return rig.n_cables

        @property
        def path_interval(self):
            return np.array([0.0, path.s_end])

        @property
        def duration(self):
            return path.s_end

    return CablePath()


def make_tension_constraint(rig: Rig, path: PosePath, t_min: float, t_max: float, margin: float):
    """Tension feasibility with dynamics as a toppra LinearConstraint (Interpolation scheme)."""
    tc, _ = _toppra()

    class TensionConstraint(tc.LinearConstraint):
        def __init__(self):
            super().__init__()
            self.discretization_type = tc.DiscretizationType.Interpolation
            self.identical = False

        def compute_constraint_params(self, _cable_path, gridpoints, *args, **kwargs):
            return (*tension_canonical_from_path(rig, path.evaluate(np.asarray(gridpoints, dtype=float)), t_min, t_max, margin), None, None)

    return TensionConstraint()


def make_rider_constraint(path: PosePath, rider: RiderLimits):
    """The rider envelope's sustained levels as a toppra LinearConstraint (Interpolation scheme)."""
    tc, _ = _toppra()

    class RiderConstraint(tc.LinearConstraint):
        def __init__(self):
            super().__init__()
            self.discretization_type = tc.DiscretizationType.Interpolation
            self.identical = False

        def compute_constraint_params(self, _cable_path, gridpoints, *args, **kwargs):
            return (*rider_canonical_from_path(path.evaluate(np.asarray(gridpoints, dtype=float)), rider), None, None)

    return RiderConstraint()


def tension_canonical_from_path(rig: Rig, ps: PathSample, t_min: float, t_max: float, margin: float):
    """Tension feasibility with dynamics in canonical form at path samples: (a, b, c) (N, n) with
    v = a u + b x + c = S⁺ w, and facets (F, g) (N, 2C, n), (N, 2C): F v ≤ g."""
    S = structure_matrices_from_transforms(rig, ps.T)
    P = pseudo_inverses(S)
    A, B, C = wrench_coefficients_from_path(rig, ps)
    a = np.einsum("nij,nj->ni", P, A)
    b = np.einsum("nij,nj->ni", P, B)
    c = np.einsum("nij,nj->ni", P, C)
    F, g = facets_from_structure_matrices(S, t_min, t_max, margin)
    return a, b, c, F, g


#: Share of a rate bound its constant term may take (the rest is for the path's own terms).
RATE_CONSTANT_SHARE = 0.5


def third_order_problem_from_path(rig: Rig, path: PosePath, grid: np.ndarray, limits, *, tension_margin: float,
                                  speed_fraction: float, accel_fraction: float, jerk_fraction: float, rider: RiderLimits | None = None,
                                  tension_reference: float | None = None):
    """Every limit of a cable-robot path in the solver's canonical third-order form (see
    `planner.trajectory.canonical.ThirdOrderProblem`): cable speed as x ≤ x_max; cable acceleration and
    tension feasibility as node rows Hu u + Hx x ≤ h, cable acceleration also at the interval
    midpoints; cable jerk as interval rows
    |ṡ (L' u_s + 3 L'' u + L''' x)| ≤ j_max at the interval midpoints. With `rider`, also the
    rider envelope's sustained levels as node rows and its onset (`planner.trajectory.rider`) as
    rate rows, scaled by j_max / onset so that one bound serves both; with a tension-rate limit
    and `tension_reference`, the rate of the distribution's closed form (`tension_rate_rows_from_path`)."""
    from .canonical import ThirdOrderProblem

    grid = np.asarray(grid, dtype=float)
    mid = 0.5 * (grid[1:] + grid[:-1])
    n_nodes = grid.size
    _, L1, L2, L3, ps = cable_jerk_terms_from_path(rig, path, np.concatenate([grid, mid]), with_sample=True)
    v_max = speed_fraction * limits.cable_speed_max_m_s
    a_max = accel_fraction * limits.cable_accel_max_m_s2
    L1n, L2n = L1[:n_nodes], L2[:n_nodes]
    x_max = v_max**2 / np.maximum(np.max(L1n**2, axis=1), DIVISOR_FLOOR)
    a, b, c, F, g = tension_canonical_from_path(rig, ps.take(np.arange(n_nodes)), limits.tension_min_N, limits.tension_max_N, tension_margin)
    Hu = [L1n, -L1n, np.einsum("nkj,nj->nk", F, a)]
    Hx = [L2n, -L2n, np.einsum("nkj,nj->nk", F, b)]
    h = [np.full(L1n.shape, a_max), np.full(L1n.shape, a_max), g - np.einsum("nkj,nj->nk", F, c)]
    j_max = jerk_fraction * limits.cable_jerk_max_m_s3
    rates = [L1[n_nodes:], 3 * L2[n_nodes:], L3[n_nodes:], np.zeros_like(L1[n_nodes:])]
    if rider is not None:
        a, b, c, F, g = rider_canonical_from_path(ps.take(np.arange(n_nodes)), rider)
        Hu.append(np.einsum("nkj,nj->nk", F, a))
        Hx.append(np.einsum("nkj,nj->nk", F, b))
        h.append(g - np.einsum("nkj,nj->nk", F, c))
        k = j_max / (jerk_fraction * rider.onset_max)
        onset = onset_rows_from_path(ps.take(np.arange(n_nodes, ps.s.size)), rider)
        rates = [np.concatenate([r, k * o], axis=1) for r, o in zip(rates, onset)]
    if limits.tension_rate_max_N_s and tension_reference is not None:
        k = j_max / (jerk_fraction * limits.tension_rate_max_N_s)
        ten = tension_rate_rows_from_path(rig, path, mid, tension_reference)
        rates = [np.concatenate([r, k * o], axis=1) for r, o in zip(rates, ten)]
    # a rate row with a constant term (the onset: gravity turning with the platform; the tension
    # rate: the geometry changing) bounds |ṡ r_c| as well: keep ṡ where that takes at most
    # RATE_CONSTANT_SHARE of the bound, so that the rows hold with u, x near their caps
    r_c = np.abs(rates[3]).max(axis=1)  # (N,) per interval
    with np.errstate(divide="ignore"):
        cap = (RATE_CONSTANT_SHARE * j_max / r_c) ** 2
    x_max = x_max.copy()
    x_max[:-1] = np.minimum(x_max[:-1], cap)
    x_max[1:] = np.minimum(x_max[1:], cap)
    return ThirdOrderProblem(
        s=grid, x_max=x_max, Hu=np.concatenate(Hu, axis=1), Hx=np.concatenate(Hx, axis=1), h=np.concatenate(h, axis=1),
        r_us=rates[0], r_u=rates[1], r_x=rates[2], r_c=rates[3], r_max=j_max,
        m_u=L1[n_nodes:], m_x=L2[n_nodes:], m_max=a_max,
    )


def make_cable_constraints(v_max: float, a_max: float, n: int):
    """Cable speed and acceleration limits on the cable path (toppra's own joint constraints)."""
    tc, _ = _toppra()
    vlim = np.tile([-v_max, v_max], (n, 1))
    alim = np.tile([-a_max, a_max], (n, 1))
    return [
        tc.JointVelocityConstraint(vlim),
        tc.JointAccelerationConstraint(alim, discretization_scheme=tc.DiscretizationType.Interpolation),
    ]


#: Relative step of the central differences of the tension coefficients along the path.
TENSION_RATE_STEP = 1e-4


def tension_rate_rows_from_path(rig: Rig, path: PosePath, s: np.ndarray, t_ref: float) -> tuple[np.ndarray, ...]:
    """The tension rate as rate rows (N, n) at path positions s: where no bound is active the
    bounded distribution is t = t_ref + S⁺ (w − S t_ref) = α u + β x + γ (α = S⁺A, β = S⁺B,
    γ = S⁺(C − S t_ref) + t_ref), so dt/dt = ṡ (α u_s + (α′ + 2β) u + β′ x + γ′); the
    s-derivatives by central differences. Where bounds are active the check of the timed
    segment has the last word."""
    h = TENSION_RATE_STEP * max(path.s_end, 1.0)
    sp, sm = np.minimum(s + h, path.s_end), np.maximum(s - h, 0.0)

    def coefficients(x: np.ndarray):
        ps = path.evaluate(x)
        S = structure_matrices_from_transforms(rig, ps.T)
        P = pseudo_inverses(S)
        A, B, C = wrench_coefficients_from_path(rig, ps)
        gamma = np.einsum("nij,nj->ni", P, C - t_ref * S.sum(axis=-1)) + t_ref
        return np.einsum("nij,nj->ni", P, A), np.einsum("nij,nj->ni", P, B), gamma

    (a, b, _), (ap, bp, gp), (am, bm, gm) = coefficients(s), coefficients(sp), coefficients(sm)
    d = (sp - sm)[:, None]
    return a, (ap - am) / d + 2 * b, (bp - bm) / d, (gp - gm) / d
