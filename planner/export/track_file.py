"""MCAP export of a verified track: the interface to hardware (README "MCAP contract").

Deterministic: log and publish times are ride time in ns from 0 (or from a given fixed start
time), no wall clock anywhere, fixed chunking and compression, so the same ride and rig give
byte-identical files.
"""

from __future__ import annotations

import json
import os
import struct
from pathlib import Path
from typing import Any, BinaryIO, Callable

import numpy as np

from .. import __version__
from ..base.errors import InputError, VerificationError
from ..model.bundle import TrackBundle
from ..model.track import Track
from .layout import (  # noqa: F401 (the names of a track file, here as before)
    CHUNK_SIZE,
    CUE_TOPICS,
    FORMAT,
    LATCHED,
    MARKER_RATE_HZ,
    STAMP_MAX_NS,
    TF_RATE_HZ,
    TOPIC_ACCEL,
    TOPIC_CABLES,
    TOPIC_CUE_RIDER,
    TOPIC_CUE_VEHICLE,
    TOPIC_MARKERS,
    TOPIC_POSE,
    TOPIC_RIDER,
    TOPIC_SCENE,
    TOPIC_TF,
    TOPIC_TF_STATIC,
    TOPIC_TWIST,
    TOPICS,
    _decimate,
    _decimation_step,
    _ns,
    _rig,
)
from .ros_msgs import (
    SCHEMAS,
    decode_joint_state_names,
    decode_joint_states,
    decode_pose_stamped,
    decode_vector_pair_stamped,
)
from .scene import BASE_FRAME


def _check_start(start_time_ns: int, duration_ns: int) -> int:
    if isinstance(start_time_ns, bool) or not isinstance(start_time_ns, (int, np.integer)):
        raise InputError(f"the start time must be whole nanoseconds, got {start_time_ns!r}", location="start_time")
    if start_time_ns < 0 or start_time_ns + duration_ns > STAMP_MAX_NS:
        raise InputError(f"the start time must be in [0, {STAMP_MAX_NS - duration_ns}] ns (header stamps carry int32 seconds), "
                         f"got {start_time_ns}", location="start_time")
    return int(start_time_ns)


def _topics(bundle: TrackBundle) -> tuple[tuple[str, str], ...]:
    return TOPICS + CUE_TOPICS if bundle.cue is not None else TOPICS


def bundle_mcap_bytes(bundle: TrackBundle, *, start_time_ns: int = 0, threads: int | None = None, cache=None) -> bytes:
    """A verified track bundle as MCAP (ros2 profile; README "MCAP contract"). Ride time 0 is
    `start_time_ns` on the file's clock (log, publish and header times; default 0). Refuses a
    bundle that is not verified. Chunks are made in `threads` threads (the same bytes); with a
    `cache` (`planner.base.cache.ContentCache`), those whose samples it has seen are taken
    from there (`planner.export.chunks`)."""
    from .writer import write_chunks

    return write_chunks(**_mcap_arguments(bundle, start_time_ns, threads, cache))


