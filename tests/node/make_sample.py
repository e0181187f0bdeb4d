"""Write a small ROS 2 MCAP file for checking tests/node/read_mcap.mjs by hand.

Uses the plain ``mcap.writer.Writer`` (not mcap_ros2's writer) and
``mcap_ros2._dynamic.serialize_dynamic`` for CDR encoding.

    .venv/bin/python tests/node/make_sample.py /tmp/sample.mcap [--compression zstd|lz4|none]

Schema-text conventions that both Foxglove's ``@foxglove/rosmsg`` (``ros2: true``)
and ``rosbags`` accept (same layout as rosbag2 writes):

* the top-level definition comes first, without a ``MSG:`` line;
* each dependency follows after a separator line of exactly 80 ``=`` characters
  (rosbags rejects shorter ones; Foxglove accepts any line starting with ``==``),
  then ``MSG: pkg/Name`` -- *without* ``/msg/``: Foxglove resolves a
  fully-qualified field type such as ``std_msgs/Header`` by exact name match and
  fails on ``MSG: std_msgs/msg/Header`` (rosbags accepts both spellings);
* ``\n`` line endings (rosbags rejects ``\r\n``);
* ``builtin_interfaces/Time`` is listed as a dependency as rosbag2 does. Both
  readers also work without it, but mcap_ros2's serializer then encodes ``sec``
  as uint32 instead of int32.
"""

from __future__ import annotations

import argparse
import json
import math

from mcap.writer import CompressionType, Writer
from mcap_ros2._dynamic import serialize_dynamic

SEP = "=" * 80

TIME = "int32 sec\nuint32 nanosec\n"
HEADER = "builtin_interfaces/Time stamp\nstring frame_id\n"
POINT = "float64 x\nfloat64 y\nfloat64 z\n"
VECTOR3 = "float64 x\nfloat64 y\nfloat64 z\n"
QUATERNION = "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n"
POSE = "Point position\nQuaternion orientation\n"
TRANSFORM = "Vector3 translation\nQuaternion rotation\n"
TRANSFORM_STAMPED = "std_msgs/Header header\nstring child_frame_id\nTransform transform\n"


def concat(top: str, deps: list[tuple[str, str]]) -> str:
    """rosbag2-style concatenated definition: top text, then SEP / 'MSG: pkg/Name' / text."""
    parts = [top]
    for name, text in deps:
        parts.append(f"{SEP}\nMSG: {name}\n{text}")
    return "\n".join(parts)


JOINT_STATE = concat(
    "# Joint state of the cable winches\n"
    "std_msgs/Header header\n\nstring[] name\nfloat64[] position\nfloat64[] velocity\nfloat64[] effort\n",
    [("std_msgs/Header", HEADER), ("builtin_interfaces/Time", TIME)],
)

POSE_STAMPED = concat(
    "std_msgs/Header header\nPose pose\n",
    [
        ("std_msgs/Header", HEADER),
        ("builtin_interfaces/Time", TIME),
        ("geometry_msgs/Pose", POSE),
        ("geometry_msgs/Point", POINT),
        ("geometry_msgs/Quaternion", QUATERNION),
    ],
)

TF_MESSAGE = concat(
    "geometry_msgs/TransformStamped[] transforms\n",
    [
        ("geometry_msgs/TransformStamped", TRANSFORM_STAMPED),
        ("std_msgs/Header", HEADER),
        ("builtin_interfaces/Time", TIME),
        ("geometry_msgs/Transform", TRANSFORM),
        ("geometry_msgs/Vector3", VECTOR3),
        ("geometry_msgs/Quaternion", QUATERNION),
    ],
)

# rosbag2 (Humble) style QoS for the channel metadata; optional for rosbags.
QOS = """- history: 3
  depth: 0
  reliability: 1
  durability: 2
  deadline:
    sec: 2147483647
    nsec: 4294967295
  lifespan:
    sec: 2147483647
    nsec: 4294967295
  liveliness: 1
  liveliness_lease_duration:
    sec: 2147483647
    nsec: 4294967295
  avoid_ros_namespace_conventions: false
"""

