// Frame rate while dragging: headless Chromium (Debian's, driven by playwright-core with the
// project's launch flags), one point of a big curve dragged in circles, in `<bspline-demo>` and
// in the demo, with the default layers and with every layer on; the requestAnimationFrame
// timestamps and the long tasks (PerformanceObserver "longtask") recorded in the page, and the
// time to the first draw. Reported, never asserted.
import { createReadStream, existsSync, readFileSync, statSync, writeFileSync } from "node:fs";
import { createServer } from "node:http";
import { extname, join, normalize } from "node:path";
import { SITE_CSP_META } from "../site-csp.mjs";
import { percentile } from "./timing.mjs";

const TYPES = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript; charset=utf-8",
  ".css": "text/css; charset=utf-8",
  ".json": "application/json",
  ".wasm": "application/wasm",
  ".svg": "image/svg+xml",
  ".png": "image/png",
};

/** Every layer, as `<bspline-demo layers>` names them and as the demo's hash does. */
const ELEMENT_LAYERS =
  "polygon curve segment-colors labels knots hulls samples derivatives comb bezier-points bezier-curve weights";
const DEMO_LAYERS =
  "polygon.curve.segmentColors.labels.knots.hulls.samples.derivatives.comb.bezierPoints.bezierCurve.weights";

/** A static server over `dir` on 127.0.0.1 (what the browser tests use, in plain Node); its
 * headers may be long, for the demo's links of thousands of points. */
export function serve(dir) {
  const server = createServer({ maxHeaderSize: 4 << 20 }, (req, res) => {
    const path = decodeURIComponent(new URL(req.url ?? "/", "http://x").pathname);
    let file = normalize(join(dir, path));
    if (!file.startsWith(dir)) return res.writeHead(403).end();
    if (existsSync(file) && statSync(file).isDirectory()) file = join(file, "index.html");
    if (!existsSync(file)) return res.writeHead(404).end();
    res.writeHead(200, { "content-type": TYPES[extname(file)] ?? "application/octet-stream" });
    createReadStream(file).pipe(res);
  });
  return new Promise((done) =>
    server.listen(0, "127.0.0.1", () =>
      done({
        url: `http://127.0.0.1:${server.address().port}`,
        close: () => new Promise((closed) => server.close(closed)),
      }),
    ),
  );
}

/** `count` points along a wave across the 640 × 360 design area (world pixels, y down). */
export function wavePoints(count) {
  return Array.from({ length: count }, (_, i) => [
    Math.round((20 + (600 * i) / (count - 1)) * 10) / 10,
    Math.round((180 + 120 * Math.sin(i / 6) * Math.cos(i / 41)) * 10) / 10,
  ]);
}

/** Writes the benchmark figure page into dist/site/examples/ and returns its path in the site. */
function writeFigurePage(site, points, every) {
  const name = `benchmark-${points.length}${every ? "" : "-default"}.html`;
  const layers = every ? `\n      layers="${ELEMENT_LAYERS}"` : "";
  const html = `<!doctype html>
<html lang="en">
  <head>
    <meta charset="utf-8" />
    ${SITE_CSP_META}
    <meta name="viewport" content="width=device-width, initial-scale=1" />
    <title>Benchmark: ${points.length} points, ${every ? "every layer" : "the default layers"}</title>
    <!-- Written by scripts/bench.mjs (not part of the site): the drag frame-rate figure. -->
    <script type="module" src="../standalone.js"></script>
    <link rel="stylesheet" href="benchmark.css" />
  </head>
  <body>
    <bspline-demo
      points="${JSON.stringify(points)}"${layers}
      caption="${points.length} control points, ${every ? "every layer on" : "the default layers"}"
    ></bspline-demo>
  </body>
</html>
`;
  writeFileSync(join(site, "examples", name), html);
  // The page carries the site's strict policy, under which styles come from files only.
  writeFileSync(
    join(site, "examples", "benchmark.css"),
    "body { margin: 16px; max-width: 960px; }\n",
  );
  return `/examples/${name}`;
}