def _mcap_arguments(bundle: TrackBundle, start_time_ns: int, threads: int | None, cache=None) -> dict:
    """What `write_chunks` writes for a bundle (after refusing one that is not verified); its
    chunks are made as they are taken."""
    from ..verification.checks import summary
    from .chunks import TrackChunks
    from .rosbag2 import (
        QOS_LATCHED,
        QOS_STREAM,
        TopicRecord,
        channel_metadata,
        rosbag2_record,
    )

    if not bundle.verified:
        raise VerificationError("refusing to export a track that was not verified or failed verification", report=bundle.verification)
    track = bundle.track
    start = _check_start(start_time_ns, int(_ns(track.t[-1])))
    all_topics = _topics(bundle)
    types = list(dict.fromkeys(typ for _, typ in all_topics))
    schemas = [(typ, "ros2msg", SCHEMAS[typ].encode()) for typ in types]
    qos = {topic: QOS_LATCHED if topic in LATCHED else QOS_STREAM for topic, _ in all_topics}
    channels = [(topic, "cdr", types.index(typ) + 1, channel_metadata(typ, qos[topic])) for topic, typ in all_topics]
    channel_id = {topic: i + 1 for i, (topic, _) in enumerate(all_topics)}
    chunks = TrackChunks(bundle, start, channel_id, chunk_size=CHUNK_SIZE)
    dumps = lambda o: json.dumps(o, sort_keys=True, separators=(",", ":"))  # noqa: E731
    meta = {
        "format": FORMAT,
        "rig": dumps(bundle.rig_doc),
        "limits": dumps(bundle.limits),
        "ride_sha256": bundle.ride_sha256,
        "planner_version": __version__,
        "output_rate_hz": repr(float(track.rate_hz)),
        "verification": dumps(summary(bundle.verification)),
        "duration_s": repr(track.duration),
        "samples": str(track.n_samples),
        "cable_names": json.dumps(list(bundle.cable_names)),
        "planning": dumps(bundle.planning),
        "start_time_ns": str(start),
    }
    topics = [TopicRecord(topic, typ, qos[topic], chunks.counts[channel_id[topic]]) for topic, typ in all_topics]
    end = int(_ns(track.t[-1:])[0]) + start  # (the last sample: every sampled topic's last message)
    attachments = [
        (name, "application/json", json.dumps(doc, sort_keys=True, indent=2).encode())
        for name, doc in (("ride.json", bundle.ride_doc), ("rig.json", bundle.rig_doc), ("verification.json", bundle.verification))
    ]
    metadata = [("vss", meta), ("rosbag2", rosbag2_record(topics, start_ns=start, end_ns=end, custom_data=meta))]
    if bundle.cue is not None:  # cued rides only: every other file keeps its bytes
        cue = bundle.cue
        metadata.append(("vss_cue", {"method": cue.method, "params": dumps(cue.params), "scorecard": dumps(cue.scorecard)}))
        attachments.append(("cue_scorecard.json", "application/json", json.dumps(cue.scorecard, sort_keys=True, indent=2).encode()))
    return dict(profile="ros2", library=f"vss-planner {__version__}", schemas=schemas, channels=channels,
                chunks=chunks.encoded(cache, threads), channel_counts=dict(sorted(chunks.counts.items())),
                metadata=metadata, attachments=attachments)


def write_bundle(bundle: TrackBundle, path: str | Path | BinaryIO, *, start_time_ns: int = 0, threads: int | None = None,
                 cache=None) -> Path | BinaryIO:
    """Write a verified track bundle's MCAP atomically (temp file, fsync, rename), streamed to
    the file (the same bytes as `bundle_mcap_bytes`, never all in memory); or, given a binary
    file instead of a path, to that file from its position (the service's staged file). With a
    `cache` (`planner.base.cache.ContentCache`), chunks it has seen are not made again."""
    from .writer import write_chunks

    arguments = _mcap_arguments(bundle, start_time_ns, threads, cache)  # (refuses before any file is made)
    if not isinstance(path, (str, os.PathLike)):
        write_chunks(**arguments, out=path)
        return path
    return write_atomic(path, lambda f: write_chunks(**arguments, out=f))


def write_atomic(path: str | Path, data: bytes | Callable[[BinaryIO], object]) -> Path:
    """Write `data` (bytes, or a function that writes them to a binary file) to `path`
    atomically (temp file beside it, fsync, rename), creating missing parent directories. The file gets mode 0666 less the umask (0644 under the usual umask),
    like any file a program creates: a player running as another user can read it."""
    path = Path(path)
    tmp = staged_file(path, data)
    try:
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    return path


