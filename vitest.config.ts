// Unit tests (no browser): web/test/** mirrors web/src/**. They import web/src/node.ts, whose init()
// reads web/src/wasm/bspline_wasm_bg.wasm from disk (built by `node scripts/build.mjs --wasm`).
import { defineConfig } from "vitest/config";

export default defineConfig({
  test: {
    include: ["web/test/**/*.test.ts"],
    environment: "node",
  },
});
