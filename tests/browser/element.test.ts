/**
 * <bspline-demo> in a real browser (issue #4): the standalone bundle under a strict CSP, several
 * figures with hostile attributes, keyboard edits in the shadow DOM, the change event, property
 * round-trips, lazy loading, the ESM element build, the iframe route and the course page.
 *
 * Needs the built site: `node scripts/build.mjs`.
 */
import { existsSync, mkdirSync } from "node:fs";
import { join } from "node:path";
import { AxeBuilder } from "@axe-core/playwright";
import type { Browser, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import {
  collectErrors,
  launchBrowser,
  newPage,
  ROOT,
  SITE,
  type StaticServer,
  serveStatic,
} from "./harness.js";

const CSP = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'";
const cspHeaders = (path: string): Record<string, string> =>
  path.endsWith(".html") || path.endsWith("/") ? { "content-security-policy": CSP } : {};

const page = (body: string, script = "/standalone.js"): { body: string } => ({
  body: `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>test</title>
<link rel="stylesheet" href="/t/test.css">
<script type="module" src="${script}"></script></head><body>${body}</body></html>`,
});

const SIX = JSON.stringify([
  [60, 280],
  [140, 80],
  [300, 70],
  [360, 280],
  [500, 290],
  [590, 100],
]);

const ROUTES = {
  "/favicon.ico": { type: "image/x-icon", body: "" },
  // Small figures, so that all of them are in view at once (they load lazily otherwise).
  "/t/test.css": {
    type: "text/css",
    body: "bspline-demo { display: inline-block; width: 300px; vertical-align: top; margin: 4px; }\n#spacer { height: 4000px; }",
  },
  "/t/figures.html": page(`
    <bspline-demo id="good" points='${SIX}' caption="Good figure"></bspline-demo>
    <bspline-demo id="html" points='<img src=x onerror=alert(1)>'></bspline-demo>
    <bspline-demo id="json" points='[[1,2],[3,4'></bspline-demo>
    <bspline-demo id="few" points='[[10,10],[50,50]]'></bspline-demo>
    <bspline-demo id="text" points='[[1,"a"],[2,3],[4,5],[6,7]]'></bspline-demo>
    <bspline-demo id="caption" lesson="closed-m6" caption='<img src=y onerror=alert(2)>'></bspline-demo>
    <bspline-demo id="closed" points='[[100,100],[300,80],[320,260],[90,250]]' closed></bspline-demo>`),
  "/t/lazy.html": page(`
    <div id="spacer"></div>
    <bspline-demo id="far1" points='${SIX}'></bspline-demo>
    <bspline-demo id="far2" lesson="triplicate"></bspline-demo>`),
  "/t/motion.html": page(
    `<bspline-demo id="anim" lesson="blending" autoplay speed="1"></bspline-demo>`,
  ),
  "/t/esm.html": {
    body: `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>esm</title>
<script type="module" src="/t/esm.js"></script></head><body>
<bspline-demo id="esm" points='${SIX}'></bspline-demo></body></html>`,
  },
  "/t/esm.js": {
    type: "text/javascript",
    body: `import { BSplineDemoElement } from "/element.js";
await import("/standalone.js"); // a second copy on the page: must not throw
window.__sameClass = customElements.get("bspline-demo") === BSplineDemoElement;
window.__imported = true;`,
  },
};

let browser: Browser;
let site: StaticServer;
let dist: StaticServer;

beforeAll(async () => {
  if (!existsSync(join(SITE, "standalone.js")) || !existsSync(join(ROOT, "dist", "element.js"))) {
    throw new Error("dist/ is not built: run `node scripts/build.mjs` first");
  }
  site = await serveStatic(SITE, { headers: cspHeaders, routes: ROUTES });
  dist = await serveStatic(join(ROOT, "dist"), { headers: cspHeaders, routes: ROUTES });
  browser = await launchBrowser();
});

afterAll(async () => {
  await browser?.close();
  await site?.close();
  await dist?.close();
});

/** A page that records warnings, CSP violations, dialogs, requests and change events. */
async function open(path: string, server = site, options: Parameters<typeof newPage>[1] = {}) {
  const { context, page } = await newPage(browser, options);
  const errors = collectErrors(page);
  const warnings: string[] = [];
  const requests: string[] = [];
  const dialogs: string[] = [];
  page.on("console", (msg) => {
    if (msg.type() === "warning") warnings.push(msg.text());
  });
  page.on("request", (req) => requests.push(new URL(req.url()).pathname));
  page.on("dialog", async (d) => {
    dialogs.push(d.message());
    await d.dismiss();
  });
  await page.addInitScript(() => {
    const w = window as unknown as Record<string, unknown>;
    const violations: string[] = [];
    const changes: unknown[] = [];
    w.__violations = violations;
    w.__changes = changes;
    w.__wasmInstantiations = 0;
    document.addEventListener("securitypolicyviolation", (e) =>
      violations.push(`${e.violatedDirective} ${e.blockedURI}`),
    );
    document.addEventListener("change", (e) => {
      const ce = e as CustomEvent;
      changes.push({
        target: (e.target as Element).id,
        bubbles: e.bubbles,
        composed: e.composed,
        detail: ce.detail,
      });
    });
    for (const name of ["instantiate", "instantiateStreaming"] as const) {
      const original = WebAssembly[name] as (...args: unknown[]) => unknown;
      (WebAssembly as unknown as Record<string, unknown>)[name] = function (...args: unknown[]) {
        w.__wasmInstantiations = (w.__wasmInstantiations as number) + 1;
        return original.apply(this, args);
      };
    }
  });
  await page.goto(server.url + path);
  return { context, page, errors, warnings, requests, dialogs };
}

const violations = (page: Page) =>
  page.evaluate(() => (window as unknown as { __violations: string[] }).__violations);
const changes = (page: Page) =>
  page.evaluate(() => (window as unknown as { __changes: unknown[] }).__changes) as Promise<
    {
      target: string;
      bubbles: boolean;
      composed: boolean;
      detail: { points: [number, number][]; closed: boolean };
    }[]
  >;

describe("<bspline-demo> from standalone.js under a strict CSP", () => {
  it("draws the good figures, reports bad attributes as text, and injects nothing", async () => {
    const { context, page, errors, warnings, requests, dialogs } = await open("/t/figures.html");
    await page.evaluate(() =>
      Promise.all(
        ["good", "caption", "closed"].map(
          (id) => (document.getElementById(id) as HTMLElement & { ready: Promise<void> }).ready,
        ),
      ),
    );
    await page.waitForTimeout(100);

    const report = await page.evaluate(() => {
      const out: Record<string, unknown> = {};
      for (const el of document.querySelectorAll("bspline-demo")) {
        const root = el.shadowRoot as ShadowRoot;
        // Before the figure exists the element shows errors itself; afterwards the figure's
        // message area does (sticky). Either way it is the text a reader sees.
        const own = root.querySelector(".message") as HTMLElement;
        const figure = root.querySelector(".bspline-figure__message") as HTMLElement | null;
        out[el.id] = {
          message: !own.hidden && own.textContent ? own.textContent : (figure?.textContent ?? ""),
          canvas: root.querySelectorAll("canvas[part=canvas]").length,
          segmentCount: (el as unknown as { segmentCount: number }).segmentCount,
          caption: root.querySelector("[part=caption]")?.textContent,
          images: root.querySelectorAll("img").length,
          styleElements: root.querySelectorAll("style").length,
        };
      }
      return { figures: out, images: document.querySelectorAll("img").length };
    });
    const f = report.figures as Record<string, Record<string, unknown>>;
    expect(report.images).toBe(0);
    expect(dialogs).toEqual([]);
    for (const [id, r] of Object.entries(f)) {
      expect(r.images, id).toBe(0);
      expect(r.styleElements, id).toBe(0);
    }
    expect(f.good).toMatchObject({
      message: "",
      canvas: 1,
      segmentCount: 3,
      caption: "Good figure",
    });
    expect(f.html.message).toMatch(/^points: expected a JSON array of \[x, y\] pairs \(.+\)/);
    expect(f.json.message).toMatch(/^points: expected a JSON array of \[x, y\] pairs \(/);
    expect(f.few.message).toBe("points: 2 points make no segment; an open curve needs at least 4");
    expect(f.text.message).toBe('points: P0 y is the text "a", expected a number');
    expect(f.caption).toMatchObject({
      message: "",
      segmentCount: 4,
      caption: "<img src=y onerror=alert(2)>",
    });
    expect(f.closed).toMatchObject({ message: "", segmentCount: 4 });

    // The too-few figure still shows what it can: its two points, as handles.
    const fewHandles = await page
      .locator("#few")
      .getByRole("button", { name: /^Control point P/ })
      .count();
    expect(fewHandles).toBe(2);

    // Exactly one warning per bad figure, each naming the attribute.
    expect(warnings.filter((w) => w.includes("points:"))).toHaveLength(4);
    expect(warnings).toHaveLength(4);
    expect(errors).toEqual([]);
    expect(await violations(page)).toEqual([]);
    // The standalone bundle makes no request besides itself (the browser may ask for a favicon).
    expect(requests.filter((p) => p !== "/favicon.ico")).toEqual([
      "/t/figures.html",
      "/t/test.css",
      "/standalone.js",
    ]);
    await context.close();
  });

  it("edits with the keyboard inside the shadow root and fires change (bubbles, composed)", async () => {
    const { context, page, errors } = await open("/t/figures.html");
    await page.evaluate(
      () => (document.getElementById("good") as HTMLElement & { ready: Promise<void> }).ready,
    );
    const handle = page.locator("#good").getByRole("button", { name: /^Control point P1\b/ });
    await expect(handle.getAttribute("aria-label")).resolves.toBe("Control point P1 at (140, 80)");
    await handle.focus();
    await page.keyboard.press("ArrowRight");
    await page.waitForTimeout(50);
    const events = await changes(page);
    expect(events).toHaveLength(1);
    expect(events[0]).toMatchObject({ target: "good", bubbles: true, composed: true });
    expect(events[0].detail.closed).toBe(false);
    expect(events[0].detail.points[1]).toEqual([141, 80]);
    expect(Object.keys(events[0].detail).sort()).toEqual(["closed", "points"]);
    const after = await page.evaluate(() => ({
      good: (document.getElementById("good") as unknown as { points: number[][] }).points[1],
      other: (document.getElementById("closed") as unknown as { points: number[][] }).points[1],
    }));
    expect(after).toEqual({ good: [141, 80], other: [300, 80] });
    expect(errors).toEqual([]);
    expect(await violations(page)).toEqual([]);
    await context.close();
  });

  it("round-trips the properties, without change events for programmatic sets", async () => {
    const { context, page, errors } = await open("/t/figures.html");
    const result = await page.evaluate(async () => {
      type Demo = HTMLElement & {
        points: [number, number][];
        closed: boolean;
        segmentCount: number;
        ready: Promise<void>;
        layers: string;
        readOnly: boolean;
        height: number;
      };
      const el = document.getElementById("good") as Demo;
      await el.ready;
      const copy = el.points;
      copy[0][0] = -999;
      const untouched = el.points[0][0];
      el.points = [
        [10, 10],
        [100, 20],
        [200, 200],
        [300, 40],
        [400, 300],
      ];
      const open = { n: el.points.length, segments: el.segmentCount };
      el.closed = true;
      const closed = { segments: el.segmentCount, attr: el.hasAttribute("closed") };
      el.setAttribute("closed", "false");
      const viaAttribute = { closed: el.closed, segments: el.segmentCount };
      el.readOnly = true;
      el.layers = "polygon curve comb";
      el.height = 300;
      let throws = "";
      try {
        el.points = [[1, Number.NaN]] as [number, number][];
      } catch (e) {
        throws = `${(e as Error).name}: ${(e as Error).message}`;
      }
      // Before the core is ready (never connected): points and segmentCount still work.
      const early = document.createElement("bspline-demo") as Demo;
      early.points = [
        [0, 0],
        [1, 1],
        [2, 0],
        [3, 1],
        [4, 0],
      ];
      const earlyOpen = early.segmentCount;
      early.closed = true;
      const earlyClosed = early.segmentCount;
      early.points = [[0, 0]];
      return {
        untouched,
        open,
        closed,
        viaAttribute,
        readonlyAttr: el.getAttribute("readonly"),
        layersAttr: el.getAttribute("layers"),
        heightAttr: el.getAttribute("height"),
        handles: el.shadowRoot?.querySelectorAll("[part=handle]").length,
        throws,
        early: { earlyOpen, earlyClosed, few: early.segmentCount, points: early.points },
      };
    });
    expect(result).toEqual({
      untouched: 60,
      open: { n: 5, segments: 2 },
      closed: { segments: 5, attr: true },
      viaAttribute: { closed: false, segments: 2 },
      readonlyAttr: "",
      layersAttr: "polygon curve comb",
      heightAttr: "300",
      handles: 5,
      throws: "TypeError: <bspline-demo>.points: P0 y is NaN, expected a finite number",
      early: { earlyOpen: 2, earlyClosed: 5, few: 0, points: [[0, 0]] },
    });
    expect(await changes(page)).toEqual([]);
    expect(errors).toEqual([]);
    expect(await violations(page)).toEqual([]);
    await context.close();
  });

  it("clears the too-few message once there are enough points, and keeps it cleared", async () => {
    const { context, page, errors, warnings } = await open("/t/figures.html");
    const result = await page.evaluate(async () => {
      const el = document.getElementById("few") as HTMLElement & {
        ready: Promise<void>;
        points: number[][];
      };
      await el.ready;
      const message = el.shadowRoot?.querySelector(".bspline-figure__message") as HTMLElement;
      const before = message.textContent;
      el.points = [...el.points, [90, 10], [130, 50]];
      el.setAttribute("layers", "+comb");
      await new Promise((r) => setTimeout(r, 50));
      return { before, after: message.textContent };
    });
    expect(result).toEqual({
      before: "points: 2 points make no segment; an open curve needs at least 4",
      after: "",
    });
    expect(warnings).toHaveLength(4);
    expect(errors).toEqual([]);
    await context.close();
  });

  it("frees its figure when removed and rebuilds it, with the same points, when added again", async () => {
    const { context, page, errors } = await open("/t/figures.html");
    const result = await page.evaluate(async () => {
      const el = document.getElementById("good") as HTMLElement & {
        ready: Promise<void>;
        points: number[][];
      };
      await el.ready;
      el.points = [
        [10, 10],
        [100, 20],
        [200, 200],
        [300, 40],
      ];
      const parent = el.parentNode as Node;
      el.remove();
      await new Promise((r) => setTimeout(r, 50));
      const removed = el.shadowRoot?.querySelectorAll("canvas[part=canvas]").length;
      parent.appendChild(el);
      await new Promise((r) => setTimeout(r, 300));
      return {
        removed,
        again: el.shadowRoot?.querySelectorAll("canvas[part=canvas]").length,
        points: el.points,
      };
    });
    expect(result).toEqual({
      removed: 0,
      again: 1,
      points: [
        [10, 10],
        [100, 20],
        [200, 200],
        [300, 40],
      ],
    });
    expect(errors).toEqual([]);
    await context.close();
  });

  it("compiles the core only when a figure scrolls near the viewport, once for all figures", async () => {
    const { context, page, errors, requests } = await open("/t/lazy.html");
    await page.waitForTimeout(300);
    const before = await page.evaluate(() => ({
      wasm: (window as unknown as { __wasmInstantiations: number }).__wasmInstantiations,
      states: [...document.querySelectorAll("bspline-demo")].map(
        (el) =>
          ((el.shadowRoot as ShadowRoot).querySelector(".stage") as HTMLElement).dataset.state,
      ),
      canvases: [...document.querySelectorAll("bspline-demo")].map(
        (el) => el.shadowRoot?.querySelectorAll("canvas[part=canvas]").length,
      ),
      handles: [...document.querySelectorAll("bspline-demo")].map(
        (el) => el.shadowRoot?.querySelectorAll("[part~=handle]").length,
      ),
    }));
    // The shadow DOM is complete at once (canvas, polygon, one handle per point: no WebAssembly
    // needed); only the curve waits for the core.
    expect(before).toEqual({
      wasm: 0,
      states: ["waiting", "waiting"],
      canvases: [1, 1],
      handles: [6, 9],
    });
    expect(await page.evaluate(() => document.querySelectorAll(":state(ready)").length)).toBe(0);
    // Before the core is there, the points are kept in the element.
    expect(
      await page.evaluate(
        () => (document.getElementById("far1") as unknown as { segmentCount: number }).segmentCount,
      ),
    ).toBe(3);

    await page.locator("#far2").scrollIntoViewIfNeeded();
    await page.evaluate(() =>
      Promise.all(
        [...document.querySelectorAll("bspline-demo")].map(
          (el) => (el as unknown as { ready: Promise<void> }).ready,
        ),
      ),
    );
    const after = await page.evaluate(() => ({
      wasm: (window as unknown as { __wasmInstantiations: number }).__wasmInstantiations,
      canvases: [...document.querySelectorAll("bspline-demo")].map(
        (el) => el.shadowRoot?.querySelectorAll("canvas[part=canvas]").length,
      ),
      segments: [...document.querySelectorAll("bspline-demo")].map(
        (el) => (el as unknown as { segmentCount: number }).segmentCount,
      ),
    }));
    expect(after).toEqual({ wasm: 1, canvases: [1, 1], segments: [3, 6] });
    expect(await page.evaluate(() => document.querySelectorAll(":state(ready)").length)).toBe(2);
    expect(requests.filter((p) => p !== "/favicon.ico")).toEqual([
      "/t/lazy.html",
      "/t/test.css",
      "/standalone.js",
    ]);
    expect(errors).toEqual([]);
    expect(await violations(page)).toEqual([]);
    await context.close();
  });

  it("autoplays, but not with prefers-reduced-motion", async () => {
    const parameter = async (reducedMotion: "reduce" | "no-preference") => {
      const { context, page, errors } = await open("/t/motion.html", site, { reducedMotion });
      await page.evaluate(
        () => (document.getElementById("anim") as unknown as { ready: Promise<void> }).ready,
      );
      await page.waitForTimeout(400);
      const state = await page.evaluate(() => {
        const root = document.getElementById("anim")?.shadowRoot as ShadowRoot;
        return {
          u: Number((root.querySelector("input[type=range]") as HTMLInputElement).value),
          button: root.querySelector("[part=controls] button")?.textContent,
          blending: (root.querySelector("canvas[part=blending]") as HTMLCanvasElement).hidden,
        };
      });
      expect(errors).toEqual([]);
      expect(await violations(page)).toEqual([]);
      await context.close();
      return state;
    };
    const moving = await parameter("no-preference");
    expect(moving.u).toBeGreaterThan(0.1);
    expect(moving.u).toBeLessThan(2);
    expect(moving).toMatchObject({ button: "Pause", blending: false });
    expect(await parameter("reduce")).toEqual({ u: 0, button: "Play", blending: false });
  });
});

describe("bspline-lab/element (dist/element.js, ESM)", () => {
  it("defines <bspline-demo> once, loads the core next to the module, and tolerates a second copy", async () => {
    const { context, page, errors, requests } = await open("/t/esm.html", dist);
    await page.waitForFunction(
      () => (window as unknown as { __imported?: boolean }).__imported === true,
    );
    const result = await page.evaluate(async () => {
      const el = document.getElementById("esm") as HTMLElement & {
        ready: Promise<void>;
        segmentCount: number;
      };
      await el.ready;
      return {
        sameClass: (window as unknown as { __sameClass: boolean }).__sameClass,
        segments: el.segmentCount,
        canvas: el.shadowRoot?.querySelectorAll("canvas[part=canvas]").length,
      };
    });
    expect(result).toEqual({ sameClass: true, segments: 3, canvas: 1 });
    expect(requests).toContain("/wasm/bspline_wasm_bg.wasm");
    expect(errors).toEqual([]);
    expect(await violations(page)).toEqual([]);
    await context.close();
  });
});

describe("the iframe route (embed.html)", () => {
  it("configures one figure from the query", async () => {
    const points = JSON.stringify([
      [100, 100],
      [300, 80],
      [320, 260],
      [90, 250],
    ]);
    const query = `?points=${encodeURIComponent(points)}&closed&layers=polygon,curve,hulls&caption=${encodeURIComponent("From the <query>")}`;
    const { context, page, errors } = await open(`/embed.html${query}`, site, {
      viewport: { width: 640, height: 420 },
    });
    const result = await page.evaluate(async () => {
      const figures = document.querySelectorAll("bspline-demo");
      const el = figures[0] as HTMLElement & {
        ready: Promise<void>;
        segmentCount: number;
        closed: boolean;
        layers: string;
      };
      await el.ready;
      const rect = el.getBoundingClientRect();
      return {
        count: figures.length,
        closed: el.closed,
        segments: el.segmentCount,
        layers: el.layers,
        caption: el.shadowRoot?.querySelector("[part=caption]")?.textContent,
        fits: rect.bottom <= innerHeight + 1 && rect.width > 300,
      };
    });
    expect(result).toEqual({
      count: 1,
      closed: true,
      segments: 4,
      layers: "polygon,curve,hulls",
      caption: "From the <query>",
      fits: true,
    });
    expect(errors).toEqual([]);
    expect(await violations(page)).toEqual([]);
    await context.close();
  });
});

describe("the course page (examples/course.html)", () => {
  it("loads every figure under its CSP, without errors; screenshot in tests/.tmp/screenshots/course.png", async () => {
    const { context, page, errors, requests, warnings } = await open(
      "/examples/course.html",
      site,
      {
        viewport: { width: 1000, height: 900 },
      },
    );
    const count = await page.locator("bspline-demo").count();
    expect(count).toBeGreaterThanOrEqual(6);
    for (let i = 0; i < count; i++)
      await page.locator("bspline-demo").nth(i).scrollIntoViewIfNeeded();
    await page.evaluate(() =>
      Promise.all(
        [...document.querySelectorAll("bspline-demo")].map(
          (el) => (el as unknown as { ready: Promise<void> }).ready,
        ),
      ),
    );
    await page.evaluate(() => window.scrollTo(0, 0));
    await page.waitForTimeout(200);
    const messages = await page.evaluate(() =>
      [...document.querySelectorAll("bspline-demo")].map((el) => {
        const root = el.shadowRoot as ShadowRoot;
        const own = root.querySelector(".message") as HTMLElement;
        const figure = root.querySelector(".bspline-figure__message");
        return own.hidden && !figure?.textContent;
      }),
    );
    expect(messages.every(Boolean)).toBe(true);
    // For a person to look at (tests/.tmp is gitignored; `npm run screenshots` refreshes the
    // committed pictures in screenshots/).
    mkdirSync(join(ROOT, "tests", ".tmp", "screenshots"), { recursive: true });
    await page.screenshot({
      path: join(ROOT, "tests", ".tmp", "screenshots", "course.png"),
      fullPage: true,
    });
    // The page's own files and its same-origin icon: no /favicon.ico 404, nothing else.
    expect([...new Set(requests)].sort()).toEqual(
      [
        "/examples/course.css",
        "/examples/course.html",
        "/examples/favicon.svg",
        "/standalone.js",
      ].sort(),
    );
    expect(warnings).toEqual([]);
    expect(errors).toEqual([]);
    expect(await violations(page)).toEqual([]);
    const axe = await new AxeBuilder({ page }).analyze();
    expect(axe.violations.map((v) => `${v.id}: ${v.nodes[0]?.target}`)).toEqual([]);
    await context.close();
  });
});
