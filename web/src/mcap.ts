// Reading a verified track (README "MCAP contract": ros2 profile, CDR, zstd chunks) into
// column arrays for plots and playback.
//
// Why not `@mcap/core`'s readers here: they allocate an object per record, and for the 180 s
// benchmark track (743 461 messages) `McapStreamReader` took 3.2 s with the same zstd. This reader
// walks the records itself (one pass over the file, chunk by chunk), decodes only the four topics
// the tool shows, and reads their fixed CDR layouts straight into typed arrays. A channel whose
// schema is not the expected type, or whose data is not little-endian CDR, is decoded with
// Foxglove's generic `@foxglove/rosmsg2-serialization` instead. The unit tests check this reader
// against `@mcap/core` + `@foxglove/rosmsg2-serialization` on a real track, message by message.

import type { Zstd } from "./zstd";

export const OP = {
  Header: 0x01, Footer: 0x02, Schema: 0x03, Channel: 0x04, Message: 0x05, Chunk: 0x06, MessageIndex: 0x07,
  ChunkIndex: 0x08, Attachment: 0x09, AttachmentIndex: 0x0a, Statistics: 0x0b, Metadata: 0x0c, MetadataIndex: 0x0d,
  SummaryOffset: 0x0e, DataEnd: 0x0f,
} as const;

export const MAGIC = [0x89, 0x4d, 0x43, 0x41, 0x50, 0x30, 0x0d, 0x0a]; // \x89MCAP0\r\n

export interface DecodedTrack {
  n: number;
  nCables: number;
  rateHz: number;
  t: Float64Array; // ride time [s]
  length: Float32Array[]; // per cable [m]
  speed: Float32Array[]; // per cable [m/s]
  tension: Float32Array[]; // per cable [N]
  pos: Float32Array[]; // x, y, z of P in {B} [m]
  quat: Float32Array[]; // x, y, z, w
  linVel: Float32Array[]; // {B} [m/s]
  angVel: Float32Array[]; // {B} [rad/s]
  linAcc: Float32Array[]; // {B} [m/s²]
  angAcc: Float32Array[]; // {B} [rad/s²]
  meta: Record<string, string>; // the `vss` metadata record
  attachments: Record<string, string>; // JSON attachments (ride.json, rig.json, verification.json)
  profile: string;
  counts: Record<string, number>; // messages per topic
  decoder: Record<string, "fixed" | "generic">;
}

interface Channel { id: number; topic: string; schemaId: number; encoding: string }
interface Schema { id: number; name: string; encoding: string; data: Uint8Array }

const utf8 = new TextDecoder();

class Cursor {
  dv: DataView;
  constructor(public u8: Uint8Array, public p = 0, dv?: DataView) {
    this.dv = dv ?? new DataView(u8.buffer, u8.byteOffset, u8.byteLength);
  }
  u8v(): number { return this.u8[this.p++]; }
  u16(): number { const v = this.dv.getUint16(this.p, true); this.p += 2; return v; }
  u32(): number { const v = this.dv.getUint32(this.p, true); this.p += 4; return v; }
  u64(): number { const lo = this.dv.getUint32(this.p, true), hi = this.dv.getUint32(this.p + 4, true); this.p += 8; return hi * 4294967296 + lo; }
  str(): string { const n = this.u32(); const s = utf8.decode(this.u8.subarray(this.p, this.p + n)); this.p += n; return s; }
  bytes32(): Uint8Array { const n = this.u32(); const b = this.u8.subarray(this.p, this.p + n); this.p += n; return b; }
  bytes64(): Uint8Array { const n = this.u64(); const b = this.u8.subarray(this.p, this.p + n); this.p += n; return b; }
  strMap(): Record<string, string> {
    const end = this.u32() + this.p;
    const out: Record<string, string> = {};
    while (this.p < end) { const k = this.str(); out[k] = this.str(); }
    return out;
  }
}

