"""Model-predictive motion cueing: a receding-horizon QP per step, solved by CasADi (DAQP).

The platform model is linear and decouples into four groups, each a set of triple integrators
(position, velocity, acceleration; the control is the jerk, held over a step of `step_s`):

* longitudinal: surge x and pitch β;   rider f_x ≈ ẍ − g β,   ω_y ≈ β̇
* lateral:      sway y and roll γ;     rider f_y ≈ ÿ + g γ,   ω_x ≈ γ̇
* heave z:                              rider f_z − g ≈ z̈ − g (1 − cos β cos γ)
* yaw α:                                ω_z ≈ α̇

(small angles, the rider point's lever arm neglected: the pipeline's checks and the scorecard
use the exact motion; the heave group, solved last in each step, is given the tilt the other two
plan over the horizon). At every step the QP minimises over the horizon (N steps, the vehicle's
future known: a recorded run gives its preview)

    Σ_k  w_f |f_k − f_ref,k|² + w_w |ω_k − ω_ref,k|² + w_p |p_k|² + w_v |v_k|² + w_θ |θ_k|² + w_u |u_k|²

(the reference low-passed at `input_lp_hz`, as the washout's inputs) subject to the dynamics, |p| ≤ the feasible box (`workspace_box`, times `box_fraction`),
|v|, |a|, |u| within platform-space limits of the rig's cable limits (MpcParams), the rider
envelope's sustained levels on f and the onset limit on ḟ, and rest (v = a = 0) at the end of
the horizon, which makes every next QP feasible (the shifted plan stays feasible). The first
jerk is applied, the state advanced exactly, and the next QP warm-started from the last. What
the horizon cannot hold exactly (cable jerk, safe stops, interference, the dose) is left to the
margins of these limits and to the verified scale-down loop of `planner.cueing.cue`.
"""

from __future__ import annotations

import time
from dataclasses import asdict, dataclass

import numpy as np

from .telemetry import GRAVITY_M_S2, Telemetry
from .washout import WashoutChannels, smoothstep_fade


@dataclass(frozen=True)
class MpcParams:
    """MPC weights [1/(unit)²], limits in platform space and the horizon."""

    step_s: float = 0.05
    horizon: int = 40
    w_f: float = 1.0          # specific-force error, x and y [1/(m/s²)²]
    w_fz: float = 4.0         # specific-force error, z [1/(m/s²)²]
    w_w: float = 50.0         # angular-velocity error [1/(rad/s)²]
    w_p: float = 1.0          # position from neutral [1/m²]
    w_v: float = 0.5          # velocity [1/(m/s)²]
    w_tilt: float = 0.05      # roll and pitch angle [1/rad²]
    w_yaw: float = 2.0        # yaw angle [1/rad²]
    w_u: float = 1e-4         # jerk [1/(m/s³)²] and angular jerk
    v_max_m_s: float = 0.8
    a_max_m_s2: float = 4.0
    j_max_m_s3: float = 20.0
    rate_max_rad_s: float = 0.2
    ang_acc_max_rad_s2: float = 3.0
    ang_jerk_max_rad_s3: float = 15.0
    #: share of the rider envelope's sustained levels and of the onset limit planned to [1]
    rider_fraction: float = 0.9
    #: the reference's low-pass [Hz] (what the steps cannot resolve would alias)
    input_lp_hz: float = 5.0
    fade_s: float = 1.0

    def to_dict(self) -> dict:
        return asdict(self)


def _integrator(h: float) -> tuple[np.ndarray, np.ndarray]:
    return np.array([[1.0, h, h * h / 2], [0.0, 1.0, h], [0.0, 0.0, 1.0]]), np.array([h**3 / 6, h * h / 2, h])


@dataclass
class _Group:
    """One decoupled group: c channels (triple integrators), its QP data and its solver."""

    names: tuple[str, ...]
    n: int
    m: int
    A: np.ndarray
    B: np.ndarray
    Phi: np.ndarray
    Gam: np.ndarray
    Cy: np.ndarray        # outputs (per step, p rows) from the state
    Wy: np.ndarray        # their weights
    Q: np.ndarray         # state weights
    H: np.ndarray
    G_lin_z: np.ndarray   # g = G_lin_z z0 + G_lin_r R
    G_lin_r: np.ndarray
    Arows: np.ndarray     # constraint rows: Arows U + Az z0 within [lo, hi]
    Az: np.ndarray
    lo: np.ndarray
    hi: np.ndarray
    ubx: np.ndarray
    solver: object = None
    x_prev: np.ndarray | None = None


