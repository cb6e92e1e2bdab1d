/**
 * The student half of #11 in Chromium, on the built site: brute force as the notes draw it (and
 * the notes' float loop), forward differences with numbers, the speed panel (counted and
 * measured without blocking the page), the derivation (d shifted and pinned, the 1, 4, 1
 * weights), exercises that check themselves (kept across a reload), MathML formulas, the comb in
 * the CAD convention and the layer colours, Fit to view, the editing rules, and a page that never
 * contradicts itself. Screenshots go to tests/.tmp/student-*.png. Build first: node scripts/build.mjs.
 */
import { mkdirSync } from "node:fs";
import { join } from "node:path";
import AxeBuilder from "@axe-core/playwright";
import type { Browser, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import type { Figure } from "../../web/src/figure/index.js";
import {
  DEFAULT_LAYERS,
  launchBrowser,
  openDemoPage,
  ROOT,
  SEVEN_POINTS,
  SITE,
  type StaticServer,
  serveStatic,
} from "./harness.js";

const SEVEN = SEVEN_POINTS;
const LAYERS = DEFAULT_LAYERS;
const SHOTS = join(ROOT, "tests", ".tmp");

let server: StaticServer;
let browser: Browser;

beforeAll(async () => {
  mkdirSync(SHOTS, { recursive: true });
  server = await serveStatic(process.env.DEMO_SITE || SITE);
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
  await server?.close();
});

function open(options: Parameters<Browser["newContext"]>[0] = {}, hash = `#${SEVEN}&${LAYERS}`) {
  return openDemoPage(browser, server.url, hash, options);
}

/** Runs `fn` on the demo's figure in the page. */
function onFigure<T, A = undefined>(page: Page, fn: (f: Figure, arg: A) => T, arg?: A): Promise<T> {
  return page.evaluate(
    ([source, a]) => {
      const figure = (globalThis as unknown as { bsplineDemo: { figure: Figure } }).bsplineDemo
        .figure;
      return new Function("f", "a", `return (${source})(f, a);`)(figure, a) as T;
    },
    [fn.toString(), arg] as const,
  );
}

const handle = (page: Page, i: number) =>
  page.getByRole("button", { name: new RegExp(`^Control point P${i} `) });

/** Screen position of a world point on the figure's canvas (the design window). */
async function screenOf(page: Page, x: number, y: number): Promise<{ x: number; y: number }> {
  const box = await page.locator(".bspline-figure__canvas").boundingBox();
  if (!box) throw new Error("no canvas");
  const s = box.width / 640;
  return { x: box.x + x * s, y: box.y + y * s };
}

/** Opens a folded panel (its heading is the button). */
async function unfold(page: Page, id: string): Promise<void> {
  const button = page.locator(`#${id} > h2 > button.fold`);
  if ((await button.getAttribute("aria-expanded")) !== "true") await button.click();
}

/** A number as the demo prints it (real minus sign). */
const parse = (text: string) => Number(text.replace("−", "-"));

async function shot(page: Page, name: string, selector?: string): Promise<void> {
  const path = join(SHOTS, `student-${name}.png`);
  if (selector) await page.locator(selector).first().screenshot({ path });
  else await page.screenshot({ path, fullPage: false });
}

describe("the student half of #11", () => {
  it("brute force as the notes draw it: a faceted polyline, and the notes' loop losing the knots", async () => {
    const { page, errors, close } = await open();
    await expect(page.locator("#brute-force-panel .panel-body").isHidden()).resolves.toBe(true);
    await unfold(page, "brute-force-panel");
    await page.getByRole("button", { name: "δ = 0.25" }).click();
    const drawn = await onFigure(page, (f) => ({
      polyline: f.layers.polyline,
      n: f.samplesPerSegment,
      svg: f.toSVG(),
    }));
    expect(drawn).toMatchObject({ polyline: true, n: 4 });
    // One path of 4 segments × 4 lines: MoveTo then 16 LineTo.
    const lines = [...drawn.svg.matchAll(/<path d="([^"]*)"/g)].map(
      (m) => (m[1].match(/L/g) ?? []).length,
    );
    expect(lines).toContain(16);
    await shot(page, "brute-force-faceted", ".figure-host");
    for (const method of ["Forward differences", "Brute force (each point on its own)"]) {
      await page.getByLabel("Evaluate by").selectOption({ label: method });
      await expect(page.locator("#loop-facts").textContent()).resolves.toContain("runs 5 times");
    }

    await page.getByRole("button", { name: "δ = 0.05" }).click();
    await page.getByLabel("The notes': t += δ, in floating point").check();
    const facts = (await page.locator("#loop-facts").textContent()) ?? "";
    expect(facts).toContain("runs 20 times");
    expect(facts).toContain("1.0000000000000002");
    expect(facts).toContain("would run 21 times");
    expect(facts).toContain("The library's loop runs 21 times (n = 20)");
    await expect(page.locator("pre code").first().textContent()).resolves.toContain(
      "for (t = 0; t <= 1; t += δ)",
    );
    const overlay = await onFigure(page, (f) =>
      (f.overlay ?? []).map((p) => ({ n: p.points.length / 2, closed: Boolean(p.closed) })),
    );
    // Four segment polylines of 20 points (no t = 1), and a ring at each of the 4 lost knots.
    expect(overlay.filter((p) => !p.closed)).toEqual(Array(4).fill({ n: 20, closed: false }));
    expect(overlay.filter((p) => p.closed)).toHaveLength(4);
    await expect(onFigure(page, (f) => f.layers.polyline)).resolves.toBe(false);
    await shot(page, "brute-force-notes-loop", ".figure-host");
    await shot(page, "brute-force-panel", "#brute-force-panel");
    expect(errors).toEqual([]);
    await close();
  });

  it("forward differences with numbers: start values from a, b, c, d and a table to follow by hand", async () => {
    const { page, errors, close } = await open();
    await page.getByRole("combobox", { name: "Segment" }).selectOption({ label: "Q₄" });
    await unfold(page, "brute-force-panel");
    await unfold(page, "differences-panel");
    await page.getByRole("button", { name: "δ = 0.25" }).click();
    const c = await onFigure(page, (f) => [...(f.curve?.segmentCoefficients(1) ?? [])]);
    const [ax, bx, cx, dx] = c;
    const d = 0.25;
    const cells = async (table: string) =>
      page
        .locator(`${table} tbody tr`)
        .evaluateAll((rows) =>
          rows.map((r) => [...r.querySelectorAll("th, td")].map((c) => c.textContent ?? "")),
        );
    const start = await cells("#differences-start");
    expect(start.map((r) => r[0])).toEqual(["f₀", "Δf₀", "Δ²f₀", "Δ³f"]);
    const expected = [
      dx,
      ax * d ** 3 + bx * d ** 2 + cx * d,
      6 * ax * d ** 3 + 2 * bx * d ** 2,
      6 * ax * d ** 3,
    ];
    for (const [k, row] of start.entries()) expect(parse(row[2])).toBeCloseTo(expected[k], 3);
    // Each row is the row above plus its right-hand neighbour; f ends at the library's Q(1).
    const steps = await cells("#differences-steps");
    expect(steps).toHaveLength(5);
    for (let j = 1; j < steps.length; j++) {
      const [f0, d10, d20] = steps[j - 1].slice(2, 5).map(parse);
      const [f1, d11] = steps[j].slice(2, 4).map(parse);
      expect(f1).toBeCloseTo(f0 + d10, 3);
      expect(d11).toBeCloseTo(d10 + d20, 3);
    }
    for (const row of steps) expect(parse(row[2])).toBeCloseTo(parse(row[5]), 3);
    await expect(page.locator("#differences-panel math").count()).resolves.toBeGreaterThanOrEqual(
      3,
    );
    await shot(page, "differences-panel", "#differences-panel");
    expect(errors).toEqual([]);
    await close();
  });

  it("speed: operations counted per point, and a measurement on request that never blocks the page", async () => {
    const { page, errors, close } = await open();
    await unfold(page, "speed-panel");
    const ops = await page
      .locator("#operation-counts tbody tr")
      .evaluateAll((rows) =>
        rows.map((r) => [...r.querySelectorAll("th, td")].map((c) => c.textContent)),
      );
    expect(ops.map((r) => r.slice(1, 3))).toEqual([
      ["12", "6"],
      ["6", "6"],
      ["0", "6"],
      ["12", "24"],
    ]);
    // Watch the frame gaps while it measures: the page keeps painting.
    await page.evaluate(() => {
      const w = globalThis as unknown as { maxGap: number; last: number };
      w.maxGap = 0;
      w.last = performance.now();
      const tick = (t: number) => {
        w.maxGap = Math.max(w.maxGap, t - w.last);
        w.last = t;
        requestAnimationFrame(tick);
      };
      requestAnimationFrame(tick);
    });
    await page.getByRole("button", { name: "Measure on this device" }).click();
    await expect(page.getByRole("button", { name: "Stop measuring" }).count()).resolves.toBe(1);
    await page.waitForFunction(
      () => /Done/.test(document.querySelector("#speed-status")?.textContent ?? ""),
      null,
      { timeout: 60_000 },
    );
    const rows = page.locator("#speed-chart tbody tr");
    await expect(rows.count()).resolves.toBe(6);
    await expect(page.locator("#speed-chart caption").textContent()).resolves.toMatch(
      /Measured on this device.*1,000,00\d points per method/,
    );
    const widths = await page
      .locator("#speed-chart .bar")
      .evaluateAll((bars) => bars.map((b) => (b as HTMLElement).style.width));
    expect(widths.every((w) => /%$/.test(w))).toBe(true);
    const maxGap = await page.evaluate(() => (globalThis as unknown as { maxGap: number }).maxGap);
    expect(maxGap).toBeLessThan(1500); // one run of a million points at most, on a loaded machine
    await shot(page, "speed-panel", "#speed-panel");
    expect(errors).toEqual([]);
    await close();
  });

  it("the derivation: shifting d slides the segment with its end tangents, pinning joins it; P_{i−2} pulls 4/6", async () => {
    const { page, errors, close } = await open();
    await page.getByRole("combobox", { name: "Segment" }).selectOption({ label: "Q₄" });
    await unfold(page, "derivation-panel");
    await page.locator("#derivation-shift-x").fill("50");
    await page.locator("#derivation-shift-y").fill("-30");
    const shifted = await onFigure(page, (f) => {
      const c = f.curve;
      const paths = f.overlay ?? [];
      const dashed = paths.find((p) => p.dash && p.dash.length > 0);
      return {
        first: dashed ? [dashed.points[0], dashed.points[1]] : [Number.NaN, Number.NaN],
        q: c?.pointAt(1) ?? [Number.NaN, Number.NaN],
        d1: c?.derivativeAt(1, 1) ?? [],
        e1: c?.derivativeAt(2, 1) ?? [],
        arrows: paths.filter((p) => p.points.length === 4).length,
      };
    });
    expect(shifted.first[0]).toBeCloseTo(shifted.q[0] + 50, 6);
    expect(shifted.first[1]).toBeCloseTo(shifted.q[1] - 30, 6);
    expect(shifted.arrows).toBe(4); // the tangents at both ends, on the real and the shifted segment
    const text = (await page.locator("#derivation-shift").textContent()) ?? "";
    const pair = (v: number[]) => `(${v.map((x) => x.toFixed(1).replace("-", "−")).join(", ")})`;
    expect(text).toContain(`still ${pair(shifted.d1)}`);
    expect(text).toContain(`still ${pair(shifted.e1)}`);
    expect(text).toContain("58.3 px apart");
    await shot(page, "derivation-shifted", ".figure-host");
    await page.getByRole("button", { name: "Pin d (the notes' condition)" }).click();
    await expect(onFigure(page, (f) => f.overlay)).resolves.toBeNull();
    await expect(page.locator("#derivation-shift").textContent()).resolves.toContain("pinned");

    // The knot's weights: three lines 1 : 4 : 1, and the measured pull of each point.
    await page.getByLabel(/Show the knot's weights/).check();
    const widths = await onFigure(page, (f) => (f.overlay ?? []).map((p) => p.width));
    expect(widths).toEqual([1.6, 6.4, 1.6].map((w) => expect.closeTo(w, 6)));
    for (const [i, ratio] of [
      [2, "4/6"],
      [1, "1/6"],
      [3, "1/6"],
      [4, "0 of it"],
    ] as const) {
      await handle(page, i).focus();
      await page.keyboard.press("Shift+ArrowRight");
      await expect(page.locator("#derivation-pull").textContent()).resolves.toContain(
        `moved P${"₀₁₂₃₄"[i]} by 10 px`,
      );
      await expect(page.locator("#derivation-pull").textContent()).resolves.toContain(ratio);
    }
    await shot(page, "derivation-weights", ".figure-host");
    expect(errors).toEqual([]);
    await close();
  });

  it("exercises check themselves, tick, give hints and are kept across a reload", async () => {
    const { page, errors, close } = await open({}, "");
    const four = page.locator('[data-exercise="draftsman.four-segments"]');
    await expect(page.getByRole("heading", { name: "Exercises" }).count()).resolves.toBe(1);
    await expect(four.getAttribute("data-done")).resolves.toBe("false");
    // Moving P₀ changes one segment: that solves the second task, not the first.
    await handle(page, 0).focus();
    await page.keyboard.press("ArrowUp");
    await expect(four.getAttribute("data-done")).resolves.toBe("false");
    await expect(
      page.locator('[data-exercise="draftsman.one-segment"]').getAttribute("data-done"),
    ).resolves.toBe("true");
    await handle(page, 4).focus();
    await page.keyboard.press("ArrowUp");
    await expect(four.getAttribute("data-done")).resolves.toBe("true");
    await expect(four.locator(".status").textContent()).resolves.toBe("Done");
    await expect(page.locator("#exercises-status").textContent()).resolves.toContain(
      "Exercise done",
    );
    await expect(page.locator("#exercises-progress").textContent()).resolves.toMatch(/^2 of 2/);
    const hint = page.locator('[data-exercise="draftsman.one-segment"] .hint-button');
    await hint.click();
    await expect(hint.getAttribute("aria-expanded")).resolves.toBe("true");
    await expect(
      page.locator('[data-exercise="draftsman.one-segment"] .hint-text').isVisible(),
    ).resolves.toBe(true);
    await shot(page, "exercises-done", ".panel.lesson");
    await page.waitForTimeout(300); // the debounced save
    await page.reload();
    await page.waitForSelector("html[data-ready='true']");
    await expect(four.getAttribute("data-done")).resolves.toBe("true");

    // A typed answer: the notes' loop for δ = 0.05. The lesson opens the panels it links to.
    await page.locator("#lesson-select").selectOption("4");
    for (const id of ["brute-force-panel", "differences-panel", "speed-panel"])
      await expect(
        page.locator(`#${id} > h2 > button`).getAttribute("aria-expanded"),
      ).resolves.toBe("true");
    const count = page.locator('[data-exercise="plotting.loop-count"]');
    await count.getByLabel("Number of runs").fill("21");
    await expect(count.getAttribute("data-done")).resolves.toBe("false");
    await count.getByLabel("Number of runs").fill("20");
    await expect(count.getAttribute("data-done")).resolves.toBe("true");
    // The blending lesson: B_{i−2} = B_{i−1} at t = ½, found with the slider.
    await page.locator("#lesson-select").selectOption("3");
    await page.getByRole("slider", { name: "Global parameter u" }).fill("0.5");
    await expect(
      page.locator('[data-exercise="blending.equal"]').getAttribute("data-done"),
    ).resolves.toBe("true");
    expect(errors).toEqual([]);
    await close();
  });

  it("formulas are MathML (no bracket boxes of divs), readable by axe in both themes", async () => {
    for (const colorScheme of ["light", "dark"] as const) {
      const { page, errors, close } = await open({ colorScheme });
      await page.locator("#lesson-select").selectOption("2");
      await page.getByRole("combobox", { name: "Segment" }).selectOption({ label: "Q₄" });
      await expect(page.locator(".mat, .grid4").count()).resolves.toBe(0);
      const counts = await page.evaluate(() => {
        const ns = "http://www.w3.org/1998/Math/MathML";
        const all = [...document.querySelectorAll("math")];
        return {
          lesson: document.querySelectorAll("#lesson-body math").length,
          selection: document.querySelectorAll("#selection-body math").length,
          blending: document.querySelectorAll('[aria-labelledby="blending-heading"] math').length,
          namespaced: all.every((m) => m.namespaceURI === ns),
          // Every formula that is shown (folded panels hide theirs) is laid out.
          laidOut: all
            .filter((m) => !m.closest("[hidden]"))
            .every((m) => m.getBoundingClientRect().width > 0),
        };
      });
      expect(counts.lesson).toBeGreaterThanOrEqual(4);
      expect(counts.selection).toBeGreaterThanOrEqual(3);
      expect(counts.blending).toBeGreaterThanOrEqual(3);
      expect(counts.namespaced && counts.laidOut).toBe(true);
      await expect(page.getByRole("math", { name: "Matrix equation for y" }).count()).resolves.toBe(
        1,
      );
      const results = await new AxeBuilder({ page }).analyze();
      expect(
        results.violations.map(
          (v) => `${v.id}: ${v.nodes.map((n) => n.target.join(" ")).join(", ")}`,
        ),
        colorScheme,
      ).toEqual([]);
      if (colorScheme === "light") {
        await shot(page, "mathml-lesson", ".panel.lesson");
        await shot(page, "mathml-matrix", ".panel.selection");
      }
      expect(errors).toEqual([]);
      await close();
    }
  });

  it("pictures that don't mislead: an outward comb, layer colours no segment has, hulls in their segment's colour", async () => {
    const square = "p=200,80;440,80;440,300;200,300&c=1&l=polygon.curve.segmentColors.comb.hulls";
    const { page, errors, close } = await open({}, `#${square}`);
    const svg = await onFigure(page, (f) => f.toSVG());
    const palette = await page.evaluate(() =>
      getComputedStyle(document.documentElement)
        .getPropertyValue("--bspline-palette")
        .split(",")
        .map((c) => c.trim().toLowerCase()),
    );
    const paths = [...svg.matchAll(/<path d="([^"]*)"([^>]*)\/>/g)].map((m) => ({
      d: m[1],
      attrs: m[2],
    }));
    const comb = paths.filter(
      (p) => /stroke="#7A4A1E"/i.test(p.attrs) && /stroke-width="1"/.test(p.attrs),
    );
    expect(comb).toHaveLength(1);
    // Teeth: "M x y L x y" pairs, each pointing away from the centre (320, 190).
    const teeth = [
      ...comb[0].d.matchAll(/M\s*([-\d.]+)[ ,]([-\d.]+)\s*L\s*([-\d.]+)[ ,]([-\d.]+)/g),
    ].map((m) => m.slice(1, 5).map(Number));
    expect(teeth.length).toBeGreaterThan(40);
    for (const [x0, y0, x1, y1] of teeth) {
      if (Math.hypot(x1 - x0, y1 - y0) < 1e-6) continue;
      expect(Math.hypot(x1 - 320, y1 - 190)).toBeGreaterThan(Math.hypot(x0 - 320, y0 - 190));
    }
    expect(palette).not.toContain("#7a4a1e");
    // Each hull filled in its segment's colour (hulls layer, nothing selected).
    const hullFills = [...svg.matchAll(/<path d="[^"]*" fill="([^"]+)"/g)].map((m) =>
      m[1].toLowerCase(),
    );
    for (const k of [0, 1, 2, 3]) expect(hullFills).toContain(palette[k]);
    await shot(page, "comb-hulls-light", ".figure-host");
    await close();
    // Dark theme, a selected point: the faded segments are drawn at 0.45, legibly.
    const dark = await open({ colorScheme: "dark" }, `#${SEVEN}&${LAYERS}.comb.hulls&sel=p0`);
    await shot(dark.page, "comb-hulls-dark", ".figure-host");
    const faded = await onFigure(dark.page, (f) => f.toSVG());
    expect(faded).toMatch(/opacity="0\.45"/);
    expect(errors).toEqual([]);
    expect(dark.errors).toEqual([]);
    await dark.close();
  });

  it("Fit to view: an import far outside is fitted and warned about; an affine apply that leaves the view is fitted", async () => {
    const { page, errors, close } = await open();
    await page
      .locator("#import-text")
      .fill("[[60, 280], [120, 90], [230, 70], [300, 250], [5000, -3000]]");
    await page.getByRole("button", { name: "Import pasted JSON" }).click();
    await expect(page.locator("#io-message").textContent()).resolves.toContain("far outside");
    const w = await onFigure(page, (f) => ({ ...f.viewWindow, out: f.pointsOutOfView }));
    expect(w.width).toBeGreaterThan(5000);
    expect(w.out).toBe(0);
    const box = await page.locator(".bspline-figure__canvas").boundingBox();
    for (let i = 0; i < 5; i++) {
      const b = await handle(page, i).boundingBox();
      if (!b || !box) throw new Error("no box");
      expect(b.x >= box.x - 1 && b.x + b.width <= box.x + box.width + 1).toBe(true);
    }
    await shot(page, "fit-import", ".figure-host");
    // The sticky stage keeps the figure in the window; its toolbar is at the top of the page.
    await page.evaluate(() => window.scrollTo(0, 0));
    await page.getByRole("button", { name: "Undo" }).click();
    await page.getByRole("button", { name: "Fit to view" }).click();
    await expect(page.locator("#message").textContent()).resolves.toContain("design area");
    await expect(onFigure(page, (f) => f.viewWindow.width)).resolves.toBe(640);

    await page.getByLabel("Scale x").fill("2");
    await page.getByLabel("Scale y").fill("2");
    await page.getByRole("button", { name: "Apply to the figure" }).click();
    await expect(page.locator("#affine-deviation").textContent()).resolves.toContain(
      "the view was fitted",
    );
    await expect(onFigure(page, (f) => f.pointsOutOfView)).resolves.toBe(0);
    expect(errors).toEqual([]);
    await close();
  });

  it("editing does what a person means: nearer the polygon inserts, near an open curve's start prepends", async () => {
    const { page, errors, close } = await open();
    // A spot 3 px from the edge P₂P₃ and nearer to it than to the curve, the curve within 10 px.
    const spot = await onFigure(page, (f) => {
      const pts = f.points;
      const samples = f.curve?.sample(200) ?? new Float64Array();
      const toCurve = (x: number, y: number) => {
        let best = Infinity;
        for (let j = 0; j < samples.length; j += 2)
          best = Math.min(best, Math.hypot(samples[j] - x, samples[j + 1] - y));
        return best;
      };
      const [a, b] = [pts[2], pts[3]];
      const len = Math.hypot(b.x - a.x, b.y - a.y);
      const nx = -(b.y - a.y) / len;
      const ny = (b.x - a.x) / len;
      for (let s = 0.1; s < 0.9; s += 0.01) {
        for (const side of [1, -1]) {
          const x = a.x + s * (b.x - a.x) + side * 3 * nx;
          const y = a.y + s * (b.y - a.y) + side * 3 * ny;
          const c = toCurve(x, y);
          if (c < 9 && c > 3.5) return { x, y, curve: c };
        }
      }
      return undefined;
    });
    expect(spot).toBeDefined();
    if (!spot) return;
    const at = await screenOf(page, spot.x, spot.y);
    await page.mouse.click(at.x, at.y);
    await expect(onFigure(page, (f) => f.points.length)).resolves.toBe(8);
    const inserted = await onFigure(page, (f) => f.points[3]);
    expect(Math.hypot(inserted.x - spot.x, inserted.y - spot.y)).toBeLessThan(4);

    // An empty spot near P₀ (60, 280): the new point becomes P₀, no edge across the figure.
    const near = await screenOf(page, 25, 330);
    await page.mouse.click(near.x, near.y);
    await expect(onFigure(page, (f) => f.points.length)).resolves.toBe(9);
    const first = await onFigure(page, (f) => f.points[0]);
    expect(Math.abs(first.x - 25)).toBeLessThan(2);
    expect(Math.abs(first.y - 330)).toBeLessThan(2);
    await shot(page, "edit-prepend", ".figure-host");
    expect(errors).toEqual([]);
    await close();
  });

  it("one consistent page: reload, undo of a lesson switch, deleting down to the minimum", async () => {
    const { page, errors, close } = await open({}, "");
    const title = page.locator("#lesson-title");
    await expect(title.textContent()).resolves.toMatch(/draftsman/i);
    await expect(onFigure(page, (f) => f.selection)).resolves.toEqual({ kind: "point", index: 4 });
    await page.waitForTimeout(300);
    await page.reload();
    await page.waitForSelector("html[data-ready='true']");
    await expect(title.textContent()).resolves.toMatch(/draftsman/i);
    await expect(onFigure(page, (f) => f.selection)).resolves.toEqual({ kind: "point", index: 4 });

    await page.getByRole("button", { name: "Next →" }).click();
    await expect(title.textContent()).resolves.toMatch(/Segments/);
    await expect(onFigure(page, (f) => f.selection)).resolves.toEqual({
      kind: "segment",
      index: 0,
    });
    await page.getByRole("button", { name: "Undo" }).click();
    await expect(title.textContent()).resolves.toMatch(/draftsman/i);
    await expect(onFigure(page, (f) => f.selection)).resolves.toEqual({ kind: "point", index: 4 });
    await expect(page.locator("#lesson-select").inputValue()).resolves.toBe("0");
    await expect(page.locator("#lesson-note").isHidden()).resolves.toBe(true);
    await page.getByRole("button", { name: "Redo" }).click();
    await expect(title.textContent()).resolves.toMatch(/Segments/);

    // Delete points down to the minimum and below: the note says what the figure is now.
    await page.getByRole("button", { name: "Undo" }).click();
    for (let left = 8; left >= 3; left--) {
      await handle(page, 0).focus();
      await page.keyboard.press("Delete");
      await expect(onFigure(page, (f) => f.points.length)).resolves.toBe(left);
      await expect(page.locator("#lesson-note").isVisible()).resolves.toBe(true);
      const sel = await onFigure(page, (f) => f.selection);
      if (sel) expect(sel.index).toBeLessThan(left);
    }
    await expect(page.locator("#lesson-note").textContent()).resolves.toContain("too few");
    await expect(page.locator("#selection-body").textContent()).resolves.toContain(
      "Add control points",
    );
    await expect(page.locator("#differences-segment").textContent()).resolves.toContain(
      "Add points",
    );
    await shot(page, "consistent-too-few", ".layout");
    await page.getByRole("button", { name: "Reset this lesson's figure" }).click();
    await expect(page.locator("#lesson-note").isHidden()).resolves.toBe(true);
    expect(errors).toEqual([]);
    await close();
  });
});