type Kind = "cables" | "pose" | "twist" | "accel";
const TOPICS: Record<string, { kind: Kind; type: string }> = {
  "/vss/cables": { kind: "cables", type: "sensor_msgs/msg/JointState" },
  "/vss/pose": { kind: "pose", type: "geometry_msgs/msg/PoseStamped" },
  "/vss/twist": { kind: "twist", type: "geometry_msgs/msg/TwistStamped" },
  "/vss/accel": { kind: "accel", type: "geometry_msgs/msg/AccelStamped" },
};

/** Growable float columns. */
class Columns {
  cols: Float32Array[];
  n = 0;
  constructor(width: number, public cap: number) {
    this.cols = Array.from({ length: width }, () => new Float32Array(cap));
  }
  ensure(k: number) {
    if (k < this.cap) return;
    let cap = this.cap * 2;
    while (cap <= k) cap *= 2;
    this.cols = this.cols.map((c) => { const d = new Float32Array(cap); d.set(c); return d; });
    this.cap = cap;
  }
  trimmed(n: number): Float32Array[] {
    return this.cols.map((c) => (c.length === n ? c : c.slice(0, n)));
  }
}

interface GenericReader { readMessage<T = unknown>(b: Uint8Array): T }
type GenericFactory = (schemaName: string, schemaText: string) => GenericReader;

export interface ReadOptions {
  zstd?: Zstd;
  /** Decodes a message generically (tests and fallbacks); loaded lazily when needed. */
  generic?: GenericFactory;
  onProgress?: (fraction: number) => void;
  /** Decode every channel generically (tests compare both paths). */
  forceGeneric?: boolean;
}

export class McapError extends Error {}

type Handler = (u8: Uint8Array, dv: DataView, off: number, len: number, logNs: number) => void;

/**
 * An incremental reader: `advance(n)` decodes every complete top-level record in the first n
 * bytes of `file` (a buffer being filled by a download), so decompressing and decoding overlap
 * the transfer; `finish()` checks the end and returns the columns.
 */
export class TrackReader {
  private pos = 8;
  private done = false;
  private schemas = new Map<number, Schema>();
  private channels = new Map<number, Channel>();
  private meta: Record<string, string> = {};
  private attachments: Record<string, string> = {};
  private profile = "";
  private decoder: Record<string, "fixed" | "generic"> = {};
  private counters: Record<string, () => number> = {};
  private nCables = 0;
  private cables: { len: Columns; vel: Columns; eff: Columns } | null = null;
  private t: Float64Array;
  private vec: { pose: Columns; twist: Columns; accel: Columns };
  private handlers = new Map<number, Handler | null>();
  private generics = new Map<number, GenericReader>();
  private cap: number;

  constructor(private file: Uint8Array, private opts: ReadOptions = {}, capacity = 0) {
    this.cap = Math.max(1024, capacity);
    this.t = new Float64Array(this.cap);
    this.vec = { pose: new Columns(7, this.cap), twist: new Columns(6, this.cap), accel: new Columns(6, this.cap) };
  }

  /** Decode the complete records in file[0, available). */
  advance(available: number): void {
    const u8 = this.file;
    if (available < 8 || this.done) return;
    if (this.pos === 8) for (let i = 0; i < 8; i++) if (u8[i] !== MAGIC[i]) throw new McapError("not an MCAP file (bad magic)");
    const dv = new DataView(u8.buffer, u8.byteOffset, u8.byteLength);
    while (!this.done && this.pos + 9 <= available) {
      const op = u8[this.pos];
      const len = dv.getUint32(this.pos + 1, true) + dv.getUint32(this.pos + 5, true) * 4294967296;
      const body = this.pos + 9;
      if (body + len > available) break;
      this.record(u8, dv, op, body, body + len, true);
      this.pos = body + len;
      if (this.opts.onProgress) this.opts.onProgress(this.pos / u8.length);
    }
  }

