"""Small vehicle models that make the sample telemetry (`rides/telemetry/`, README "Motion cueing").

Both are kinematic: an authored schedule of the vehicle's longitudinal acceleration and of its
turn (yaw rate, or bank), integrated, with a little body motion; they give what an IMU at the
driver's or pilot's head would read (specific force and angular velocity in the vehicle frame,
x forward, y left, z up) and the attitude. Deterministic (the turbulence from a seeded
generator). Schedules are built of C² ramps (`_ramp`), so every signal is smooth but fast.

* `car_lap()` (46 s): standstill, a launch at up to 6 m/s² to 40 m/s, braking at 9 m/s², a
  chicane (yaw rate ±0.5 rad/s at 15 m/s: ±7.5 m/s² lateral), a long left corner (0.3 rad/s
  at 25 m/s), braking to a stop. Body pitch 0.4°/(m/s²) and roll 0.5°/(m/s²) against the
  accelerations (a sprung body), a 12 Hz road texture of 0.15 m/s² on z.
* `aircraft()` (55 s): a take-off roll at 2.5 m/s², rotation to 10° pitch and lift-off
  (+0.15 g), a climb, a coordinated 30° bank turn (f_z = g / cos φ, no side force), light
  turbulence (band-limited noise, 0.8 m/s² rms on z, 0.25 on y, 0.03 rad/s roll), the roll-out.
"""

from __future__ import annotations

import numpy as np

from .telemetry import GRAVITY_M_S2, Telemetry

RATE_HZ = 100.0


def _ramp(t: np.ndarray, t0: float, t1: float) -> np.ndarray:
    """0 before t0, 1 after t1, a C² quintic smoothstep between."""
    x = np.clip((t - t0) / (t1 - t0), 0.0, 1.0)
    return x**3 * (10 - 15 * x + 6 * x**2)


def _pulse(t, t0, t1, ramp):
    """1 on [t0 + ramp, t1 − ramp], 0 outside [t0, t1], C² ramps."""
    return _ramp(t, t0, t0 + ramp) * (1 - _ramp(t, t1 - ramp, t1))


def _integrate(t: np.ndarray, x: np.ndarray) -> np.ndarray:
    return np.concatenate([[0.0], np.cumsum(0.5 * (x[1:] + x[:-1]) * np.diff(t))])


def _body(t, ax, ay, pitch_per, roll_per):
    """Sprung-body pitch and roll [rad] lagging the accelerations (a first-order lag, 0.15 s)."""
    from .filters import TransferFunction

    lag = TransferFunction((1.0,), (0.15, 1.0))
    dt = float(t[1] - t[0])
    return lag.response(-np.deg2rad(pitch_per) * ax, dt), lag.response(-np.deg2rad(roll_per) * ay, dt)


def car_lap(rate_hz: float = RATE_HZ, start_s: float = 1_734_430_000.0) -> Telemetry:
    """The car lap (module docstring), timed from `start_s` (a wall clock)."""
    t = np.arange(int(46 * rate_hz) + 1) / rate_hz
    ax = 6.0 * _pulse(t, 2.0, 8.5, 0.4) - 9.0 * _pulse(t, 14.0, 16.8, 0.3) + 2.0 * _pulse(t, 23.0, 28.0, 0.5)
    stop = _pulse(t, 39.0, 42.3, 0.4)
    ax = ax - _integrate(t, ax)[-1] / _integrate(t, stop)[-1] * stop  # the last braking ends at rest
    v = np.maximum(_integrate(t, ax), 0.0)
    r = 0.5 * np.sin(2 * np.pi * (t - 17.5) / 3.0) * _pulse(t, 17.5, 23.5, 0.5) + 0.3 * _pulse(t, 28.0, 38.0, 1.0)
    ay = v * r
    pitch, roll = _body(t, ax, ay, 0.4, 0.5)
    yaw = _integrate(t, r)
    texture = 0.15 * np.sin(2 * np.pi * 12.0 * t) * np.minimum(v / 10.0, 1.0)
    att = np.stack([roll, pitch, yaw], axis=1)
    w = np.stack([np.gradient(roll, t), np.gradient(pitch, t), r], axis=1)
    # specific force in the (pitched, rolled) body: the horizontal accelerations and gravity rotated in
    f = _body_force(np.stack([ax, ay, texture], axis=1), att)
    return Telemetry(t=t + start_s, specific_force=f, angular_velocity=w, attitude=att, source="car lap model")


def _body_force(a_level: np.ndarray, att: np.ndarray) -> np.ndarray:
    """f = Rᵀ (a + (0, 0, g)) with a in the heading frame, R the body's roll and pitch (yaw excluded)."""
    from .telemetry import rotations_from_attitudes

    R = rotations_from_attitudes(att * np.array([1.0, 1.0, 0.0]))
    return np.einsum("nji,nj->ni", R, a_level + np.array([0.0, 0.0, GRAVITY_M_S2]))


