"""The jerk-limited stage: a third-order time scaling by sequential linear programs (HiGHS
through `highspy`, kept warm between the solves of one problem: `lp_highs`; CasADi's `conic`,
cold, for a move whose warm path loses its way (`WarmPathLost`); scipy's `linprog` solves the
same LPs as an oracle: both in `lp_cold`), warm-started from TOPP-RA's optimum, on a
`ThirdOrderProblem`."""

from __future__ import annotations

import functools
import threading

import numpy as np

from ..model.limits import Limits
from ..model.rig import Rig
from .canonical import ThirdOrderProblem, TimingFailed
from .constraints import cable_rates_at_times
from .lp_cold import casadi_guard, dm_from_csc, solve_lp_scipy
from .path import PosePath
from .rider import RiderLimits
from .scaling import SmoothTimeScaling, TimeScaling
from .topp import time_optimal


def jerk_grid_for(path: PosePath, n_points: int | None) -> np.ndarray:
    """The jerk-limited timing's grid: coarser than TOPP-RA's by default (its LPs grow with the
    grid; on the sample rides 120 intervals time within 0.1 % of 330)."""
    if n_points is None:
        n_points = int(np.clip(50 * path.s_end + 60, 100, 600))
    return np.linspace(0.0, path.s_end, n_points + 1)


#: Constraint coefficients below this are zero when the node rows' u range is bounded.
COEF_ZERO = 1e-12
#: Relative slack under which a node row counts as able to bind (pruning keeps it).
PRUNE_REL_SLACK = 1e-9
#: Smallest ṡ a rate row's bound is divided by, and smallest ṡ² of a trust cap.
SD_FLOOR = 1e-9
X_FLOOR = 1e-12
#: An iterate within this relative distance of its cap binds there.
BINDING_REL = 1e-6
#: Weight of the total variation Σ|u_{i+1} − u_i| of the path acceleration in the LP objective
#: (whose duration gradient is scaled to a largest entry of 1). The node equations
#: x_{i+1} − x_i = Δs (u_i + u_{i+1}) leave an alternating u free (only the jerk rows bound
#: it): without this term the LP's vertex solutions chatter in s̈ at the grid's own frequency.
TV_WEIGHT = 1e-4

#: The LP solver of the jerk-limited stage: `"highs"`, highspy kept warm (each re-solve starts
#: from the last basis), with CasADi's cold conic (`"casadi"`) as the fallback. Their optima
#: are as optimal but not the same vertices (these LPs have nearly flat optimal faces), and the
#: SLP can take them down different paths: on random spline ride 12 and a 1000-point grid warm
#: highspy's path once reached a refinement round whose first LP is infeasible (linprog agrees;
#: its round-0 profile peaked at ~280× the onset target inside one interval, and the round
#: scaled that interval's rate bounds below the onset rows' constant terms; tighter tolerances
#: do not cure it, see `lp_highs`). Such a move (`WarmPathLost`) is timed on CasADi's path.
LP_SOLVER = "highs"

