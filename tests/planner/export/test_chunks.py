"""A track file's chunks (issue 17): fixed sample ranges, reused from a cache without encoding."""

from __future__ import annotations

import dataclasses
import io

import numpy as np
import pytest

import planner.export.chunks as chunks_mod
from planner.base.cache import ContentCache
from planner.export import bundle_mcap_bytes, write_bundle
from planner.export.chunks import TrackChunks
from planner.export.track_file import TOPICS
from planner.model.bundle import CueTrack
from tests.planner.export.test_writer import assert_chunks_cut_at_samples, chunk_ranges


@pytest.fixture
def small_chunks(monkeypatch):
    """Chunks of 64 KiB of records: a sample ride has dozens."""
    import planner.export.track_file as track_file

    monkeypatch.setattr(track_file, "CHUNK_SIZE", 64 * 1024)


@pytest.fixture(scope="module")
def bundle(compiled_rides):
    b = compiled_rides["car_chicane"].bundle
    assert b.track.n_samples > 2000
    return b


def _edited(bundle, at: int, n: int = 5, **more):
    """The bundle with samples [at, at + n) of the track moved (the export does not re-verify)."""
    tr = bundle.track
    p, tensions = tr.p.copy(), tr.tensions.copy()
    p[at : at + n, 0] += 1e-3
    tensions[at : at + n] += 1.0
    return dataclasses.replace(bundle, track=tr.replace(p=p, tensions=tensions, **more))


def _cued(bundle):
    rng = np.random.default_rng(3)
    K = bundle.track.n_samples
    cue = CueTrack(vehicle_f=rng.normal(size=(K, 3)), vehicle_w=rng.normal(size=(K, 3)), vehicle_q=None,
                   rider_f=rng.normal(size=(K, 3)), rider_w=rng.normal(size=(K, 3)), method="test", params={"a": 1},
                   scorecard={"score": 0.5})
    return dataclasses.replace(bundle, cue=cue)


