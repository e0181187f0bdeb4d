"""A bulk, deterministic MCAP writer for tracks (hundreds of thousands of small messages).

`mcap.writer.Writer.add_message` costs ~10 µs a message in Python; a 180 s track at 1 kHz has
~750k of them. Here the message records are built with numpy for whole streams at once and
cut into chunks at sample boundaries (all messages of one instant in one chunk: chunks never
overlap in time); every other record (header, schemas, channels, chunk indexes, statistics,
metadata, attachments, summary, footer) is written with the `mcap` library's own record
classes, in the same layout as its Writer. CRCs: chunk, attachment, data section and summary.
Checked in the tests by two independent readers (rosbags and Foxglove's @mcap/core).

A chunk is an `EncodedChunk`: its compressed records, its message index records (their
offsets are into the chunk's own records) and the CRC of both as written. Nothing in it
depends on where in the file it goes, so a chunk can be made once and written into any file
(`write_chunks`; `planner.export.chunks` keeps a track's chunks in a cache by the samples they
hold). The data section's CRC is combined from the chunks' CRCs (`crc32_combine`), not
computed again over their bytes.
"""

from __future__ import annotations

import struct
import zlib
from dataclasses import dataclass, replace
from typing import BinaryIO

import numpy as np

from .records import _MSG_HEADER, Stream, _Records  # noqa: F401 (_MSG_HEADER, Stream: the writer's names)

MAGIC = struct.pack("<8B", 137, 77, 67, 65, 80, 48, 13, 10)


@dataclass(frozen=True)
class EncodedChunk:
    """One chunk as written, independent of its place in the file: the Chunk record's fields,
    its message index records (concatenated, channels in stream order; `index_lengths` and
    `counts` per channel in that order) and `crc`, the CRC-32 of the chunk record followed by
    those message index records (`chunk_record(c) + c.compressed + c.index`: what goes into
    the file)."""

    compressed: bytes
    uncompressed_crc: int
    uncompressed_size: int
    start_time: int
    end_time: int
    counts: tuple[tuple[int, int], ...]  # (channel id, messages)
    index: bytes
    index_lengths: tuple[int, ...]
    crc: int

    @property
    def nbytes(self) -> int:
        """About the memory it takes (a cache's accounting)."""
        return len(self.compressed) + len(self.index) + 64 * (len(self.counts) + 4)


_CRC_POLY = 0xEDB88320  # reflected


def _multmodp(a: int, b: int) -> int:
    """a·b modulo the CRC-32 polynomial (reflected bit order, as zlib's multmodp)."""
    m, p = 1 << 31, 0
    while True:
        if a & m:
            p ^= b
            if not a & (m - 1):
                return p
        m >>= 1
        b = (b >> 1) ^ _CRC_POLY if b & 1 else b >> 1


def _x2n_table() -> list[int]:
    t, p = [], 1 << 30  # x¹
    for _ in range(32):
        t.append(p)
        p = _multmodp(p, p)
    return t


_X2N = _x2n_table()


def crc32_combine(crc1: int, crc2: int, len2: int) -> int:
    """The CRC-32 of A + B from crc1 = crc32(A), crc2 = crc32(B) and len(B) (zlib's
    crc32_combine): zlib.crc32(a + b) == crc32_combine(zlib.crc32(a), zlib.crc32(b), len(b))."""
    p, k, n = 1 << 31, 3, len2  # x⁰; x^(8·len2) by squarings
    while n:
        if n & 1:
            p = _multmodp(_X2N[k & 31], p)
        n >>= 1
        k += 1
    return _multmodp(p, crc1) ^ crc2


def chunk_record(c: EncodedChunk) -> bytes:
    """The Chunk record of `c` without its compressed records (which follow it)."""
    return struct.pack("<BQQQQII4sQ", 0x06, 8 + 8 + 8 + 4 + 4 + 4 + 8 + len(c.compressed), c.start_time, c.end_time,
                       c.uncompressed_size, c.uncompressed_crc, 4, b"zstd", len(c.compressed))


