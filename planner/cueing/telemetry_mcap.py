"""Telemetry from an MCAP file: `sensor_msgs/msg/Imu` (and optionally `nav_msgs/msg/Odometry`
for the attitude), CDR-encoded as ROS 2 writes them (see `planner.cueing.telemetry`)."""

from __future__ import annotations

import struct
from pathlib import Path

import numpy as np

from ..base.errors import InputError
from .telemetry import Telemetry, telemetry_checked

IMU = "sensor_msgs/msg/Imu"
ODOMETRY = "nav_msgs/msg/Odometry"


def _header(raw: bytes) -> tuple[int, int]:
    """(stamp [ns], offset after the header relative to the CDR payload) of a message that starts
    with std_msgs/Header."""
    if len(raw) < 16 or raw[1] != 0x01:
        raise ValueError("not little-endian CDR")
    sec, nsec, n = struct.unpack_from("<iII", raw, 4)
    return sec * 1_000_000_000 + nsec, 12 + n


def imu_from_cdr(raw: bytes) -> tuple[int, np.ndarray]:
    """(stamp [ns], the 37 float64 of an Imu after its header: orientation 4 [x y z w], its
    covariance 9, angular_velocity 3, covariance 9, linear_acceleration 3, covariance 9)."""
    stamp, o = _header(raw)
    o += -o % 8
    return stamp, np.frombuffer(raw, dtype="<f8", count=37, offset=4 + o)


def odometry_orientation_from_cdr(raw: bytes) -> tuple[int, np.ndarray]:
    """(stamp [ns], pose.pose.orientation [x y z w]) of a nav_msgs/Odometry."""
    stamp, o = _header(raw)
    o += -o % 4
    (n,) = struct.unpack_from("<I", raw, 4 + o)
    o += 4 + n
    o += -o % 8
    return stamp, np.frombuffer(raw, dtype="<f8", count=7, offset=4 + o)[3:]


def _attitudes_from_quaternions(q: np.ndarray) -> np.ndarray:
    """(N, 4) [x y z w] → (N, 3) [roll, pitch, yaw] [rad] (Z-Y-X)."""
    from ..physics.transforms import euler_zyx_from_rotations, rotations_from_quaternions

    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    return euler_zyx_from_rotations(rotations_from_quaternions(q))[..., ::-1]


def telemetry_from_mcap(path: str | Path, *, topic: str | None = None) -> Telemetry:
    """Telemetry from the Imu topic of an MCAP file (the only one, or `topic`)."""
    path, src = Path(path), str(path)
    try:
        f = path.open("rb")
    except OSError as exc:
        raise InputError(f"cannot read the telemetry file: {exc.strerror or exc}", location=src) from None
    with f:
        return telemetry_from_mcap_stream(f, topic=topic, source=src)


def telemetry_from_mcap_bytes(data: bytes, *, topic: str | None = None, source: str = "telemetry") -> Telemetry:
    """Telemetry from MCAP bytes (e.g. an upload)."""
    import io

    return telemetry_from_mcap_stream(io.BytesIO(data), topic=topic, source=source)


def telemetry_from_mcap_stream(f, *, topic: str | None = None, source: str = "telemetry") -> Telemetry:
    """Telemetry from a seekable binary stream of an MCAP; errors name `source`."""
    from mcap.reader import make_reader

    src = source
    try:
        reader = make_reader(f)
        summary = reader.get_summary()
        channels = summary.channels if summary else {}
        schemas = summary.schemas if summary else {}
        typed = {c.topic: (schemas[c.schema_id].name if c.schema_id in schemas else "", c.message_encoding) for c in channels.values()}
    except Exception as exc:  # noqa: BLE001  (the mcap library raises several types for a broken file)
        raise InputError(f"not a readable MCAP file ({type(exc).__name__}: {exc})", location=src) from None
    imus = sorted(t for t, (typ, _) in typed.items() if typ == IMU)
    if topic is not None:
        if topic not in typed:
            raise InputError(f"no topic {topic!r}; the file has {', '.join(sorted(typed)) or 'no topics'}", location=src)
        if typed[topic][0] != IMU:
            raise InputError(f"topic {topic!r} is a {typed[topic][0] or 'schemaless topic'}, not a {IMU}", location=src)
    elif not imus:
        raise InputError(f"no {IMU} topic; the file has {', '.join(f'{t} ({typ})' for t, (typ, _) in sorted(typed.items())) or 'no topics'}",
                         location=src)
    elif len(imus) > 1:
        raise InputError(f"{len(imus)} Imu topics ({', '.join(imus)}): name one with --topic", location=src)
    topic = topic or imus[0]
    if typed[topic][1] != "cdr":
        raise InputError(f"topic {topic!r} is {typed[topic][1]!r}-encoded; cueing reads ROS 2 CDR", location=src)
    odoms = sorted(t for t, (typ, enc) in typed.items() if typ == ODOMETRY and enc == "cdr")
    stamps, logs, rows, o_t, o_q = [], [], [], [], []
    try:
        for _, ch, msg in reader.iter_messages(topics=[topic] + odoms[:1]):
            if ch.topic == topic:
                st, v = imu_from_cdr(msg.data)
                stamps.append(st)
                logs.append(msg.log_time)
                rows.append(v)
            else:
                st, q = odometry_orientation_from_cdr(msg.data)
                o_t.append(st or msg.log_time)
                o_q.append(q)
    except (ValueError, struct.error) as exc:
        raise InputError(f"message {len(rows)} of {topic!r} is not a {IMU} in CDR ({exc})", location=src) from None
    except Exception as exc:  # noqa: BLE001  (a broken chunk: the mcap library and its decompressors raise several types)
        raise InputError(f"the MCAP file is broken after {len(rows)} messages of {topic!r} ({type(exc).__name__}: {exc})",
                         location=src) from None
    if not rows:
        raise InputError(f"topic {topic!r} has no messages", location=src)
    ns = np.array(stamps if any(stamps) else logs, dtype=np.int64)
    x = np.array(rows)
    t = (ns - ns[0]) * 1e-9
    att = None
    if np.all(x[:, 4] != -1.0) and np.all(np.linalg.norm(x[:, :4], axis=-1) > 0.5):
        att = _attitudes_from_quaternions(x[:, :4])
    elif o_q:
        on = np.array(o_t, dtype=np.int64)
        order = np.argsort(on, kind="stable")
        a = np.unwrap(_attitudes_from_quaternions(np.array(o_q)[order]), axis=0)
        ot = (on[order] - ns[0]) * 1e-9
        att = np.stack([np.interp(t, ot, a[:, j]) for j in range(3)], axis=-1)
    return telemetry_checked(t, x[:, 25:28], x[:, 13:16], att, source=f"{src} {topic}", what="message")