def _whole_streams(bundle, start_ns: int = 0) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Every topic's messages encoded from the whole track at once (what the files carried before
    chunks were made per range): topic → (log times, rows)."""
    from planner.export import ros_msgs as m
    from planner.export import track_file as tf
    from planner.export.scene import BASE_FRAME, PLATFORM_FRAME, RIDER_FRAME, moving_markers, rider_g, rider_point, static_markers

    track, rig = bundle.track, tf._rig(bundle.rig_doc)
    t_ns = tf._ns(track.t) + start_ns
    t0 = t_ns[:1]
    itf, imk = tf._decimate(track, tf.TF_RATE_HZ), tf._decimate(track, tf.MARKER_RATE_HZ)
    lim = bundle.limits
    out = {
        tf.TOPIC_TF_STATIC: (t0, m.encode_tf(t0, rider_point(rig)[None], np.array([[0.0, 0.0, 0.0, 1.0]]), PLATFORM_FRAME, RIDER_FRAME)),
        tf.TOPIC_SCENE: (t0, m.encode_marker_arrays(t0, static_markers(rig))),
        tf.TOPIC_CABLES: (t_ns, m.encode_joint_states(t_ns, list(bundle.cable_names), track.lengths, track.speeds, track.tensions)),
        tf.TOPIC_POSE: (t_ns, m.encode_pose_stamped(t_ns, track.p, track.q, BASE_FRAME)),
        tf.TOPIC_TWIST: (t_ns, m.encode_vector_pair_stamped(t_ns, track.v, track.omega, BASE_FRAME)),
        tf.TOPIC_ACCEL: (t_ns, m.encode_vector_pair_stamped(t_ns, track.a, track.alpha, BASE_FRAME)),
        tf.TOPIC_RIDER: (t_ns, m.encode_vector3_stamped(t_ns, rider_g(track, rig), RIDER_FRAME)),
        tf.TOPIC_TF: (t_ns[itf], m.encode_tf(t_ns[itf], track.p[itf], track.q[itf], BASE_FRAME, PLATFORM_FRAME)),
        tf.TOPIC_MARKERS: (t_ns[imk], m.encode_marker_arrays(
            t_ns[imk], moving_markers(track, rig, imk, lim["tension_min_N"], lim["tension_max_N"]))),
    }
    if bundle.cue is not None:
        c = bundle.cue
        out[tf.TOPIC_CUE_VEHICLE] = (t_ns, m.encode_imu(t_ns, c.vehicle_q, c.vehicle_w, c.vehicle_f, RIDER_FRAME))
        out[tf.TOPIC_CUE_RIDER] = (t_ns, m.encode_imu(t_ns, track.q, c.rider_w, c.rider_f, RIDER_FRAME))
    return out


def _messages(data: bytes) -> dict[str, list[tuple[int, int, bytes]]]:
    """topic → [(log time, sequence, data)] in file order, every CRC checked (chunks, data section)."""
    from mcap.records import Channel, DataEnd, Message
    from mcap.stream_reader import StreamReader

    topic, out, ended = {}, {}, False
    for rec in StreamReader(io.BytesIO(data), validate_crcs=True).records:
        if isinstance(rec, Channel):
            topic[rec.id] = rec.topic
        elif isinstance(rec, Message):
            out.setdefault(topic[rec.channel_id], []).append((rec.log_time, rec.sequence, rec.data))
        elif isinstance(rec, DataEnd):
            ended = rec.data_section_crc != 0
    assert ended  # (the data section CRC is written, and the reader checked it)
    return out


@pytest.mark.parametrize("cued", [False, True])
def test_chunks_carry_the_messages_of_the_whole_track(small_chunks, bundle, cued):
    """Made range by range, the messages are those of the whole track encoded at once: the same
    data, log times and sequence numbers (a decimated topic's numbers run on across chunks)."""
    b = _cued(bundle) if cued else bundle
    data = bundle_mcap_bytes(b, start_time_ns=5_000_000_000)
    got = _messages(data)
    want = _whole_streams(b, 5_000_000_000)
    assert set(got) == set(want)
    for topic, (t, rows) in want.items():
        assert [(tt, s) for tt, s, _ in got[topic]] == [(int(x), k) for k, x in enumerate(t)], topic
        assert all(d == bytes(r) for (_, _, d), r in zip(got[topic], rows)), topic
    ranges = chunk_ranges(data)
    assert len(ranges) > 10
    assert_chunks_cut_at_samples(ranges)
    from mcap.reader import make_reader

    stats = make_reader(io.BytesIO(data)).get_summary().statistics
    assert stats.message_count == sum(len(t) for t, _ in want.values())
    assert stats.chunk_count == len(ranges)


def test_a_cached_export_after_an_edit_is_the_cold_one_and_encodes_only_what_changed(small_chunks, bundle, monkeypatch):
    made = []
    real_make = TrackChunks.make
    monkeypatch.setattr(TrackChunks, "make", lambda self, i: made.append(self.ranges[i]) or real_make(self, i))
    cache = ContentCache()
    cold = bundle_mcap_bytes(bundle)
    n_chunks = len(made)
    assert n_chunks > 10
    assert bundle_mcap_bytes(bundle, cache=cache) == cold
    assert len(made) == 2 * n_chunks and cache.stats()["misses"] == n_chunks

    made.clear()
    before = cache.stats()
    assert bundle_mcap_bytes(bundle, cache=cache) == cold  # unchanged: every chunk from the cache, nothing encoded
    assert made == [] and cache.stats()["hits"] - before["hits"] == n_chunks

    mid = bundle.track.n_samples // 2
    edit = _edited(bundle, mid)
    cold_edit = bundle_mcap_bytes(edit)
    assert cold_edit != cold
    made.clear()
    before = cache.stats()
    assert bundle_mcap_bytes(edit, cache=cache) == cold_edit
    after = cache.stats()
    # only the chunk(s) of the edited samples are made again
    assert made and all(a < mid + 5 and b > mid for a, b in made) and len(made) <= 2
    assert after["misses"] - before["misses"] == len(made) and after["hits"] - before["hits"] == n_chunks - len(made)
    assert bundle_mcap_bytes(edit, cache=cache) == cold_edit


def test_an_edit_that_changes_the_track_length_gives_the_cold_bytes(small_chunks, bundle):
    cache = ContentCache()
    assert bundle_mcap_bytes(bundle, cache=cache) == bundle_mcap_bytes(bundle)
    tr = bundle.track
    for n in (tr.n_samples - 37, tr.n_samples - 1, tr.n_samples + 55):
        if n <= tr.n_samples:
            short = tr.replace(**{f: getattr(tr, f)[:n] for f in ("t", "p", "q", "v", "omega", "a", "alpha", "lengths", "speeds",
                                                                  "accels", "jerks", "tensions")})
        else:  # held at the last sample for longer
            extra = n - tr.n_samples
            short = tr.replace(t=np.concatenate([tr.t, tr.t[-1] + np.arange(1, extra + 1) / tr.rate_hz]),
                               **{f: np.concatenate([getattr(tr, f), np.repeat(getattr(tr, f)[-1:], extra, axis=0)])
                                  for f in ("p", "q", "v", "omega", "a", "alpha", "lengths", "speeds", "accels", "jerks", "tensions")})
        b = dataclasses.replace(bundle, track=short)
        before = cache.stats()
        warm = bundle_mcap_bytes(b, cache=cache)
        assert warm == bundle_mcap_bytes(b), n
        assert cache.stats()["hits"] > before["hits"]  # the chunks before the end are reused
        got = _messages(warm)
        assert len(got["/vss/cables"]) == n
        assert got["/tf"][-1][0] == got["/vss/markers"][-1][0] == got["/vss/cables"][-1][0]  # the last sample, always


def test_threads_and_caches_give_the_same_bytes(small_chunks, bundle, tmp_path):
    cold = bundle_mcap_bytes(bundle, threads=1)
    cache = ContentCache()
    for threads in (2, 3):
        assert bundle_mcap_bytes(bundle, threads=threads) == cold
        assert bundle_mcap_bytes(bundle, threads=threads, cache=cache) == cold
    assert write_bundle(bundle, tmp_path / "t.mcap", threads=3, cache=cache).read_bytes() == cold
    edit = _edited(bundle, 100)
    assert write_bundle(edit, tmp_path / "e.mcap", threads=2, cache=cache).read_bytes() == bundle_mcap_bytes(edit, threads=1)


def test_the_key_holds_what_the_chunks_share(small_chunks, bundle):
    """A start time, a zstd level, other tension limits or another rig are other chunks."""
    cache = ContentCache()
    bundle_mcap_bytes(bundle, cache=cache)
    base = cache.stats()["misses"]
    limits = dict(bundle.limits, tension_max_N=bundle.limits["tension_max_N"] + 1.0)
    for other, kw in ((bundle, {"start_time_ns": 1}), (dataclasses.replace(bundle, limits=limits), {})):
        before = cache.stats()
        assert bundle_mcap_bytes(other, cache=cache, **kw) == bundle_mcap_bytes(other, **kw)
        assert cache.stats()["hits"] == before["hits"] and cache.stats()["misses"] > before["misses"]
    assert base > 0
    ch = {t: i + 1 for i, (t, _) in enumerate(TOPICS)}
    one, two = TrackChunks(bundle, 0, ch), TrackChunks(bundle, 0, ch, zstd_level=3)
    assert one.context != two.context and one.ranges == two.ranges


def test_rosbags_reads_a_file_of_reused_chunks(small_chunks, bundle, tmp_path):
    from rosbags.highlevel import AnyReader
    from rosbags.typesys import Stores, get_typestore

    cache = ContentCache()
    bundle_mcap_bytes(bundle, cache=cache)
    edit = _edited(bundle, bundle.track.n_samples // 3)
    path = write_bundle(edit, tmp_path / "reused.mcap", cache=cache)
    store = get_typestore(Stores.ROS2_JAZZY)
    counts: dict[str, int] = {}
    with AnyReader([path], default_typestore=store) as reader:
        for conn, _, raw in reader.messages():
            msg = reader.deserialize(raw, conn.msgtype)
            counts[conn.topic] = counts.get(conn.topic, 0) + 1
            if conn.topic == "/vss/cables" and counts[conn.topic] == edit.track.n_samples // 3 + 1:
                np.testing.assert_array_equal(msg.effort, edit.track.tensions[edit.track.n_samples // 3])
    assert counts["/vss/cables"] == edit.track.n_samples and counts["/vss/scene"] == 1


@pytest.mark.parametrize("size", [64 * 1024, 1024 * 1024])
def test_chunk_lengths_follow_the_sample_width(bundle, size):
    """About `chunk_size` bytes of records per chunk (fixed sample ranges), the last one the rest."""
    c = TrackChunks(bundle, 0, {t: i + 1 for i, (t, _) in enumerate(TOPICS)}, chunk_size=size)
    assert c.ranges[0] == (0, c.samples) and c.ranges[-1][1] == bundle.track.n_samples
    assert all(b - a == c.samples for a, b in c.ranges[:-1]) and len(c.ranges) >= 2
    sizes = [c.make(i).uncompressed_size for i in range(1, len(c.ranges) - 1)]  # (the first holds the latched scene too)
    assert all(0.9 * size < s < 1.05 * size for s in sizes), sizes


def test_a_chunk_without_a_cache_key_is_made(bundle, monkeypatch):
    """A bundle whose chunks have no content key (never for JSON documents) is exported uncached."""
    monkeypatch.setattr(chunks_mod, "STEP", chunks_mod.STEP)
    c = TrackChunks(bundle, 0, {t: i + 1 for i, (t, _) in enumerate(TOPICS)})
    c.context = None
    cache = ContentCache()
    assert c.chunk(0, cache) == c.make(0) and cache.stats()["entries"] == 0