def encoded_chunk(body: bytes, log_time: np.ndarray, channel: np.ndarray, offset: np.ndarray, channel_order: list[int],
                  zstd_level: int = 1) -> EncodedChunk:
    """The chunk of the message records `body` (in time order; message k at `offset[k]`
    with `log_time[k]` on channel `channel[k]`): compressed, and its message indexes, the
    channels in `channel_order`."""
    import zstandard

    # (a copy of exactly its size: zstandard's result keeps the buffer of the compressed
    # size's bound, about the body's size, and a chunk may be kept in a cache or a file's parts)
    comp = memoryview(zstandard.ZstdCompressor(level=zstd_level).compress(body)).tobytes()
    body_crc, size = zlib.crc32(body), len(body)
    present = set(np.unique(channel).tolist())
    counts, parts = [], []
    for cid in (c for c in channel_order if c in present):
        sel = channel == cid
        pairs = np.empty((int(sel.sum()), 2), dtype="<u8")
        pairs[:, 0] = log_time[sel]
        pairs[:, 1] = offset[sel]
        parts.append(struct.pack("<BQHI", 0x07, 2 + 4 + pairs.nbytes, cid, pairs.nbytes) + pairs.tobytes())
        counts.append((cid, int(pairs.shape[0])))
    index = b"".join(parts)
    c = EncodedChunk(compressed=comp, uncompressed_crc=body_crc, uncompressed_size=size, start_time=int(log_time.min()),
                     end_time=int(log_time.max()), counts=tuple(counts), index=index,
                     index_lengths=tuple(len(p) for p in parts), crc=0)
    crc = zlib.crc32(index, zlib.crc32(comp, zlib.crc32(chunk_record(c))))
    return replace(c, crc=crc)


def encode_chunk(streams: list[Stream], zstd_level: int = 1) -> EncodedChunk:
    """One chunk of all messages of `streams` (time order, stable by stream order at ties)."""
    streams = [s for s in streams if len(s.log_time)]
    times = np.concatenate([s.log_time for s in streams]).astype(np.int64)
    which = np.concatenate([np.full(len(s.log_time), j) for j, s in enumerate(streams)])
    order = np.lexsort((which, times))
    t_sorted = times[order]
    recs = _Records(streams, which, order, t_sorted)
    ch = np.array([s.channel_id for s in streams])[which[order]]
    offs = np.concatenate([[0], recs.ends[:-1]]).astype(np.int64)
    return encoded_chunk(recs.body(0, len(order)), t_sorted, ch, offs, [s.channel_id for s in streams], zstd_level)