def staged_file(path: str | Path, data: bytes | Callable[[BinaryIO], object]) -> Path:
    """The temp file `write_atomic` renames to `path`: beside it (missing parent directories
    created), named for its writer (host and pid, for a sweeper of dead writers' leftovers),
    `data` written and fsynced; the caller renames it into place (or removes it)."""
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
            if callable(data):  # a writer of the contents
                data(f)
            else:
                f.write(data)
            f.flush()
            os.fsync(f.fileno())
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    return tmp


def _records(p: Path) -> tuple[str | None, dict[str, list[bytes]], dict[str, dict[str, str]], dict[str, bytes]]:
    """One streaming pass (every CRC checked: chunks and the whole data section): the profile,
    the messages of the sampled topics, the metadata records and the attachments."""
    from mcap.records import Attachment, Channel, Header, Message, Metadata
    from mcap.stream_reader import StreamReader

    raw: dict[str, list[bytes]] = {t: [] for t in (TOPIC_CABLES, TOPIC_POSE, TOPIC_TWIST, TOPIC_ACCEL)}
    meta: dict[str, dict[str, str]] = {}
    attached: dict[str, bytes] = {}
    profile = None
    try:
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
                elif isinstance(rec, Metadata):
                    meta[rec.name] = dict(rec.metadata)
                elif isinstance(rec, Attachment):
                    attached[rec.name] = rec.data
    except OSError as exc:
        raise InputError(f"{p}: cannot read: {exc.strerror or exc}") from None
    except Exception as exc:  # McapError, EOFError, struct and decompression errors: the mcap reader raises all kinds
        raise InputError(f"{p}: unreadable or corrupt MCAP: {_describe(exc)}") from None
    return profile, raw, meta, attached


def _describe(exc: BaseException) -> str:
    """What went wrong, never an empty string (several of the mcap reader's errors have no message)."""
    from mcap.exceptions import EndOfFile, InvalidMagic

    if isinstance(exc, (EndOfFile, EOFError)):
        return "the file ends early (truncated?)"
    if isinstance(exc, InvalidMagic):
        return "not an MCAP file (bad magic bytes)"
    if isinstance(exc, struct.error):
        return f"a record is cut short or damaged ({exc})"
    text = str(exc).strip()
    return f"{type(exc).__name__}: {text}" if text else f"{type(exc).__name__} (a record is damaged)"


def _vss_metadata(meta: dict[str, dict[str, str]]) -> dict[str, str]:
    """The `vss` record, or its mirror in the `rosbag2` record's custom_data, or {}."""
    if meta.get("vss", {}).get("format") == FORMAT:
        return meta["vss"]
    try:
        import yaml

        custom = yaml.safe_load(meta["rosbag2"]["serialized_metadata"]).get("custom_data") or {}
    except Exception:
        return {}
    return custom if custom.get("format") == FORMAT else {}


def _rate(stamps: np.ndarray) -> float:
    """The sample rate of uniformly spaced stamps [Hz] (to 1 µHz)."""
    if stamps.size < 2:
        raise InputError("a track needs at least two samples to know its rate")
    return round((stamps.size - 1) * 1e9 / float(stamps[-1] - stamps[0]), 6)


