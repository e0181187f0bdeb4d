"""The cueing scorecard: how well the rider's cue follows the vehicle, per axis.

Both signals are in the rider frame (= vehicle frame: x forward, y left, z up) at the track's
sample times: the specific force f (K, 3) [m/s²] (tilt included: gravity in the rider frame is
part of what the rider feels) and the angular velocity ω (K, 3) [rad/s]. Per axis:

* `rmse` — root-mean-square of rider − vehicle [m/s² or rad/s];
* `correlation` — Pearson's r (None when either signal is constant);
* `false_cues` — instants where the rider's deviation from rest (f_z − g on z) exceeds the
  threshold (FALSE_CUE_F_M_S2, FALSE_CUE_W_RAD_S, about the perception thresholds) while the
  vehicle's has the opposite sign or none: `count` (episodes, runs of such instants) and `seconds`;
* `delay_s` — the lag (0 … DELAY_MAX_S, rider after vehicle) that maximises the correlation of
  the two deviations (None when either is constant);
* `msdv_m_s15` — ISO 2631-1 motion-sickness dose of the rider's specific force (Wf), and the
  vehicle's beside it (specific force only).

And for the whole run `workspace`: per cable the fraction of its length range
[length_min, length_max] used, and the fraction of the static workspace volume at the neutral
orientation (`planner.tools.workspace`, a 24³ grid) taken by the convex hull of the positions.
"""

from __future__ import annotations

import numpy as np

#: False-cue thresholds: specific force [m/s²] and angular velocity [rad/s] (~2 deg/s).
FALSE_CUE_F_M_S2 = 0.3
FALSE_CUE_W_RAD_S = 0.035
#: Largest cueing delay searched [s].
DELAY_MAX_S = 2.0
WORKSPACE_GRID = 24


def _corr(a: np.ndarray, b: np.ndarray) -> float | None:
    sa, sb = float(np.std(a)), float(np.std(b))
    if sa < 1e-12 or sb < 1e-12:
        return None
    return float(np.mean((a - a.mean()) * (b - b.mean())) / (sa * sb))


def false_cues(rider: np.ndarray, vehicle: np.ndarray, threshold: float, rate_hz: float) -> dict:
    """Runs where |rider| > threshold and rider · vehicle ≤ 0 (deviations from rest)."""
    bad = (np.abs(rider) > threshold) & (rider * vehicle <= 0)
    starts = int(np.count_nonzero(np.diff(np.concatenate([[0], bad.astype(np.int8)])) == 1))
    return {"count": starts, "seconds": float(np.count_nonzero(bad) / rate_hz)}


def delay(rider: np.ndarray, vehicle: np.ndarray, rate_hz: float, max_s: float = DELAY_MAX_S) -> float | None:
    """The lag [s] in [0, max_s] maximising corr(rider[k + lag], vehicle[k])."""
    n = rider.size
    best, arg = -np.inf, None
    for lag in range(min(int(max_s * rate_hz), n - 2) + 1):
        c = _corr(rider[lag:], vehicle[: n - lag])
        if c is not None and c > best:
            best, arg = c, lag
    return None if arg is None else arg / rate_hz


def axis_scores(rider: np.ndarray, vehicle: np.ndarray, rest: float, threshold: float, rate_hz: float) -> dict:
    dr, dv = rider - rest, vehicle - rest
    step = max(1, int(round(rate_hz / 100.0)))  # the delay at 100 Hz resolution is enough
    lag = delay(dr[::step], dv[::step], rate_hz / step)
    return {"rmse": float(np.sqrt(np.mean((rider - vehicle) ** 2))), "correlation": _corr(rider, vehicle),
            "false_cues": false_cues(dr, dv, threshold, rate_hz), "delay_s": lag}


def workspace_usage(rig, track, neutral_deg, *, static_volume_m3: float | None) -> dict:
    """Cable length ranges used and the hull volume's share of the static workspace."""
    from scipy.spatial import ConvexHull, QhullError

    lim = rig.limits
    span = lim.length_max_m - lim.length_min_m
    used = (track.lengths.max(axis=0) - track.lengths.min(axis=0)) / span
    try:
        hull = float(ConvexHull(track.p).volume)
    except (QhullError, ValueError):
        hull = 0.0
    return {"length_range_fraction": dict(zip(rig.cable_names, map(float, used))), "hull_volume_m3": hull,
            "static_volume_m3": static_volume_m3,
            "volume_fraction": None if not static_volume_m3 else hull / static_volume_m3}


def static_volume(rig, neutral_deg, margin: float) -> float:
    """The static workspace volume [m³] at the neutral orientation, with the tension margin."""
    from ..tools.workspace import WorkspaceSpec

    spec = WorkspaceSpec(orientation_deg=tuple(neutral_deg[3:]), margin_N=margin, grid=WORKSPACE_GRID)
    return float(spec.compute(rig).summary()["volume_m3"])


def scorecard(*, rate_hz: float, vehicle_f, vehicle_w, rider_f, rider_w, gravity: float, workspace: dict) -> dict:
    """The scorecard (module docstring) of rider vs vehicle signals (K, 3) at `rate_hz`."""
    from ..verification.safety import msdv_from_accelerations

    rest = np.array([0.0, 0.0, gravity])
    msdv_r = msdv_from_accelerations(rider_f, rate_hz)
    msdv_v = msdv_from_accelerations(vehicle_f, rate_hz)
    out = {"specific_force": {}, "angular_velocity": {}, "workspace": workspace,
           "thresholds": {"false_cue_f_m_s2": FALSE_CUE_F_M_S2, "false_cue_w_rad_s": FALSE_CUE_W_RAD_S}}
    for j, ax in enumerate("xyz"):
        s = axis_scores(rider_f[:, j], vehicle_f[:, j], rest[j], FALSE_CUE_F_M_S2, rate_hz)
        s["msdv_m_s15"] = {"rider": float(msdv_r[j]), "vehicle": float(msdv_v[j])}
        out["specific_force"][ax] = s
        out["angular_velocity"][ax] = axis_scores(rider_w[:, j], vehicle_w[:, j], 0.0, FALSE_CUE_W_RAD_S, rate_hz)
    return out