def _group(names, step, N, state_lim, u_lim, out_rows, out_w, q_w, con_rows, w_u):
    """Build a group's condensed QP: states per channel [p, v, a]; `out_rows` (p, n) outputs from
    the state; `con_rows` [(rows on z (·, n), rows on u (·, m), lo, hi)] per step."""
    import casadi as ca
    from scipy.linalg import block_diag

    c = len(names)
    A1, B1 = _integrator(step)
    A, B = block_diag(*[A1] * c), block_diag(*[B1[:, None]] * c)
    n, m = A.shape[0], B.shape[1]
    Phi = np.vstack([np.linalg.matrix_power(A, k + 1) for k in range(N)])
    Gam = np.zeros((N * n, N * m))
    for k in range(N):
        for i in range(k + 1):
            Gam[k * n:(k + 1) * n, i * m:(i + 1) * m] = np.linalg.matrix_power(A, k - i) @ B
    Cy = block_diag(*[out_rows] * N)
    Wy = np.diag(np.tile(out_w, N))
    Q = np.diag(np.tile(q_w, N))
    M = Cy.T @ Wy @ Cy + Q
    H = 2 * (Gam.T @ M @ Gam + w_u * np.eye(N * m))
    G_lin_z = 2 * Gam.T @ M @ Phi
    G_lin_r = -2 * Gam.T @ Cy.T @ Wy
    rows, az, lo, hi = [], [], [], []
    for k in range(N):  # state bounds, outputs and onset per step
        Zk, Pk = Gam[k * n:(k + 1) * n], Phi[k * n:(k + 1) * n]
        rows.append(Zk)
        az.append(Pk)
        lo.append(-state_lim)
        hi.append(state_lim)
        for rz, ru, l, h in con_rows:
            Uk = np.zeros((rz.shape[0], N * m))
            Uk[:, k * m:(k + 1) * m] = ru
            # ḟ at step k uses the state before the step (z_k: k = 0 is z0) and the jerk of the step
            Zprev = Gam[(k - 1) * n:k * n] if k else np.zeros((n, N * m))
            Pprev = Phi[(k - 1) * n:k * n] if k else np.eye(n)
            rows.append(rz @ Zprev + Uk)
            az.append(rz @ Pprev)
            lo.append(np.full(rz.shape[0], l))
            hi.append(np.full(rz.shape[0], h))
    term = np.zeros((2 * c, n))  # rest at the horizon's end
    for j in range(c):
        term[2 * j, 3 * j + 1] = term[2 * j + 1, 3 * j + 2] = 1.0
    rows.append(term @ Gam[(N - 1) * n:])
    az.append(term @ Phi[(N - 1) * n:])
    lo.append(np.zeros(2 * c))
    hi.append(np.zeros(2 * c))
    Arows, Az = np.vstack(rows), np.vstack(az)
    qp = {"h": ca.DM(H).sparsity(), "a": ca.DM(Arows).sparsity()}
    conic = ca.conic("mpc", QP_SOLVER, qp, {"error_on_fail": False})
    # H and A are constants of the group: embedded in a Function, a call passes vectors only
    gs, lb, ub, x0 = (ca.MX.sym(k, d) for k, d in (("g", N * m), ("lba", Arows.shape[0]), ("uba", Arows.shape[0]), ("x0", N * m)))
    ux = np.tile(u_lim, N)
    res = conic(h=ca.DM(H), g=gs, a=ca.DM(Arows), lba=lb, uba=ub, lbx=-ux, ubx=ux, x0=x0)
    solver = ca.Function("mpc_step", [gs, lb, ub, x0], [res["x"]])
    return _Group(names, n, m, A, B, Phi, Gam, Cy, Wy, Q, H, G_lin_z, G_lin_r, Arows, Az, np.concatenate(lo), np.concatenate(hi),
                  np.tile(u_lim, N), solver)


