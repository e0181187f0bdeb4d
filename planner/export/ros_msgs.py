"""ROS 2 message definitions (rosbag2 concatenated form) and fixed-layout CDR codecs.

Schema text rules that both Foxglove's @foxglove/rosmsg and rosbags accept (tested): the
top-level definition first; each dependency after a line of exactly 80 '=' then
``MSG: pkg/Name`` (no ``/msg/``); '\n' line endings; builtin_interfaces/Time listed.

The definitions are those of ROS 2 Humble and Jazzy (tested against rosbags' type stores of
both distros): `visualization_msgs/msg/Marker` with `texture_resource`, `texture`,
`uv_coordinates` and `mesh_file`, which Foxy lacked.

Messages whose layout is fixed for a track (names and frame ids never change) are encoded for
all samples at once: one template per type, numeric fields written through numpy views.
"""

from __future__ import annotations

import struct
from dataclasses import dataclass

import numpy as np

SEP = "=" * 80
TIME = "int32 sec\nuint32 nanosec\n"
HEADER = "builtin_interfaces/Time stamp\nstring frame_id\n"
VECTOR3 = "float64 x\nfloat64 y\nfloat64 z\n"
POINT = "float64 x\nfloat64 y\nfloat64 z\n"
QUATERNION = "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n"
POSE = "Point position\nQuaternion orientation\n"
TWIST = "Vector3 linear\nVector3 angular\n"
ACCEL = "Vector3 linear\nVector3 angular\n"
TRANSFORM = "Vector3 translation\nQuaternion rotation\n"
TRANSFORM_STAMPED = "std_msgs/Header header\nstring child_frame_id\nTransform transform\n"
COLOR = "float32 r\nfloat32 g\nfloat32 b\nfloat32 a\n"
DURATION = "int32 sec\nuint32 nanosec\n"
MARKER = (
    "int32 ARROW=0\nint32 CUBE=1\nint32 SPHERE=2\nint32 CYLINDER=3\nint32 LINE_STRIP=4\nint32 LINE_LIST=5\n"
    "int32 CUBE_LIST=6\nint32 SPHERE_LIST=7\nint32 POINTS=8\nint32 TEXT_VIEW_FACING=9\nint32 MESH_RESOURCE=10\n"
    "int32 TRIANGLE_LIST=11\nint32 ARROW_STRIP=12\nint32 ADD=0\nint32 MODIFY=0\nint32 DELETE=2\nint32 DELETEALL=3\n"
    "std_msgs/Header header\nstring ns\nint32 id\nint32 type\nint32 action\ngeometry_msgs/Pose pose\n"
    "geometry_msgs/Vector3 scale\nstd_msgs/ColorRGBA color\nbuiltin_interfaces/Duration lifetime\nbool frame_locked\n"
    "geometry_msgs/Point[] points\nstd_msgs/ColorRGBA[] colors\nstring texture_resource\nsensor_msgs/CompressedImage texture\n"
    "UVCoordinate[] uv_coordinates\nstring text\nstring mesh_resource\nMeshFile mesh_file\nbool mesh_use_embedded_materials\n"
)
COMPRESSED_IMAGE = "std_msgs/Header header\nstring format\nuint8[] data\n"
UV_COORDINATE = "float32 u\nfloat32 v\n"
MESH_FILE = "string filename\nuint8[] data\n"

#: Marker types and actions (visualization_msgs/msg/Marker constants).
CUBE, SPHERE, LINE_STRIP, LINE_LIST, SPHERE_LIST, TEXT_VIEW_FACING = 1, 2, 4, 5, 7, 9


def concat(top: str, deps: list[tuple[str, str]]) -> str:
    return "\n".join([top] + [f"{SEP}\nMSG: {name}\n{text}" for name, text in deps])