def aircraft(rate_hz: float = RATE_HZ, start_s: float = 1_734_440_000.0, seed: int = 19) -> Telemetry:
    """The aircraft run (module docstring), timed from `start_s`."""
    from .filters import lowpass2

    t = np.arange(int(55 * rate_hz) + 1) / rate_hz
    dt = 1.0 / rate_hz
    ax = 2.5 * _pulse(t, 1.0, 17.0, 1.0) + 0.8 * _pulse(t, 17.0, 25.0, 1.0)
    pitch = np.deg2rad(10.0) * _ramp(t, 15.0, 19.0) * (1 - 0.5 * _ramp(t, 24.0, 27.0))
    lift = 0.15 * GRAVITY_M_S2 * _pulse(t, 16.0, 21.0, 1.5)
    bank = np.deg2rad(30.0) * _pulse(t, 26.0, 50.0, 3.0)
    v = 30.0 + _integrate(t, ax)
    psi_dot = GRAVITY_M_S2 * np.tan(bank) / v  # coordinated turn
    rng = np.random.default_rng(seed)
    gust = _pulse(t, 38.0, 47.0, 1.0)[:, None]
    noise = lowpass2(2 * np.pi * 1.5, 0.7).response(rng.standard_normal((t.size, 3)), dt)
    noise = noise / noise.std(axis=0) * np.array([0.25, 0.8, 0.03]) * gust
    roll = bank + _integrate(t, noise[:, 2])
    yaw = _integrate(t, psi_dot)
    att = np.stack([roll, pitch, yaw], axis=1)
    # body rates: Euler rates mapped to the body (small pitch), the turn rate resolved in the banked body
    w = np.stack([np.gradient(roll, t), np.gradient(pitch, t) + psi_dot * np.sin(roll), psi_dot * np.cos(roll)], axis=1)
    fz = GRAVITY_M_S2 * np.cos(pitch) / np.cos(bank) + lift + noise[:, 1]
    f = np.stack([ax + GRAVITY_M_S2 * np.sin(pitch), noise[:, 0], fz], axis=1)
    return Telemetry(t=t + start_s, specific_force=f, angular_velocity=w, attitude=att, source="aircraft model")


def telemetry_csv(tel: Telemetry) -> str:
    """The telemetry as the documented CSV (README "Motion cueing"), 6 decimals."""
    lines = ["# vehicle frame x forward, y left, z up; specific force (an IMU's reading), angular velocity, attitude Z-Y-X",
             "t_s,fx_m_s2,fy_m_s2,fz_m_s2,wx_rad_s,wy_rad_s,wz_rad_s,roll_rad,pitch_rad,yaw_rad"]
    cols = [tel.specific_force, tel.angular_velocity] + ([tel.attitude] if tel.attitude is not None else [])
    X = np.concatenate(cols, axis=1)
    for k in range(tel.t.size):
        lines.append(f"{tel.t[k]:.3f}," + ",".join(f"{x:.6f}" for x in X[k]))
    if tel.attitude is None:
        lines[1] = lines[1].rsplit(",roll_rad", 1)[0]
    return "\n".join(lines) + "\n"


def telemetry_mcap_bytes(tel: Telemetry, *, topic: str = "/imu", frame_id: str = "imu_link") -> bytes:
    """The telemetry as an MCAP of sensor_msgs/msg/Imu (ros2 profile; header and log times from
    the telemetry's own clock; deterministic)."""
    import io

    from mcap.writer import CompressionType, Writer

    from ..export.ros_msgs import SCHEMAS, encode_imu
    from ..physics.transforms import quaternions_from_rotations
    from .telemetry import rotations_from_attitudes

    ns = np.round(tel.t * 1e9).astype(np.int64)
    q = None if tel.attitude is None else quaternions_from_rotations(rotations_from_attitudes(tel.attitude))
    rows = encode_imu(ns, q, tel.angular_velocity, tel.specific_force, frame_id)
    buf = io.BytesIO()
    w = Writer(buf, compression=CompressionType.ZSTD, enable_data_crcs=True)
    w.start(profile="ros2", library="vss-planner vehicle model")
    sid = w.register_schema("sensor_msgs/msg/Imu", "ros2msg", SCHEMAS["sensor_msgs/msg/Imu"].encode())
    cid = w.register_channel(topic, "cdr", sid)
    for k in range(ns.size):
        w.add_message(cid, log_time=int(ns[k]), publish_time=int(ns[k]), data=bytes(rows[k]), sequence=k)
    w.finish()
    return buf.getvalue()
