// Build: `npm run build` writes the bundle into ../api/webapp (committed, shipped as package data,
// served by api/routers/web.py). Content-hashed file names, no source maps, no timestamps: the same
// sources and lock file give byte-identical output (tests/web/test_frontend.py checks it).
import { defineConfig } from "vitest/config";

export default defineConfig({
  base: "/",
  esbuild: { jsx: "automatic", jsxImportSource: "preact", legalComments: "none" },
  build: {
    outDir: "../api/webapp",
    emptyOutDir: true,
    assetsDir: "assets",
    sourcemap: false,
    target: "es2022",
    chunkSizeWarningLimit: 1500,
    modulePreload: { polyfill: false },
    reportCompressedSize: false,
  },
  worker: { format: "es" },
  server: {
    // `npm run dev` next to `make serve`: the API stays on the service's origin
    proxy: { "/v1": "http://127.0.0.1:8000", "/samples.json": "http://127.0.0.1:8000" },
  },
  test: { include: ["test/**/*.test.ts"], environment: "node", testTimeout: 30000 },
});