  private record(u8: Uint8Array, dv: DataView, op: number, body: number, next: number, top: boolean): void {
    if (op === OP.Message) { // the hot path: no allocation
      const chId = dv.getUint16(body, true);
      const h = this.handlers.has(chId) ? this.handlers.get(chId) : this.handlerFor(chId);
      if (h) h(u8, dv, body + 22, next - body - 22, dv.getUint32(body + 6, true) + dv.getUint32(body + 10, true) * 4294967296);
      return;
    }
    const c = new Cursor(u8, body, dv);
    switch (op) {
      case OP.Header:
        this.profile = c.str();
        break;
      case OP.Schema:
      case OP.Channel:
        parseDef(op, c, this.schemas, this.channels);
        break;
      case OP.Chunk: {
        if (!top) throw new McapError("chunk inside a chunk");
        c.u64(); c.u64();
        const usize = c.u64();
        c.u32();
        const compression = c.str();
        const records = c.bytes64();
        let inner: Uint8Array;
        if (compression === "") inner = records;
        else if (compression === "zstd") {
          if (!this.opts.zstd) throw new McapError("zstd chunks need a zstd decoder");
          inner = this.opts.zstd.decompress(records, usize);
        } else throw new McapError(`unsupported chunk compression ${JSON.stringify(compression)}`);
        const idv = new DataView(inner.buffer, inner.byteOffset, inner.byteLength);
        let p = 0;
        while (p + 9 <= inner.length) {
          const iop = inner[p];
          const ilen = idv.getUint32(p + 1, true) + idv.getUint32(p + 5, true) * 4294967296;
          const ib = p + 9;
          if (ib + ilen > inner.length) throw new McapError(`truncated record (opcode ${iop}) in a chunk`);
          this.record(inner, idv, iop, ib, ib + ilen, false);
          p = ib + ilen;
        }
        break;
      }
      case OP.Metadata: {
        const name = c.str();
        const m = c.strMap();
        if (name === "vss") Object.assign(this.meta, m);
        break;
      }
      case OP.Attachment: {
        c.u64(); c.u64();
        const name = c.str();
        const media = c.str();
        const data = c.bytes64();
        if (name.endsWith(".json") || media.includes("json")) this.attachments[name] = utf8.decode(data);
        break;
      }
      case OP.DataEnd:
        this.done = true;
        break;
      default:
        break;
    }
  }

