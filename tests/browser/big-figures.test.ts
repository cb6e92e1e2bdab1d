/**
 * The largest figures the demo and the element accept (10,000 points), and figures at the
 * coordinate bound (±1e300), in headless Chromium: the tab must not crash, the figure must get
 * drawn and the page must keep answering while a point is dragged. The time to the first draw
 * and the longest task after it are measured and printed (they depend on the machine: the bounds
 * asserted here only catch a freeze, the goals are in issue #8).
 */
import type { Browser, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import {
  collectErrors,
  launchBrowser,
  newPage,
  SITE,
  type StaticServer,
  serveStatic,
} from "./harness.js";

const BIG = 10_000;
/** A task this long means the page froze (the goal is < 100 ms; see the module comment). */
const FREEZE_MS = 5_000;

/** n points in a zigzag over the design area (the worst case for drawing: long crossing lines). */
function zigzag(n: number, scale = 1): [number, number][] {
  return Array.from({ length: n }, (_, i) => [
    (20 + (600 * i) / n) * scale,
    (180 + 150 * Math.sin(i * 0.7)) * scale,
  ]);
}

const elementPage = (points: [number, number][], layers = "") => ({
  body: `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>big</title>
<script type="module" src="/standalone.js"></script></head><body>
<bspline-demo id="big" points='${JSON.stringify(points)}'${layers ? ` layers="${layers}"` : ""}></bspline-demo>
</body></html>`,
});

const ROUTES = {
  "/favicon.ico": { type: "image/x-icon", body: "" },
  "/t/big.html": elementPage(zigzag(BIG)),
  "/t/big-all-layers.html": elementPage(
    zigzag(BIG),
    "polygon curve segment-colors labels knots hulls samples derivatives comb bezier-points bezier-curve weights",
  ),
  "/t/far.html": elementPage([
    [-1e300, -1e300],
    [1e300, 5e299],
    [320, 180],
    [-7e299, 1e300],
    [1e300, -1e300],
    [400, 100],
  ]),
  "/t/far-many.html": elementPage(zigzag(1000, 1e297)),
};

let server: StaticServer;
let browser: Browser;

beforeAll(async () => {
  server = await serveStatic(SITE, { routes: ROUTES });
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
  await server?.close();
});

interface Measured {
  crashed: boolean;
  errors: string[];
  /** ms from navigation to the first draw. */
  firstDraw: number;
  /** The longest task after the first draw, in ms (the drag included). */
  longestTask: number;
}

/** Opens `path`, waits for the first draw (`ready()` in the page), drags a point, measures. */
async function measure(
  path: string,
  ready: (page: Page) => Promise<number>,
  handles: (page: Page) => Promise<void>,
): Promise<Measured> {
  const { context, page } = await newPage(browser, { reducedMotion: "reduce" });
  let crashed = false;
  page.on("crash", () => {
    crashed = true;
  });
  const errors = collectErrors(page);
  await page.addInitScript(() => {
    const tasks: [number, number][] = [];
    Object.assign(window, { __tasks: tasks });
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) tasks.push([e.startTime, e.duration]);
    }).observe({ type: "longtask", buffered: true });
  });
  await page.goto(`${server.url}${path}`);
  const firstDraw = await ready(page);
  await handles(page);
  // Still answering: a round trip through the page's event loop.
  await page.evaluate(() => new Promise((done) => requestAnimationFrame(done)));
  const tasks = await page.evaluate(() => (window as unknown as { __tasks: number[][] }).__tasks);
  const longestTask = Math.max(0, ...tasks.filter(([s]) => s >= firstDraw).map(([, d]) => d));
  await context.close();
  return { crashed, errors, firstDraw, longestTask };
}