class _ThirdOrderLP:
    """The linearised problem as one sparse LP over z = [x_0..x_N, u_0..u_N, v_0..v_{N−1}]
    (v_i ≥ |u_{i+1} − u_i|, weighted by TV_WEIGHT in the objective); only bounds and the
    objective change between iterations, so the matrix (and the solver) are built once."""

    def __init__(self, prob: ThirdOrderProblem, solver: str, x_ceiling: np.ndarray):
        import scipy.sparse as sp

        s = prob.s
        n1 = s.size
        N = n1 - 1
        ds = np.diff(s)
        X = x_ceiling
        self.n1, self.solver = n1, solver
        self.ceiling = X
        # the u range the node rows allow for some x in [0, X] (a sound box for pruning)
        Hu, Hx, h = prob.Hu, prob.Hx, prob.h
        rhs = h - np.minimum(0.0, Hx * X[:, None])
        with np.errstate(divide="ignore", invalid="ignore"):
            q = rhs / Hu
        u_hi = np.min(np.where(Hu > COEF_ZERO, q, np.inf), axis=1)
        u_lo = np.max(np.where(Hu < -COEF_ZERO, q, -np.inf), axis=1)
        u_hi, u_lo = np.maximum(u_hi, 0.0), np.minimum(u_lo, 0.0)
        with np.errstate(invalid="ignore"):
            box_u = np.where(Hu > 0, Hu * u_hi[:, None], np.where(Hu < 0, Hu * u_lo[:, None], 0.0))
        box_max = box_u + np.maximum(0.0, Hx * X[:, None])
        keep = box_max > h - PRUNE_REL_SLACK * (1 + np.abs(h))  # rows that can bind somewhere in the box
        ii, kk = np.nonzero(keep)
        self.rows_kept = int(ii.size)
        self.rows_total = int(keep.size)
        r_eq = np.arange(N)
        eq_rows = np.concatenate([r_eq, r_eq, r_eq, r_eq])
        eq_cols = np.concatenate([r_eq + 1, r_eq, n1 + r_eq, n1 + r_eq + 1])
        # the two end intervals leave or reach rest with constant path jerk: there
        # x₁ = (3/2) Δs u₁ exactly (linear u in s would make x₁ = Δs u₁, which no C² s(t) has)
        ends = np.zeros(N)
        ends[[0, -1]] = 1.0
        ds_eff = ds * (1 + 0.5 * ends)
        eq_vals = np.concatenate([np.ones(N), -np.ones(N), -ds_eff, -ds_eff])
        m0 = N
        nr = ii.size
        node_rows = m0 + np.concatenate([np.arange(nr), np.arange(nr)])
        node_cols = np.concatenate([ii, n1 + ii])
        node_vals = np.concatenate([Hx[ii, kk], Hu[ii, kk]])
        m1 = m0 + nr
        J = prob.r_us.shape[1]
        iv, jv = np.meshgrid(np.arange(N), np.arange(J), indexing="ij")
        iv, jv = iv.ravel(), jv.ravel()
        nrr = iv.size
        rr = m1 + np.arange(nrr)
        # interior intervals: u_s = Δu/Δs and interval means; end intervals (constant path jerk
        # j = u₁ṡ₁/(3Δs) from or to rest): u_s = Δu/(3Δs) and the moving node's u, x (the largest)
        end_iv = ends[iv]
        cu = prob.r_us[iv, jv] / (ds[iv] * (1 + 2 * end_iv))
        self.rate_scale = np.broadcast_to(np.asarray(prob.r_max, dtype=float), (N,))[iv]
        hu = 0.5 * prob.r_u[iv, jv] * (1 + end_iv)
        hx = 0.5 * prob.r_x[iv, jv] * (1 + end_iv)
        rate_rows = np.concatenate([rr, rr, rr, rr])
        rate_cols = np.concatenate([n1 + iv, n1 + iv + 1, iv, iv + 1])
        rate_vals = np.concatenate([hu - cu, hu + cu, hx, hx])
        m2 = m1 + nrr
        im, jm = (x.ravel() for x in np.meshgrid(np.arange(N), np.arange(prob.m_u.shape[1]), indexing="ij"))
        nmr = im.size
        mr = m2 + np.arange(nmr)
        mu, mx = 0.5 * prob.m_u[im, jm], 0.5 * prob.m_x[im, jm]
        mid_rows = np.concatenate([mr, mr, mr, mr])
        mid_cols = np.concatenate([n1 + im, n1 + im + 1, im, im + 1])
        mid_vals = np.concatenate([mu, mu, mx, mx])
        m3 = m2 + nmr
        # total variation: ±(u_{i+1} − u_i) − v_i ≤ 0
        tr_ = m3 + np.arange(2 * N)
        r_n = np.arange(N)
        tv_rows = np.concatenate([tr_, tr_, tr_])
        tv_cols = np.concatenate([n1 + np.tile(r_n + 1, 2), n1 + np.tile(r_n, 2), 2 * n1 + np.tile(r_n, 2)])
        tv_vals = np.concatenate([np.r_[np.ones(N), -np.ones(N)], np.r_[-np.ones(N), np.ones(N)], -np.ones(2 * N)])
        m = m3 + 2 * N
        A = sp.csc_matrix(
            (np.concatenate([eq_vals, node_vals, rate_vals, mid_vals, tv_vals]),
             (np.concatenate([eq_rows, node_rows, rate_rows, mid_rows, tv_rows]),
              np.concatenate([eq_cols, node_cols, rate_cols, mid_cols, tv_cols]))),
            shape=(m, 2 * n1 + N),
        )
        self.A = A
        self.mid_ub = np.broadcast_to(np.asarray(prob.m_max, dtype=float), (N,))[im]
        self.mid_iv = im
        self.m_eq, self.m_node = m0, m1
        self.node_ub = h[ii, kk]
        self.rate_c = prob.r_c[iv, jv]
        self.rate_iv = iv
        self._casadi = None
        self._highs = None
        self._rate_base, self._mid_base = self.rate_scale.copy(), self.mid_ub.copy()

    def set_scales(self, r_scale: np.ndarray | None, m_scale: np.ndarray | None) -> None:
        """Scale the rate and midpoint bounds per interval (1 = as built)."""
        iv = self.rate_iv
        self.rate_scale = self._rate_base * (1.0 if r_scale is None else np.asarray(r_scale)[iv])
        self.mid_ub = self._mid_base * (1.0 if m_scale is None else np.asarray(m_scale)[self.mid_iv])

    def solve(self, c: np.ndarray, x_cap: np.ndarray, sd_ref: np.ndarray) -> np.ndarray | None:
        """Minimise c·x subject to the rows with rate bounds r_max / ṡ_ref per interval and
        0 ≤ x ≤ x_cap; x and u are zero at both ends. Returns z or None if the LP failed."""
        g, lba, uba, lbx, ubx = self.lp_data(c, x_cap, sd_ref)
        if self.solver == "highs":
            if self._highs is None:
                from .lp_highs import WarmLP

                self._highs = WarmLP(self.A)
            return self._highs.solve(g, lba, uba, lbx, ubx)
        if self.solver == "scipy":
            return solve_lp_scipy(self.A, g, lba, uba, lbx, ubx, self.m_eq)
        return self._solve_casadi(g, lba, uba, lbx, ubx)

    def lp_data(self, c: np.ndarray, x_cap: np.ndarray, sd_ref: np.ndarray) -> tuple[np.ndarray, ...]:
        """The LP that `solve` solves: min g·z subject to lba ≤ A z ≤ uba, lbx ≤ z ≤ ubx (the
        first `m_eq` rows equalities); returns (g, lba, uba, lbx, ubx)."""
        n1 = self.n1
        N = n1 - 1
        b = self.rate_scale / np.maximum(sd_ref, SD_FLOOR)[self.rate_iv]
        lba = np.concatenate([np.zeros(self.m_eq), np.full(self.m_node - self.m_eq, -np.inf), -b - self.rate_c, -self.mid_ub,
                              np.full(2 * N, -np.inf)])
        uba = np.concatenate([np.zeros(self.m_eq), self.node_ub, b - self.rate_c, self.mid_ub, np.zeros(2 * N)])
        lbx = np.concatenate([np.zeros(n1), np.full(n1, -np.inf), np.zeros(N)])
        ubx = np.concatenate([x_cap, np.full(n1, np.inf), np.full(N, np.inf)])
        for k in (0, n1 - 1):
            ubx[k] = 0.0
            lbx[n1 + k] = ubx[n1 + k] = 0.0
        g = np.concatenate([c, np.zeros(n1), np.full(N, TV_WEIGHT)])
        return g, lba, uba, lbx, ubx

    def _solve_casadi(self, g, lba, uba, lbx, ubx):
        import casadi as ca

        with casadi_guard():
            if self._casadi is None:
                A = dm_from_csc(self.A)
                self._A_dm = A
                # HiGHS's presolve costs more than it saves on these small LPs (measured: the same
                # optima, a fifth less time)
                self._casadi = ca.conic("third_order_lp", "highs", {"a": A.sparsity(), "h": ca.Sparsity(self.A.shape[1], self.A.shape[1])},
                                        {"error_on_fail": False, "highs": {"output_flag": False, "presolve": "off"}})
            r = self._casadi(g=g, a=self._A_dm, lba=lba, uba=uba, lbx=lbx, ubx=ubx)
            if not self._casadi.stats().get("success", False):
                return None
            return np.asarray(r["x"]).ravel()