def write_mcap(
    *,
    profile: str,
    library: str,
    schemas: list[tuple[str, str, bytes]],
    channels: list[tuple[str, str, int, dict[str, str]]],
    streams: list[Stream],
    metadata: list[tuple[str, dict[str, str]]],
    attachments: list[tuple[str, str, bytes]],
    chunk_size: int = 4 * 1024 * 1024,
    zstd_level: int = 1,
    threads: int | None = None,
    out: BinaryIO | None = None,
) -> bytes | None:
    """Streams of messages as MCAP (see `write_chunks`), cut into chunks of about `chunk_size`
    bytes of records at instants. Chunks are compressed in `threads` threads (default:
    `planner.base.parallel.default_threads()`); the bytes are the same for any number. (A
    track's chunks are reused by the samples they hold: `planner.export.chunks`.)"""
    from ..base.parallel import map_ahead, resolve

    threads = resolve(threads)
    # ---- messages: one time-ordered sequence of records (stable by stream order at ties)
    streams = list(streams)
    n = sum(len(s.log_time) for s in streams)
    if n:
        times = np.concatenate([s.log_time for s in streams]).astype(np.int64)
        which = np.concatenate([np.full(len(s.log_time), j) for j, s in enumerate(streams)])
        order = np.lexsort((which, times))
        t_sorted = times[order]
        recs = _Records(streams, which, order, t_sorted)
        ends = recs.ends
        ch_sorted = np.array([s.channel_id for s in streams])[which[order]]
    bounds = []  # (start, stop) sorted positions of each chunk
    start = 0
    while start < n:
        base = ends[start - 1] if start else 0
        stop = int(np.searchsorted(ends, base + chunk_size, side="right"))
        stop = max(stop, start + 1)
        # cut at a sample boundary: every message of one instant in one chunk, so no two
        # chunks share a time ([start, end] ranges are disjoint, in time order)
        stop = int(np.searchsorted(t_sorted, t_sorted[stop - 1], side="right"))
        bounds.append((start, stop))
        start = stop
    channel_order = list(dict.fromkeys(s.channel_id for s in streams))

    def encoded(bound: tuple[int, int]) -> EncodedChunk:
        a, b = bound
        base = ends[a - 1] if a else 0
        offs = np.concatenate([[0], ends[a : b - 1] - base]).astype(np.int64)
        return encoded_chunk(recs.body(a, b), t_sorted[a:b], ch_sorted[a:b], offs, channel_order, zstd_level)

    # chunks are compressed independently (side by side in threads: zstd and crc32 release the
    # GIL), a few ahead of the writing, and written in order: the same bytes for any number
    return write_chunks(profile=profile, library=library, schemas=schemas, channels=channels,
                        chunks=map_ahead(encoded, bounds, threads), metadata=metadata, attachments=attachments,
                        channel_counts={s.channel_id: len(s.log_time) for s in streams}, out=out)


