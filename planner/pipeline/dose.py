"""The motion-sickness dose of a timed ride, the planner's own computation (the verifier has its
own, on the samples): ISO 2631-1's Wf weighting of the rider's accelerations, MSDV per axis,
checked right after timing and before sampling, with the segments that contribute most.

Wf as in the standard: band limits 0.08 / 0.63 Hz (second-order Butterworth), a-v transition
f4 = 0.25 Hz (Q 0.86), upward step f5 = 0.0625 Hz / f6 = 0.1 Hz (Q 0.80), discretised here with
scipy.signal's bilinear transform and run as second-order sections from rest.
MSDV = (∫ a_w² dt)^½ [m/s^1.5] per rider axis, a_w the weighted specific force less its value at
rest at the start.
"""

from __future__ import annotations

from functools import cache

import numpy as np

from ..base.errors import InfeasibleError
from ..base.units import G0
from ..trajectory.rider import rider_at_times
from .context import Context, report

#: The rate at which the dose is computed [Hz]: Wf has no gain above a few hertz.
DOSE_RATE_HZ = 50.0
#: Segments named in a dose report, the largest contributions first.
DOSE_SEGMENTS_NAMED = 5


@cache
def wf_sos(rate_hz: float) -> np.ndarray:
    """ISO 2631-1 Wf as digital second-order sections at `rate_hz` (scipy's sos layout)."""
    from scipy.signal import bilinear, tf2sos

    w = {k: 2 * np.pi * f for k, f in {"1": 0.08, "2": 0.63, "4": 0.25, "5": 0.0625, "6": 0.1}.items()}
    q = 1 / np.sqrt(2)
    sections = [([1.0, 0.0, 0.0], [1.0, w["1"] / q, w["1"] ** 2]), ([w["2"] ** 2], [1.0, w["2"] / q, w["2"] ** 2]),
                ([w["4"] ** 2], [1.0, w["4"] / 0.86, w["4"] ** 2]), ([1.0, w["5"] / 0.80, w["5"] ** 2], [1.0, w["6"] / 0.80, w["6"] ** 2])]
    return np.vstack([tf2sos(*bilinear(b, a, fs=rate_hz)) for b, a in sections])


def dose_of_segments(ctx: Context, segments) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(MSDV (3,) [m/s^1.5], contribution of each segment to ∫a_w² per axis (S, 3), instants)."""
    from scipy.signal import sosfilt

    end = segments[-1].end if segments else 0.0
    t = np.arange(int(np.floor(end * DOSE_RATE_HZ)) + 1) / DOSE_RATE_HZ
    starts = np.array([s.start for s in segments])
    which = np.clip(np.searchsorted(starts, t, side="right") - 1, 0, len(segments) - 1)
    G = np.zeros((t.size, 3))
    for seg in segments:
        sel = np.flatnonzero(which == seg.index)
        if sel.size:
            G[sel] = rider_at_times(seg.path, seg.timing, t[sel] - seg.start, ctx.rider)[0]
    a = (G - G[:1]) * G0
    aw = sosfilt(wf_sos(DOSE_RATE_HZ), a, axis=0)
    energy = aw**2 / DOSE_RATE_HZ
    per_segment = np.zeros((len(segments), 3))
    np.add.at(per_segment, which, energy)
    return np.sqrt(energy.sum(axis=0)), per_segment, t


def check_dose(ctx: Context, segments) -> dict:
    """Raise an InfeasibleError naming the axis, the dose, the limit and the segments that
    contribute most when the ride's MSDV is over the rig's limit; else the figures."""
    limit = ctx.rig.file.safety.msdv_max_m_s15
    msdv, per_segment, _ = dose_of_segments(ctx, segments)
    i = int(np.argmax(msdv))
    out = {"msdv_m_s15": dict(zip("xyz", map(float, msdv))), "limit_m_s15": limit}
    if msdv[i] > limit:
        share = per_segment[:, i] / max(float(per_segment[:, i].sum()), 1e-300)
        top = np.argsort(-share)[:DOSE_SEGMENTS_NAMED]
        named = [{"segment": int(k), "keyframes": list(segments[k].items), "share": float(share[k])} for k in top if share[k] > 0]
        listing = ", ".join(f"segment {d['segment']} (keyframes {d['keyframes'][0]}–{d['keyframes'][-1]}) {100 * d['share']:.0f} %" for d in named)
        raise InfeasibleError(
            f"the ride's motion-sickness dose on the {'xyz'[i]} axis is {msdv[i]:.2f} m/s^1.5, over the limit of {limit:g} "
            f"(ISO 2631-1, Wf): the most of it comes from {listing}; make them gentler or shorter",
            report=report("motion-sickness dose", constraint=f"msdv_{'xyz'[i]}", value=float(msdv[i]), limit=limit,
                          segment=named[0]["segment"] if named else None, contributions=named),
        )
    return out