// Records when the page first drew: the element's `ready` promise (it resolves once the figure
// is drawn), or the demo's `data-ready` attribute. Runs before any script of the page.
function firstDrawProbe() {
  window.__tasks = [];
  new PerformanceObserver((list) => {
    for (const e of list.getEntries()) window.__tasks.push([e.startTime, e.duration]);
  }).observe({ type: "longtask", buffered: true });
  const mark = () => {
    window.__firstDraw ??= performance.now();
  };
  customElements
    .whenDefined("bspline-demo")
    .then(() => document.querySelector("bspline-demo")?.ready)
    .then(mark, () => {});
  new MutationObserver(() => {
    if (document.documentElement?.dataset.ready === "true") mark();
  }).observe(document, { attributes: true, subtree: true, attributeFilter: ["data-ready"] });
}

function startFrames() {
  window.__frames = [];
  window.__recording = true;
  const tick = (t) => {
    if (!window.__recording) return;
    window.__frames.push(t);
    requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
}

function stopFrames() {
  window.__recording = false;
  return window.__frames;
}

/**
 * Drags from `start` in circles of radius `radius` px for `ms`, and on until the page drew
 * `minFrames` frames (at most 30 s), so that a page that takes seconds per frame still gets a
 * median. Moves are sent every few milliseconds without waiting for each (at most two in
 * flight), like a mouse that reports faster than the screen refreshes: a move is pending at
 * every frame, so every frame has a drag to draw. Returns the frame timestamps and the moves sent.
 */
async function drag(page, start, ms, minFrames, radius = 40) {
  await page.mouse.move(start.x, start.y);
  await page.mouse.down();
  await page.evaluate(startFrames);
  const began = Date.now();
  const pending = new Set();
  let moves = 0;
  for (;;) {
    const elapsed = Date.now() - began;
    if (elapsed >= ms) {
      if (elapsed >= 30_000) break;
      if ((await page.evaluate(() => window.__frames.length)) >= minFrames) break;
    }
    if (pending.size < 2) {
      const a = moves * 0.15;
      const move = page.mouse.move(
        start.x + radius * Math.sin(a),
        start.y - radius * (1 - Math.cos(a)),
      );
      pending.add(move);
      move.finally(() => pending.delete(move));
      moves++;
    }
    await new Promise((done) => setTimeout(done, 4));
  }
  await Promise.all(pending);
  const frames = await page.evaluate(stopFrames);
  await page.mouse.up();
  return { frames, moves };
}

function frameStats(frames) {
  const intervals = frames.slice(1).map((t, i) => t - frames[i]);
  if (intervals.length === 0) return { frames: frames.length };
  const sorted = [...intervals].sort((a, b) => a - b);
  return {
    frames: frames.length,
    median: sorted[sorted.length >> 1],
    p95: percentile(intervals, 95),
    max: sorted[sorted.length - 1],
    fps: ((frames.length - 1) * 1000) / (frames[frames.length - 1] - frames[0]),
  };
}

/** Points that differ between two lists of `[x, y]`. */
const changed = (a, b) => a.filter((p, i) => p[0] !== b[i]?.[0] || p[1] !== b[i]?.[1]).length;

/** The longest task (ms) that started after the first draw, and the longest during the drag. */
async function longTasks(page, firstDraw, dragStart) {
  const tasks = await page.evaluate(() => window.__tasks);
  const longest = (from) => Math.max(0, ...tasks.filter(([t]) => t >= from).map(([, d]) => d));
  return { longestTask: longest(firstDraw), longestDragTask: longest(dragStart) };
}

/**
 * Opens `path`, waits for the first draw, drags point k (in the middle) of the figure whose
 * canvas `canvas` finds and whose points `points()` reads, and measures.
 */
async function measurePage(browser, url, path, { canvas, points, ready }, { ms, minFrames }) {
  const context = await browser.newContext({
    viewport: { width: 1280, height: 900 },
    reducedMotion: "reduce", // the parameter animation paused, so only the drag draws
  });
  const page = await context.newPage();
  const errors = [];
  page.on("pageerror", (e) => errors.push(e.message));
  page.on("crash", () => errors.push("the renderer crashed"));
  await page.addInitScript(firstDrawProbe);
  await page.goto(`${url}${path}`);
  await ready(page);
  await page.waitForFunction(() => window.__firstDraw !== undefined, null, { timeout: 120_000 });
  const firstDraw = await page.evaluate(() => window.__firstDraw);
  // A moment after the first draw (what a reader takes to reach for the mouse).
  await page.evaluate(() => new Promise((done) => setTimeout(done, 500)));
  const before = await points(page);
  const box = await page.locator(canvas).boundingBox();
  const k = before.length >> 1;
  const s = box.width / 640;
  const start = { x: box.x + before[k][0] * s, y: box.y + before[k][1] * s };
  const dragStart = await page.evaluate(() => performance.now());
  const { frames, moves } = await drag(page, start, ms, minFrames);
  const tasks = await longTasks(page, firstDraw, dragStart);
  const after = await points(page);
  await context.close();
  return {
    points: before.length,
    firstDraw,
    moves,
    moved: changed(after, before),
    errors,
    ...tasks,
    ...frameStats(frames),
  };
}

const ELEMENT = {
  canvas: "bspline-demo canvas[part=canvas]",
  points: (page) => page.evaluate(() => document.querySelector("bspline-demo").points),
  ready: () => Promise.resolve(),
};
const DEMO = {
  canvas: ".bspline-figure__canvas",
  points: (page) => page.evaluate(() => window.bsplineDemo.state().points.map((p) => [p.x, p.y])),
  ready: (page) => page.waitForSelector("html[data-ready='true']", { timeout: 120_000 }),
};

/** The demo's own limit on points (`MAX_FIGURE_POINTS` in web/src/curve/limits.ts, which the
 * demo's `MAX_POINTS` is). */
function demoLimit(root) {
  const text = readFileSync(join(root, "web", "src", "curve", "limits.ts"), "utf8");
  const m = /export const MAX_FIGURE_POINTS = ([\d_]+)/.exec(text);
  return m ? Number(m[1].replaceAll("_", "")) : Number.POSITIVE_INFINITY;
}

/**
 * Measures `<bspline-demo>` and the demo at each of `counts` points (the demo at most at its
 * limit), with the default layers and with every layer, dragging for `ms` each.
 */
export async function measureFrames({ root, counts = [1000, 10_000], ms = 2000, minFrames = 10 }) {
  const site = join(root, "dist", "site");
  const { chromium } = await import("playwright-core");
  const flags = JSON.parse(readFileSync(join(root, "scripts", "chromium-flags.json"), "utf8"));
  const server = await serve(site);
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM_PATH || "/usr/bin/chromium",
    args: flags,
  });
  const limit = demoLimit(root);
  const cases = [];
  try {
    for (const count of counts) {
      const points = wavePoints(count);
      for (const every of [false, true]) {
        const layers = every ? "every layer" : "default layers";
        const page = writeFigurePage(site, points, every);
        console.log(`    <bspline-demo>, ${count} points, ${layers} …`);
        const element = await measurePage(browser, server.url, page, ELEMENT, { ms, minFrames });
        cases.push({ what: "element", layers, page: `dist/site${page}`, ...element });
        const n = Math.min(count, limit);
        const hash = `#p=${wavePoints(n)
          .map(([x, y]) => `${x},${y}`)
          .join(";")}${every ? `&l=${DEMO_LAYERS}` : ""}`;
        console.log(`    the demo, ${n} points, ${layers} …`);
        const demo = await measurePage(browser, server.url, `/index.html${hash}`, DEMO, {
          ms,
          minFrames,
        });
        cases.push({ what: "demo", layers, page: "dist/site/index.html", asked: count, ...demo });
      }
    }
    return { cases, limit, version: browser.version() };
  } finally {
    await browser.close();
    await server.close();
  }
}