@functools.cache
def load_lp_solver(solver: str = LP_SOLVER) -> None:
    """Load the LP solver now (its first use would); once per process. For CasADi, its HiGHS
    plugin (loading a plugin from two threads at once is not known to be safe)."""
    if solver == "highs":
        import highspy  # noqa: F401
    elif solver == "casadi":
        import casadi as ca

        ca.conic("load_highs", "highs", {"a": ca.Sparsity.dense(1, 1), "h": ca.Sparsity(1, 1)})


#: Caps never exceed TOPP-RA's ṡ² by more than this factor. The time-optimal profile is the
#: pointwise upper envelope of all feasible ones, so this only bounds the search box (and lets
#: the node rows that cannot bind below it be pruned); the slack absorbs the different
#: discretisations of the two problems.
TOPP_ENVELOPE_SLACK = 1.05


def envelope_ceiling(prob: ThirdOrderProblem, x_topp: np.ndarray) -> np.ndarray:
    """Upper bound of ṡ² for the search: the speed limit and TOPP_ENVELOPE_SLACK × TOPP-RA's."""
    return np.minimum(prob.x_max, TOPP_ENVELOPE_SLACK * np.clip(x_topp, 0.0, None))


#: Relative growth the trust caps allow per iteration where they bind.
TRUST_GROWTH = 1.0
#: Sequential-LP iterations at most, and the relative duration change that ends them.
SLP_MAX_ITER = 6
SLP_TOL = 2e-3
#: The first δ of a cold start (it halves per iteration, and iterations end below 0.05).
#: Measured from 0.5: on the benchmark ride 0.125 needs 51 LP solves instead of 71 for the
#: same durations (within 5e-5); on the sample rides durations move by −0.3 … +0.15 %.
SLP_FIRST_DELTA = 0.125
#: Cap slack and first δ of a warm start; iterations of a warm-started refinement round (one:
#: on the benchmark ride a second gained 1e-5 of the duration for a fifth of all LP solves).
WARM_DELTA = 0.04
#: Times the caps are halved when the first LP of a timing has no solution (a refinement round's
#: caps just above the last profile can be infeasible under its tightened rate bounds where lower
#: caps are not: warm highspy's path on random spline ride 12, timed then 2.8× slower than CasADi's).
CAP_HALVINGS = 6
WARM_ITER = 1
#: An iterate longer than this [s] is at rest between two nodes (ṡ = 0 at both: on a grid too
#: coarse for the jerk limit where TOPP-RA's profile touches zero, every iterate is): no timing.
MAX_TIMING_S = 1e6


