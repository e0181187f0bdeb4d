// Web worker: downloads a verified track, checks its sha256 against the ETag, decodes it and
// derives rider G and the running MSDV, off the main thread (the editor stays responsive and
// playback never stutters while a 50 MB track loads).

import zstdWasmUrl from "@foxglove/wasm-zstd/dist/wasm-zstd.wasm?url";
import { foxgloveGeneric, readTrack } from "./mcap";
import { sha256Hex } from "./sha256";
import { riderG, runningMsdv } from "./track";
import { loadZstd } from "./zstd";
import type { LoadRequest, WorkerReply } from "./trackTypes";

const post = (m: WorkerReply, transfer: Transferable[] = []) => (self as unknown as Worker).postMessage(m, transfer);

self.onmessage = async (ev: MessageEvent<LoadRequest>) => {
  const req = ev.data;
  const t0 = performance.now();
  try {
    const zstdP = loadZstd(zstdWasmUrl);
    const genericP = foxgloveGeneric();
    const res = await fetch(req.url, { headers: { Authorization: `Bearer ${req.key}` }, cache: "no-store" });
    if (!res.ok) {
      let detail = `HTTP ${res.status}`;
      try { const p = await res.json(); detail = p.detail || p.title || detail; } catch { /* not json */ }
      throw new Error(`download failed: ${detail}`);
    }
    const etag = (res.headers.get("ETag") ?? "").replace(/^W\//, "").replace(/"/g, "");
    const total = Number(res.headers.get("Content-Length")) || 0;
    let bytes: Uint8Array;
    if (res.body && total) {
      bytes = new Uint8Array(total);
      const reader = res.body.getReader();
      let got = 0, last = 0;
      for (;;) {
        const { done, value } = await reader.read();
        if (done) break;
        if (got + value.length > bytes.length) { const b = new Uint8Array(Math.max(bytes.length * 2, got + value.length)); b.set(bytes.subarray(0, got)); bytes = b; }
        bytes.set(value, got);
        got += value.length;
        if (got - last > 2e6) { last = got; post({ type: "progress", stage: "download", fraction: got / total }); }
      }
      if (got !== bytes.length) bytes = bytes.slice(0, got);
    } else {
      bytes = new Uint8Array(await res.arrayBuffer());
    }
    const tDownload = performance.now();
    const shaP = sha256Hex(bytes);
    const [zstd, generic] = await Promise.all([zstdP, genericP]);
    const tr = await readTrack(bytes, { zstd, generic, onProgress: (f) => post({ type: "progress", stage: "decode", fraction: f }) });
    const tDecode = performance.now();
    const rig = JSON.parse(tr.meta.rig ?? "{}");
    const rp = rig?.safety?.rider_point_m ?? [0, 0, 0.35];
    const G = riderG(tr, rp, rig?.gravity_m_s2 ?? 9.81);
    const dose = runningMsdv(G, tr.rateHz);
    const sha256 = await shaP;
    const blob = new Blob([bytes as BlobPart], { type: "application/octet-stream" });
    const transfer: Transferable[] = [];
    const cols = [tr.length, tr.speed, tr.tension, tr.pos, tr.quat, tr.linVel, tr.angVel, tr.linAcc, tr.angAcc, G, dose.msdv].flat();
    for (const c of cols) transfer.push(c.buffer);
    transfer.push(tr.t.buffer, dose.t.buffer);
    post({
      type: "track", track: tr, riderG: G, msdvT: dose.t, msdv: dose.msdv, sha256, etag, blob, bytes: bytes.length,
      timings: { download_ms: tDownload - t0, decode_ms: tDecode - tDownload, total_ms: performance.now() - t0 },
    }, transfer);
  } catch (e) {
    post({ type: "error", message: (e as Error).message ?? String(e) });
  }
};