def read_bundle(path: str | Path, *, rig_doc: dict | None = None, limits: dict | None = None) -> TrackBundle:
    """The track bundle in a track file, using only what is inside it: the samples, the `vss`
    metadata (rig, limits, planning, ride hash, start time) and the ride and verification
    attachments (when a tool dropped those, the ride document is empty and the verification
    the metadata's summary). `rig_doc` replaces the file's rig and limits (the rig's own, or
    `limits`); a file whose `vss` metadata is gone (rosbag2 tools drop it, and the attachments)
    needs `rig_doc`: its rate, cable names and start time then come from the messages."""
    p = Path(path)
    if not p.is_file():
        raise InputError(f"{p} is a directory, not a track file" if p.is_dir() else f"no file {str(p)!r}")
    if p.stat().st_size == 0:
        raise InputError(f"{p}: empty file, not an MCAP track")
    profile, raw, records, attached = _records(p)
    if profile != "ros2":
        raise InputError(f"{p}: profile {profile!r} is not ros2")
    meta = _vss_metadata(records)
    if not meta and rig_doc is None:
        raise InputError(f"{p}: no 'vss' metadata with format {FORMAT} (rosbag2 tools drop it and the attachments): give the "
                         "rig it was made for (vss verify --rig NAME|FILE, and --limits FILE if the ride changed the rig's limits)")
    if not raw[TOPIC_CABLES]:
        raise InputError(f"{p}: no {TOPIC_CABLES} messages")
    try:
        names = json.loads(meta["cable_names"]) if meta else decode_joint_state_names(raw[TOPIC_CABLES][0])[1]
        js = decode_joint_states(raw[TOPIC_CABLES], names)
        ps = decode_pose_stamped(raw[TOPIC_POSE], BASE_FRAME)
        tw = decode_vector_pair_stamped(raw[TOPIC_TWIST], BASE_FRAME)
        ac = decode_vector_pair_stamped(raw[TOPIC_ACCEL], BASE_FRAME)
    except (ValueError, struct.error, IndexError) as exc:
        raise InputError(f"{p}: the messages are not a VSS track's ({_describe(exc)})") from None
    K = js["position"].shape[0]
    if not (ps["first"].shape[0] == tw["first"].shape[0] == ac["first"].shape[0] == K):
        raise InputError(f"{p}: topics have different sample counts")
    stamps = js["stamp_ns"]
    if not (np.array_equal(stamps, ps["stamp_ns"]) and np.array_equal(stamps, tw["stamp_ns"]) and np.array_equal(stamps, ac["stamp_ns"])):
        raise InputError(f"{p}: topics are not sampled at the same instants")
    start = int(meta.get("start_time_ns", 0)) if meta else int(stamps[0])
    rate = float(meta["output_rate_hz"]) if meta else _rate(stamps)
    L = js["position"]
    acc = np.gradient(js["velocity"], 1.0 / rate, axis=0) if K > 2 else np.zeros_like(L)
    track = Track(
        rate_hz=rate, t=(stamps - start) / 1e9, p=ps["first"], q=ps["second"], v=tw["first"], omega=tw["second"],
        a=ac["first"], alpha=ac["second"], lengths=L, speeds=js["velocity"], accels=acc, jerks=np.zeros_like(L), tensions=js["effort"],
    )
    doc = lambda name: json.loads(attached[name]) if name in attached else None  # noqa: E731
    if limits is None:
        limits = dict(rig_doc["limits"]) if rig_doc is not None else json.loads(meta["limits"])
    rig_doc = rig_doc if rig_doc is not None else json.loads(meta["rig"])
    return TrackBundle(
        track=track, rig_doc=rig_doc, limits=limits, ride_doc=doc("ride.json") or {}, ride_sha256=meta.get("ride_sha256", ""),
        planning=json.loads(meta.get("planning", "{}")), verification=doc("verification.json") or json.loads(meta.get("verification", "{}")),
        cable_names=tuple(names),
    )


def verify_mcap(path: str | Path, *, rig_doc: dict | None = None, limits: dict | None = None, processes: bool = False) -> dict[str, Any]:
    """Re-verify a file from its own contents (the report of `verify_bundle`, with the file and
    the ride hash); `rig_doc` and `limits` replace the file's (see `read_bundle`); `processes`:
    `verify_bundle`'s (forked workers instead of threads, the same report)."""
    from ..verification.verify import verify_bundle

    bundle = read_bundle(path, rig_doc=rig_doc, limits=limits)
    against = {"rig": "file" if rig_doc is None else "given",
               "limits": "given" if limits is not None else ("file" if rig_doc is None else "the given rig's")}
    return verify_bundle(bundle, processes=processes) | {"file": str(path), "ride_sha256": bundle.ride_sha256, "checked_against": against}
