/**
 * Advanced mode at the documented limit, 10,000 points (#20, item 1: it was O(n²), never ready):
 * from a link with `a=1&deg=7` and from the "Advanced mode" check box on a uniform figure. What
 * is asserted is structure, not time: the basis-function plot draws a bounded number of paths
 * and O(n) vertices per draw, the knot editor has a bounded number of sliders, the panel's DOM is
 * small, and the page says which functions it draws. The timings are in
 * scripts/bench/advanced.mjs.
 */
import { join } from "node:path";
import type { Page } from "playwright-core";
import { describe, expect, it } from "vitest";
import { collectErrors, newPage, ROOT, startTestSite, type TestSite } from "./harness.js";

const site = {} as TestSite;
const SHOTS = join(ROOT, "tests", ".tmp", "screenshots");
startTestSite(site, "demo", SHOTS);

type Demo = { bsplineDemo: { figure: { points: unknown[]; spline: { degree: number } } } };

const BIG = 10_000;
/** Each plot draw may use this many stroke/fill calls at most, whatever n is. */
const MAX_PATHS_PER_DRAW = 60;

function wave(n: number): string {
  return Array.from({ length: n }, (_, i) => {
    const x = Math.round((20 + (600 * i) / (n - 1)) * 10) / 10;
    const y = Math.round((180 + 120 * Math.sin(i / 6) * Math.cos(i / 41)) * 10) / 10;
    return `${x},${y}`;
  }).join(";");
}

/** Counts the canvas calls made on the basis plot's canvas (per draw: setTransform). */
const COUNT_PLOT_CALLS = () => {
  const counts: Record<string, number> = { draws: 0, paths: 0, vertices: 0, texts: 0 };
  (globalThis as unknown as { __plot: typeof counts }).__plot = counts;
  const proto = CanvasRenderingContext2D.prototype;
  const wrap = (
    name: "setTransform" | "stroke" | "fill" | "lineTo" | "moveTo" | "fillText",
    key: string,
  ) => {
    const original = proto[name] as (...a: unknown[]) => unknown;
    (proto as unknown as Record<string, unknown>)[name] = function (
      this: CanvasRenderingContext2D,
      ...args: unknown[]
    ) {
      if (this.canvas?.classList?.contains("basis-plot")) counts[key]++;
      return original.apply(this, args);
    };
  };
  wrap("setTransform", "draws");
  wrap("stroke", "paths");
  wrap("fill", "paths");
  wrap("lineTo", "vertices");
  wrap("moveTo", "vertices");
  wrap("fillText", "texts");
};

async function openBig(
  hash: string,
): Promise<{ page: Page; errors: string[]; close: () => Promise<void> }> {
  const { context, page } = await newPage(site.browser, { reducedMotion: "reduce" });
  const errors = collectErrors(page);
  await page.addInitScript(COUNT_PLOT_CALLS);
  await page.goto(`${site.server.url}/index.html#${hash}`);
  await page.waitForSelector("html[data-ready='true']", { timeout: 90_000 });
  return { page, errors, close: () => context.close() };
}

const plotCalls = (page: Page) =>
  page.evaluate(() => ({
    ...(globalThis as unknown as { __plot: Record<string, number> }).__plot,
  }));

async function expectBoundedAdvancedMode(page: Page, n: number): Promise<void> {
  await page.waitForSelector(".knot-editor:not([hidden]) canvas.basis-plot");
  // One more draw after the first ones: the cursor moves to a new u.
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => setTimeout(r, 50))));
  const calls = await plotCalls(page);
  expect(calls.draws).toBeGreaterThan(0);
  expect(calls.paths / calls.draws).toBeLessThanOrEqual(MAX_PATHS_PER_DRAW);
  // O(n) vertices a draw (the plot's functions and the knot line), not O(n²).
  expect(calls.vertices / calls.draws).toBeLessThan(40 * n);
  expect(calls.texts / calls.draws).toBeLessThan(200);
  // A window of sliders, not one per knot; the panel's DOM does not grow with n.
  expect(await page.locator(".knot-handle").count()).toBeLessThanOrEqual(120);
  expect(await page.locator("#advanced-panel *").count()).toBeLessThan(2_000);
  // The page says that not every function is drawn.
  await expect
    .poll(() => page.locator(".knot-note").textContent())
    .toMatch(/every \d+th of the 10000 basis functions/);
}

describe("advanced mode at 10,000 points (#20)", () => {
  it("from a link with a=1&deg=7: ready, the plot's paths bounded, the sliders a window", async () => {
    const { page, errors, close } = await openBig(`a=1&deg=7&p=${wave(BIG)}`);
    try {
      expect(
        await page.evaluate(() => (globalThis as unknown as Demo).bsplineDemo.figure.points.length),
      ).toBe(BIG);
      expect(await page.locator("#degree-select").inputValue()).toBe("7");
      await expectBoundedAdvancedMode(page, BIG);
      // Tabbing through the sliders moves the window on: every knot can be reached.
      const last = page.locator(".knot-handle").last();
      const before = await last.getAttribute("aria-label");
      await last.focus();
      await expect
        .poll(() => page.locator(".knot-handle").last().getAttribute("aria-label"))
        .not.toBe(before);
      await page
        .locator("canvas.basis-plot")
        .screenshot({ path: join(SHOTS, "advanced-10000-basis.png") });
      await page.screenshot({ path: join(SHOTS, "advanced-10000.png") });
      expect(errors).toEqual([]);
    } finally {
      await close();
    }
  }, 180_000);

  it("from the Advanced mode check box on a 10,000-point figure", async () => {
    const { page, errors, close } = await openBig(`p=${wave(BIG)}`);
    try {
      await page.locator("#advanced-checkbox").check();
      await page.locator("#degree-select").selectOption("7");
      await expect
        .poll(() =>
          page.evaluate(() => (globalThis as unknown as Demo).bsplineDemo.figure.spline.degree),
        )
        .toBe(7);
      await expectBoundedAdvancedMode(page, BIG);
      expect(errors).toEqual([]);
    } finally {
      await close();
    }
  }, 180_000);
});