  private handlerFor(chId: number): Handler | null {
    const ch = this.channels.get(chId);
    const spec = ch && TOPICS[ch.topic];
    if (!ch || !spec) { this.handlers.set(chId, null); return null; }
    const schema = this.schemas.get(ch.schemaId);
    const fixedOk = !this.opts.forceGeneric && ch.encoding === "cdr" && schema?.name === spec.type;
    this.decoder[ch.topic] = fixedOk ? "fixed" : "generic";
    let k = 0; // messages of this channel so far: the sample index
    this.counters[ch.topic] = () => k;
    const generic = (u8: Uint8Array, off: number, len: number): Record<string, unknown> => {
      let r = this.generics.get(chId);
      if (!r) {
        if (!this.opts.generic) throw new McapError(`no generic decoder for ${ch.topic} (${schema?.name})`);
        r = this.opts.generic(schema?.name ?? "", utf8.decode(schema?.data ?? new Uint8Array()));
        this.generics.set(chId, r);
      }
      return r.readMessage(u8.subarray(off, off + len)) as Record<string, unknown>;
    };
    let h: Handler;
    if (spec.kind === "cables") {
      const init = (m: number) => {
        if (!this.cables) {
          this.nCables = m;
          this.cables = { len: new Columns(m, this.cap), vel: new Columns(m, this.cap), eff: new Columns(m, this.cap) };
        }
        if (m !== this.nCables) throw new McapError(`/vss/cables message ${k} has ${m} lengths, expected ${this.nCables}`);
        const cc = this.cables;
        cc.len.ensure(k); cc.vel.ensure(k); cc.eff.ensure(k);
        return cc;
      };
      h = (u8, dv, off, len, logNs) => {
        if (k >= this.t.length) { const d = new Float64Array(this.t.length * 2); d.set(this.t); this.t = d; }
        this.t[k] = logNs / 1e9;
        if (fixedOk && u8[off] === 0 && u8[off + 1] === 1) {
          const base = off + 4;
          let p = skipHeader(dv, base, 0);
          p = align(p, 4);
          const nn = dv.getUint32(base + p, true); p += 4;
          for (let i = 0; i < nn; i++) { p = align(p, 4); p += 4 + dv.getUint32(base + p, true); }
          let cc: { len: Columns; vel: Columns; eff: Columns } | null = null;
          for (let a = 0; a < 3; a++) {
            p = align(p, 4);
            const m = dv.getUint32(base + p, true); p += 4;
            if (a === 0) cc = init(m);
            const cols = (a === 0 ? cc!.len : a === 1 ? cc!.vel : cc!.eff).cols;
            if (m === 0 && a > 0) { for (let i = 0; i < this.nCables; i++) cols[i][k] = NaN; continue; }
            if (m !== this.nCables) throw new McapError(`/vss/cables message ${k}: ${m} values, expected ${this.nCables}`);
            p = align(p, 8);
            for (let i = 0; i < m; i++) cols[i][k] = dv.getFloat64(base + p + 8 * i, true);
            p += 8 * m;
          }
        } else {
          const msg = generic(u8, off, len);
          const pos = msg.position as ArrayLike<number>, vel = msg.velocity as ArrayLike<number>, eff = msg.effort as ArrayLike<number>;
          const cc = init(pos.length);
          for (let i = 0; i < this.nCables; i++) {
            cc.len.cols[i][k] = pos[i];
            cc.vel.cols[i][k] = vel.length ? vel[i] : NaN;
            cc.eff.cols[i][k] = eff.length ? eff[i] : NaN;
          }
        }
        k++;
      };
    } else {
      const kind = spec.kind;
      const cols = this.vec[kind];
      const w = kind === "pose" ? 7 : 6;
      h = (u8, dv, off, len) => {
        cols.ensure(k);
        if (fixedOk && u8[off] === 0 && u8[off + 1] === 1) {
          const base = off + 4;
          const p = base + align(skipHeader(dv, base, 0), 8);
          const c = cols.cols;
          for (let i = 0; i < w; i++) c[i][k] = dv.getFloat64(p + 8 * i, true);
        } else {
          const m = generic(u8, off, len);
          const vals = kind === "pose" ? poseValues(m) : pairValues(m, kind);
          for (let i = 0; i < w; i++) cols.cols[i][k] = vals[i];
        }
        k++;
      };
    }
    this.handlers.set(chId, h);
    return h;
  }

  /** The decoded track (the whole file must be there). */
  finish(): DecodedTrack {
    const file = this.file;
    this.advance(file.length);
    for (let i = 0; i < 8; i++) if (file[file.length - 8 + i] !== MAGIC[i]) throw new McapError("not an MCAP file (bad magic at the end)");
    if (!this.done) throw new McapError("the file ends before its data section does (no DataEnd record)");
    if (!this.cables) throw new McapError("the file has no /vss/cables messages");
    const counts: Record<string, number> = {};
    for (const [topic, f] of Object.entries(this.counters)) counts[topic] = f();
    const n = counts["/vss/cables"];
    for (const topic of ["/vss/pose", "/vss/twist", "/vss/accel"]) {
      if ((counts[topic] ?? 0) !== n) throw new McapError(`${topic} has ${counts[topic] ?? 0} messages, /vss/cables ${n}`);
    }
    const tt = this.t.slice(0, n);
    for (let i = 1; i < n; i++) if (!(tt[i] >= tt[i - 1])) throw new McapError(`/vss/cables messages out of time order at ${i}`);
    const rate = Number(this.meta.output_rate_hz) || (n > 1 ? (n - 1) / (tt[n - 1] - tt[0]) : 1);
    const pose = this.vec.pose.trimmed(n), tw = this.vec.twist.trimmed(n), ac = this.vec.accel.trimmed(n);
    const cab = this.cables;
    return {
      n, nCables: this.nCables, rateHz: rate, t: tt,
      length: cab.len.trimmed(n), speed: cab.vel.trimmed(n), tension: cab.eff.trimmed(n),
      pos: pose.slice(0, 3), quat: pose.slice(3, 7), linVel: tw.slice(0, 3), angVel: tw.slice(3, 6),
      linAcc: ac.slice(0, 3), angAcc: ac.slice(3, 6),
      meta: this.meta, attachments: this.attachments, profile: this.profile, counts, decoder: this.decoder,
    };
  }
}

