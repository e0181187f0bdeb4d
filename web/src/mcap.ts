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
  constructor(public u8: Uint8Array, public p = 0) {
    this.dv = new DataView(u8.buffer, u8.byteOffset, u8.byteLength);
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

/** Read the whole track from an MCAP file in memory. */
export async function readTrack(file: Uint8Array, opts: ReadOptions = {}): Promise<DecodedTrack> {
  for (let i = 0; i < 8; i++) {
    if (file[i] !== MAGIC[i] || file[file.length - 8 + i] !== MAGIC[i]) throw new McapError("not an MCAP file (bad magic)");
  }
  const schemas = new Map<number, Schema>();
  const channels = new Map<number, Channel>();
  const meta: Record<string, string> = {};
  const attachments: Record<string, string> = {};
  let profile = "";
  let capacity = 0;
  let chunkTotal = 0;

  // summary first (statistics for the array sizes, metadata for the rate): optional
  const foot = new Cursor(file, file.length - 8 - 29);
  if (foot.u8v() === OP.Footer) {
    foot.u64();
    const summaryStart = foot.u64();
    if (summaryStart > 0 && summaryStart < file.length) {
      const c = new Cursor(file, summaryStart);
      const end = file.length - 8 - 29;
      while (c.p < end) {
        const op = c.u8v();
        const len = c.u64();
        const next = c.p + len;
        if (op === OP.Statistics) {
          c.u64(); c.u16(); c.u32(); c.u32(); c.u32();
          chunkTotal = c.u32();
        } else if (op === OP.Channel || op === OP.Schema) {
          parseDef(op, c, schemas, channels);
        }
        c.p = next;
      }
      const stats = statisticsCounts(file, summaryStart, end, channels);
      capacity = stats["/vss/cables"] ?? 0;
    }
  }

  const decoder: Record<string, "fixed" | "generic"> = {};
  const counts: Record<string, number> = {};
  let nCables = 0;
  let cables: { len: Columns; vel: Columns; eff: Columns } | null = null;
  const t = { data: new Float64Array(Math.max(capacity, 1024)) };
  const vec = {
    pose: new Columns(7, Math.max(capacity, 1024)),
    twist: new Columns(6, Math.max(capacity, 1024)),
    accel: new Columns(6, Math.max(capacity, 1024)),
  };
  const handlers = new Map<number, ((u8: Uint8Array, dv: DataView, off: number, len: number, logNs: number) => void) | null>();
  const generics = new Map<number, GenericReader>();

  const handlerFor = (chId: number) => {
    if (handlers.has(chId)) return handlers.get(chId)!;
    const ch = channels.get(chId);
    const spec = ch && TOPICS[ch.topic];
    if (!ch || !spec) { handlers.set(chId, null); return null; }
    const schema = schemas.get(ch.schemaId);
    const fixedOk = !opts.forceGeneric && ch.encoding === "cdr" && schema?.name === spec.type;
    decoder[ch.topic] = fixedOk ? "fixed" : "generic";
    counts[ch.topic] = 0;
    const kind = spec.kind;
    let k = 0; // messages of this channel so far: the sample index
    const genericRead = (u8: Uint8Array, off: number, len: number): Record<string, unknown> => {
      let r = generics.get(chId);
      if (!r) {
        if (!opts.generic) throw new McapError(`no generic decoder for ${ch.topic} (${schema?.name})`);
        r = opts.generic(schema?.name ?? "", utf8.decode(schema?.data ?? new Uint8Array()));
        generics.set(chId, r);
      }
      return r.readMessage(u8.subarray(off, off + len)) as Record<string, unknown>;
    };
    const h = (u8: Uint8Array, dv: DataView, off: number, len: number, logNs: number) => {
      const le = u8[off] === 0 && u8[off + 1] === 1;
      const fixed = fixedOk && le;
      if (kind === "cables") {
        if (k >= t.data.length) { const d = new Float64Array(t.data.length * 2); d.set(t.data); t.data = d; }
        t.data[k] = logNs / 1e9;
        const init = (m: number) => {
          if (!cables) {
            nCables = m;
            const cap = Math.max(capacity, 1024);
            cables = { len: new Columns(m, cap), vel: new Columns(m, cap), eff: new Columns(m, cap) };
          }
          if (m !== nCables) throw new McapError(`/vss/cables message ${k} has ${m} lengths, expected ${nCables}`);
          cables.len.ensure(k); cables.vel.ensure(k); cables.eff.ensure(k);
          return cables;
        };
        if (fixed) {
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
            if (m === 0 && a > 0) { for (let i = 0; i < nCables; i++) cols[i][k] = NaN; continue; }
            if (m !== nCables) throw new McapError(`/vss/cables message ${k}: ${m} values, expected ${nCables}`);
            p = align(p, 8);
            for (let i = 0; i < m; i++) cols[i][k] = dv.getFloat64(base + p + 8 * i, true);
            p += 8 * m;
          }
        } else {
          const msg = genericRead(u8, off, len);
          const pos = msg.position as ArrayLike<number>, vel = msg.velocity as ArrayLike<number>, eff = msg.effort as ArrayLike<number>;
          const cc = init(pos.length);
          for (let i = 0; i < nCables; i++) {
            cc.len.cols[i][k] = pos[i];
            cc.vel.cols[i][k] = vel.length ? vel[i] : NaN;
            cc.eff.cols[i][k] = eff.length ? eff[i] : NaN;
          }
        }
      } else {
        const cols = vec[kind];
        cols.ensure(k);
        const w = kind === "pose" ? 7 : 6;
        if (fixed) {
          const base = off + 4;
          const p = align(skipHeader(dv, base, 0), 8);
          for (let i = 0; i < w; i++) cols.cols[i][k] = dv.getFloat64(base + p + 8 * i, true);
        } else {
          const m = genericRead(u8, off, len);
          const vals = kind === "pose" ? poseValues(m) : kind === "twist" ? pairValues(m, "twist") : pairValues(m, "accel");
          for (let i = 0; i < w; i++) cols.cols[i][k] = vals[i];
        }
      }
      k++;
      counts[ch.topic] = k;
    };
    handlers.set(chId, h);
    return h;
  };

  const scan = (u8: Uint8Array, start: number, end: number, top: boolean) => {
    const c = new Cursor(u8, start);
    const dv = c.dv;
    while (c.p < end) {
      const op = c.u8v();
      const len = c.u64();
      const body = c.p;
      const next = body + len;
      if (next > end) throw new McapError(`truncated record (opcode ${op}) at ${body - 9}`);
      switch (op) {
        case OP.Header:
          profile = c.str();
          break;
        case OP.Schema:
        case OP.Channel:
          parseDef(op, c, schemas, channels);
          break;
        case OP.Message: {
          const chId = c.u16();
          c.u32();
          const logNs = c.u64();
          c.u64();
          const h = handlerFor(chId);
          if (h) h(u8, dv, c.p, next - c.p, logNs);
          break;
        }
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
            if (!opts.zstd) throw new McapError("zstd chunks need a zstd decoder");
            inner = opts.zstd.decompress(records, usize);
          } else throw new McapError(`unsupported chunk compression ${JSON.stringify(compression)}`);
          scan(inner, 0, inner.length, false);
          chunksDone++;
          if (opts.onProgress && chunkTotal) opts.onProgress(Math.min(1, chunksDone / chunkTotal));
          break;
        }
        case OP.Metadata: {
          const name = c.str();
          const m = c.strMap();
          if (name === "vss") Object.assign(meta, m);
          break;
        }
        case OP.Attachment: {
          c.u64(); c.u64();
          const name = c.str();
          const media = c.str();
          const data = c.bytes64();
          if (name.endsWith(".json") || media.includes("json")) attachments[name] = utf8.decode(data);
          break;
        }
        case OP.DataEnd:
          return;
        default:
          break;
      }
      c.p = next;
    }
  };
  let chunksDone = 0;
  scan(file, 8, file.length - 8, true);

  if (!cables) throw new McapError("the file has no /vss/cables messages");
  const cab = cables as { len: Columns; vel: Columns; eff: Columns };
  const n = counts["/vss/cables"];
  for (const topic of ["/vss/pose", "/vss/twist", "/vss/accel"]) {
    if ((counts[topic] ?? 0) !== n) throw new McapError(`${topic} has ${counts[topic] ?? 0} messages, /vss/cables ${n}`);
  }
  const tt = t.data.slice(0, n);
  for (let i = 1; i < n; i++) if (!(tt[i] >= tt[i - 1])) throw new McapError(`/vss/cables messages out of time order at ${i}`);
  const rate = Number(meta.output_rate_hz) || (n > 1 ? (n - 1) / (tt[n - 1] - tt[0]) : 1);
  const pose = vec.pose.trimmed(n), tw = vec.twist.trimmed(n), ac = vec.accel.trimmed(n);
  return {
    n, nCables, rateHz: rate, t: tt,
    length: cab.len.trimmed(n), speed: cab.vel.trimmed(n), tension: cab.eff.trimmed(n),
    pos: pose.slice(0, 3), quat: pose.slice(3, 7), linVel: tw.slice(0, 3), angVel: tw.slice(3, 6),
    linAcc: ac.slice(0, 3), angAcc: ac.slice(3, 6),
    meta, attachments, profile, counts, decoder,
  };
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
  const a = key === "twist" ? v.linear : v.linear;
  const b = v.angular;
  return [a.x, a.y, a.z, b.x, b.y, b.z];
}

/** Foxglove's generic ROS 2 decoder, for channels the fixed layouts do not cover. */
export async function foxgloveGeneric(): Promise<GenericFactory> {
  const [{ parse }, { MessageReader }] = await Promise.all([import("@foxglove/rosmsg"), import("@foxglove/rosmsg2-serialization")]);
  return (_name: string, text: string) => new MessageReader(parse(text, { ros2: true })) as GenericReader;
}
