// Tests across the boundary, run after the build: the packed package (tests/package/) and the
// browser tests (tests/browser/, playwright-core driving Debian's Chromium against dist/site/).
import { defineConfig } from "vitest/config";

export default defineConfig({
  test: {
    include: ["tests/browser/**/*.test.ts", "tests/package/**/*.test.ts"],
    environment: "node",
    testTimeout: 60_000,
    hookTimeout: 60_000,
    fileParallelism: false,
  },
});