def third_order_timing(
    prob: ThirdOrderProblem, x_start: np.ndarray, *, solver: str = LP_SOLVER, x_warm: np.ndarray | None = None, max_iter: int | None = None,
    lp: _ThirdOrderLP | None = None, r_scale: np.ndarray | None = None, m_scale: np.ndarray | None = None, strict: bool = False,
) -> tuple[SmoothTimeScaling, dict]:
    """Jerk-limited (third-order) rest-to-rest timing by sequential linear programming.

    The rate rows are nonlinear only through ṡ = √x. Each iteration fixes a trust cap x ≤ c
    and imposes |G| ≤ r_max / √c, which implies |ṡ G| ≤ r_max for every x the LP may choose:
    every iterate is feasible for the discretised problem, not only the last one. The
    objective is the duration linearised at the caps. Caps start at `x_start` (TOPP-RA's ṡ², an
    upper envelope of every feasible profile), then follow the iterates: where a cap binds it
    grows by TRUST_GROWTH, elsewhere by a shrinking δ so the √c over-estimate vanishes.
    `x_warm` (a previous solution of a nearby problem) starts the caps just above it instead;
    `lp` reuses a built LP of the same problem, with its rate and midpoint bounds scaled per
    interval by `r_scale`, `m_scale`.
    Returns the best iterate and solver statistics. With `strict`, a warm-started timing whose
    first LP has no solution raises `WarmPathLost` instead of lowering the caps.
    """
    s = prob.s
    if lp is None:
        lp = _ThirdOrderLP(prob, solver, envelope_ceiling(prob, x_start))
    ceiling = lp.ceiling
    lp.set_scales(r_scale, m_scale)
    n1 = s.size
    cap = np.minimum(np.clip(x_start, 0.0, None), ceiling)
    delta = SLP_FIRST_DELTA
    if x_warm is not None:
        cap = np.minimum(ceiling, np.clip(x_warm, 0.0, None) * (1 + WARM_DELTA))
        delta = WARM_DELTA
    best = None
    best_T = np.inf
    history = []
    halvings = 0
    stalled = False
    while len(history) < (max_iter or SLP_MAX_ITER):
        cap_ref = np.maximum(cap, X_FLOOR)
        sd_ref = np.sqrt(np.maximum(cap_ref[:-1], cap_ref[1:]))
        sq = np.sqrt(cap_ref)
        dT = -np.diff(s) / (sq[:-1] + sq[1:]) ** 2  # ∂Δt_i/∂√x at either end
        grad = np.zeros(n1)
        grad[:-1] += dT / (2 * sq[:-1])
        grad[1:] += dT / (2 * sq[1:])
        grad[[0, -1]] = 0.0
        z = lp.solve(grad / np.abs(grad).max(), cap, sd_ref)
        if z is None:
            if best is not None or halvings == CAP_HALVINGS:
                break
            if strict and x_warm is not None:
                raise WarmPathLost("a refinement round's first LP has no solution")
            # no iterate yet: lower caps loosen the rate rows (r_max / √c) and keep x = 0 inside
            halvings += 1
            cap = 0.5 * cap
            continue
        x, u = np.clip(z[:n1], 0.0, None), z[n1 : 2 * n1]
        T = SmoothTimeScaling.from_nodes(s, x, u).duration
        if not T <= MAX_TIMING_S:  # (a profile at rest between nodes: no timing, and no start for the next caps)
            stalled = True
            break
        history.append(T)
        if T < best_T:
            improved = (best_T - T) / T if np.isfinite(best_T) else np.inf
            best, best_T = (x, u), T
        else:
            improved = 0.0
        binding = x >= cap * (1 - BINDING_REL) - X_FLOOR
        binding[[0, -1]] = False
        if improved < SLP_TOL and delta < 0.05 and not binding.any():
            break
        cap = np.minimum(ceiling, x * (1 + np.where(binding, TRUST_GROWTH, delta)))
        delta *= 0.5
    if best is None:
        raise TimingFailed(f"the jerk-limited linear programs found no timing that keeps moving on a grid of {n1} points (a finer "
                           "planning.grid_points may find one)" if stalled else "the jerk-limited linear programs found no timing")
    x, u = best
    stats = {"iterations": len(history), "durations_s": history, "rows_kept": lp.rows_kept, "rows_total": lp.rows_total}
    return SmoothTimeScaling.from_nodes(s, x, u), stats


