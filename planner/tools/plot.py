"""PNG plots of a track, like the paper's Figure 7a–e plus speeds, accelerations and margins.

Each axis carries one unit (the pose is two axes: position [m] and orientation [deg]); the cables
are labelled with the track's cable names. Files are written atomically, mode 0666 less the umask.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..model.rig import Rig
from ..model.track import Track


def plot_track(track: Track, rig: Rig, out_dir: str | Path, *, title: str = "", max_points: int = 2000,
               cable_names: tuple[str, ...] | None = None) -> list[Path]:
    """The plots of `track` in `out_dir` (created if missing); `cable_names` label the cables
    (default the rig's)."""
    import io

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..export.track_file import write_atomic
    from ..physics.feasibility import tension_margins_from_wrenches
    from ..physics.statics import tensions_lower_specified, tensions_nnls, tensions_particular, wrenches_of_samples
    from ..physics.transforms import euler_zyx_from_rotations, rotations_from_quaternions

    out = Path(out_dir)
    step = max(1, track.n_samples // max_points)
    k = np.arange(0, track.n_samples, step)
    t = track.t[k]
    R = rotations_from_quaternions(track.q[k])
    S, w = wrenches_of_samples(rig, track, k)
    lim = rig.limits
    n_low = rig.n_cables - 6
    low = tuple(range(6, rig.n_cables))
    files: list[Path] = []
    cables = list(cable_names or rig.cable_names)

    def draw(ax, ylabel, series, labels, hlines=()):
        for y, lab in zip(series, labels):
            ax.plot(t, y, label=lab, lw=1.2)
        for h, lab in hlines:
            ax.axhline(h, color="k", ls="--", lw=0.8)
            ax.text(t[0], h, f" {lab}", va="bottom", fontsize=8)
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
        ax.legend(ncol=min(len(labels), 9), fontsize=8, loc="best")

    def save(f, name):
        f.tight_layout()
        buf = io.BytesIO()
        f.savefig(buf, format="png", metadata={"Software": None})
        plt.close(f)
        files.append(write_atomic(out / f"{name}.png", buf.getvalue()))

    def fig(name, ylabel, series, labels, hlines=(), subtitle=""):
        f, ax = plt.subplots(figsize=(9, 4.8), dpi=100)
        draw(ax, ylabel, series, labels, hlines)
        ax.set_xlabel("time [s]")
        ax.set_title(f"{title}: {subtitle}" if title else subtitle)
        save(f, name)

    eul = np.rad2deg(euler_zyx_from_rotations(R))
    f, (ax_p, ax_o) = plt.subplots(2, 1, figsize=(9, 6.4), dpi=100, sharex=True)
    draw(ax_p, "position [m]", track.p[k].T, ["x", "y", "z"])
    draw(ax_o, "orientation [deg]", eul.T, ["alpha", "beta", "gamma"])
    ax_o.set_xlabel("time [s]")
    ax_p.set_title(f"{title}: Fig. 7a commanded pose" if title else "Fig. 7a commanded pose")
    save(f, "7a_pose")
    fig("7b_lengths", "cable length [m]", track.lengths[k].T, cables, [(lim.length_min_m, "min"), (lim.length_max_m, "max")], "Fig. 7b cable lengths")
    tp = tensions_particular(S, w)
    fig("7c_tensions_particular", "tension [N]", tp.T, cables, [(0.0, "0")], "Fig. 7c particular solution (dynamic wrench)")
    tn, _ = tensions_nnls(S, w)
    fig("7d_tensions_nnls", "tension [N]", tn.T, cables, [(0.0, "0")], "Fig. 7d lsqnonneg (dynamic wrench)")
    tl = tensions_lower_specified(S, w, [lim.tension_min_N] * n_low, low)
    fig("7e_tensions_lower", "tension [N]", tl.T, cables, [(lim.tension_min_N, "t_min")], f"Fig. 7e lower cables at {lim.tension_min_N} N")
    fig("tensions_track", "tension [N]", track.tensions[k].T, cables, [(lim.tension_min_N, "t_min"), (lim.tension_max_N, "t_max")], "track tensions (bounded QP)")
    fig("speeds", "cable speed [m/s]", track.speeds[k].T, cables, [(lim.cable_speed_max_m_s, "max"), (-lim.cable_speed_max_m_s, "-max")], "cable speeds")
    fig("accelerations", "cable acceleration [m/s²]", track.accels[k].T, cables, [(lim.cable_accel_max_m_s2, "max"), (-lim.cable_accel_max_m_s2, "-max")], "cable accelerations")
    margin = tension_margins_from_wrenches(S, w, lim.tension_min_N, lim.tension_max_N)
    lo_m = track.tensions[k].min(axis=1) - lim.tension_min_N
    fig("tension_margins", "margin [N]", [margin, lo_m], ["exact feasibility margin δ*", "track: min t − t_min"], [(0.0, "0")], "tension margins")
    return files
