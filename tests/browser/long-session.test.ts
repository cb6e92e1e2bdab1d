/**
 * A long session, simulated fast (issue #8): an hour of use of the demo and of `<bspline-demo>`
 * figures must not leave anything behind. Each round does what a long lesson does, in minutes:
 *
 * - the demo: thousands of animation frames (the parameter u moved and the figure drawn, as the
 *   Player does), hundreds of edits (moves, drags with the pointer, inserts, deletes), undo and
 *   redo, lesson switches (and their undo), layer toggles, language and theme switches;
 * - a page of elements: figures created, configured by attribute and property, removed and
 *   re-attached, over and over.
 *
 * After a warm-up round (caches, lazily built panels, the JIT), the page's JS heap after a forced
 * garbage collection, its DOM nodes and JS event listeners (CDP `Memory.getDOMCounters`) and the
 * size of its WebAssembly memory (read from the instances the page creates: the init script
 * below wraps `WebAssembly.instantiate*`, the library needs no test hook) must stay where the
 * warm-up left them, within a little slack. Nothing here is timed.
 */
import type { Browser, BrowserContext, CDPSession, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { collectErrors, launchBrowser, SITE, type StaticServer, serveStatic } from "./harness.js";

/** Rounds after the warm-up; each is a few minutes of a lesson. */
const ROUNDS = 3;
const FRAMES_PER_ROUND = 8000;
const MOVES_PER_ROUND = 400;
/** JS heap after GC may exceed the warm-up's by this much (or 10 %, whichever is more). */
const HEAP_SLACK = 2 * 1024 * 1024;
/** DOM nodes and listeners may differ by this much (a status message showing or not). */
const COUNT_SLACK = 8;

const ELEMENTS_PAGE = `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>long</title>
<script type="module" src="/standalone.js"></script>
<style>bspline-demo { display: block; width: 320px; }</style></head><body>
<div id="stage"></div><div id="parked"></div></body></html>`;

let server: StaticServer;
let browser: Browser;

beforeAll(async () => {
  server = await serveStatic(SITE, {
    routes: {
      "/favicon.ico": { type: "image/x-icon", body: "" },
      "/t/long.html": { body: ELEMENTS_PAGE },
    },
  });
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
  await server?.close();
});

/** Keeps every WebAssembly memory the page instantiates, for `wasmBytes`. Runs before the page. */
function watchWasm(): void {
  const memories: WebAssembly.Memory[] = [];
  Object.assign(window, { __wasmMemories: memories });
  const keep = (instance: WebAssembly.Instance) => {
    for (const value of Object.values(instance.exports))
      if (value instanceof WebAssembly.Memory) memories.push(value);
  };
  const instantiate = WebAssembly.instantiate;
  WebAssembly.instantiate = async function (this: unknown, ...args: unknown[]) {
    const result = await (instantiate as (...a: unknown[]) => Promise<unknown>).apply(this, args);
    keep(
      result instanceof WebAssembly.Instance
        ? result
        : (result as { instance: WebAssembly.Instance }).instance,
    );
    return result;
  } as typeof WebAssembly.instantiate;
  const streaming = WebAssembly.instantiateStreaming;
  WebAssembly.instantiateStreaming = async function (this: unknown, ...args: unknown[]) {
    const result = await (
      streaming as (...a: unknown[]) => Promise<WebAssembly.WebAssemblyInstantiatedSource>
    ).apply(this, args);
    keep(result.instance);
    return result;
  } as typeof WebAssembly.instantiateStreaming;
}

interface Sample {
  heap: number;
  nodes: number;
  listeners: number;
  documents: number;
  wasm: number;
}

async function sample(page: Page, cdp: CDPSession): Promise<Sample> {
  // Let timers (fading messages, debounced saves) and frames run out first.
  await page.evaluate(() => new Promise((done) => setTimeout(done, 400)));
  for (let i = 0; i < 3; i++) await cdp.send("HeapProfiler.collectGarbage");
  const { usedSize } = await cdp.send("Runtime.getHeapUsage");
  const dom = await cdp.send("Memory.getDOMCounters");
  const wasm = await page.evaluate(() =>
    (window as unknown as { __wasmMemories: WebAssembly.Memory[] }).__wasmMemories.reduce(
      (sum, m) => sum + m.buffer.byteLength,
      0,
    ),
  );
  return {
    heap: usedSize,
    nodes: dom.nodes,
    listeners: dom.jsEventListeners,
    documents: dom.documents,
    wasm,
  };
}

/** The checks: every round's sample against the warm-up's. */
function expectNoGrowth(what: string, base: Sample, samples: Sample[]): void {
  const mib = (b: number) => `${(b / 1048576).toFixed(2)} MiB`;
  console.log(
    `${what}: warm-up ${mib(base.heap)} heap, ${base.nodes} nodes, ${base.listeners} listeners, ${base.wasm} B wasm; then ` +
      samples.map((s) => `${mib(s.heap)}/${s.nodes}/${s.listeners}/${s.wasm}`).join(", "),
  );
  expect(base.wasm, `${what}: a wasm memory was seen`).toBeGreaterThan(0);
  for (const [i, s] of samples.entries()) {
    const round = `${what}, round ${i + 1}`;
    expect(s.heap, `${round}: JS heap`).toBeLessThanOrEqual(
      base.heap + Math.max(HEAP_SLACK, 0.1 * base.heap),
    );
    expect(s.nodes, `${round}: DOM nodes`).toBeLessThanOrEqual(base.nodes + COUNT_SLACK);
    expect(s.listeners, `${round}: event listeners`).toBeLessThanOrEqual(
      base.listeners + COUNT_SLACK,
    );
    expect(s.documents, `${round}: documents`).toBeLessThanOrEqual(base.documents);
    expect(s.wasm, `${round}: wasm memory`).toBe(base.wasm);
  }
}

async function open(path: string): Promise<{
  context: BrowserContext;
  page: Page;
  cdp: CDPSession;
  errors: string[];
}> {
  const context = await browser.newContext({
    viewport: { width: 1280, height: 900 },
    reducedMotion: "reduce", // the Player does not run by itself: the test drives u
  });
  const page = await context.newPage();
  const errors = collectErrors(page);
  await page.addInitScript(watchWasm);
  const cdp = await context.newCDPSession(page);
  await cdp.send("HeapProfiler.enable");
  await page.goto(`${server.url}${path}`);
  return { context, page, cdp, errors };
}

// ─── the demo ────────────────────────────────────────────────────────────────

/** One round of the demo, run inside the page (its own module scope: only `window`). */
function demoRound({ frames, moves }: { frames: number; moves: number }): Promise<void> {
  type Fig = {
    points: { x: number; y: number }[];
    segmentCount: number;
    setParameter(u: number): void;
    drawNow(): void;
    movePoint(i: number, p: { x: number; y: number }): void;
    insertPoint(i: number, p: { x: number; y: number }): void;
    deletePoint(i: number): void;
    undo(): boolean;
    redo(): boolean;
    select(sel: { kind: "point" | "segment"; index: number } | null): void;
  };
  const figure = (window as unknown as { bsplineDemo: { figure: Fig } }).bsplineDemo.figure;
  const $ = <T extends HTMLElement>(id: string) => document.getElementById(id) as T;
  const frame = () => new Promise((done) => requestAnimationFrame(done));
  const choose = (id: string, value: string) => {
    const select = $<HTMLSelectElement>(id);
    select.value = value;
    select.dispatchEvent(new Event("change", { bubbles: true }));
  };
  const drag = async (index: number) => {
    const handles = document.querySelectorAll<HTMLElement>(".bspline-figure__handle");
    const h = handles[index % handles.length];
    const box = h.getBoundingClientRect();
    const at = (type: string, d: number) =>
      new PointerEvent(type, {
        clientX: box.left + box.width / 2 + d,
        clientY: box.top + box.height / 2 + d / 2,
        pointerId: 1,
        isPrimary: true,
        pointerType: "mouse",
        button: 0,
        bubbles: true,
        composed: true,
      });
    h.dispatchEvent(at("pointerdown", 0));
    for (let d = 1; d <= 6; d++) h.dispatchEvent(at("pointermove", d % 2 === 0 ? d : -d));
    h.dispatchEvent(at("pointerup", 0));
  };
  return (async () => {
    const lessons = $<HTMLSelectElement>("lesson-select").options.length - 1;
    for (let lesson = 1; lesson <= 4; lesson++) {
      choose("lesson-select", String((lesson * 3) % lessons));
      // Animation: u over the segments, drawn at every step, as the Player's frames do.
      for (let j = 0; j < frames / 4; j++) {
        figure.setParameter((j * 0.013) % Math.max(1, figure.segmentCount));
        figure.drawNow();
      }
      // Edits: moves (one undo step each), pointer drags, inserts and deletes, undo and redo.
      for (let j = 0; j < moves / 4; j++) {
        const n = figure.points.length;
        const i = j % n;
        const p = figure.points[i];
        figure.movePoint(i, { x: p.x + (j % 2 ? 3 : -3), y: p.y + 1 });
        if (j % 10 === 0) {
          await drag(j);
          figure.insertPoint(1, { x: 300 + (j % 7), y: 180 });
          figure.select({ kind: "segment", index: 0 });
          figure.deletePoint(1);
          figure.select({ kind: "point", index: 0 });
        }
        if (j % 25 === 0) await frame();
      }
      for (let j = 0; j < 30; j++) figure.undo();
      for (let j = 0; j < 20; j++) figure.redo();
      figure.undo(); // the lesson switch itself, in time
      for (const key of ["hulls", "samples", "comb", "derivatives", "bezierPoints"]) {
        $<HTMLInputElement>(`layer-${key}`).click();
        await frame();
        $<HTMLInputElement>(`layer-${key}`).click();
      }
      choose("language-select", lesson % 2 ? "de" : "en");
      choose("theme-select", lesson % 2 ? "dark" : "light");
      await frame();
    }
    choose("language-select", "en");
    choose("theme-select", "light");
    figure.select(null);
    await frame();
  })();
}

/** One warm-up round, a sample, then ROUNDS rounds with a sample after each. */
async function measureRounds(
  round: () => Promise<unknown>,
  measure: () => Promise<Sample>,
): Promise<{ base: Sample; samples: Sample[] }> {
  await round(); // warm-up
  const base = await measure();
  const samples: Sample[] = [];
  for (let r = 0; r < ROUNDS; r++) {
    await round();
    samples.push(await measure());
  }
  return { base, samples };
}

describe("a long session", () => {
  it("the demo: frames, edits, undo, lessons, layers, languages and themes leave nothing behind", async () => {
    const { context, page, cdp, errors } = await open("/index.html");
    await page.waitForSelector("html[data-ready='true']");
    const round = () =>
      page.evaluate(demoRound, { frames: FRAMES_PER_ROUND, moves: MOVES_PER_ROUND });
    const { base, samples } = await measureRounds(round, () => sample(page, cdp));
    await context.close();
    expect(errors).toEqual([]);
    expectNoGrowth("demo", base, samples);
  }, 600_000);

  it("elements: created, configured, removed and re-attached, over and over, leave nothing behind", async () => {
    const { context, page, cdp, errors } = await open("/t/long.html");
    await page.evaluate(() => customElements.whenDefined("bspline-demo"));
    const round = () => page.evaluate(elementRound, 12);
    const { base, samples } = await measureRounds(round, () => sample(page, cdp));
    await context.close();
    expect(errors).toEqual([]);
    expectNoGrowth("elements", base, samples);
  }, 600_000);
});

// ─── the elements ────────────────────────────────────────────────────────────

/** One round on the element page: `count` figures through their whole life, one kept figure moved around. */
function elementRound(count: number): Promise<void> {
  type El = HTMLElement & { points: [number, number][]; closed: boolean };
  const stage = document.getElementById("stage") as HTMLElement;
  const parked = document.getElementById("parked") as HTMLElement;
  const frame = () => new Promise((done) => requestAnimationFrame(done));
  /** The figure drew (a re-attached element builds a new figure: its stage says so). */
  const drawn = async (el: HTMLElement) => {
    for (let i = 0; i < 600; i++) {
      const state = el.shadowRoot?.querySelector<HTMLElement>("[data-state]")?.dataset.state;
      if (state === "ready") return;
      await frame();
    }
    throw new Error("a figure never got ready");
  };
  const wave = (n: number, k: number): [number, number][] =>
    Array.from({ length: n }, (_, i) => [40 + (560 * i) / (n - 1), 180 + 100 * Math.sin(i + k)]);
  const layers = ["polygon curve", "polygon curve labels knots hulls", "curve comb weights", ""];
  return (async () => {
    let kept = document.getElementById("kept") as El | null;
    if (!kept) {
      kept = document.createElement("bspline-demo") as El;
      kept.id = "kept";
      kept.setAttribute("controls", "");
      kept.setAttribute("points", JSON.stringify(wave(12, 0)));
      stage.append(kept);
    }
    for (let j = 0; j < count; j++) {
      const el = document.createElement("bspline-demo") as El;
      el.setAttribute("points", JSON.stringify(wave(6 + (j % 5), j)));
      if (j % 3 === 0) el.setAttribute("blending", "");
      if (j % 4 === 1) el.setAttribute("lesson", "local-control");
      stage.prepend(el);
      await drawn(el);
      for (let k = 0; k < 6; k++) {
        el.setAttribute("layers", layers[(j + k) % layers.length]);
        el.toggleAttribute("closed", k % 2 === 1);
        el.setAttribute("speed", String(1 + k));
        el.setAttribute("caption", `figure ${j}, step ${k}`);
        el.setAttribute("lang", k % 2 ? "de" : "en");
        el.points = wave(5 + k, j + k);
        await frame();
      }
      el.remove();
      await frame();
      stage.prepend(el); // re-attached: a new figure
      await drawn(el);
      el.remove();
      // The kept figure moves between two places (one task) and leaves and comes back.
      parked.append(kept);
      stage.append(kept);
      if (j % 2 === 0) {
        kept.remove();
        await frame();
        stage.append(kept);
        await drawn(kept);
      }
      kept.points = wave(12, j);
    }
    await frame();
  })();
}
