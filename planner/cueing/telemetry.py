"""Vehicle telemetry: what a driving or flight simulation recorded, read from CSV or MCAP.

The value is `Telemetry`: time t (N,) [s] from 0, the specific force f (N, 3) [m/s²] and the
angular velocity ω (N, 3) [rad/s] in the vehicle frame (x forward, y left, z up: ISO 8855 /
ROS REP 103; a vehicle at rest on level ground has f = (0, 0, +9.81)), and optionally the
attitude (N, 3) [roll, pitch, yaw, rad; R = Rz(yaw) Ry(pitch) Rx(roll)].

CSV (README "Motion cueing"): a header row, then one row per sample; `#` lines are comments.

    t_s | t_ms                                  time (any start, strictly increasing)
    fx_m_s2 fy_m_s2 fz_m_s2 | fx_g fy_g fz_g     specific force (what an IMU measures), or
    ax_m_s2 ay_m_s2 az_m_s2                     acceleration without gravity (f = a + Rᵀ (0, 0, g),
                                                R from the attitude, level if there is none)
    wx_rad_s wy_rad_s wz_rad_s | wx_deg_s ...   angular velocity
    roll_rad pitch_rad yaw_rad | roll_deg ...   optional attitude

MCAP: `sensor_msgs/msg/Imu` (linear_acceleration is specific force, REP 145), the one Imu topic
or the one named; the attitude from the Imu's orientation when it has one (orientation_covariance[0]
≠ −1), else from a `nav_msgs/msg/Odometry` topic when there is one. Header stamps (log times
when the stamps are all zero). Every problem is an `InputError` naming the row or message, the
column and what to change, with a hint when the units look wrong.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from ..base.errors import InputError

#: The least sample rate accepted [Hz] (median interval), and the longest gap [s].
MIN_RATE_HZ = 50.0
MAX_GAP_S = 0.25
#: Standard gravity used to complete an acceleration into a specific force [m/s²].
GRAVITY_M_S2 = 9.81
#: Unit hints: a specific force whose median magnitude is below this looks like g or like an
#: acceleration without gravity [m/s²]; an angular rate above this looks like deg/s [rad/s].
HINT_F_MIN_M_S2 = 3.0
HINT_OMEGA_MAX_RAD_S = 35.0
#: Resampling: telemetry faster than this many times the new rate is low-passed first, at this
#: share of the new rate [1] (0.4: 40 Hz at 100 Hz, below the 50 Hz Nyquist frequency).
ANTIALIAS_RATIO = 1.5
ANTIALIAS_CORNER = 0.4


@dataclass(frozen=True, eq=False)
class Telemetry:
    """Vehicle motion in the vehicle frame (see the module docstring for frames and units)."""

    t: np.ndarray
    specific_force: np.ndarray
    angular_velocity: np.ndarray
    attitude: np.ndarray | None = None
    source: str = ""

    @property
    def duration(self) -> float:
        return float(self.t[-1] - self.t[0])

    @property
    def rate_hz(self) -> float:
        """1 / the median sample interval [Hz]."""
        return float(1.0 / np.median(np.diff(self.t)))

    def resampled(self, rate_hz: float) -> Telemetry:
        """The telemetry on the uniform grid k / rate_hz from its first sample (linear
        interpolation); telemetry faster than ANTIALIAS_RATIO × rate_hz is first low-passed
        without phase (a second-order Butterworth forwards and backwards at ANTIALIAS_CORNER
        of the new rate), so what the new rate cannot carry does not alias into it."""
        n = int(np.floor(self.duration * rate_hz + 1e-9)) + 1
        t = np.arange(n) / rate_hz
        own = self.t - self.t[0]
        fast = self.rate_hz > ANTIALIAS_RATIO * rate_hz

        def at(x):
            if fast:
                from scipy.signal import butter, sosfiltfilt

                sos = butter(2, ANTIALIAS_CORNER * rate_hz, fs=self.rate_hz, output="sos")
                x = sosfiltfilt(sos, x, axis=0)
            return np.stack([np.interp(t, own, x[:, j]) for j in range(x.shape[1])], axis=-1)

        att = None if self.attitude is None else at(np.unwrap(self.attitude, axis=0))
        return replace(self, t=t, specific_force=at(self.specific_force), angular_velocity=at(self.angular_velocity), attitude=att)


def telemetry_checked(t, f, w, att=None, *, source: str, what: str = "message", numbers=None) -> Telemetry:
    """A `Telemetry` from raw arrays: finite, strictly increasing time at ≥ MIN_RATE_HZ, plausible
    units; time shifted to start at 0. Errors name sample k as `what` numbers[k] (default k)."""
    t = np.asarray(t, dtype=float)
    num = (lambda k: int(numbers[k])) if numbers is not None else int
    cols = {"time": t[:, None], "specific force": f, "angular velocity": w}
    if att is not None:
        cols["attitude"] = att
    for name, x in cols.items():
        bad = ~np.isfinite(x)
        if bad.any():
            k, j = np.argwhere(bad)[0]
            raise InputError(f"{what} {num(k)}: {name} is not a finite number ({float(x[k, j])!r}, component {j})", location=source)
    if t.size < 2:
        raise InputError(f"{t.size} sample(s): telemetry needs at least two", location=source)
    dt = np.diff(t)
    if (dt <= 0).any():
        k = int(np.argmax(dt <= 0)) + 1
        raise InputError(f"{what} {num(k)}: time {float(t[k])!r} does not increase (the {what} before has {float(t[k - 1])!r}); "
                         "telemetry must be in time order, one sample per instant", location=source)
    rate = 1.0 / float(np.median(dt))
    if rate < MIN_RATE_HZ * 0.99:
        hint = " (if the times are milliseconds, name the column t_ms)" if rate < 0.1 else ""
        raise InputError(f"the sample rate is {rate:.3g} Hz, below the {MIN_RATE_HZ:g} Hz cueing needs{hint}", location=source)
    if dt.max() > MAX_GAP_S:
        k = int(np.argmax(dt))
        raise InputError(f"{what} {num(k + 1)}: a gap of {dt[k]:.3f} s after t = {t[k] - t[0]:.3f} s (at most {MAX_GAP_S:g} s)",
                         location=source)
    fm = float(np.median(np.linalg.norm(f, axis=-1)))
    if fm < HINT_F_MIN_M_S2:
        raise InputError(f"the specific force has a median magnitude of {fm:.3g} m/s², where a vehicle on the ground or in "
                         "level flight has about 9.81: if it is in g, name the columns fx_g, fy_g, fz_g; if it is an "
                         "acceleration without gravity, name them ax_m_s2, ay_m_s2, az_m_s2", location=source)
    wm = float(np.abs(w).max())
    if wm > HINT_OMEGA_MAX_RAD_S:
        raise InputError(f"an angular velocity of {wm:.3g} rad/s: if it is in deg/s, name the columns wx_deg_s, wy_deg_s, wz_deg_s",
                         location=source)
    return Telemetry(t=t - t[0], specific_force=np.asarray(f, dtype=float), angular_velocity=np.asarray(w, dtype=float),
                     attitude=None if att is None else np.asarray(att, dtype=float), source=source)


def rotations_from_attitudes(att: np.ndarray) -> np.ndarray:
    """(N, 3) [roll, pitch, yaw] [rad] → (N, 3, 3) R = Rz(yaw) Ry(pitch) Rx(roll)."""
    from ..physics.transforms import rotations_from_euler_zyx

    return rotations_from_euler_zyx(np.asarray(att)[..., ::-1])


def specific_force_from_acceleration(a: np.ndarray, att: np.ndarray | None) -> np.ndarray:
    """f = a − Rᵀ g_vec = a + Rᵀ (0, 0, g) in the vehicle frame (level, R = I, without attitude)."""
    up = np.array([0.0, 0.0, GRAVITY_M_S2])
    if att is None:
        return a + up
    return a + np.einsum("nji,j->ni", rotations_from_attitudes(att), up)


_TIME = {"t_s": 1.0, "time_s": 1.0, "t_ms": 1e-3}
_GROUPS = {  # name: ((column stem, unit suffix → factor), ...)
    "specific force": (("fx", "fy", "fz"), {"_m_s2": 1.0, "_g": 9.80665}),
    "acceleration": (("ax", "ay", "az"), {"_m_s2": 1.0}),
    "angular velocity": (("wx", "wy", "wz"), {"_rad_s": 1.0, "_deg_s": np.pi / 180}),
    "attitude": (("roll", "pitch", "yaw"), {"_rad": 1.0, "_deg": np.pi / 180}),
}


def _group(header: list[str], name: str) -> tuple[list[int], float] | None:
    stems, units = _GROUPS[name]
    for suffix, factor in units.items():
        idx = [header.index(s + suffix) if s + suffix in header else -1 for s in stems]
        if all(i >= 0 for i in idx):
            return idx, factor
        if any(i >= 0 for i in idx):
            missing = [s + suffix for s, i in zip(stems, idx) if i < 0]
            raise InputError(f"the {name} needs all three columns: missing {', '.join(missing)}", location="header")
    return None


def telemetry_from_csv(path: str | Path) -> Telemetry:
    """Telemetry from a CSV file (columns in the module docstring)."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8-sig")
    except OSError as exc:
        raise InputError(f"cannot read the telemetry file: {exc.strerror or exc}", location=str(path)) from None
    return telemetry_from_csv_text(text, source=str(path))


