"""MCAP export of a verified track: the interface to hardware (README "MCAP contract").

Deterministic: log and publish times are ride time in ns from 0, no wall clock anywhere, fixed
chunking and compression, so the same ride and rig give byte-identical files.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

import numpy as np

from .. import __version__
from ..base.errors import InputError, VerificationError
from ..model.bundle import TrackBundle
from ..model.track import Track
from .ros_msgs import (
    LINE_LIST,
    LINE_STRIP,
    QOS_YAML,
    SCHEMAS,
    MarkerSpec,
    decode_joint_states,
    decode_pose_stamped,
    decode_vector_pair_stamped,
    encode_joint_states,
    encode_marker_arrays,
    encode_pose_stamped,
    encode_tf,
    encode_vector_pair_stamped,
)

FORMAT = "vss-track/1"
BASE_FRAME = "vss_base"
PLATFORM_FRAME = "vss_platform"
TOPIC_CABLES = "/vss/cables"
TOPIC_POSE = "/vss/pose"
TOPIC_TWIST = "/vss/twist"
TOPIC_ACCEL = "/vss/accel"
TOPIC_TF = "/tf"
TOPIC_MARKERS = "/vss/markers"
TF_RATE_HZ = 100.0
MARKER_RATE_HZ = 30.0
CHUNK_SIZE = 4 * 1024 * 1024


def _ns(t: np.ndarray) -> np.ndarray:
    return np.round(np.asarray(t) * 1e9).astype(np.int64)


def _decimate(track: Track, rate: float) -> np.ndarray:
    step = max(1, int(round(track.rate_hz / rate)))
    idx = np.arange(0, track.n_samples, step)
    if idx[-1] != track.n_samples - 1:
        idx = np.append(idx, track.n_samples - 1)
    return idx


def _rig(rig_doc: dict):
    """The numeric rig of a track's rig document (no re-validation of its home pose: the track
    is judged by its samples)."""
    from ..model.rig import RigFile, rig_from_file

    return rig_from_file(RigFile.model_validate(rig_doc))


def _marker_messages(track: Track, rig_doc: dict, idx: np.ndarray) -> np.ndarray:
    """MarkerArray rows: cables as anchor→attachment segments, platform outline closed."""
    from ..model.rig import distinct_point_indices
    from ..physics.kinematics import platform_points_from_transforms
    from ..physics.transforms import rotations_from_quaternions, transforms_from_rotations

    rig = _rig(rig_doc)
    P = platform_points_from_transforms(rig, transforms_from_rotations(rotations_from_quaternions(track.q[idx]), track.p[idx]))
    uniq = distinct_point_indices(rig.attachments)
    K = idx.size
    cables = np.stack([np.broadcast_to(rig.anchors, P.shape), P], axis=2).reshape(K, -1, 3)
    outline = P[:, uniq + uniq[:1], :]
    markers = [
        MarkerSpec(ns="cables", id=0, type=LINE_LIST, frame_id=BASE_FRAME, scale=(0.02, 0.0, 0.0), color=(1.0, 0.8, 0.1, 1.0), points=cables),
        MarkerSpec(ns="platform", id=1, type=LINE_STRIP, frame_id=BASE_FRAME, scale=(0.04, 0.0, 0.0), color=(0.2, 0.6, 1.0, 1.0),
                   points=outline),
    ]
    return encode_marker_arrays(_ns(track.t[idx]), markers)


def bundle_mcap_bytes(bundle: TrackBundle) -> bytes:
    """A verified track bundle as MCAP (ros2 profile; README "MCAP contract"). Refuses a bundle
    that is not verified."""
    from ..verification.checks import summary
    from .writer import Stream, write_mcap

    if not bundle.verified:
        raise VerificationError("refusing to export a track that was not verified or failed verification", report=bundle.verification)
    track, rig_doc, limits, verification = bundle.track, bundle.rig_doc, bundle.limits, bundle.verification
    cable_names = bundle.cable_names
    K = track.n_samples
    t_ns = _ns(track.t)
    topics = (
        (TOPIC_CABLES, "sensor_msgs/msg/JointState"),
        (TOPIC_POSE, "geometry_msgs/msg/PoseStamped"),
        (TOPIC_TWIST, "geometry_msgs/msg/TwistStamped"),
        (TOPIC_ACCEL, "geometry_msgs/msg/AccelStamped"),
        (TOPIC_TF, "tf2_msgs/msg/TFMessage"),
        (TOPIC_MARKERS, "visualization_msgs/msg/MarkerArray"),
    )
    schemas = [(name, "ros2msg", SCHEMAS[name].encode()) for _, name in topics]
    qos = {"offered_qos_profiles": QOS_YAML}
    channels = [(topic, "cdr", i + 1, qos) for i, (topic, _) in enumerate(topics)]
    itf = _decimate(track, TF_RATE_HZ)
    imk = _decimate(track, MARKER_RATE_HZ)
    streams = [
        Stream(1, t_ns, encode_joint_states(t_ns, list(cable_names), track.lengths, track.speeds, track.tensions)),
        Stream(2, t_ns, encode_pose_stamped(t_ns, track.p, track.q, BASE_FRAME)),
        Stream(3, t_ns, encode_vector_pair_stamped(t_ns, track.v, track.omega, BASE_FRAME)),
        Stream(4, t_ns, encode_vector_pair_stamped(t_ns, track.a, track.alpha, BASE_FRAME)),
        Stream(5, t_ns[itf], encode_tf(t_ns[itf], track.p[itf], track.q[itf], BASE_FRAME, PLATFORM_FRAME)),
        Stream(6, t_ns[imk], _marker_messages(track, rig_doc, imk)),
    ]
    dumps = lambda o: json.dumps(o, sort_keys=True, separators=(",", ":"))  # noqa: E731
    meta = {
        "format": FORMAT,
        "rig": dumps(rig_doc),
        "limits": dumps(limits),
        "ride_sha256": bundle.ride_sha256,
        "planner_version": __version__,
        "output_rate_hz": repr(float(track.rate_hz)),
        "verification": dumps(summary(verification)),
        "duration_s": repr(track.duration),
        "samples": str(K),
        "cable_names": json.dumps(list(cable_names)),
        "planning": dumps(bundle.planning),
    }
    attachments = [
        (name, "application/json", json.dumps(doc, sort_keys=True, indent=2).encode())
        for name, doc in (("ride.json", bundle.ride_doc), ("rig.json", rig_doc), ("verification.json", verification))
    ]
    return write_mcap(profile="ros2", library=f"vss-planner {__version__}", schemas=schemas, channels=channels,
                      streams=streams, metadata=[("vss", meta)], attachments=attachments, chunk_size=CHUNK_SIZE)


def write_bundle(bundle: TrackBundle, path: str | Path) -> Path:
    """Write a verified track bundle's MCAP atomically (temp file, fsync, rename)."""
    return write_atomic(path, bundle_mcap_bytes(bundle))