CHANNELS = [
    ("/vss/cables", "sensor_msgs/msg/JointState", JOINT_STATE),
    ("/vss/pose", "geometry_msgs/msg/PoseStamped", POSE_STAMPED),
    ("/tf", "tf2_msgs/msg/TFMessage", TF_MESSAGE),
]

T0_NS = 1_700_000_000_000_000_000


def stamp(t_ns: int) -> dict:
    return {"sec": t_ns // 1_000_000_000, "nanosec": t_ns % 1_000_000_000}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--compression", choices=["zstd", "lz4", "none"], default="zstd")
    ap.add_argument("--count", type=int, default=50, help="messages per topic")
    ap.add_argument("--chunk-size", type=int, default=4096)
    ap.add_argument("--no-qos", action="store_true", help="omit offered_qos_profiles")
    args = ap.parse_args()

    compression = {
        "zstd": CompressionType.ZSTD,
        "lz4": CompressionType.LZ4,
        "none": CompressionType.NONE,
    }[args.compression]

    with open(args.out, "wb") as f:
        w = Writer(
            f,
            chunk_size=args.chunk_size,
            compression=compression,
            enable_crcs=True,
            enable_data_crcs=True,
        )
        w.start(profile="ros2", library="vss-planner make_sample.py")
        ids = {}
        encoders = {}
        for topic, schema_name, text in CHANNELS:
            sid = w.register_schema(name=schema_name, encoding="ros2msg", data=text.encode())
            meta = {} if args.no_qos else {"offered_qos_profiles": QOS}
            ids[topic] = w.register_channel(
                topic=topic, message_encoding="cdr", schema_id=sid, metadata=meta
            )
            encoders[topic] = serialize_dynamic(schema_name, text)[schema_name]

        w.add_metadata("vss", {"ride": "demo", "planner_version": "0.1.0", "units": "SI"})

        names = ["winch_1", "winch_2", "winch_3", "winch_4"]
        for i in range(args.count):
            t = T0_NS + i * 10_000_000  # 100 Hz
            hdr = {"stamp": stamp(t), "frame_id": "world"}
            js = {
                "header": hdr,
                "name": names,
                "position": [1.5 + 0.01 * i + k for k in range(4)],
                "velocity": [0.1 * k for k in range(4)],
                "effort": [],
            }
            yaw = 0.01 * i
            pose = {
                "header": hdr,
                "pose": {
                    "position": {"x": 0.1 * i, "y": -0.2, "z": 3.0},
                    "orientation": {"x": 0.0, "y": 0.0, "z": math.sin(yaw / 2), "w": math.cos(yaw / 2)},
                },
            }
            tf = {
                "transforms": [
                    {
                        "header": hdr,
                        "child_frame_id": "platform",
                        "transform": {
                            "translation": {"x": 0.1 * i, "y": -0.2, "z": 3.0},
                            "rotation": {"x": 0.0, "y": 0.0, "z": math.sin(yaw / 2), "w": math.cos(yaw / 2)},
                        },
                    },
                    {
                        "header": {"stamp": stamp(t), "frame_id": "platform"},
                        "child_frame_id": "camera_ünïcode",
                        "transform": {
                            "translation": {"x": 0.0, "y": 0.0, "z": -0.05},
                            "rotation": {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0},
                        },
                    },
                ]
            }
            for k, (topic, msg) in enumerate((("/vss/cables", js), ("/vss/pose", pose), ("/tf", tf))):
                w.add_message(
                    channel_id=ids[topic],
                    log_time=t + k,
                    publish_time=t,
                    data=encoders[topic](msg),
                    sequence=i,
                )

        w.add_attachment(
            create_time=T0_NS,
            log_time=T0_NS,
            name="ride.json",
            media_type="application/json",
            data=json.dumps({"ride": "demo", "duration_s": args.count / 100}).encode(),
        )
        w.finish()


if __name__ == "__main__":
    main()