def write_chunks(
    *,
    profile: str,
    library: str,
    schemas: list[tuple[str, str, bytes]],
    channels: list[tuple[str, str, int, dict[str, str]]],
    chunks,
    metadata: list[tuple[str, dict[str, str]]],
    attachments: list[tuple[str, str, bytes]],
    channel_counts: dict[int, int] | None = None,
    out: BinaryIO | None = None,
) -> bytes | None:
    """The whole file of the `EncodedChunk`s `chunks` (an iterable, in time order, taken one at
    a time) as bytes, or written to the binary file `out` from its current position (then None:
    the file is never held in memory). Schema ids and channel ids are 1-based in list order.
    The statistics count every channel of `channel_counts` (its keys, in that order; default:
    the channels of the chunks in the order they appear) with the messages of the chunks."""
    from mcap.data_stream import RecordBuilder
    from mcap.opcode import Opcode
    from mcap.records import (
        Attachment,
        AttachmentIndex,
        Channel,
        ChunkIndex,
        DataEnd,
        Footer,
        Header,
        Metadata,
        MetadataIndex,
        Schema,
        Statistics,
        SummaryOffset,
    )

    as_bytes = out is None
    out = _Counting(out)
    rb = RecordBuilder()
    crc = zlib.crc32(MAGIC)
    out.write(MAGIC)

    def flush():
        nonlocal crc
        data = rb.end()
        crc = zlib.crc32(data, crc)
        out.write(data)

    Header(profile=profile, library=library).write(rb)
    schema_recs = [Schema(id=i + 1, name=n, encoding=e, data=d) for i, (n, e, d) in enumerate(schemas)]
    chan_recs = [Channel(id=i + 1, topic=t, message_encoding=e, schema_id=s, metadata=m) for i, (t, e, s, m) in enumerate(channels)]
    for r in schema_recs + chan_recs:
        r.write(rb)
    flush()

    counts: dict[int, int] = {cid: 0 for cid in channel_counts} if channel_counts is not None else {}
    chunk_indexes = []
    t_min = t_max = None
    for c in chunks:
        chunk_start = out.tell()
        head = chunk_record(c)
        out.write(head)
        out.write(c.compressed)
        chunk_len = len(head) + len(c.compressed)
        out.write(c.index)
        crc = crc32_combine(crc, c.crc, chunk_len + len(c.index))
        mi_offsets, pos = {}, chunk_start + chunk_len
        for (cid, k), length in zip(c.counts, c.index_lengths):
            mi_offsets[cid] = pos
            pos += length
            counts[cid] = counts.get(cid, 0) + k
        t_min = c.start_time if t_min is None else min(t_min, c.start_time)
        t_max = c.end_time if t_max is None else max(t_max, c.end_time)
        chunk_indexes.append(ChunkIndex(message_start_time=c.start_time, message_end_time=c.end_time,
                                        chunk_start_offset=chunk_start, chunk_length=chunk_len, message_index_offsets=mi_offsets,
                                        message_index_length=len(c.index), compression="zstd", compressed_size=len(c.compressed),
                                        uncompressed_size=c.uncompressed_size))
    if channel_counts is not None and counts != {cid: int(k) for cid, k in channel_counts.items()}:
        raise AssertionError(f"the chunks hold {counts} messages per channel, not {channel_counts}")

    meta_idx = []
    for name, md in metadata:
        off = out.tell()
        Metadata(name=name, metadata=md).write(rb)
        meta_idx.append(MetadataIndex(offset=off, length=rb.count, name=name))
        flush()
    att_idx = []
    for name, media, data in attachments:
        off = out.tell()
        Attachment(log_time=0, create_time=0, name=name, media_type=media, data=data).write(rb)
        att_idx.append(AttachmentIndex(offset=off, length=rb.count, log_time=0, create_time=0, data_size=len(data), name=name, media_type=media))
        flush()
    DataEnd(data_section_crc=crc).write(rb)
    out.write(rb.end())

    # ---- summary
    summary_start = out.tell()
    sb = RecordBuilder()
    offsets = []

    def group(opcode, recs):
        g = sb.count
        for r in recs:
            r.write(sb)
        offsets.append(SummaryOffset(group_opcode=opcode, group_start=summary_start + g, group_length=sb.count - g))

    group(Opcode.SCHEMA, schema_recs)
    group(Opcode.CHANNEL, chan_recs)
    stats = Statistics(message_count=sum(counts.values()), schema_count=len(schema_recs), channel_count=len(chan_recs),
                       attachment_count=len(attachments), metadata_count=len(metadata), chunk_count=len(chunk_indexes),
                       message_start_time=t_min or 0, message_end_time=t_max or 0, channel_message_counts=counts)
    group(Opcode.STATISTICS, [stats])
    group(Opcode.CHUNK_INDEX, chunk_indexes)
    group(Opcode.ATTACHMENT_INDEX, att_idx)
    group(Opcode.METADATA_INDEX, meta_idx)
    summary_offset_start = summary_start + sb.count
    for o in offsets:
        o.write(sb)
    summary = sb.end()
    scrc = zlib.crc32(summary)
    scrc = zlib.crc32(struct.pack("<BQQQ", int(Opcode.FOOTER), 8 + 8 + 4, summary_start, summary_offset_start), scrc)
    out.write(summary)
    fb = RecordBuilder()
    Footer(summary_start=summary_start, summary_offset_start=summary_offset_start, summary_crc=scrc).write(fb)
    out.write(fb.end())
    out.write(MAGIC)
    return out.getvalue() if as_bytes else None


class _Counting:
    """Writes with `tell` counted from where writing began (offsets in the file are from its
    start: the file is written from position 0): to a binary file, or (None) kept as a list of
    the objects written, joined only by `getvalue`."""

    def __init__(self, f: BinaryIO | None = None):
        self._f, self._pos = f, 0
        self._parts: list[bytes] = []

    def write(self, data) -> int:
        if self._f is None:
            self._parts.append(data)
        else:
            self._f.write(data)
        self._pos += len(data)
        return len(data)

    def tell(self) -> int:
        return self._pos

    def getvalue(self) -> bytes:
        return b"".join(self._parts)
