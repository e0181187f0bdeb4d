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

import numpy as np

MAGIC = struct.pack("<8B", 137, 77, 67, 65, 80, 48, 13, 10)
_MSG_HEADER = 1 + 8 + 2 + 4 + 8 + 8  # opcode, record length, channel, sequence, log, publish


@dataclass
class Stream:
    """Messages of one channel, in time order: fixed-size rows (K, n) uint8 or a list of bytes."""

    channel_id: int
    log_time: np.ndarray  # (K,) int64 ns
    data: np.ndarray | list[bytes]


def _records_fixed(s: Stream) -> np.ndarray:
    """(K, 31 + n) uint8 message records of a fixed-size stream."""
    K, n = s.data.shape
    rec = np.empty((K, _MSG_HEADER + n), dtype=np.uint8)
    rec[:, 0] = 0x05
    rec[:, 1:9] = np.frombuffer(struct.pack("<Q", 2 + 4 + 8 + 8 + n), dtype=np.uint8)
    rec[:, 9:11] = np.frombuffer(struct.pack("<H", s.channel_id), dtype=np.uint8)
    rec[:, 11:15] = np.arange(K, dtype="<u4").view(np.uint8).reshape(K, 4)
    t = np.ascontiguousarray(s.log_time, dtype="<u8").view(np.uint8).reshape(K, 8)
    rec[:, 15:23] = t
    rec[:, 23:31] = t
    rec[:, 31:] = s.data
    return rec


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
) -> bytes:
    """The whole file as bytes. Schema ids and channel ids are 1-based in list order."""
    import zstandard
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

    out = io.BytesIO()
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
    parts: list[np.ndarray | list[bytes]] = []
    for s in streams:
        if isinstance(s.data, np.ndarray):
            parts.append(_records_fixed(s))
        else:
            parts.append([_record_var(s.channel_id, i, int(t), d) for i, (t, d) in enumerate(zip(s.log_time.tolist(), s.data))])
    times = np.concatenate([s.log_time for s in streams]).astype(np.int64)
    which = np.concatenate([np.full(len(s.log_time), j) for j, s in enumerate(streams)])
    index = np.concatenate([np.arange(len(s.log_time)) for s in streams])
    order = np.lexsort((which, times))
    sizes_by_stream = [
        np.full(p.shape[0], p.shape[1], dtype=np.int64) if isinstance(p, np.ndarray) else np.array([len(b) for b in p], dtype=np.int64)
        for p in parts
    ]
    sizes = np.concatenate(sizes_by_stream)[order]
    rows = [list(map(bytes, p)) if isinstance(p, np.ndarray) else p for p in parts]
    w_list, i_list = which[order].tolist(), index[order].tolist()
    ordered = [rows[w][i] for w, i in zip(w_list, i_list)]
    ends = np.cumsum(sizes)
    t_sorted = times[order]
    ch_sorted = np.array([streams[w].channel_id for w in range(len(streams))])[which[order]]

    stats_counts = {s.channel_id: len(s.log_time) for s in streams}
    chunk_indexes = []
    start = 0
    n = len(ordered)
    while start < n:
        base = ends[start - 1] if start else 0
        stop = int(np.searchsorted(ends, base + chunk_size, side="right"))
        stop = max(stop, start + 1)
        # cut at a sample boundary: every message of one instant in one chunk, so no two
        # chunks share a time ([start, end] ranges are disjoint, in time order)
        stop = int(np.searchsorted(t_sorted, t_sorted[stop - 1], side="right"))
        body = b"".join(ordered[start:stop])
        offs = np.concatenate([[0], ends[start : stop - 1] - base]).astype(np.int64)
        tt = t_sorted[start:stop]
        cc = ch_sorted[start:stop]
        comp = zstandard.ZstdCompressor(level=zstd_level).compress(body)
        chunk = Chunk(compression="zstd", data=comp, message_start_time=int(tt.min()), message_end_time=int(tt.max()),
                      uncompressed_crc=zlib.crc32(body), uncompressed_size=len(body))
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
                                        uncompressed_size=len(body)))
        start = stop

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
    return out.getvalue()
