"""The cue plotted: vehicle vs rider specific force and angular velocity per axis (one PNG)."""

from __future__ import annotations

from pathlib import Path


def plot_cue(compiled, path: str | Path, *, title: str = "") -> Path:
    """Six panels (f_x, f_y, f_z [m/s²]; ω_x, ω_y, ω_z [rad/s]) of a cued track's `bundle.cue`."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    cue, t = compiled.bundle.cue, compiled.track.t
    fig, axes = plt.subplots(3, 2, figsize=(12, 8), sharex=True)
    for j, ax in enumerate("xyz"):
        for col, (name, v, r, unit) in enumerate((("f", cue.vehicle_f, cue.rider_f, "m/s²"), ("ω", cue.vehicle_w, cue.rider_w, "rad/s"))):
            a = axes[j, col]
            a.plot(t, v[:, j], lw=0.8, label="vehicle")
            a.plot(t, r[:, j], lw=0.8, label="rider")
            a.set_ylabel(f"{name}{ax} [{unit}]")
            a.grid(alpha=0.3)
    axes[0, 0].legend(loc="upper right")
    for a in axes[-1]:
        a.set_xlabel("t [s]")
    fig.suptitle(f"{title}: vehicle vs rider (rider frame)" if title else "vehicle vs rider (rider frame)")
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=100, metadata={"Software": None})
    plt.close(fig)
    return path
