"""A bulk, deterministic MCAP writer for tracks (hundreds of thousands of small messages).

`mcap.writer.Writer.add_message` costs ~10 µs a message in Python; a 180 s track at 1 kHz has
~750k of them. Here the message records are built with numpy for whole streams at once and
cut into chunks at sample boundaries (all messages of one instant in one chunk: chunks never
overlap in time); every other record (header, schemas, channels, chunk, indexes, statistics,
metadata, attachments, summary, footer) is written with the `mcap` library's own record
classes, in the same layout as its Writer. CRCs: chunk, attachment, data section and summary.
Checked in the tests by two independent readers (rosbags and Foxglove's @mcap/core).
"""

from __future__ import annotations

import io
import struct
import zlib
from dataclasses import dataclass
from typing import BinaryIO

import numpy as np

MAGIC = struct.pack("<8B", 137, 77, 67, 65, 80, 48, 13, 10)
_MSG_HEADER = 1 + 8 + 2 + 4 + 8 + 8  # opcode, record length, channel, sequence, log, publish


@dataclass
class Stream:
    """Messages of one channel, in time order: fixed-size rows (K, n) uint8 or a list of bytes."""

    channel_id: int
    log_time: np.ndarray  # (K,) int64 ns
    data: np.ndarray | list[bytes]


def _records_fixed(s: Stream, idx: np.ndarray | None = None) -> np.ndarray:
    """(len(idx), 31 + n) uint8 message records of rows `idx` (default all) of a fixed-size
    stream (a row's sequence number is its index in the stream)."""
    idx = np.arange(s.data.shape[0]) if idx is None else idx
    K, n = idx.size, s.data.shape[1]
    rec = np.empty((K, _MSG_HEADER + n), dtype=np.uint8)
    rec[:, 0] = 0x05
    rec[:, 1:9] = np.frombuffer(struct.pack("<Q", 2 + 4 + 8 + 8 + n), dtype=np.uint8)
    rec[:, 9:11] = np.frombuffer(struct.pack("<H", s.channel_id), dtype=np.uint8)
    rec[:, 11:15] = idx.astype("<u4").view(np.uint8).reshape(K, 4)
    t = np.ascontiguousarray(s.log_time[idx], dtype="<u8").view(np.uint8).reshape(K, 8)
    rec[:, 15:23] = t
    rec[:, 23:31] = t
    rec[:, 31:] = s.data[idx]
    return rec


class _Part:
    """One stream's message records, rows of one size: built on demand from a fixed-size
    stream (no copy of the whole stream), or kept as an array of whole records."""

    def __init__(self, stream: Stream | None = None, records: np.ndarray | None = None):
        self.stream, self.records = stream, records
        self.size = records.shape[0] if records is not None else stream.data.shape[0]
        self.width = records.shape[1] if records is not None else _MSG_HEADER + stream.data.shape[1]

    def rows(self, idx: np.ndarray) -> np.ndarray:
        return self.records[idx] if self.records is not None else _records_fixed(self.stream, idx)