/** The number of /vss/cables messages from the summary's statistics (0 when there is none). */
export function summaryCapacity(file: Uint8Array): number {
  if (file.length < 8 + 29 + 8) return 0;
  const foot = new Cursor(file, file.length - 8 - 29);
  if (foot.u8v() !== OP.Footer) return 0;
  foot.u64();
  const summaryStart = foot.u64();
  if (!(summaryStart > 0 && summaryStart < file.length)) return 0;
  const schemas = new Map<number, Schema>();
  const channels = new Map<number, Channel>();
  const end = file.length - 8 - 29;
  const c = new Cursor(file, summaryStart);
  while (c.p < end) {
    const op = c.u8v();
    const len = c.u64();
    const next = c.p + len;
    if (op === OP.Channel || op === OP.Schema) parseDef(op, c, schemas, channels);
    c.p = next;
  }
  return statisticsCounts(file, summaryStart, end, channels)["/vss/cables"] ?? 0;
}

/** Read the whole track from an MCAP file in memory. */
export async function readTrack(file: Uint8Array, opts: ReadOptions = {}): Promise<DecodedTrack> {
  if (file.length < 16) throw new McapError("not an MCAP file (too short)");
  const r = new TrackReader(file, opts, summaryCapacity(file));
  return r.finish();
}

function parseDef(op: number, c: Cursor, schemas: Map<number, Schema>, channels: Map<number, Channel>) {
  if (op === OP.Schema) {
    const id = c.u16();
    const name = c.str();
    const encoding = c.str();
    const data = c.bytes32();
    schemas.set(id, { id, name, encoding, data });
  } else {
    const id = c.u16();
    const schemaId = c.u16();
    const topic = c.str();
    const encoding = c.str();
    channels.set(id, { id, schemaId, topic, encoding });
  }
}

function statisticsCounts(file: Uint8Array, start: number, end: number, channels: Map<number, Channel>): Record<string, number> {
  const c = new Cursor(file, start);
  const out: Record<string, number> = {};
  while (c.p < end) {
    const op = c.u8v();
    const len = c.u64();
    const next = c.p + len;
    if (op === OP.Statistics) {
      c.u64(); c.u16(); c.u32(); c.u32(); c.u32(); c.u32(); c.u64(); c.u64();
      const mapEnd = c.u32() + c.p;
      while (c.p < mapEnd) {
        const id = c.u16();
        const count = c.u64();
        const ch = channels.get(id);
        if (ch) out[ch.topic] = count;
      }
    }
    c.p = next;
  }
  return out;
}

const align = (p: number, a: number) => (p + (a - 1)) & ~(a - 1);

/** Past std_msgs/Header (stamp sec, nanosec, frame_id) at CDR offset p. */
function skipHeader(dv: DataView, base: number, p: number): number {
  p += 8;
  const n = dv.getUint32(base + p, true);
  return p + 4 + n;
}

function poseValues(m: Record<string, unknown>): number[] {
  const pose = m.pose as { position: Record<string, number>; orientation: Record<string, number> };
  return [pose.position.x, pose.position.y, pose.position.z, pose.orientation.x, pose.orientation.y, pose.orientation.z, pose.orientation.w];
}

function pairValues(m: Record<string, unknown>, key: string): number[] {
  const v = m[key] as Record<string, Record<string, number>>;
  const a = v.linear, b = v.angular;
  return [a.x, a.y, a.z, b.x, b.y, b.z];
}

/** Foxglove's generic ROS 2 decoder, for channels the fixed layouts do not cover. */
export async function foxgloveGeneric(): Promise<GenericFactory> {
  const [{ parse }, { MessageReader }] = await Promise.all([import("@foxglove/rosmsg"), import("@foxglove/rosmsg2-serialization")]);
  return (_name: string, text: string) => new MessageReader(parse(text, { ros2: true })) as GenericReader;
}
