"""What a track file is made of, shared by its writer (`track_file`) and its chunks
(`chunks`): the topics and their channel order, the rates of the decimated topics, the chunk
size, and the sample times and decimation of a track."""

from __future__ import annotations

import numpy as np

from ..model.track import Track

FORMAT = "vss-track/1"
TOPIC_CABLES = "/vss/cables"
TOPIC_POSE = "/vss/pose"
TOPIC_TWIST = "/vss/twist"
TOPIC_ACCEL = "/vss/accel"
TOPIC_RIDER = "/vss/rider"
TOPIC_TF = "/tf"
TOPIC_TF_STATIC = "/tf_static"
TOPIC_MARKERS = "/vss/markers"
TOPIC_SCENE = "/vss/scene"
#: Every topic of a track file and its type, in channel order.
TOPICS = (
    (TOPIC_CABLES, "sensor_msgs/msg/JointState"),
    (TOPIC_POSE, "geometry_msgs/msg/PoseStamped"),
    (TOPIC_TWIST, "geometry_msgs/msg/TwistStamped"),
    (TOPIC_ACCEL, "geometry_msgs/msg/AccelStamped"),
    (TOPIC_RIDER, "geometry_msgs/msg/Vector3Stamped"),
    (TOPIC_TF, "tf2_msgs/msg/TFMessage"),
    (TOPIC_MARKERS, "visualization_msgs/msg/MarkerArray"),
    (TOPIC_TF_STATIC, "tf2_msgs/msg/TFMessage"),
    (TOPIC_SCENE, "visualization_msgs/msg/MarkerArray"),
)
#: The topics a cued ride adds (`TrackBundle.cue`): the vehicle reference and the delivered
#: rider cue, both in the rider frame.
TOPIC_CUE_VEHICLE = "/vss/cue/vehicle"
TOPIC_CUE_RIDER = "/vss/cue/rider"
CUE_TOPICS = ((TOPIC_CUE_VEHICLE, "sensor_msgs/msg/Imu"), (TOPIC_CUE_RIDER, "sensor_msgs/msg/Imu"))
LATCHED = (TOPIC_TF_STATIC, TOPIC_SCENE)
TF_RATE_HZ = 100.0
MARKER_RATE_HZ = 30.0
CHUNK_SIZE = 4 * 1024 * 1024
#: Header stamps carry int32 seconds: the last stamp must stay below 2³¹ s.
STAMP_MAX_NS = (2**31 - 1) * 1_000_000_000


def _ns(t: np.ndarray) -> np.ndarray:
    return np.round(np.asarray(t) * 1e9).astype(np.int64)


def _decimation_step(track: Track, rate: float) -> int:
    return max(1, int(round(track.rate_hz / rate)))


def _decimate(track: Track, rate: float) -> np.ndarray:
    """The samples of a topic at `rate`: every step-th from the first, and the last."""
    step = _decimation_step(track, rate)
    idx = np.arange(0, track.n_samples, step)
    if idx[-1] != track.n_samples - 1:
        idx = np.append(idx, track.n_samples - 1)
    return idx


def _rig(rig_doc: dict):
    """The numeric rig of a track's rig document (no re-validation of its home pose: the track
    is judged by its samples)."""
    from ..model.rig import RigFile, rig_from_file

    return rig_from_file(RigFile.model_validate(rig_doc))