_H = [("std_msgs/Header", HEADER), ("builtin_interfaces/Time", TIME)]
SCHEMAS: dict[str, str] = {
    "sensor_msgs/msg/JointState": concat(
        "std_msgs/Header header\n\nstring[] name\nfloat64[] position\nfloat64[] velocity\nfloat64[] effort\n", _H
    ),
    "geometry_msgs/msg/PoseStamped": concat(
        "std_msgs/Header header\nPose pose\n", _H + [("geometry_msgs/Pose", POSE), ("geometry_msgs/Point", POINT), ("geometry_msgs/Quaternion", QUATERNION)]
    ),
    "geometry_msgs/msg/TwistStamped": concat(
        "std_msgs/Header header\nTwist twist\n", _H + [("geometry_msgs/Twist", TWIST), ("geometry_msgs/Vector3", VECTOR3)]
    ),
    "geometry_msgs/msg/AccelStamped": concat(
        "std_msgs/Header header\nAccel accel\n", _H + [("geometry_msgs/Accel", ACCEL), ("geometry_msgs/Vector3", VECTOR3)]
    ),
    "tf2_msgs/msg/TFMessage": concat(
        "geometry_msgs/TransformStamped[] transforms\n",
        [("geometry_msgs/TransformStamped", TRANSFORM_STAMPED)] + _H
        + [("geometry_msgs/Transform", TRANSFORM), ("geometry_msgs/Vector3", VECTOR3), ("geometry_msgs/Quaternion", QUATERNION)],
    ),
    "visualization_msgs/msg/MarkerArray": concat(
        "Marker[] markers\n",
        [("visualization_msgs/Marker", MARKER)] + _H
        + [("geometry_msgs/Pose", POSE), ("geometry_msgs/Point", POINT), ("geometry_msgs/Quaternion", QUATERNION),
           ("geometry_msgs/Vector3", VECTOR3), ("std_msgs/ColorRGBA", COLOR), ("builtin_interfaces/Duration", DURATION),
           ("sensor_msgs/CompressedImage", COMPRESSED_IMAGE), ("visualization_msgs/UVCoordinate", UV_COORDINATE),
           ("visualization_msgs/MeshFile", MESH_FILE)],
    ),
    "sensor_msgs/msg/Imu": concat(
        "std_msgs/Header header\n\ngeometry_msgs/Quaternion orientation\nfloat64[9] orientation_covariance\n\n"
        "geometry_msgs/Vector3 angular_velocity\nfloat64[9] angular_velocity_covariance\n\n"
        "geometry_msgs/Vector3 linear_acceleration\nfloat64[9] linear_acceleration_covariance\n",
        _H + [("geometry_msgs/Quaternion", QUATERNION), ("geometry_msgs/Vector3", VECTOR3)],
    ),
    "geometry_msgs/msg/Vector3Stamped": concat(
        "std_msgs/Header header\nVector3 vector\n", _H + [("geometry_msgs/Vector3", VECTOR3)]
    ),
}

class CdrBuilder:
    """Little-endian CDR (encapsulation 0x0001) with alignment relative to the payload start.
    Records the byte offset of every field it writes (for templates)."""

    def __init__(self):
        self.buf = bytearray(b"\x00\x01\x00\x00")
        self.offsets: dict[str, int] = {}

    def _align(self, n: int) -> None:
        pad = (-(len(self.buf) - 4)) % n
        self.buf += b"\x00" * pad

    def _put(self, fmt: str, size: int, value, name: str | None) -> None:
        self._align(size)
        if name:
            self.offsets[name] = len(self.buf)
        self.buf += struct.pack("<" + fmt, value)

    def int32(self, v, name=None):
        self._put("i", 4, v, name)

    def uint32(self, v, name=None):
        self._put("I", 4, v, name)

    def float32(self, v, name=None):
        self._put("f", 4, v, name)

    def float64(self, v, name=None):
        self._put("d", 8, v, name)

    def boolean(self, v, name=None):
        self._put("B", 1, 1 if v else 0, name)

    def string(self, s: str) -> None:
        b = s.encode() + b"\x00"
        self.uint32(len(b))
        self.buf += b

    def float64_array(self, values, name=None) -> None:
        self.uint32(len(values))
        if len(values):
            self._align(8)
        if name:
            self.offsets[name] = len(self.buf)
        self.buf += struct.pack(f"<{len(values)}d", *values)

    def header(self, frame_id: str) -> None:
        self.int32(0, "sec")
        self.uint32(0, "nanosec")
        self.string(frame_id)

    def vec(self, name: str, n: int) -> None:
        """A block of n float64 (zeros), filled in later through `offsets[name]`."""
        self._align(8)
        self.offsets[name] = len(self.buf)
        self.buf += b"\x00" * (8 * n)

    def block(self, values: np.ndarray, dtype: str, name: str | None = None) -> None:
        """Consecutive fixed-size numbers (the elements of a sequence of Point or ColorRGBA)."""
        a = np.ascontiguousarray(values, dtype=dtype)
        self._align(a.dtype.itemsize)
        if name:
            self.offsets[name] = len(self.buf)
        self.buf += a.tobytes()

    def bytes(self) -> bytes:
        return bytes(self.buf)


IDENTITY_POSE = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0)


