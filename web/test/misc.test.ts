import { createHash } from "node:crypto";
import { describe, expect, it } from "vitest";
import { eulerZYXFromRotation, quatFromRotation, RigModel, rotationFromEulerZYX, rotationFromQuat } from "../src/geometry";
import { History } from "../src/history";
import { retryAfterSeconds } from "../src/api";
import { sha256Js } from "../src/sha256";
import { readFixture } from "./helpers";

describe("geometry", () => {
  it("Z-Y-X Euler angles, matrices and quaternions agree", () => {
    for (const [a, b, g] of [[15, 10, 5], [-170, 80, 33], [0, 0, 0], [90, -45, 120]]) {
      const R = rotationFromEulerZYX(a, b, g);
      const e = eulerZYXFromRotation(R);
      expect(e[0]).toBeCloseTo(a, 9); expect(e[1]).toBeCloseTo(b, 9); expect(e[2]).toBeCloseTo(g, 9);
      const q = quatFromRotation(R);
      rotationFromQuat(...q).forEach((v, i) => expect(v).toBeCloseTo(R[i], 12));
    }
  });
  it("inverse kinematics reproduces the paper rig's lengths", async () => {
    const rig = new RigModel(await rigDoc());
    const L = rig.lengths([0, 0, 1.5, 0, 0, 0]);
    expect(L[0]).toBeCloseTo(2.565800719594526, 6);
    expect(L[6]).toBeCloseTo(1.4224392194798245, 6);
    const L2 = rig.lengths([0.2, 0.6, 1.5, 15, 10, 5]);
    // README: vss ik --pose 0.2 0.6 1.5 15 10 5 and vss fk on these lengths
    [2.1224, 2.1153, 2.8805, 3.0514, 2.5667, 3.0092, 1.3142, 1.7152, 1.618].forEach((v, i) => expect(L2[i]).toBeCloseTo(v, 3));
    expect(rig.floorZ).toBe(0);
    expect(rig.ceilingZ).toBe(3);
  });
});

async function rigDoc() {
  const { readTrack } = await import("../src/mcap");
  const { zstd } = await import("./helpers");
  const tr = await readTrack(readFixture("ptp_100hz.mcap"), { zstd: await zstd() });
  return JSON.parse(tr.meta.rig);
}

describe("sha256", () => {
  it("matches node's", () => {
    for (const n of [0, 1, 55, 56, 63, 64, 65, 1000, 123457]) {
      const d = Uint8Array.from({ length: n }, (_, i) => (i * 31 + 7) & 255);
      expect(sha256Js(d)).toBe(createHash("sha256").update(d).digest("hex"));
    }
    const f = readFixture("sine_100hz.mcap");
    expect(sha256Js(f)).toBe(createHash("sha256").update(f).digest("hex"));
  });
});

describe("undo history", () => {
  it("undoes and redoes, coalescing one gesture", () => {
    const h = new History<number>();
    h.push(0, null, 0);
    h.push(1, "cell", 10);
    h.push(2, "cell", 20); // continues the same gesture: one step
    expect(h.undo(3)).toBe(1);
    expect(h.undo(1)).toBe(0);
    expect(h.undo(0)).toBe(null);
    expect(h.redo(0)).toBe(1);
    expect(h.redo(1)).toBe(3);
    expect(h.canRedo).toBe(false);
    h.push(3, "cell", 5000);
    h.seal();
    h.push(4, "cell", 5001);
    expect(h.undo(5)).toBe(4);
  });
});

describe("Retry-After", () => {
  it("reads seconds and dates", () => {
    expect(retryAfterSeconds("3")).toBe(3);
    expect(retryAfterSeconds(null)).toBe(null);
    expect(retryAfterSeconds(new Date(10_000).toUTCString(), 5_000)).toBe(5);
    expect(retryAfterSeconds("soon")).toBe(null);
  });
});
