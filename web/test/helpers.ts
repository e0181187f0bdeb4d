import { readFileSync, readdirSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { instantiateFoxgloveZstd, type Zstd } from "../src/zstd";

export const HERE = dirname(fileURLToPath(import.meta.url));
export const ROOT = join(HERE, "..", "..");
export const fixture = (name: string) => join(HERE, "fixtures", name);
export const readFixture = (name: string) => new Uint8Array(readFileSync(fixture(name)));
export const json = (name: string) => JSON.parse(readFileSync(fixture(name), "utf8"));

let z: Promise<Zstd> | null = null;
export function zstd(): Promise<Zstd> {
  z ??= instantiateFoxgloveZstd(readFileSync(join(HERE, "..", "node_modules", "@foxglove", "wasm-zstd", "dist", "wasm-zstd.wasm")));
  return z;
}

export function sampleRides(): { name: string; text: string }[] {
  const dir = join(ROOT, "rides");
  return readdirSync(dir).filter((f) => f.endsWith(".yaml")).sort().map((f) => ({ name: f, text: readFileSync(join(dir, f), "utf8") }));
}
