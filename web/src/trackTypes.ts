import type { DecodedTrack } from "./mcap";

export interface LoadRequest { url: string; key: string }

export type WorkerReply =
  | { type: "progress"; stage: "download" | "decode"; fraction: number }
  | { type: "error"; message: string }
  | {
      type: "track";
      track: DecodedTrack;
      riderG: Float32Array[];
      msdvT: Float64Array;
      msdv: Float32Array[];
      sha256: string;
      etag: string;
      blob: Blob;
      bytes: number;
      timings: { download_ms: number; decode_ms: number; total_ms: number };
    };
