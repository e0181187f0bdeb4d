"""A track file's message records, built with numpy for whole streams at once: no Python
object per message (`planner.export.writer` cuts them into chunks and writes the file)."""

from __future__ import annotations

import struct
from dataclasses import dataclass

import numpy as np

_MSG_HEADER = 1 + 8 + 2 + 4 + 8 + 8  # opcode, record length, channel, sequence, log, publish


@dataclass
class Stream:
    """Messages of one channel, in time order: fixed-size rows (K, n) uint8 or a list of bytes.
    Their sequence numbers are `first_seq` + the row's index (a part of a longer stream)."""

    channel_id: int
    log_time: np.ndarray  # (K,) int64 ns
    data: np.ndarray | list[bytes]
    first_seq: int = 0


def _records_fixed(s: Stream, idx: np.ndarray | None = None) -> np.ndarray:
    """(len(idx), 31 + n) uint8 message records of rows `idx` (default all) of a fixed-size
    stream (a row's sequence number is its index in the stream)."""
    idx = np.arange(s.data.shape[0]) if idx is None else idx
    K, n = idx.size, s.data.shape[1]
    rec = np.empty((K, _MSG_HEADER + n), dtype=np.uint8)
    rec[:, 0] = 0x05
    rec[:, 1:9] = np.frombuffer(struct.pack("<Q", 2 + 4 + 8 + 8 + n), dtype=np.uint8)
    rec[:, 9:11] = np.frombuffer(struct.pack("<H", s.channel_id), dtype=np.uint8)
    rec[:, 11:15] = (idx + s.first_seq).astype("<u4").view(np.uint8).reshape(K, 4)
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
                rows = _as_rows([_record_var(s.channel_id, s.first_seq + i, int(t), d)
                                 for i, (t, d) in enumerate(zip(s.log_time.tolist(), s.data))])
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


# ---- CRC-32 of concatenations (zlib's crc32_combine, which Python's zlib does not expose)