def telemetry_from_csv_text(text: str, *, source: str = "telemetry") -> Telemetry:
    """Telemetry from CSV text; errors name `source` (a file name)."""
    import csv

    path = source
    try:
        numbered = [(n + 1, r) for n, r in enumerate(csv.reader(text.splitlines())) if r and not r[0].lstrip().startswith("#")]
    except csv.Error as exc:
        raise InputError(f"not CSV text: {exc}", location=str(path)) from None
    if not numbered:
        raise InputError("the telemetry file has no header row", location=str(path))
    (hline, header), body = numbered[0], numbered[1:]
    header = [h.strip() for h in header]
    src = str(path)
    try:
        tcol = next(c for c in _TIME if c in header)
        f_g, a_g = _group(header, "specific force"), _group(header, "acceleration")
        w_g, att_g = _group(header, "angular velocity"), _group(header, "attitude")
    except StopIteration:
        raise InputError(f"line {hline}: no time column: name it t_s (seconds) or t_ms; the header has {', '.join(header)}",
                         location=src) from None
    except InputError as exc:
        raise InputError(f"line {hline}: {exc.errors[0]['msg']}", location=src) from None
    need = []
    if f_g is None and a_g is None:
        need.append("the specific force fx_m_s2, fy_m_s2, fz_m_s2 (or fx_g, ...; or the acceleration ax_m_s2, ay_m_s2, az_m_s2)")
    if w_g is None:
        need.append("the angular velocity wx_rad_s, wy_rad_s, wz_rad_s (or wx_deg_s, ...)")
    if need:
        raise InputError(f"line {hline}: missing columns: {'; '.join(need)}; the header has {', '.join(header)}", location=src)
    rows = np.full((len(body), len(header)), np.nan)
    for k, (line, r) in enumerate(body):
        if len(r) != len(header):
            raise InputError(f"line {line}: {len(r)} values for {len(header)} columns", location=src)
        for j, v in enumerate(r):
            try:
                rows[k, j] = float(v)
            except ValueError:
                raise InputError(f"line {line}, column {header[j]}: {v.strip()!r} is not a number", location=src) from None
    lines = [line for line, _ in body]
    for k in range(len(body)):  # name the file's line in an error about a non-finite value
        if not np.isfinite(rows[k]).all():
            j = int(np.argmax(~np.isfinite(rows[k])))
            raise InputError(f"line {lines[k]}, column {header[j]}: {float(rows[k, j])!r} is not a finite number", location=src)
    t = rows[:, header.index(tcol)] * _TIME[tcol]
    att = None if att_g is None else rows[:, att_g[0]] * att_g[1]
    f = rows[:, f_g[0]] * f_g[1] if f_g is not None else specific_force_from_acceleration(rows[:, a_g[0]] * a_g[1], att)
    w = rows[:, w_g[0]] * w_g[1]
    if len(body) and f_g is None and np.median(np.abs(rows[:, a_g[0][2]] - GRAVITY_M_S2)) < 1.0:
        raise InputError("az_m_s2 is about +9.81 throughout: that is a specific force (gravity included); name the columns "
                         "fx_m_s2, fy_m_s2, fz_m_s2", location=src)
    return telemetry_checked(t, f, w, att, source=src, what="line", numbers=lines)