/** Drags the handle `selector` finds (inside `root`'s shadow root, if any) over 20 frames. */
async function drag(page: Page, host: string | null, index: (n: number) => number): Promise<void> {
  await page.evaluate(
    async ({ host, at }) => {
      const root: ParentNode = host
        ? ((document.querySelector(host) as HTMLElement).shadowRoot as ShadowRoot)
        : document;
      const handles = root.querySelectorAll<HTMLElement>(".bspline-figure__handle");
      const h = handles[Math.min(handles.length - 1, Math.max(0, Math.floor(at)))];
      const box = h.getBoundingClientRect();
      const x = box.left + box.width / 2;
      const y = box.top + box.height / 2;
      const event = (type: string, d: number) =>
        new PointerEvent(type, {
          clientX: x + d,
          clientY: y + d,
          pointerId: 1,
          isPrimary: true,
          pointerType: "mouse",
          button: 0,
          bubbles: true,
          composed: true,
        });
      h.dispatchEvent(event("pointerdown", 0));
      for (let i = 1; i <= 20; i++) {
        h.dispatchEvent(event("pointermove", i));
        await new Promise((done) => requestAnimationFrame(done));
      }
      h.dispatchEvent(event("pointerup", 20));
      await new Promise((done) => requestAnimationFrame(done));
    },
    { host, at: index(BIG) },
  );
}

const elementReady = (page: Page) =>
  page.evaluate(async () => {
    await (document.getElementById("big") as unknown as { ready: Promise<void> }).ready;
    await new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done)));
    return performance.now();
  });

function report(what: string, m: Measured): void {
  console.log(
    `${what}: first draw after ${m.firstDraw.toFixed(0)} ms, longest task after it ${m.longestTask.toFixed(0)} ms`,
  );
  expect(m.crashed, what).toBe(false);
  expect(m.errors, what).toEqual([]);
  expect(m.longestTask, what).toBeLessThan(FREEZE_MS);
}

describe("big figures", () => {
  it(`<bspline-demo> with ${BIG.toLocaleString("en-US")} points: drawn, and a point drags`, async () => {
    const m = await measure("/t/big.html", elementReady, (page) =>
      drag(page, "#big", (n) => n / 2),
    );
    report(`element, ${BIG} points`, m);
  });

  it(`<bspline-demo> with ${BIG.toLocaleString("en-US")} points and every layer`, async () => {
    const m = await measure("/t/big-all-layers.html", elementReady, (page) =>
      drag(page, "#big", (n) => n / 3),
    );
    report(`element, ${BIG} points, every layer`, m);
  });

  it("<bspline-demo> with points at the coordinate bound (±1e300) does not crash the tab", async () => {
    const m = await measure("/t/far.html", elementReady, (page) => drag(page, "#big", () => 2));
    report("element, points near ±1e300", m);
    const far = await measure("/t/far-many.html", elementReady, (page) =>
      drag(page, "#big", () => 0),
    );
    report("element, 1,000 points scaled by 1e297", far);
  });

  it(`embed.html with ${BIG.toLocaleString("en-US")} points in its query`, async () => {
    const query = `points=${encodeURIComponent(JSON.stringify(zigzag(BIG)))}`;
    const m = await measure(
      `/embed.html?${query}`,
      (page) =>
        page.evaluate(async () => {
          const el = document.querySelector("bspline-demo") as unknown as { ready: Promise<void> };
          await el.ready;
          await new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done)));
          return performance.now();
        }),
      (page) => drag(page, "bspline-demo", (n) => n / 2),
    );
    report(`embed.html, ${BIG} points`, m);
  });

  it(`the demo with ${BIG.toLocaleString("en-US")} points from a link: drawn, labelled in summary, a point drags`, async () => {
    const points = zigzag(BIG)
      .map(([x, y]) => `${x.toFixed(1)},${y.toFixed(1)}`)
      .join(";");
    const m = await measure(
      `/index.html#p=${points}`,
      async (page) => {
        await page.waitForSelector("html[data-ready='true']", { timeout: 60_000 });
        const count = await page.locator("#counts").getAttribute("data-segments");
        expect(Number(count)).toBe(BIG - 3);
        const svg = await page.evaluate(() =>
          (
            window as unknown as { bsplineDemo: { figure: { toSVG(): string } } }
          ).bsplineDemo.figure.toSVG(),
        );
        expect(svg).toContain("Labels: only P₀ and the last point");
        return page.evaluate(() => performance.now());
      },
      (page) => drag(page, null, (n) => n / 2),
    );
    report(`demo, ${BIG} points`, m);
  });
});
