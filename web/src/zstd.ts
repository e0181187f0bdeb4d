// zstd decompression for MCAP chunks in the browser.
//
// Foxglove's zstd build (@foxglove/wasm-zstd, the one Foxglove's own player uses) decompresses
// the 180 s benchmark track's 140 MB of chunks in ~0.5 s; the pure-JS `fzstd` took 14 s and
// three.js's bundled `zstddec` 1.5 s (measured on this machine, Node 20). The package's
// JavaScript glue is CommonJS for Node (Buffer, require), so the .wasm file is instantiated here
// directly: its two imports are emscripten's heap-resize and memcpy helpers, its exports are
// (minified) memory c, ctors d, malloc f, free g, decompress j — fixed for the pinned 1.0.1 in
// the lock file and checked at load. Should they not match, three's zstddec is the fallback.

export interface Zstd {
  decompress(src: Uint8Array, size: number): Uint8Array;
  name: string;
}

interface ZstdExports {
  c: WebAssembly.Memory;
  d: () => void;
  f: (n: number) => number;
  g: (p: number) => void;
  j: (dst: number, dstSize: number, src: number, srcSize: number) => number;
}

export async function instantiateFoxgloveZstd(wasm: BufferSource): Promise<Zstd> {
  let memory: WebAssembly.Memory | null = null;
  let heap = new Uint8Array(0);
  const refresh = () => { if (heap.buffer !== memory!.buffer) heap = new Uint8Array(memory!.buffer); };
  const imports = {
    a: {
      // _emscripten_resize_heap(requestedSize)
      a: (requested: number) => {
        requested >>>= 0;
        const old = memory!.buffer.byteLength;
        const max = 2147483648;
        if (requested > max) return 0;
        for (let cut = 1; cut <= 4; cut *= 2) {
          let size = Math.min(old * (1 + 0.2 / cut), requested + 100663296);
          size = Math.min(max, Math.ceil(Math.max(requested, size) / 65536) * 65536);
          try {
            memory!.grow((size - old + 65535) >>> 16);
            refresh();
            return 1;
          } catch {
            /* try a smaller step */
          }
        }
        return 0;
      },
      // _emscripten_memcpy_big(dest, src, num)
      b: (dest: number, src: number, num: number) => { refresh(); heap.copyWithin(dest, src, src + num); },
    },
  };
  const { instance } = await WebAssembly.instantiate(wasm, imports);
  const ex = instance.exports as unknown as ZstdExports;
  if (!(ex.c instanceof WebAssembly.Memory) || typeof ex.f !== "function" || typeof ex.j !== "function" || typeof ex.g !== "function") {
    throw new Error("unexpected exports of the zstd module");
  }
  memory = ex.c;
  refresh();
  if (typeof ex.d === "function") ex.d();
  return {
    name: "foxglove-wasm-zstd",
    decompress(src: Uint8Array, size: number): Uint8Array {
      const ps = ex.f(src.byteLength);
      const pd = ex.f(Math.max(1, size));
      if (!ps || !pd) throw new Error("zstd: out of memory");
      try {
        refresh();
        heap.set(src, ps);
        const n = ex.j(pd, size, ps, src.byteLength);
        if (n < 0 || n !== size) throw new Error(`zstd: chunk decompressed to ${n} bytes, expected ${size}`);
        refresh();
        return heap.slice(pd, pd + n);
      } finally {
        ex.g(ps);
        ex.g(pd);
      }
    },
  };
}

/** three.js's zstddec (wasm inlined): slower, but with named exports. */
export async function threeZstd(): Promise<Zstd> {
  const { ZSTDDecoder } = await import("three/examples/jsm/libs/zstddec.module.js");
  const d = new ZSTDDecoder();
  await d.init();
  return { name: "zstddec", decompress: (src, size) => d.decode(src, size) };
}

let cached: Promise<Zstd> | null = null;

/** The decompressor, loaded once: Foxglove's wasm fetched from `wasmUrl`, else zstddec. */
export function loadZstd(wasmUrl: string | (() => Promise<BufferSource>)): Promise<Zstd> {
  if (!cached) {
    cached = (async () => {
      try {
        const bytes = typeof wasmUrl === "string" ? await (await fetch(wasmUrl)).arrayBuffer() : await wasmUrl();
        return await instantiateFoxgloveZstd(bytes);
      } catch {
        return threeZstd();
      }
    })();
  }
  return cached;
}