#: CasADi's conic plugin for the step QPs (dense, active set, warm-startable; qpOASES does as well
#: but prints its licence on stdout).
QP_SOLVER = "daqp"
#: A step's solution is accepted when it meets every constraint to this [the constraint's units].
QP_TOL = 1e-6


def _solve(g: _Group, z0: np.ndarray, R: np.ndarray) -> tuple[np.ndarray, bool]:
    """The first jerk of the group's QP at state z0 and reference R, and whether the QP's answer
    met every constraint (if not, the last plan shifted, which does: the horizon ends at rest)."""
    grad = g.G_lin_z @ z0 + g.G_lin_r @ R
    off = g.Az @ z0
    lba, uba = g.lo - off, g.hi - off
    shifted = np.concatenate([g.x_prev[g.m:], np.zeros(g.m)]) if g.x_prev is not None else np.zeros(g.H.shape[0])
    u = np.array(g.solver(grad, lba, uba, shifted)).ravel()
    r = g.Arows @ u
    ok = bool(np.all(np.isfinite(u)) and np.all(r >= lba - QP_TOL) and np.all(r <= uba + QP_TOL) and np.all(np.abs(u) <= g.ubx + QP_TOL))
    if not ok:
        u = shifted
    g.x_prev = u
    return u[: g.m], ok


