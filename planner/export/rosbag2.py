"""The rosbag2 view of a track file: what rosbag2's MCAP storage plugin (`rosbag2_storage_mcap`)
reads besides the messages, in the form it writes them.

* Channel metadata `offered_qos_profiles`: YAML with integer enums (Humble's and Jazzy's QoS
  readers both take them), and `topic_type_hash`: the REP-2011 type hash (RIHS01) that Jazzy
  writes beside it (Humble ignores it).
* A metadata record `rosbag2` with the key `serialized_metadata`: the bag's metadata as YAML,
  the encoding of rosbag2_storage's `YAML::convert<BagMetadata>` at version 9 (Jazzy), with every
  key its decoder requires: version, storage_identifier, duration, starting_time, message_count,
  topics_with_message_count, compression_format, compression_mode, relative_file_paths, files,
  custom_data, ros_distro. Jazzy's reader then replaces the counts, times and topics by the
  file's own Statistics and channels; Humble's reader ignores the record.
"""

from __future__ import annotations

import functools

from dataclasses import dataclass

#: QoS of the streams: what rosbag2 records for a publisher it sees (history unknown, depth 0,
#: reliable, volatile, liveliness automatic, infinite durations).
QOS_STREAM = (
    "- history: 3\n  depth: 0\n  reliability: 1\n  durability: 2\n  deadline:\n    sec: 2147483647\n    nsec: 4294967295\n"
    "  lifespan:\n    sec: 2147483647\n    nsec: 4294967295\n  liveliness: 1\n  liveliness_lease_duration:\n"
    "    sec: 2147483647\n    nsec: 4294967295\n  avoid_ros_namespace_conventions: false\n"
)
#: QoS of the one-message topics (/tf_static, /vss/scene): keep last 1, transient local, so a
#: subscriber that joins after `ros2 bag play` published them still gets them.
QOS_LATCHED = QOS_STREAM.replace("history: 3\n  depth: 0", "history: 1\n  depth: 1").replace("durability: 2", "durability: 1")

#: RIHS01 type hashes of ROS 2 Jazzy's definitions (tested against rosbags' Jazzy type store).
TYPE_HASHES = {
    "sensor_msgs/msg/JointState": "RIHS01_a13ee3a330e346c9d87b5aa18d24e11690752bd33a0350f11c5882bc9179260e",
    "geometry_msgs/msg/PoseStamped": "RIHS01_10f3786d7d40fd2b54367835614bff85d4ad3b5dab62bf8bca0cc232d73b4cd8",
    "geometry_msgs/msg/TwistStamped": "RIHS01_5f0fcd4f81d5d06ad9b4c4c63e3ea51b82d6ae4d0558f1d475229b1121db6f64",
    "geometry_msgs/msg/AccelStamped": "RIHS01_ef1df9eabae0a708cc049a061ebcddc4e2a5f745730100ba680e086a9698b165",
    "tf2_msgs/msg/TFMessage": "RIHS01_e369d0f05a23ae52508854b66f6aa0437f3449d652e8cbf22d5abe85d020f087",
    "visualization_msgs/msg/MarkerArray": "RIHS01_86cb8800b6fb05b5eff1abd7a56f62a5641d3ae9a1c29e78e67e704f1d067dcf",
    "geometry_msgs/msg/Vector3Stamped": "RIHS01_d4829622288cbb443886e7ea94ea5671a3b1be6bab4ad04224432a65f7d7887a",
    "sensor_msgs/msg/Imu": "RIHS01_7d9a00ff131080897a5ec7e26e315954b8eae3353c3f995c55faf71574000b5b",  # (cued rides)
}
BAG_METADATA_VERSION = 9
STORAGE_IDENTIFIER = "mcap"
ROS_DISTRO = "jazzy"
#: The file name the record gives (rosbag2 reads the real one from the file system instead).
FILE_NAME = "track.mcap"


@dataclass(frozen=True)
class TopicRecord:
    topic: str
    type: str
    qos_yaml: str
    count: int


def channel_metadata(msgtype: str, qos_yaml: str) -> dict[str, str]:
    return {"offered_qos_profiles": qos_yaml, "topic_type_hash": TYPE_HASHES[msgtype]}


@functools.lru_cache(maxsize=8)
def _qos_profiles(qos_yaml: str):
    """A QoS YAML parsed (once per profile: the yaml parser is slow; the result is only dumped)."""
    import yaml

    return yaml.safe_load(qos_yaml)


def bag_metadata(topics: list[TopicRecord], *, start_ns: int, end_ns: int, custom_data: dict[str, str]) -> dict:
    """rosbag2's BagMetadata (version 9) of a file whose messages span [start_ns, end_ns]."""
    n = sum(t.count for t in topics)
    span = {"duration": {"nanoseconds": int(end_ns - start_ns)}, "starting_time": {"nanoseconds_since_epoch": int(start_ns)}}
    return {
        "version": BAG_METADATA_VERSION,
        "storage_identifier": STORAGE_IDENTIFIER,
        **span,
        "message_count": n,
        "topics_with_message_count": [
            {"topic_metadata": {"name": t.topic, "type": t.type, "serialization_format": "cdr",
                                "offered_qos_profiles": _qos_profiles(t.qos_yaml), "type_description_hash": TYPE_HASHES[t.type]},
             "message_count": t.count}
            for t in topics
        ],
        "compression_format": "",  # MCAP's own chunk compression, not rosbag2's file/message compression
        "compression_mode": "",
        "relative_file_paths": [FILE_NAME],
        "files": [{"path": FILE_NAME, "starting_time": span["starting_time"], "duration": span["duration"], "message_count": n}],
        "custom_data": {str(k): str(v) for k, v in custom_data.items()},
        "ros_distro": ROS_DISTRO,
    }


def _dump_yaml(doc: dict, *, pure: bool = False) -> str:
    """Plain block YAML of `doc`, by libyaml's emitter when PyYAML has it (~7× faster than the
    Python one, which `pure` forces; the same text: tested on the track files' documents)."""
    import yaml

    base = yaml.SafeDumper if pure else getattr(yaml, "CSafeDumper", yaml.SafeDumper)

    class Dumper(base):
        def ignore_aliases(self, data):  # plain YAML: the shared time spans written out, no &anchors
            return True

    return yaml.dump(doc, Dumper=Dumper, sort_keys=False, default_flow_style=False, width=1 << 30)


def rosbag2_record(topics: list[TopicRecord], *, start_ns: int, end_ns: int, custom_data: dict[str, str]) -> dict[str, str]:
    """The `rosbag2` metadata record's map: {"serialized_metadata": YAML}."""
    return {"serialized_metadata": _dump_yaml(bag_metadata(topics, start_ns=start_ns, end_ns=end_ns, custom_data=custom_data))}