class _Records:
    """The message records of all streams in time order, without a Python object per message
    and without a copy of all records at once.

    Messages are sorted by (time, stream). An instant's records are the rows of the streams
    present at it, in stream order. A chunk's instants with the same set of streams (the
    full-rate streams alone, or with /tf, ...) are built as one 2-D array, the streams' rows
    side by side; the chunk's body is then a few slices of those arrays: a handful per sparse
    message, not one per message. Streams with two messages at one instant or rows of varying
    size take the plain path (one bytes object per message)."""

    def __init__(self, streams: list[Stream], which: np.ndarray, order: np.ndarray, t_sorted: np.ndarray):
        parts: list = []
        for s in streams:
            if isinstance(s.data, np.ndarray):
                parts.append(_Part(stream=s))
            else:
                rows = _as_rows([_record_var(s.channel_id, i, int(t), d) for i, (t, d) in enumerate(zip(s.log_time.tolist(), s.data))])
                parts.append(_Part(records=rows) if isinstance(rows, np.ndarray) else rows)
        sizes = np.concatenate([np.full(p.size, p.width, dtype=np.int64) if isinstance(p, _Part)
                                else np.array([len(r) for r in p], dtype=np.int64) for p in parts])
        self.ends = np.cumsum(sizes[order])  # end of each sorted record in the sorted sequence
        w = which[order]
        self.inst = np.concatenate([[0], np.cumsum(np.diff(t_sorted) != 0)]).astype(np.int64) if len(order) else np.zeros(0, np.int64)
        unique_per_stream = all(isinstance(p, _Part) for p in parts) and len(parts) < 63 and all(
            np.all(np.diff(t_sorted[w == j]) > 0) for j in range(len(parts)))
        if not unique_per_stream:
            self.rows = [list(map(bytes, p.rows(np.arange(p.size)))) if isinstance(p, _Part) else p for p in parts]
            self.which, self.index = w.tolist(), np.concatenate([np.arange(len(p)) for p in self.rows])[order].tolist()
            self.sig = None
            return
        n_inst = int(self.inst[-1]) + 1 if len(order) else 0
        firsts = np.flatnonzero(np.diff(self.inst, prepend=-1))
        # which streams have a message at each instant (a bit per stream), and at which row
        self.sig = np.bitwise_or.reduceat(np.left_shift(1, w.astype(np.int64)), firsts) if len(order) else np.zeros(0, np.int64)
        self.row_of = []
        for j, p in enumerate(parts):
            r = np.full(n_inst, -1, dtype=np.int64)
            r[self.inst[w == j]] = np.arange(p.size)
            self.row_of.append(r)
        self.parts = parts

    def body(self, a: int, b: int) -> bytes:
        """The records of sorted positions a..b-1 (whole instants) concatenated."""
        if self.sig is None:
            return b"".join(self.rows[j][i] for j, i in zip(self.which[a:b], self.index[a:b]))
        ua, ub = int(self.inst[a]), int(self.inst[b - 1]) + 1
        sig = self.sig[ua:ub]
        groups: dict[int, np.ndarray] = {}
        pos = np.empty(ub - ua, dtype=np.int64)  # row of each instant in its group
        for s in np.unique(sig).tolist():
            members = np.flatnonzero(sig == s)
            pos[members] = np.arange(members.size)
            groups[s] = np.hstack([p.rows(self.row_of[j][ua + members]) for j, p in enumerate(self.parts) if s >> j & 1])
        # runs of consecutive instants with the same streams: consecutive rows of their group
        first = np.flatnonzero(np.diff(sig, prepend=-1)).tolist() + [ub - ua]
        return b"".join(groups[int(sig[f])][pos[f] : pos[f] + g - f].tobytes() for f, g in zip(first[:-1], first[1:]))


def _as_rows(p):
    """A stream's records as a (K, n) array when they all have one size (else the list)."""
    if isinstance(p, np.ndarray) or not p or len({len(r) for r in p}) != 1:
        return p
    return np.frombuffer(b"".join(p), dtype=np.uint8).reshape(len(p), -1)