@dataclass(frozen=True, eq=False)
class MarkerSpec:
    """One marker of a MarkerArray stream. `points` (m, 3) [m] and `colors` (m, 4) RGBA are
    constant, or (K, m, 3) and (K, m, 4) for K messages (moving); `pose` is position and
    quaternion [x, y, z, qx, qy, qz, qw] in `frame_id`."""

    ns: str
    id: int
    type: int
    frame_id: str
    scale: tuple[float, float, float]
    color: tuple[float, float, float, float]
    pose: tuple[float, ...] = IDENTITY_POSE
    frame_locked: bool = False
    points: np.ndarray | None = None
    colors: np.ndarray | None = None
    text: str = ""


def _marker(b: CdrBuilder, j: int, m: MarkerSpec, moving: dict[str, np.ndarray]) -> None:
    b.int32(0, f"sec{j}")
    b.uint32(0, f"nanosec{j}")
    b.string(m.frame_id)
    b.string(m.ns)
    b.int32(m.id)
    b.int32(m.type)
    b.int32(0)  # ADD
    for v in m.pose:
        b.float64(v)
    for v in m.scale:
        b.float64(v)
    for v in m.color:
        b.float32(v)
    b.int32(0)  # lifetime 0: until replaced
    b.uint32(0)
    b.boolean(m.frame_locked)
    for field, dtype, width in (("points", "<f8", 3), ("colors", "<f4", 4)):
        a = getattr(m, field)
        a = np.zeros((0, width)) if a is None else np.asarray(a)
        b.uint32(a.shape[-2])
        if a.ndim == 3:
            moving[f"{field}{j}"] = a.reshape(a.shape[0], -1).astype(dtype)
            b.block(np.zeros(a.shape[1:]), dtype, f"{field}{j}")
        elif a.size:
            b.block(a, dtype)
    b.string("")  # texture_resource
    b.int32(0)  # texture: sensor_msgs/CompressedImage with an empty header, format and data
    b.uint32(0)
    b.string("")
    b.string("")
    b.uint32(0)
    b.uint32(0)  # uv_coordinates
    b.string(m.text)
    b.string("")  # mesh_resource
    b.string("")  # mesh_file: filename, data
    b.uint32(0)
    b.boolean(False)  # mesh_use_embedded_materials


def encode_marker_arrays(t_ns, markers: list[MarkerSpec]) -> np.ndarray:
    """(K, n) uint8 MarkerArray messages, one per stamp of `t_ns` (K,): every marker stamped
    with it, moving points and colours written per message."""
    b = CdrBuilder()
    b.uint32(len(markers))
    moving: dict[str, np.ndarray] = {}
    for j, m in enumerate(markers):
        _marker(b, j, m, moving)
    K = len(t_ns)
    out = np.tile(np.frombuffer(b.bytes(), dtype=np.uint8), (K, 1))
    sec, nsec = _stamps(t_ns)
    o = b.offsets
    for j in range(len(markers)):
        out[:, o[f"sec{j}"] : o[f"sec{j}"] + 4] = sec.view(np.uint8).reshape(K, 4)
        out[:, o[f"nanosec{j}"] : o[f"nanosec{j}"] + 4] = nsec.view(np.uint8).reshape(K, 4)
    for name, a in moving.items():
        raw = np.ascontiguousarray(a).view(np.uint8)
        out[:, o[name] : o[name] + raw.shape[1]] = raw
    return out