def mpc_cue(tel: Telemetry, *, box: np.ndarray, box_fraction: float, rider, params: MpcParams = MpcParams(),
            rate_hz: float | None = None) -> tuple[WashoutChannels, dict]:
    """MPC cue of uniformly sampled telemetry (module docstring): the channels at the telemetry's
    rate (as `washout` gives them) and solve statistics (per-step solve times [s], failures).
    `rider`: `planner.trajectory.rider.RiderLimits` (sustained G levels and onset)."""
    p = params
    t = tel.t
    dt = float(t[1] - t[0])
    sub = int(round(p.step_s / dt))
    if abs(sub * dt - p.step_s) > 1e-9 or sub < 1:
        raise ValueError("the MPC step must be a whole number of telemetry samples")
    h, N, g0 = p.step_s, p.horizon, GRAVITY_M_S2
    fade = smoothstep_fade(t, float(t[-1]), p.fade_s)[:, None]
    from .filters import lowpass2

    pre = lowpass2(2 * np.pi * p.input_lp_hz, 1.0)
    ref_f = pre.response(tel.specific_force - np.array([0.0, 0.0, g0]), dt) * fade
    ref_w = pre.response(tel.angular_velocity, dt) * fade
    P = box_fraction * box
    lim_t = np.array([p.v_max_m_s, p.a_max_m_s2])
    lim_r = np.array([p.rate_max_rad_s, p.ang_acc_max_rad_s2])
    rf = p.rider_fraction
    fx_hi = rf * min(rider.hi[0], -rider.lo[0]) * 9.80665
    fy_hi = rf * min(rider.hi[1], -rider.lo[1]) * 9.80665
    fz_lo, fz_hi = (rf * (rider.lo[2] - 1) * 9.80665, rf * (rider.hi[2] - 1) * 9.80665)
    onset = rf * rider.onset_max * 9.80665

    def tri(pmax, lim):
        return np.array([pmax, *lim])

    # longitudinal: channels [x, pitch]; f_x = a_x − g β; ω_y = β̇; ḟ_x = j_x − g β̇
    lon = _group(("x", "pitch"), h, N, np.r_[tri(P[0], lim_t), tri(P[4], lim_r)], np.array([p.j_max_m_s3, p.ang_jerk_max_rad_s3]),
                 np.array([[0, 0, 1, -g0, 0, 0], [0, 0, 0, 0, 1, 0]], float), np.array([p.w_f, p.w_w]),
                 np.array([p.w_p, p.w_v, 0, p.w_tilt, 0, 0]),
                 [(np.array([[0, 0, 1, -g0, 0, 0]], float), np.zeros((1, 2)), -fx_hi, fx_hi),
                  (np.array([[0, 0, 0, 0, -g0, 0]], float), np.array([[1.0, 0.0]]), -onset, onset)], p.w_u)
    lat = _group(("y", "roll"), h, N, np.r_[tri(P[1], lim_t), tri(P[5], lim_r)], np.array([p.j_max_m_s3, p.ang_jerk_max_rad_s3]),
                 np.array([[0, 0, 1, g0, 0, 0], [0, 0, 0, 0, 1, 0]], float), np.array([p.w_f, p.w_w]),
                 np.array([p.w_p, p.w_v, 0, p.w_tilt, 0, 0]),
                 [(np.array([[0, 0, 1, g0, 0, 0]], float), np.zeros((1, 2)), -fy_hi, fy_hi),
                  (np.array([[0, 0, 0, 0, g0, 0]], float), np.array([[1.0, 0.0]]), -onset, onset)], p.w_u)
    hea = _group(("z",), h, N, tri(P[2], lim_t), np.array([p.j_max_m_s3]), np.array([[0, 0, 1.0]]), np.array([p.w_fz]),
                 np.array([p.w_p, p.w_v, 0]), [(np.array([[0, 0, 1.0]]), np.zeros((1, 1)), fz_lo, fz_hi),
                                               (np.zeros((1, 3)), np.array([[1.0]]), -onset, onset)], p.w_u)
    yaw = _group(("yaw",), h, N, tri(P[3], lim_r), np.array([p.ang_jerk_max_rad_s3]), np.array([[0, 1.0, 0]]), np.array([p.w_w]),
                 np.array([p.w_yaw, 0, 0]), [], p.w_u)
    groups = [(lon, lambda k: np.c_[ref_f[k, 0], ref_w[k, 1]]), (lat, lambda k: np.c_[ref_f[k, 1], ref_w[k, 0]]),
              (hea, lambda k: ref_f[k, 2:3]), (yaw, lambda k: ref_w[k, 2:3])]
    steps = int(np.ceil((t.size - 1) / sub))
    K = t.size
    pad = lambda idx: np.minimum(idx, K - 1)  # noqa: E731  (beyond the end: the last reference, faded to zero)
    states = {id(gr): np.zeros(gr.n) for gr, _ in groups}
    out = {name: np.zeros((steps * sub + 1, 3)) for gr, _ in groups for name in gr.names}
    times, fails = [], 0
    for i in range(steps):
        idx = pad(i * sub + sub * np.arange(1, N + 1))
        t0 = time.perf_counter()
        us = []
        tilt = []
        for gr, ref in groups:
            R = ref(idx).reshape(-1)
            if gr is hea:  # the tilt the other two plan costs g (1 − cos β cos γ) of f_z: heave makes it up
                R = R + g0 * (1 - np.cos(tilt[0]) * np.cos(tilt[1]))
            u, ok = _solve(gr, states[id(gr)], R)
            fails += not ok
            us.append(u)
            if gr is lon or gr is lat:
                tilt.append((gr.Phi @ states[id(gr)] + gr.Gam @ gr.x_prev).reshape(N, gr.n)[:, 3])
        times.append(time.perf_counter() - t0)
        for (gr, _), u in zip(groups, us):  # advance exactly, sampling at the telemetry's rate
            z = states[id(gr)]
            for s in range(1, sub + 1):
                A1, B1 = _integrator(s * dt)
                zs = np.concatenate([A1 @ z[3 * j:3 * j + 3] + B1 * u[j] for j in range(len(gr.names))])
                for j, name in enumerate(gr.names):
                    out[name][i * sub + s] = zs[3 * j:3 * j + 3]
            states[id(gr)] = gr.A @ z + gr.B @ u
    end = smoothstep_fade(t, 2 * float(t[-1]), p.fade_s)[::-1]  # 1 until the last fade_s, then to 0 (the plan starts at rest)
    pos = lambda name: out[name][:K, 0] * end  # noqa: E731  (the last fade brings it to rest exactly)
    trans = np.stack([pos("x"), pos("y"), pos("z")], axis=1)
    ang = np.stack([pos("roll"), pos("pitch"), pos("yaw")], axis=1)
    times = np.array(times)
    stats = {"steps": int(steps), "step_s": h, "horizon": N, "failures": int(fails),
             "solve_s_median": float(np.median(times)), "solve_s_p99": float(np.quantile(times, 0.99)),
             "solve_s_max": float(times.max()), "realtime": bool(np.quantile(times, 0.99) < h)}
    return WashoutChannels(t=t, translation=trans, tilt=np.zeros_like(ang), rotation=ang), stats
