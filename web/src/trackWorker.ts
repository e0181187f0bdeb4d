// Web worker: downloads a verified track, checks its sha256 against the ETag, decodes it and
// derives rider G and the running MSDV, off the main thread (the editor stays responsive and
// playback never stutters while a 50 MB track loads).

import zstdWasmUrl from "@foxglove/wasm-zstd/dist/wasm-zstd.wasm?url";
import { foxgloveGeneric, readTrack, TrackReader, type DecodedTrack } from "./mcap";
import { sha256Hex } from "./sha256";
import { riderG, runningMsdv } from "./track";
import { loadZstd } from "./zstd";
import type { LoadRequest, WorkerReply } from "./trackTypes";

const post = (m: WorkerReply, transfer: Transferable[] = []) => (self as unknown as Worker).postMessage(m, transfer);

// loaded as the worker starts (when a compile starts: ready when its track is), once for every load
void loadZstd(zstdWasmUrl);
void foxgloveGeneric().catch(() => undefined); // (a failure shows at the load that needs it)

self.onmessage = async (ev: MessageEvent<LoadRequest>) => {
  const req = ev.data;
  const t0 = performance.now();
  try {
    const zstdP = loadZstd(zstdWasmUrl);
    const genericP = foxgloveGeneric();
    let res = await fetch(req.url, { headers: { Authorization: `Bearer ${req.key}` }, cache: "no-store" });
    for (let attempt = 1; (res.status === 503 || res.status === 429) && attempt <= 4; attempt++) {
      const after = Number(res.headers.get("Retry-After"));
      await new Promise((r) => setTimeout(r, 1000 * Math.min(30, Number.isFinite(after) && after >= 0 ? after : 2 ** attempt)));
      res = await fetch(req.url, { headers: { Authorization: `Bearer ${req.key}` }, cache: "no-store" });
    }
    if (!res.ok) {
      let detail = `HTTP ${res.status}`;
      try { const p = await res.json(); detail = p.detail || p.title || detail; } catch { /* not json */ }
      throw new Error(`download failed: ${detail}`);
    }
    const etag = (res.headers.get("ETag") ?? "").replace(/^W\//, "").replace(/"/g, "");
    const total = Number(res.headers.get("Content-Length")) || 0;
    const [zstd, generic] = await Promise.all([zstdP, genericP]);
    let bytes: Uint8Array;
    let tr: DecodedTrack;
    let tDownload: number;
    let decodeMs = 0;
    if (res.body && total) {
      // decode while downloading: each complete record (a chunk) as soon as it is in
      bytes = new Uint8Array(total);
      const reader = new TrackReader(bytes, { zstd, generic }, Math.ceil(total / 200)); // ~274 B a sample at 1 kHz
      const body = res.body.getReader();
      let got = 0, last = 0;
      for (;;) {
        const { done, value } = await body.read();
        if (done) break;
        if (got + value.length > bytes.length) throw new Error("the track is longer than its Content-Length");
        bytes.set(value, got);
        got += value.length;
        const a = performance.now();
        reader.advance(got);
        decodeMs += performance.now() - a;
        if (got - last > 2e6) { last = got; post({ type: "progress", stage: "download", fraction: got / total }); }
      }
      if (got !== bytes.length) throw new Error(`the download stopped at ${got} of ${total} bytes`);
      tDownload = performance.now();
      const a = performance.now();
      tr = reader.finish();
      decodeMs += performance.now() - a;
    } else {
      bytes = new Uint8Array(await res.arrayBuffer());
      tDownload = performance.now();
      const a = performance.now();
      tr = await readTrack(bytes, { zstd, generic });
      decodeMs = performance.now() - a;
    }
    const shaP = sha256Hex(bytes);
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
      timings: { download_ms: tDownload - t0, decode_ms: decodeMs, total_ms: performance.now() - t0 },
    }, transfer);
  } catch (e) {
    post({ type: "error", message: (e as Error).message ?? String(e) });
  }
};