def _stamps(t_ns: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    t_ns = np.asarray(t_ns, dtype=np.int64)
    return (t_ns // 1_000_000_000).astype("<i4"), (t_ns % 1_000_000_000).astype("<u4")


def _fill(template: CdrBuilder, K: int, t_ns: np.ndarray, fields: dict[str, np.ndarray]) -> np.ndarray:
    """(K, len) uint8 messages: the template with stamps and float64 blocks written in."""
    raw = np.frombuffer(template.bytes(), dtype=np.uint8)
    out = np.tile(raw, (K, 1))
    sec, nsec = _stamps(t_ns)
    o = template.offsets
    out[:, o["sec"] : o["sec"] + 4] = sec.view(np.uint8).reshape(K, 4)
    out[:, o["nanosec"] : o["nanosec"] + 4] = nsec.view(np.uint8).reshape(K, 4)
    for name, arr in fields.items():
        a = np.ascontiguousarray(arr, dtype="<f8").reshape(K, -1)
        out[:, o[name] : o[name] + 8 * a.shape[1]] = a.view(np.uint8)
    return out


def _joint_state_template(names, frame_id: str) -> CdrBuilder:
    n = len(names)
    b = CdrBuilder()
    b.header(frame_id)
    b.uint32(n)
    for s in names:
        b.string(s)
    for field in ("position", "velocity", "effort"):
        b.float64_array([0.0] * n, field)
    return b


def _pair_template(frame_id: str, n_second: int) -> CdrBuilder:
    """Header + Vector3 + (Quaternion | Vector3): PoseStamped, TwistStamped, AccelStamped."""
    b = CdrBuilder()
    b.header(frame_id)
    b.vec("first", 3)
    b.vec("second", n_second)
    return b


def encode_joint_states(t_ns, names, position, velocity, effort, frame_id: str = "") -> np.ndarray:
    return _fill(_joint_state_template(names, frame_id), len(t_ns), t_ns, {"position": position, "velocity": velocity, "effort": effort})


def encode_pose_stamped(t_ns, p, q, frame_id: str) -> np.ndarray:
    return _fill(_pair_template(frame_id, 4), len(t_ns), t_ns, {"first": p, "second": q})


def encode_vector_pair_stamped(t_ns, lin, ang, frame_id: str) -> np.ndarray:
    """TwistStamped or AccelStamped (same layout)."""
    return _fill(_pair_template(frame_id, 3), len(t_ns), t_ns, {"first": lin, "second": ang})


def encode_vector3_stamped(t_ns, v, frame_id: str) -> np.ndarray:
    b = CdrBuilder()
    b.header(frame_id)
    b.vec("first", 3)
    return _fill(b, len(t_ns), t_ns, {"first": v})


def encode_imu(t_ns, q, omega, lin, frame_id: str) -> np.ndarray:
    """sensor_msgs/Imu: orientation q (K, 4) [x y z w] (None: unknown, orientation_covariance[0]
    = −1 as REP 145 says), angular velocity and linear acceleration (specific force) (K, 3);
    the other covariances zero (unknown)."""
    K = len(t_ns)
    b = CdrBuilder()
    b.header(frame_id)
    b.vec("all", 37)
    x = np.zeros((K, 37))
    if q is None:
        x[:, 3], x[:, 4] = 1.0, -1.0
    else:
        x[:, :4] = q
    x[:, 13:16], x[:, 25:28] = omega, lin
    return _fill(b, K, t_ns, {"all": x})


def encode_tf(t_ns, p, q, parent: str, child: str) -> np.ndarray:
    b = CdrBuilder()
    b.uint32(1)
    b.header(parent)
    b.string(child)
    b.vec("first", 3)
    b.vec("second", 4)
    return _fill(b, len(t_ns), t_ns, {"first": p, "second": q})


def _decode_fixed(data: list[bytes] | np.ndarray, template: CdrBuilder, fields: dict[str, int]) -> dict[str, np.ndarray]:
    if isinstance(data, np.ndarray):
        arr = data
    else:
        L = len(template.bytes())
        if any(len(d) != L for d in data):
            raise ValueError("message layout differs from this track format")
        arr = np.frombuffer(b"".join(data), dtype=np.uint8).reshape(len(data), L)
    o = template.offsets
    out = {}
    for name, n in fields.items():
        out[name] = np.ascontiguousarray(arr[:, o[name] : o[name] + 8 * n]).view("<f8").reshape(-1, n)
    sec = np.ascontiguousarray(arr[:, o["sec"] : o["sec"] + 4]).view("<i4")[:, 0].astype(np.int64)
    ns = np.ascontiguousarray(arr[:, o["nanosec"] : o["nanosec"] + 4]).view("<u4")[:, 0].astype(np.int64)
    out["stamp_ns"] = sec * 1_000_000_000 + ns
    return out


def decode_joint_states(data, names, frame_id: str = ""):
    n = len(names)
    return _decode_fixed(data, _joint_state_template(names, frame_id), {"position": n, "velocity": n, "effort": n})


def decode_pose_stamped(data, frame_id: str):
    return _decode_fixed(data, _pair_template(frame_id, 4), {"first": 3, "second": 4})


def decode_vector_pair_stamped(data, frame_id: str):
    return _decode_fixed(data, _pair_template(frame_id, 3), {"first": 3, "second": 3})


def decode_joint_state_names(data: bytes) -> tuple[str, list[str]]:
    """The frame id and the joint names of one JointState message (the start of its CDR)."""
    def u32(off: int) -> tuple[int, int]:
        off += (-(off - 4)) % 4
        return struct.unpack_from("<I", data, off)[0], off + 4

    def string(off: int) -> tuple[str, int]:
        n, off = u32(off)
        if n == 0 or off + n > len(data):
            raise ValueError("not a JointState message")
        return data[off : off + n - 1].decode(), off + n

    frame, off = string(12)  # encapsulation header (4), stamp (8)
    n, off = u32(off)
    names = []
    for _ in range(n):
        name, off = string(off)
        names.append(name)
    return frame, names
