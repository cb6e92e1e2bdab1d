// Advanced mode of the demo at big point counts (#20, item 1), in headless Chromium (Debian's,
// driven by playwright-core with the project's launch flags) against dist/site/ (build first:
// node scripts/build.mjs): the time from navigation to `html[data-ready]`, the longest task
// (PerformanceObserver "longtask") from navigation until 2 s after ready, and the JS heap after a
// garbage collection (CDP), for links with `a=1`, for the "Advanced mode" check box on a uniform
// figure, and for the uniform figure itself (the budget: ready within 2 s, no task over 200 ms,
// heap growth proportional to n). Reported, never asserted.
//   node scripts/bench/advanced.mjs [--points 1000,2000,10000] [--timeout 60000] [--site dist/site]
import { readFileSync } from "node:fs";
import { join, resolve } from "node:path";
import { chromium } from "playwright-core";
import { serve } from "./browser.mjs";

const ROOT = resolve(import.meta.dirname, "../..");
const FLAGS = JSON.parse(readFileSync(join(ROOT, "scripts", "chromium-flags.json"), "utf8"));
const arg = (name, fallback) => {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 ? process.argv[i + 1] : fallback;
};
const SITE = resolve(arg("site", join(ROOT, "dist", "site")));
const COUNTS = arg("points", "1000,2000,10000").split(",").map(Number);
const TIMEOUT = Number(arg("timeout", "60000"));
/** n points on a wave across the design area, as the demo's link writes them. */
export function wave(n) {
  return Array.from({ length: n }, (_, i) => {
    const x = Math.round((20 + (600 * i) / (n - 1)) * 10) / 10;
    const y = Math.round((180 + 120 * Math.sin(i / 6) * Math.cos(i / 41)) * 10) / 10;
    return `${x},${y}`;
  }).join(";");
}

const LONG_TASKS = `
  globalThis.__tasks = [];
  new PerformanceObserver((list) => {
    for (const e of list.getEntries()) globalThis.__tasks.push({ start: e.startTime, ms: e.duration });
  }).observe({ type: "longtask", buffered: true });
`;

async function heapMB(page) {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send("HeapProfiler.collectGarbage");
  const { usedSize } = await cdp.send("Runtime.getHeapUsage");
  await cdp.detach();
  return usedSize / 2 ** 20;
}

/** Opens `hash`, optionally runs `then` (timed from its start), measures. */
async function measure(browser, site, hash, then) {
  const context = await browser.newContext({
    viewport: { width: 1280, height: 900 },
    reducedMotion: "reduce",
  });
  const page = await context.newPage();
  await page.addInitScript(LONG_TASKS);
  const t0 = Date.now();
  let ready = Number.NaN;
  let from = 0;
  try {
    await page.goto(`${site.url}/index.html#${hash}`, { timeout: TIMEOUT });
    await page.waitForSelector("html[data-ready='true']", { timeout: TIMEOUT });
    ready = Date.now() - t0;
    if (then) {
      from = await page.evaluate(() => performance.now());
      const t1 = Date.now();
      await then(page);
      ready = Date.now() - t1;
    }
    await page.waitForTimeout(2000);
    const tasks = await page.evaluate((f) => globalThis.__tasks.filter((t) => t.start >= f), from);
    const longest = tasks.reduce((m, t) => Math.max(m, t.ms), 0);
    const heap = await heapMB(page);
    const handles = await page.locator(".knot-handle").count();
    return { ready, longest, tasks: tasks.length, heap, handles };
  } catch (e) {
    return { ready: Number.NaN, error: String(e.message).split("\n")[0] };
  } finally {
    await context.close();
  }
}

const fmt = (r) =>
  r.error
    ? `not ready (${r.error})`
    : `ready ${r.ready} ms · longest task ${Math.round(r.longest)} ms (${r.tasks} long tasks) · heap ${r.heap.toFixed(1)} MB · ${r.handles} knot sliders`;

const site = await serve(SITE);
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM_PATH || "/usr/bin/chromium",
  args: FLAGS,
});
try {
  for (const n of COUNTS) {
    const p = `p=${wave(n)}`;
    console.log(`${n} points, uniform (a=0): ${fmt(await measure(browser, site, p))}`);
    console.log(`${n} points, a=1 (degree 3): ${fmt(await measure(browser, site, `a=1&${p}`))}`);
    console.log(`${n} points, a=1&deg=7: ${fmt(await measure(browser, site, `a=1&deg=7&${p}`))}`);
    const box = await measure(browser, site, p, async (page) => {
      await page.locator("#advanced-checkbox").check();
      await page.waitForSelector(".knot-editor:not([hidden])", { timeout: TIMEOUT });
      await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => setTimeout(r))));
    });
    console.log(`${n} points, "Advanced mode" check box: ${fmt(box)} (ready: after the click)`);
  }
} finally {
  await browser.close();
  await site.close();
}
