"""The bulk writer's chunks: cut at sample boundaries, never overlapping in time."""

import numpy as np
import pytest

from planner.export.writer import Stream, write_mcap


def chunk_ranges(path_or_bytes) -> list[tuple[int, int, dict[int, list[int]]]]:
    """(message_start_time, message_end_time, {channel: [log times]}) of every chunk, in file
    order, from the summary's chunk indexes and the message index records after each chunk."""
    import io
    import struct

    from mcap.reader import make_reader

    data = path_or_bytes if isinstance(path_or_bytes, bytes) else open(path_or_bytes, "rb").read()
    out = []
    for ci in sorted(make_reader(io.BytesIO(data)).get_summary().chunk_indexes, key=lambda c: c.chunk_start_offset):
        times: dict[int, list[int]] = {}
        for channel, off in ci.message_index_offsets.items():
            opcode, length = struct.unpack_from("<BQ", data, off)
            assert opcode == 0x07  # Message Index
            ch, n = struct.unpack_from("<HI", data, off + 9)
            assert ch == channel
            pairs = np.frombuffer(data, dtype="<u8", count=n // 8, offset=off + 15).reshape(-1, 2)
            times[channel] = pairs[:, 0].astype(np.int64).tolist()
        out.append((ci.message_start_time, ci.message_end_time, times))
    return out


def assert_chunks_cut_at_samples(ranges) -> None:
    for (s0, e0, t0), (s1, e1, t1) in zip(ranges, ranges[1:]):
        assert e0 < s1, f"chunks overlap: [{s0}, {e0}] and [{s1}, {e1}]"
    seen: dict[int, int] = {}
    for i, (s, e, times) in enumerate(ranges):
        for ts in times.values():
            assert all(s <= t <= e for t in ts)
            for t in ts:
                assert seen.setdefault(t, i) == i, f"messages of t = {t} ns are in chunks {seen[t]} and {i}"


def test_small_chunks_never_split_an_instant():
    K = 500
    t = np.arange(K, dtype=np.int64) * 1_000_000
    rows = np.zeros((K, 37), dtype=np.uint8)
    sparse = np.arange(0, K, 7)
    streams = [Stream(1, t, rows), Stream(2, t, rows.copy()), Stream(3, t[sparse], [b"abc"] * sparse.size)]
    data = write_mcap(profile="", library="t", schemas=[], channels=[(f"/c{i}", "raw", 0, {}) for i in (1, 2, 3)],
                      streams=streams, metadata=[], attachments=[], chunk_size=700, threads=1)
    for threads in (2, 3):  # chunks compressed side by side: the same bytes
        assert write_mcap(profile="", library="t", schemas=[], channels=[(f"/c{i}", "raw", 0, {}) for i in (1, 2, 3)],
                          streams=streams, metadata=[], attachments=[], chunk_size=700, threads=threads) == data
    ranges = chunk_ranges(data)
    assert len(ranges) > 20
    assert_chunks_cut_at_samples(ranges)
    assert sum(len(ts) for _, _, times in ranges for ts in times.values()) == 2 * K + sparse.size


@pytest.mark.parametrize("plain", [False, True])
def test_every_message_comes_back_in_time_then_stream_order(plain):
    """Both ways of laying out the records (grouped instants, and one object per message when
    a stream repeats an instant or its rows vary in size) give every message, in order."""
    import io

    from mcap.reader import make_reader

    rng = np.random.default_rng(5)
    K = 300
    t = np.arange(K, dtype=np.int64) * 1_000_000
    sparse = np.sort(rng.choice(K, 40, replace=False))
    streams = [Stream(1, t[:1], rng.integers(0, 255, (1, 9), dtype=np.uint8)),
               Stream(2, t, rng.integers(0, 255, (K, 21), dtype=np.uint8)),
               Stream(3, t, rng.integers(0, 255, (K, 5), dtype=np.uint8)),
               Stream(4, t[sparse], [bytes(rng.integers(0, 255, 7, dtype=np.uint8)) for _ in sparse])]
    if plain:
        streams.append(Stream(5, np.repeat(t[::50], 2), [bytes([i]) * (1 + i % 3) for i in range(2 * len(t[::50]))]))
    data = write_mcap(profile="", library="t", schemas=[], channels=[(f"/c{i}", "raw", 0, {}) for i in range(1, len(streams) + 1)],
                      streams=streams, metadata=[], attachments=[], chunk_size=2000)
    expect = sorted(((int(tt), j, bytes(d)) for j, s in enumerate(streams) for tt, d in zip(s.log_time, s.data)),
                    key=lambda e: (e[0], e[1]))
    got = [(m.log_time, m.channel_id - 1, m.data) for _, _, m in make_reader(io.BytesIO(data)).iter_messages(log_time_order=False)]
    assert got == expect
    assert_chunks_cut_at_samples(chunk_ranges(data))


def test_crc32_combine_is_zlibs():
    import os
    import random
    import zlib

    from planner.export.writer import crc32_combine

    rnd = random.Random(4)
    for _ in range(200):
        a, b = os.urandom(rnd.randrange(0, 2000)), os.urandom(rnd.choice([0, 1, 7, rnd.randrange(0, 70000)]))
        assert crc32_combine(zlib.crc32(a), zlib.crc32(b), len(b)) == zlib.crc32(a + b)


def test_an_encoded_chunk_is_the_mcap_librarys_chunk_record_and_its_indexes():
    """Written by hand (position-independent bytes): the same as the mcap library's records."""
    import zlib

    from mcap.data_stream import RecordBuilder
    from mcap.records import Chunk, MessageIndex

    from planner.export.writer import chunk_record, encode_chunk

    t = np.arange(50, dtype=np.int64) * 1000 + 7
    streams = [Stream(3, t, np.arange(50 * 11, dtype=np.uint8).reshape(50, 11), first_seq=100), Stream(1, t[::4], [b"xy"] * 13, 5)]
    c = encode_chunk(streams)
    rb = RecordBuilder()
    Chunk(message_start_time=7, message_end_time=49007, uncompressed_size=c.uncompressed_size, uncompressed_crc=c.uncompressed_crc,
          compression="zstd", data=c.compressed).write(rb)
    assert rb.end() == chunk_record(c) + c.compressed
    import zstandard

    body = zstandard.ZstdDecompressor().decompress(c.compressed, max_output_size=c.uncompressed_size)
    assert len(body) == c.uncompressed_size and zlib.crc32(body) == c.uncompressed_crc
    # message indexes: channels in stream order, offsets into the body
    offsets, pos = {3: [], 1: []}, 0
    while pos < len(body):
        length, channel = int.from_bytes(body[pos + 1 : pos + 9], "little"), int.from_bytes(body[pos + 9 : pos + 11], "little")
        offsets[channel].append((int.from_bytes(body[pos + 15 : pos + 23], "little"), pos))
        pos += 9 + length
    for cid in (3, 1):
        MessageIndex(channel_id=cid, records=offsets[cid]).write(rb)
    assert rb.end() == c.index
    assert c.counts == ((3, 50), (1, 13)) and c.index_lengths == (15 + 16 * 50, 15 + 16 * 13)
    assert c.crc == zlib.crc32(chunk_record(c) + c.compressed + c.index)
    assert (c.start_time, c.end_time) == (7, 49007)


def test_an_encoded_chunk_holds_no_more_memory_than_its_bytes():
    """zstandard's result keeps a buffer of the bound of the compressed size (about the body's):
    a chunk kept in a cache, or in a file's parts, holds a copy of its exact size."""
    import tracemalloc

    from planner.export.writer import encode_chunk

    K = 20000
    rows = np.zeros((K, 100), dtype=np.uint8)  # 2.6 MB of records that compress to little
    tracemalloc.start()
    try:
        c = encode_chunk([Stream(1, np.arange(K, dtype=np.int64), rows)])
        held = tracemalloc.get_traced_memory()[0]
    finally:
        tracemalloc.stop()
    assert c.uncompressed_size > 2_500_000 and held < len(c.compressed) + len(c.index) + 100_000
