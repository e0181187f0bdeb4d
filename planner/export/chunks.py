"""A track file's chunks (issue 17): fixed sample ranges, each made from its own samples alone.

The messages of a track are cut into chunks at fixed ranges of samples [a, b): `samples` per
chunk (`layout.CHUNK_SIZE` over the bytes of records a sample's messages take), the last
chunk the rest. A chunk holds every message of its samples (all messages of one instant in one chunk, so chunks
never overlap in time); the first one also the latched `/tf_static` and `/vss/scene` at the
first sample. A chunk's bytes (`planner.export.writer.EncodedChunk`: compressed records and
message indexes, nothing that depends on its place in the file) are determined by

* the track's arrays in its range (t, lengths, speeds, tensions, p, q, v, omega, a, alpha and,
  for a cued ride, the cue's arrays),
* the range itself (sequence numbers are sample indices; the decimated `/tf` and
  `/vss/markers` take every step-th sample, and the last sample of the track: whether the
  range ends the track),
* and what every chunk of the file shares (`TrackChunks.context`): the rig document, the
  tension limits of the marker colours, the cable names, the channels, the start time, the
  zstd level, the decimation steps and the chunk length (and, through `planner.base.cache`'s
  keys, the planner's code).

So with a `planner.base.cache.ContentCache` a chunk whose inputs are unchanged (an edit
elsewhere in the ride) is taken from there without encoding anything; a miss encodes and
compresses that range's messages alone (the encoders are vectorised over rows, and every
quantity a message carries is computed per sample). The bytes are the same with or without
a cache and for any number of threads: a chunk is always made by the same code from the same
samples. (A hit is kept in the cache's memory tier as the object itself, `shared=True`: an
`EncodedChunk` is frozen bytes, handed out without a copy.)
"""

from __future__ import annotations

from typing import Iterator

import numpy as np

from ..model.bundle import TrackBundle
from ..model.track import Track
from .layout import (
    CHUNK_SIZE,
    MARKER_RATE_HZ,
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
    _decimate,
    _decimation_step,
    _ns,
    _rig,
)
from .ros_msgs import (
    encode_imu,
    encode_joint_states,
    encode_marker_arrays,
    encode_pose_stamped,
    encode_tf,
    encode_vector3_stamped,
    encode_vector_pair_stamped,
)
from .scene import (
    BASE_FRAME,
    PLATFORM_FRAME,
    RIDER_FRAME,
    moving_markers,
    rider_g,
    rider_point,
    static_markers,
)
from .writer import _MSG_HEADER, EncodedChunk, Stream, encode_chunk

#: The track's arrays a chunk's messages are made of, sliced to its samples.
TRACK_ARRAYS = ("t", "lengths", "speeds", "tensions", "p", "q", "v", "omega", "a", "alpha")
CUE_ARRAYS = ("vehicle_q", "vehicle_w", "vehicle_f", "rider_w", "rider_f")
#: The cache step of a track chunk.
STEP = "export.track_chunk"


def _window(track: Track, a: int, b: int) -> Track:
    """The samples [a, b) of a track's `TRACK_ARRAYS` (views, no copies; the others whole)."""
    return track.replace(**{f: getattr(track, f)[a:b] for f in TRACK_ARRAYS})