def write_atomic(path: str | Path, data: bytes) -> Path:
    """Write `data` to `path` atomically (temp file beside it, fsync, rename), creating missing
    parent directories. The file gets mode 0666 less the umask (0644 under the usual umask),
    like any file a program creates: a player running as another user can read it."""
    import secrets
    import socket

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    # the temp name says who writes it (host, pid): a sweeper can tell a dead writer's leftovers
    prefix = f".{path.name}.{socket.gethostname()}-{os.getpid()}."
    while True:
        tmp = path.parent / (prefix + secrets.token_hex(4))
        try:
            # os.open applies the umask to 0o666 (mkstemp would give 0600 whatever the umask)
            fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_BINARY", 0), 0o666)
            break
        except FileExistsError:
            continue
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    return path


def read_bundle(path: str | Path) -> TrackBundle:
    """The track bundle in a track file, using only what is inside it: the samples, the `vss`
    metadata (rig, limits, planning, ride hash) and the ride and verification attachments
    (when a tool dropped those, the ride document is empty and the verification the metadata's
    summary)."""
    from mcap.exceptions import McapError
    from mcap.records import Attachment, Channel, Header, Message, Metadata
    from mcap.stream_reader import StreamReader

    p = Path(path)
    if not p.is_file():
        raise InputError(f"no file {str(p)!r}", location="file")
    wanted = (TOPIC_CABLES, TOPIC_POSE, TOPIC_TWIST, TOPIC_ACCEL)
    raw: dict[str, list[bytes]] = {t: [] for t in wanted}
    meta: dict[str, str] = {}
    attached: dict[str, bytes] = {}
    profile = None
    try:
        # one streaming pass validates every CRC (chunks and the whole data section)
        with open(p, "rb") as f:
            topic_of: dict[int, str] = {}
            for rec in StreamReader(f, validate_crcs=True).records:
                if isinstance(rec, Header):
                    profile = rec.profile
                elif isinstance(rec, Channel):
                    topic_of[rec.id] = rec.topic
                elif isinstance(rec, Message):
                    t = topic_of.get(rec.channel_id)
                    if t in raw:
                        raw[t].append(rec.data)
                elif isinstance(rec, Metadata) and rec.name == "vss":
                    meta = dict(rec.metadata)
                elif isinstance(rec, Attachment):
                    attached[rec.name] = rec.data
    except (McapError, OSError, ValueError, EOFError) as exc:
        raise InputError(f"{p}: unreadable or corrupt MCAP: {exc}", location="file") from None
    except Exception as exc:  # the mcap reader raises plain exceptions for some corruptions
        raise InputError(f"{p}: unreadable or corrupt MCAP: {type(exc).__name__}: {exc}", location="file") from None
    if profile != "ros2":
        raise InputError(f"{p}: profile {profile!r} is not ros2", location="file")
    if meta.get("format") != FORMAT:
        raise InputError(f"{p}: not a VSS track (metadata 'vss' with format {FORMAT} missing)", location="file")
    names = json.loads(meta["cable_names"])
    js = decode_joint_states(raw[TOPIC_CABLES], names)
    ps = decode_pose_stamped(raw[TOPIC_POSE], BASE_FRAME)
    tw = decode_vector_pair_stamped(raw[TOPIC_TWIST], BASE_FRAME)
    ac = decode_vector_pair_stamped(raw[TOPIC_ACCEL], BASE_FRAME)
    K = js["position"].shape[0]
    if not (ps["first"].shape[0] == tw["first"].shape[0] == ac["first"].shape[0] == K):
        raise InputError(f"{p}: topics have different sample counts", location="file")
    if not (np.array_equal(js["stamp_ns"], ps["stamp_ns"]) and np.array_equal(js["stamp_ns"], tw["stamp_ns"])):
        raise InputError(f"{p}: topics are not sampled at the same instants", location="file")
    rate = float(meta["output_rate_hz"])
    L = js["position"]
    acc = np.gradient(js["velocity"], 1.0 / rate, axis=0) if K > 2 else np.zeros_like(L)
    jerk = np.zeros_like(L)
    track = Track(
        rate_hz=rate, t=js["stamp_ns"] / 1e9, p=ps["first"], q=ps["second"], v=tw["first"], omega=tw["second"],
        a=ac["first"], alpha=ac["second"], lengths=L, speeds=js["velocity"], accels=acc, jerks=jerk, tensions=js["effort"],
    )
    doc = lambda name: json.loads(attached[name]) if name in attached else None  # noqa: E731
    return TrackBundle(
        track=track, rig_doc=json.loads(meta["rig"]), limits=json.loads(meta["limits"]), ride_doc=doc("ride.json") or {},
        ride_sha256=meta.get("ride_sha256", ""), planning=json.loads(meta.get("planning", "{}")),
        verification=doc("verification.json") or json.loads(meta.get("verification", "{}")), cable_names=tuple(names),
    )


def verify_mcap(path: str | Path) -> dict[str, Any]:
    """Re-verify a file from its own contents (the report of `verify_bundle`, with the file
    and the ride hash)."""
    from ..verification.verify import verify_bundle

    bundle = read_bundle(path)
    return verify_bundle(bundle) | {"file": str(path), "ride_sha256": bundle.ride_sha256}
