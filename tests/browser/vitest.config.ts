// Tests across the boundary, run after the build: the packed package (tests/package/) and the
// browser tests (tests/browser/, playwright-core driving Debian's Chromium against dist/site/).
//
// Design: Vitest + playwright-core, files in parallel, one shared browser. global-setup.ts starts
// ONE Chromium (`chromium.launchServer()`) and the shared static servers (dist/site/ plain, and
// dist/site/ and dist/ under the strict CSP with the test pages of pages.ts) once per run and
// hands their addresses to the files with `provide`/`inject`; each file connects to the browser
// (`chromium.connect()`, harness.ts `launchBrowser`) and opens a fresh context per test, so files
// share no state (storage, permissions, routes) and can run in parallel in separate workers. Tests
// that need a server of their own (a broken .wasm, another policy, a temp project) still start
// one; it is an in-process Node server, cheap, unlike a browser launch.
// Why not Vitest's browser mode: the tests drive pages from Node (several contexts per test,
// emulated phones and colour schemes, reloads, CDP memory counters, axe, screenshots, servers with
// their own headers), which browser mode, running the test inside one page, does not offer.
// Why not @playwright/test: its fixtures would do the same job, but every file would move to
// another runner's test/expect API; Vitest already runs everything else, and its globalSetup,
// provide/inject and file parallelism are all this needed.
//
// Soak tests (long-session, big-figures: minutes each) run only with BSPLINE_SOAK=1 (`npm run
// test:soak`, scripts/test.mjs --soak), then one file at a time (they measure the page's memory
// and its longest task); `npm test` runs every other file.
// maxWorkers: 3 on 2 cores, since a worker mostly waits on its pages in the shared browser;
// BROWSER_TEST_WORKERS=<n> overrides it (2 against 3 and 4 is still to be measured on a quiet machine).
import { configDefaults, defineConfig } from "vitest/config";

const SOAK = ["tests/browser/long-session.test.ts", "tests/browser/big-figures.test.ts"];
const soak = process.env.BSPLINE_SOAK === "1";

export default defineConfig({
  test: {
    include: soak ? SOAK : ["tests/browser/**/*.test.ts", "tests/package/**/*.test.ts"],
    exclude: [...configDefaults.exclude, ...(soak ? [] : SOAK)],
    environment: "node",
    globalSetup: ["tests/browser/global-setup.ts"],
    // Hang guards, not timings: generous, because files run side by side on a shared machine.
    testTimeout: 120_000,
    hookTimeout: 120_000,
    fileParallelism: !soak,
    maxWorkers: soak ? 1 : Number(process.env.BROWSER_TEST_WORKERS || 3),
  },
});