#: Points per knot interval where the reconstructed cable jerk is measured, and how many
#: times intervals whose measured peak exceeds the planned bound get a tightened bound.
PEAK_POINTS = 12
REFINE_ROUNDS = 4


class WarmPathLost(Exception):
    """Warm highspy's SLP reached a refinement LP without a solution (see LP_SOLVER)."""


_LOADING = threading.Lock()


def jerk_limited(
    rig: Rig, path: PosePath, limits: Limits, *, tension_margin: float, limit_fraction: float, jerk_fraction: float = 0.97,
    n_points: int | None = None, optimal: TimeScaling | None = None, solver: str = LP_SOLVER, rider: RiderLimits | None = None,
    tension_reference: float | None = None,
) -> tuple[SmoothTimeScaling, dict]:
    """`_jerk_limited` with `solver`; on warm highspy (the default) a move that raises
    `WarmPathLost` or `TimingFailed` is timed on CasADi's path instead (`stats["solver"]`)."""
    kw = dict(tension_margin=tension_margin, limit_fraction=limit_fraction, jerk_fraction=jerk_fraction, n_points=n_points,
              optimal=optimal, rider=rider, tension_reference=tension_reference)
    if solver == "highs":
        try:
            return _jerk_limited(rig, path, limits, solver="highs", strict=True, **kw)
        except (WarmPathLost, TimingFailed):  # (CasADi's path may time what the warm one could not)
            solver = "casadi"
            with _LOADING:  # (CasADi's plugin is loaded by one thread at a time)
                load_lp_solver("casadi")
    return _jerk_limited(rig, path, limits, solver=solver, **kw)


