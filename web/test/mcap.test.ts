import { McapIndexedReader } from "@mcap/core";
import { parse } from "@foxglove/rosmsg";
import { MessageReader } from "@foxglove/rosmsg2-serialization";
import { describe, expect, it } from "vitest";
import { foxgloveGeneric, readTrack, McapError } from "../src/mcap";
import { json, readFixture, zstd } from "./helpers";

async function reference(bytes: Uint8Array) {
  const z = await zstd();
  const reader = await McapIndexedReader.Initialize({
    readable: { size: async () => BigInt(bytes.length), read: async (o, s) => bytes.subarray(Number(o), Number(o + s)) },
    decompressHandlers: { zstd: (b, n) => z.decompress(b, Number(n)) },
  });
  const readers = new Map<number, MessageReader>();
  for (const ch of reader.channelsById.values()) {
    const s = reader.schemasById.get(ch.schemaId)!;
    readers.set(ch.id, new MessageReader(parse(new TextDecoder().decode(s.data), { ros2: true })));
  }
  const byTopic: Record<string, { t: bigint; m: Record<string, any> }[]> = {};
  for await (const msg of reader.readMessages()) {
    const ch = reader.channelsById.get(msg.channelId)!;
    if (!["/vss/cables", "/vss/pose", "/vss/twist", "/vss/accel"].includes(ch.topic)) continue;
    (byTopic[ch.topic] ??= []).push({ t: msg.logTime, m: readers.get(ch.id)!.readMessage(msg.data) });
  }
  let meta: Record<string, string> = {};
  for await (const m of reader.readMetadata({ name: "vss" })) meta = Object.fromEntries(m.metadata);
  return { byTopic, meta, reader };
}

const f32 = (v: number) => Math.fround(v);

describe.each(["sine_100hz", "ptp_100hz"])("MCAP decoding of %s", (name) => {
  it("matches @mcap/core + @foxglove/rosmsg2-serialization message by message", async () => {
    const bytes = readFixture(`${name}.mcap`);
    const ref = await reference(bytes);
    const tr = await readTrack(bytes, { zstd: await zstd() });
    const report = json(`${name}.report.json`);
    expect(tr.profile).toBe("ros2");
    expect(tr.n).toBe(report.samples);
    expect(tr.nCables).toBe(9);
    expect(tr.rateHz).toBe(100);
    expect(Object.values(tr.decoder)).toEqual(["fixed", "fixed", "fixed", "fixed"]);
    expect(tr.meta).toEqual(ref.meta);
    const cab = ref.byTopic["/vss/cables"];
    expect(cab.length).toBe(tr.n);
    for (let k = 0; k < tr.n; k++) {
      expect(tr.t[k]).toBe(Number(cab[k].t) / 1e9);
      for (let i = 0; i < 9; i++) {
        expect(tr.length[i][k]).toBe(f32(cab[k].m.position[i]));
        expect(tr.speed[i][k]).toBe(f32(cab[k].m.velocity[i]));
        expect(tr.tension[i][k]).toBe(f32(cab[k].m.effort[i]));
      }
      const p = ref.byTopic["/vss/pose"][k].m.pose;
      expect([tr.pos[0][k], tr.pos[1][k], tr.pos[2][k]]).toEqual([p.position.x, p.position.y, p.position.z].map(f32));
      expect([tr.quat[0][k], tr.quat[1][k], tr.quat[2][k], tr.quat[3][k]]).toEqual([p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w].map(f32));
      const tw = ref.byTopic["/vss/twist"][k].m.twist, ac = ref.byTopic["/vss/accel"][k].m.accel;
      expect([0, 1, 2].map((j) => tr.linVel[j][k])).toEqual([tw.linear.x, tw.linear.y, tw.linear.z].map(f32));
      expect([0, 1, 2].map((j) => tr.angVel[j][k])).toEqual([tw.angular.x, tw.angular.y, tw.angular.z].map(f32));
      expect([0, 1, 2].map((j) => tr.linAcc[j][k])).toEqual([ac.linear.x, ac.linear.y, ac.linear.z].map(f32));
      expect([0, 1, 2].map((j) => tr.angAcc[j][k])).toEqual([ac.angular.x, ac.angular.y, ac.angular.z].map(f32));
    }
    expect(Object.keys(tr.attachments).sort()).toEqual(["ride.json", "rig.json", "verification.json"]);
    expect(JSON.parse(tr.attachments["verification.json"]).ok).toBe(true);
    expect(JSON.parse(tr.meta.rig).cables.length).toBe(9);
  });

  it("decodes the same through the generic (Foxglove) path", async () => {
    const bytes = readFixture(`${name}.mcap`);
    const fast = await readTrack(bytes, { zstd: await zstd() });
    const slow = await readTrack(bytes, { zstd: await zstd(), generic: await foxgloveGeneric(), forceGeneric: true });
    expect(Object.values(slow.decoder)).toEqual(["generic", "generic", "generic", "generic"]);
    expect(slow.tension).toEqual(fast.tension);
    expect(slow.quat).toEqual(fast.quat);
    expect(slow.angAcc).toEqual(fast.angAcc);
  });
});

describe("MCAP errors", () => {
  it("rejects what is not MCAP, or is cut short", async () => {
    const bytes = readFixture("sine_100hz.mcap");
    await expect(readTrack(new Uint8Array(100), { zstd: await zstd() })).rejects.toThrow(McapError);
    const cut = new Uint8Array(Math.floor(bytes.length / 2));
    cut.set(bytes.subarray(0, cut.length - 8));
    cut.set(bytes.subarray(bytes.length - 8), cut.length - 8);
    await expect(readTrack(cut, { zstd: await zstd() })).rejects.toThrow();
    await expect(readTrack(bytes, {})).rejects.toThrow(/zstd/);
  });
});