def _record_var(channel_id: int, seq: int, t: int, data: bytes) -> bytes:
    return struct.pack("<BQHIQQ", 0x05, 2 + 4 + 8 + 8 + len(data), channel_id, seq, t, t) + data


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
    cache=None,
) -> bytes | None:
    """The whole file as bytes, or written to the binary file `out` from its current position
    (then None: the file is never held in memory). Schema ids and channel ids are 1-based in
    list order. Chunks are compressed in `threads` threads (default:
    `planner.base.parallel.default_threads()`); the bytes are the same for any number. With a
    `cache` (`planner.base.cache.ContentCache`), a chunk whose records it has seen takes its
    compressed bytes from there (keyed by the records' digest: the same bytes)."""
    import zstandard

    from ..base.parallel import map_ahead, resolve
    from mcap.data_stream import RecordBuilder
    from mcap.opcode import Opcode
    from mcap.records import (
        Attachment,
        AttachmentIndex,
        Channel,
        Chunk,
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

    threads = resolve(threads)
    as_bytes = out is None
    out = io.BytesIO() if as_bytes else _Counting(out)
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

    # ---- messages: one time-ordered sequence of records (stable by stream order at ties)
    times = np.concatenate([s.log_time for s in streams]).astype(np.int64)
    which = np.concatenate([np.full(len(s.log_time), j) for j, s in enumerate(streams)])
    order = np.lexsort((which, times))
    t_sorted = times[order]
    recs = _Records(streams, which, order, t_sorted)
    ends = recs.ends
    ch_sorted = np.array([streams[w].channel_id for w in range(len(streams))])[which[order]]

    stats_counts = {s.channel_id: len(s.log_time) for s in streams}
    chunk_indexes = []
    bounds = []  # (start, stop) sorted positions of each chunk
    start = 0
    n = len(order)
    while start < n:
        base = ends[start - 1] if start else 0
        stop = int(np.searchsorted(ends, base + chunk_size, side="right"))
        stop = max(stop, start + 1)
        # cut at a sample boundary: every message of one instant in one chunk, so no two
        # chunks share a time ([start, end] ranges are disjoint, in time order)
        stop = int(np.searchsorted(t_sorted, t_sorted[stop - 1], side="right"))
        bounds.append((start, stop))
        start = stop

    def compressed(bound: tuple[int, int]) -> tuple[bytes, int, int]:
        body = recs.body(*bound)

        def compress() -> tuple[bytes, int, int]:
            return zstandard.ZstdCompressor(level=zstd_level).compress(body), zlib.crc32(body), len(body)

        if cache is None:
            return compress()
        from ..base.cache import digest

        return cache.memo("export.chunk", (zstd_level, len(body), digest(body)), compress, disk=False)

    # chunks are compressed independently (side by side in threads: zstd and crc32 release the
    # GIL), a few ahead of the writing, and written in order: the same bytes for any number
    for (start, stop), (comp, body_crc, body_len) in zip(bounds, map_ahead(compressed, bounds, threads)):
        base = ends[start - 1] if start else 0
        offs = np.concatenate([[0], ends[start : stop - 1] - base]).astype(np.int64)
        tt = t_sorted[start:stop]
        cc = ch_sorted[start:stop]
        chunk = Chunk(compression="zstd", data=comp, message_start_time=int(tt.min()), message_end_time=int(tt.max()),
                      uncompressed_crc=body_crc, uncompressed_size=body_len)
        flush()
        chunk_start = out.tell()
        chunk.write(rb)
        chunk_len = rb.count
        flush()
        mi_start = out.tell()
        mi_offsets: dict[int, int] = {}
        mi_bytes = []
        pos = mi_start
        for cid in sorted(set(cc.tolist()), key=lambda c: next(j for j, s in enumerate(streams) if s.channel_id == c)):
            sel = cc == cid
            pairs = np.empty((int(sel.sum()), 2), dtype="<u8")
            pairs[:, 0] = tt[sel]
            pairs[:, 1] = offs[sel]
            payload = struct.pack("<HI", cid, pairs.nbytes) + pairs.tobytes()
            rec = struct.pack("<BQ", int(Opcode.MESSAGE_INDEX), len(payload)) + payload
            mi_offsets[cid] = pos
            pos += len(rec)
            mi_bytes.append(rec)
        blob = b"".join(mi_bytes)
        crc = zlib.crc32(blob, crc)
        out.write(blob)
        chunk_indexes.append(ChunkIndex(message_start_time=chunk.message_start_time, message_end_time=chunk.message_end_time,
                                        chunk_start_offset=chunk_start, chunk_length=chunk_len, message_index_offsets=mi_offsets,
                                        message_index_length=len(blob), compression="zstd", compressed_size=len(comp),
                                        uncompressed_size=body_len))

    meta_idx = []
    for name, md in metadata:
        flush()
        off = out.tell()
        Metadata(name=name, metadata=md).write(rb)
        meta_idx.append(MetadataIndex(offset=off, length=rb.count, name=name))
        flush()
    att_idx = []
    for name, media, data in attachments:
        flush()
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
    stats = Statistics(message_count=int(n), schema_count=len(schema_recs), channel_count=len(chan_recs),
                       attachment_count=len(attachments), metadata_count=len(metadata), chunk_count=len(chunk_indexes),
                       message_start_time=int(times.min()) if n else 0, message_end_time=int(times.max()) if n else 0,
                       channel_message_counts=stats_counts)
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
    """A binary file's writes with `tell` counted from where writing began (offsets in the
    file are from its start: the file is written from position 0)."""

    def __init__(self, f: BinaryIO):
        self._f, self._pos = f, 0

    def write(self, data) -> int:
        self._f.write(data)
        self._pos += len(data)
        return len(data)

    def tell(self) -> int:
        return self._pos