def _jerk_limited(
    rig: Rig, path: PosePath, limits: Limits, *, tension_margin: float, limit_fraction: float, jerk_fraction: float = 0.97,
    n_points: int | None = None, optimal: TimeScaling | None = None, solver: str = LP_SOLVER, rider: RiderLimits | None = None,
    tension_reference: float | None = None, strict: bool = False,
) -> tuple[SmoothTimeScaling, dict]:
    """The jerk-limited rest-to-rest scaling of `path` (cable speed, acceleration and jerk,
    tension feasibility with dynamics) on `jerk_grid_for(path, n_points)`, warm-started from the
    TOPP-RA optimum `optimal` (computed on its own grid when not given). Raises `TimingFailed`.

    The LP bounds jerk and acceleration at nodes and interval midpoints; the C² reconstruction
    can peak above that inside an interval. So the reconstructed cable jerk and acceleration
    are measured PEAK_POINTS times per interval, and each interval that peaks above its planned
    bound gets that bound scaled down by the excess, up to REFINE_ROUNDS times (the rest of the
    profile keeps its bounds). With `rider`, the rider envelope's sustained levels and the onset
    limit are planned too (the onset measured and tightened with the cable jerk); with a
    tension-rate limit and `tension_reference`, the rate of the distribution's closed form.
    """
    from .constraints import third_order_problem_from_path
    from .rider import rider_at_times

    if optimal is None:
        optimal = time_optimal(rig, path, limits, tension_margin=tension_margin, limit_fraction=limit_fraction, n_points=n_points,
                               rider=rider)
    grid = jerk_grid_for(path, n_points)
    prob = third_order_problem_from_path(
        rig, path, grid, limits, tension_margin=tension_margin,
        speed_fraction=limit_fraction, accel_fraction=limit_fraction, jerk_fraction=jerk_fraction, rider=rider,
        tension_reference=tension_reference,
    )
    x_topp = np.interp(grid, optimal.s, optimal.sd**2)  # TOPP-RA's ṡ² is piecewise linear in s
    target = jerk_fraction * limits.cable_jerk_max_m_s3
    a_target = limit_fraction * limits.cable_accel_max_m_s2
    N = grid.size - 1
    scale = np.ones(N)
    a_scale = np.ones(N)
    frac = (np.arange(PEAK_POINTS) + 0.5) / PEAK_POINTS
    stats: dict = {"rounds": 0, "lp_solves": 0, "solver": solver}
    lp = _ThirdOrderLP(prob, solver, envelope_ceiling(prob, x_topp))
    sc = None
    for rnd in range(REFINE_ROUNDS + 1):
        sc, st = third_order_timing(prob, x_topp, solver=solver, x_warm=None if rnd == 0 else sc.sd**2,
                                    max_iter=None if rnd == 0 else WARM_ITER, lp=lp, r_scale=scale, m_scale=a_scale, strict=strict)
        stats["lp_solves"] += st["iterations"]
        stats.update(rows_kept=st["rows_kept"], rows_total=st["rows_total"], rounds=rnd + 1)
        t = (sc.t[:-1, None] + frac[None, :] * np.diff(sc.t)[:, None]).ravel()
        _, _, acc, jerk = cable_rates_at_times(rig, path, sc, t)
        peak = np.abs(jerk).max(axis=1).reshape(N, PEAK_POINTS).max(axis=1)
        a_peak = np.abs(acc).max(axis=1).reshape(N, PEAK_POINTS).max(axis=1)
        stats["peak_jerk_m_s3"] = float(peak.max())
        stats["peak_accel_m_s2"] = float(a_peak.max())
        if rider is not None:  # the onset against its own target, as a share of the jerk target
            onset = np.abs(rider_at_times(path, sc, t, rider)[1]).max(axis=1).reshape(N, PEAK_POINTS).max(axis=1)
            stats["peak_onset_g_s"] = float(onset.max())
            peak = np.maximum(peak, onset * (target / (jerk_fraction * rider.onset_max)))
        over, a_over = peak > target, a_peak > a_target
        if not (over.any() or a_over.any()):
            break
        scale[over] *= 0.98 * target / peak[over]
        a_scale[a_over] *= 0.995 * a_target / a_peak[a_over]
    stats["tightened_intervals"] = int(np.count_nonzero((scale < 1) | (a_scale < 1)))
    return sc, stats
