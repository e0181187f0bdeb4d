"""Our fixed-layout CDR encoders are byte-identical to mcap_ros2's dynamic serializer."""

import numpy as np
import pytest
from mcap_ros2._dynamic import serialize_dynamic

from planner.export.ros_msgs import (
    CUBE,
    LINE_LIST,
    LINE_STRIP,
    SCHEMAS,
    MarkerSpec,
    decode_joint_state_names,
    decode_joint_states,
    encode_joint_states,
    encode_marker_arrays,
    encode_pose_stamped,
    encode_tf,
    encode_vector3_stamped,
    encode_vector_pair_stamped,
)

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


def _marker_doc(m, k, points, colors):
    pose = {"position": xyz(m.pose[:3]), "orientation": xyz(m.pose[3:], "xyzw")}
    empty_header = {"stamp": {"sec": 0, "nanosec": 0}, "frame_id": ""}
    return {"header": {"stamp": STAMPS[k], "frame_id": m.frame_id}, "ns": m.ns, "id": m.id, "type": m.type, "action": 0,
            "pose": pose, "scale": xyz(m.scale), "color": xyz(m.color, "rgba"), "lifetime": {"sec": 0, "nanosec": 0},
            "frame_locked": m.frame_locked, "points": [xyz(v) for v in points], "colors": [xyz(c, "rgba") for c in colors],
            "texture_resource": "", "texture": {"header": empty_header, "format": "", "data": []}, "uv_coordinates": [],
            "text": m.text, "mesh_resource": "", "mesh_file": {"filename": "", "data": []}, "mesh_use_embedded_materials": False}


def test_marker_array(rng):
    """Moving and constant points and colours, frame-locked markers, text: the Humble/Jazzy layout."""
    moving = rng.normal(size=(3, 18, 3))
    colors = rng.uniform(size=(3, 18, 4)).astype(np.float32)
    box = (0.1, -0.2, 0.3, 0.0, 0.0, 0.6, 0.8)
    markers = [
        MarkerSpec(ns="cables", id=0, type=LINE_LIST, frame_id="vss_base", scale=(0.02, 0, 0), color=(1, 0.8, 0.1, 1),
                   points=moving, colors=colors),
        MarkerSpec(ns="box", id=1, type=CUBE, frame_id="vss_platform", scale=(1, 1, 0.8), color=(0.5, 0.5, 0.5, 0.4), pose=box,
                   frame_locked=True),
        MarkerSpec(ns="outline", id=2, type=LINE_STRIP, frame_id="vss_platform", scale=(0.04, 0, 0), color=(0.2, 0.6, 1, 1),
                   points=rng.normal(size=(5, 3)), frame_locked=True, text="P"),
    ]
    mine = encode_marker_arrays(T, markers)
    for k in range(3):
        ms = []
        for m in markers:
            pts = m.points if m.points is None or m.points.ndim == 2 else m.points[k]
            cols = m.colors if m.colors is None or m.colors.ndim == 2 else m.colors[k]
            ms.append(_marker_doc(m, k, [] if pts is None else pts, [] if cols is None else cols))
        assert bytes(mine[k]) == bytes(enc("visualization_msgs/msg/MarkerArray")({"markers": ms}))


def test_vector3_stamped_and_joint_state_names(rng):
    v = rng.normal(size=(3, 3))
    mine = encode_vector3_stamped(T, v, "vss_rider")
    for k in range(3):
        assert bytes(mine[k]) == bytes(enc("geometry_msgs/msg/Vector3Stamped")(
            {"header": {"stamp": STAMPS[k], "frame_id": "vss_rider"}, "vector": xyz(v[k])}))
    names = ["a", "cable_two", "c3"]
    js = encode_joint_states(T, names, *rng.normal(size=(3, 3, 3)), frame_id="base")
    assert decode_joint_state_names(bytes(js[1])) == ("base", names)
