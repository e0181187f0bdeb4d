"""Our fixed-layout CDR encoders are byte-identical to mcap_ros2's dynamic serializer."""

import numpy as np
import pytest
from mcap_ros2._dynamic import serialize_dynamic

from planner.export.ros_msgs import (
    SCHEMAS,
    decode_joint_states,
    encode_joint_states,
    encode_marker_arrays,
    encode_pose_stamped,
    encode_tf,
    encode_vector_pair_stamped,
)
from planner.export.track_file import MARKERS

T = np.array([3_500_000_123, 0, 7_000_000_000])
STAMPS = [{"sec": 3, "nanosec": 500_000_123}, {"sec": 0, "nanosec": 0}, {"sec": 7, "nanosec": 0}]


def enc(name):
    return serialize_dynamic(name, SCHEMAS[name])[name]


def xyz(v, keys="xyz"):
    return dict(zip(keys, map(float, v)))


@pytest.fixture
def rng():
    return np.random.default_rng(3)


def test_joint_state(rng):
    names = [f"cable_{i}" for i in range(1, 10)]
    P, V, E = rng.normal(size=(3, 3, 9))
    mine = encode_joint_states(T, names, P, V, E)
    for k in range(3):
        ref = enc("sensor_msgs/msg/JointState")({"header": {"stamp": STAMPS[k], "frame_id": ""}, "name": names,
                                                  "position": P[k].tolist(), "velocity": V[k].tolist(), "effort": E[k].tolist()})
        assert bytes(mine[k]) == bytes(ref)
    back = decode_joint_states(mine, names)
    np.testing.assert_array_equal(back["effort"], E)
    np.testing.assert_array_equal(back["stamp_ns"], T)


def test_pose_twist_tf(rng):
    p, q, w = rng.normal(size=(3, 3, 4))
    for k in range(3):
        h = {"stamp": STAMPS[k], "frame_id": "vss_base"}
        assert bytes(encode_pose_stamped(T, p[:, :3], q, "vss_base")[k]) == bytes(
            enc("geometry_msgs/msg/PoseStamped")({"header": h, "pose": {"position": xyz(p[k]), "orientation": xyz(q[k], "xyzw")}}))
        assert bytes(encode_vector_pair_stamped(T, p[:, :3], w[:, :3], "vss_base")[k]) == bytes(
            enc("geometry_msgs/msg/TwistStamped")({"header": h, "twist": {"linear": xyz(p[k]), "angular": xyz(w[k])}}))
        assert bytes(encode_vector_pair_stamped(T, p[:, :3], w[:, :3], "vss_base")[k]) == bytes(
            enc("geometry_msgs/msg/AccelStamped")({"header": h, "accel": {"linear": xyz(p[k]), "angular": xyz(w[k])}}))
        assert bytes(encode_tf(T, p[:, :3], q, "vss_base", "vss_platform")[k]) == bytes(
            enc("tf2_msgs/msg/TFMessage")({"transforms": [{"header": h, "child_frame_id": "vss_platform",
                                                             "transform": {"translation": xyz(p[k]), "rotation": xyz(q[k], "xyzw")}}]}))


def test_marker_array(rng):
    pts = [rng.normal(size=(3, 18, 3)), rng.normal(size=(3, 4, 3))]
    mine = encode_marker_arrays(T, "vss_base", list(MARKERS), pts)
    ident = {"position": xyz([0, 0, 0]), "orientation": xyz([0, 0, 0, 1], "xyzw")}
    for k in range(3):
        ms = [{"header": {"stamp": STAMPS[k], "frame_id": "vss_base"}, "ns": m["ns"], "id": m["id"], "type": m["type"], "action": 0,
               "pose": ident, "scale": xyz(m["scale"]), "color": xyz(m["color"], "rgba"), "lifetime": {"sec": 0, "nanosec": 0},
               "frame_locked": False, "points": [xyz(v) for v in pts[j][k]], "colors": [], "text": "", "mesh_resource": "",
               "mesh_use_embedded_materials": False} for j, m in enumerate(MARKERS)]
        assert bytes(mine[k]) == bytes(enc("visualization_msgs/msg/MarkerArray")({"markers": ms}))