class TrackChunks:
    """The chunks of a bundle's track file: `ranges` [(a, b)], `counts` {channel id: messages},
    and each chunk by `chunk(i, cache)` or all in order by `encoded(cache, threads)`."""

    def __init__(self, bundle: TrackBundle, start_ns: int, channel_id: dict[str, int], *, zstd_level: int = 1,
                 chunk_size: int | None = None):
        from ..base.cache import Uncacheable, fingerprint

        self.bundle, self.track, self.start_ns = bundle, bundle.track, int(start_ns)
        self.channel_id, self.zstd_level = dict(channel_id), int(zstd_level)
        self.rig = _rig(bundle.rig_doc)
        self.n = n = self.track.n_samples
        self.itf, self.imk = _decimate(self.track, TF_RATE_HZ), _decimate(self.track, MARKER_RATE_HZ)
        self.steps = (_decimation_step(self.track, TF_RATE_HZ), _decimation_step(self.track, MARKER_RATE_HZ))
        lim = bundle.limits
        self.t_min, self.t_max = float(lim["tension_min_N"]), float(lim["tension_max_N"])
        # a sample's share of a chunk: its messages' records, the decimated ones by their rate
        per_sample = 0.0
        for s in self._streams(0, 1, latched=False):
            rate = {channel_id[TOPIC_TF]: 1 / self.steps[0], channel_id[TOPIC_MARKERS]: 1 / self.steps[1]}.get(s.channel_id, 1.0)
            per_sample += (_MSG_HEADER + s.data.shape[1]) * rate
        self.samples = max(1, int((CHUNK_SIZE if chunk_size is None else chunk_size) // per_sample))
        self.ranges = [(a, min(a + self.samples, n)) for a in range(0, n, self.samples)]
        self.counts = {channel_id[t]: n for t in (TOPIC_CABLES, TOPIC_POSE, TOPIC_TWIST, TOPIC_ACCEL, TOPIC_RIDER)}
        self.counts |= {channel_id[TOPIC_TF]: int(self.itf.size), channel_id[TOPIC_MARKERS]: int(self.imk.size),
                        channel_id[TOPIC_TF_STATIC]: 1, channel_id[TOPIC_SCENE]: 1}
        if bundle.cue is not None:
            self.counts |= {channel_id[TOPIC_CUE_VEHICLE]: n, channel_id[TOPIC_CUE_RIDER]: n}
        try:
            self.context: str | None = fingerprint(
                "track chunks", bundle.rig_doc, self.t_min, self.t_max, list(bundle.cable_names), sorted(self.channel_id.items()),
                self.start_ns, self.zstd_level, self.steps, self.samples, float(self.track.rate_hz),
                bundle.cue is not None)
        except Uncacheable:
            self.context = None  # (never for a rig document: JSON)

    def _streams(self, a: int, b: int, *, latched: bool = True) -> list[Stream]:
        """The messages of samples [a, b), in the order of the streams at an instant (the
        latched ones first, only in the range of the first sample)."""
        ch, rig, w = self.channel_id, self.rig, _window(self.track, a, b)
        t_ns = _ns(w.t) + self.start_ns
        out = []
        if a == 0 and latched:
            t0 = t_ns[:1]
            identity = np.array([[0.0, 0.0, 0.0, 1.0]])
            out += [Stream(ch[TOPIC_TF_STATIC], t0, encode_tf(t0, rider_point(rig)[None], identity, PLATFORM_FRAME, RIDER_FRAME)),
                    Stream(ch[TOPIC_SCENE], t0, encode_marker_arrays(t0, static_markers(rig)))]
        out += [
            Stream(ch[TOPIC_CABLES], t_ns, encode_joint_states(t_ns, list(self.bundle.cable_names), w.lengths, w.speeds, w.tensions), a),
            Stream(ch[TOPIC_POSE], t_ns, encode_pose_stamped(t_ns, w.p, w.q, BASE_FRAME), a),
            Stream(ch[TOPIC_TWIST], t_ns, encode_vector_pair_stamped(t_ns, w.v, w.omega, BASE_FRAME), a),
            Stream(ch[TOPIC_ACCEL], t_ns, encode_vector_pair_stamped(t_ns, w.a, w.alpha, BASE_FRAME), a),
            Stream(ch[TOPIC_RIDER], t_ns, encode_vector3_stamped(t_ns, rider_g(w, rig), RIDER_FRAME), a),
        ]
        # the decimated topics: their samples in [a, b); a message's sequence number is its
        # index in the whole topic
        lo, hi = np.searchsorted(self.itf, [a, b])
        k = self.itf[lo:hi] - a
        if k.size:
            out.append(Stream(ch[TOPIC_TF], t_ns[k], encode_tf(t_ns[k], w.p[k], w.q[k], BASE_FRAME, PLATFORM_FRAME), int(lo)))
        lo, hi = np.searchsorted(self.imk, [a, b])
        k = self.imk[lo:hi] - a
        if k.size:
            out.append(Stream(ch[TOPIC_MARKERS], t_ns[k],
                              encode_marker_arrays(t_ns[k], moving_markers(w, rig, k, self.t_min, self.t_max)), int(lo)))
        cue = self.bundle.cue
        if cue is not None:
            vq = None if cue.vehicle_q is None else cue.vehicle_q[a:b]
            out += [Stream(ch[TOPIC_CUE_VEHICLE], t_ns, encode_imu(t_ns, vq, cue.vehicle_w[a:b], cue.vehicle_f[a:b], RIDER_FRAME), a),
                    Stream(ch[TOPIC_CUE_RIDER], t_ns, encode_imu(t_ns, w.q, cue.rider_w[a:b], cue.rider_f[a:b], RIDER_FRAME), a)]
        return out

    def _inputs(self, a: int, b: int) -> tuple:
        """What a chunk's bytes depend on besides the context (the cache hashes it)."""
        arrays = [getattr(self.track, f)[a:b] for f in TRACK_ARRAYS]
        cue = self.bundle.cue
        if cue is not None:
            arrays += [None if getattr(cue, f) is None else np.asarray(getattr(cue, f))[a:b] for f in CUE_ARRAYS]
        return (self.context, a, b, b == self.n, arrays)

    def make(self, i: int) -> EncodedChunk:
        """Chunk i, encoded and compressed."""
        a, b = self.ranges[i]
        return encode_chunk(self._streams(a, b), self.zstd_level)

    def chunk(self, i: int, cache=None) -> EncodedChunk:
        """Chunk i, from `cache` when it holds it (a `ContentCache`, memory tier)."""
        if cache is None or self.context is None:
            return self.make(i)
        a, b = self.ranges[i]
        # (kept as itself: an EncodedChunk is frozen bytes; a hit is handed out without a copy)
        return cache.memo(STEP, self._inputs(a, b), lambda: self.make(i), shared=True)

    def encoded(self, cache=None, threads: int | None = None) -> Iterator[EncodedChunk]:
        """Every chunk in order, made in `threads` threads a few ahead of the taking (the same
        chunks for any number)."""
        from ..base.parallel import map_ahead, resolve

        return map_ahead(lambda i: self.chunk(i, cache), range(len(self.ranges)), resolve(threads))
