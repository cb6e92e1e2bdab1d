/**
 * The demo's advanced mode (#9) in Chromium, through the names the issue gives: the "Degree"
 * select, a knot dragged with the pointer and the keyboard, the "de Boor construction" check
 * box, "Weight of P3", "Insert knot" (the same curve, one more point), interpolation through the
 * data, the "Exact circle" (every sample at distance r from the centre, read through the page),
 * keyboard-only use, the link and the session (bad fields ignored with a message), JSON import,
 * no console errors, axe, and screenshots (light, dark, phone) in tests/.tmp/ for a person to
 * look at. Build first: `node scripts/build.mjs`. DEMO_SITE=<dir> tests another build.
 */
import { mkdirSync } from "node:fs";
import { join } from "node:path";
import AxeBuilder from "@axe-core/playwright";
import type { Browser, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import type { Figure } from "../../web/src/figure/index.js";
import {
  collectErrors,
  DEFAULT_LAYERS,
  launchBrowser,
  newPage,
  ROOT,
  SEVEN_POINTS,
  SITE,
  type StaticServer,
  serveStatic,
} from "./harness.js";

const SEVEN = SEVEN_POINTS;
const LAYERS = DEFAULT_LAYERS;
const SHOTS = join(ROOT, "tests", ".tmp", "screenshots");

let server: StaticServer;
let browser: Browser;

beforeAll(async () => {
  server = await serveStatic(process.env.DEMO_SITE || SITE);
  browser = await launchBrowser();
  mkdirSync(SHOTS, { recursive: true });
});
afterAll(async () => {
  await browser?.close();
  await server?.close();
});

async function open(
  hash = `#${SEVEN}&${LAYERS}&a=1`,
  options: Parameters<Browser["newContext"]>[0] = {},
): Promise<{ page: Page; errors: string[]; close: () => Promise<void> }> {
  const { context, page } = await newPage(browser, { reducedMotion: "reduce", ...options });
  const errors = collectErrors(page);
  await page.goto(`${server.url}/index.html${hash}`);
  await page.waitForSelector("html[data-ready='true']");
  return { page, errors, close: () => context.close() };
}

type Demo = { bsplineDemo: { figure: Figure } };
/** Runs `fn` on the page's figure (the demo exposes it as `bsplineDemo.figure`). */
function onFigure<T, A = undefined>(page: Page, fn: (figure: Figure, arg: A) => T, arg?: A) {
  return page.evaluate(
    ([source, a]) => {
      const figure = (globalThis as unknown as Demo).bsplineDemo.figure;
      return new Function("figure", "arg", `return (${source})(figure, arg)`)(figure, a) as T;
    },
    [fn.toString(), arg] as const,
  );
}
const spline = (page: Page) => onFigure(page, (f) => f.spline);
const pointCount = (page: Page) => onFigure(page, (f) => f.points.length);
/** The curve at n + 1 parameters spread over its domain. */
const shape = (page: Page, n = 40) =>
  onFigure(
    page,
    (f, count) => {
      const curve = f.curve;
      if (!curve) return [];
      const [a, b] = curve.domain;
      return Array.from({ length: count + 1 }, (_, j) => curve.pointAt(a + ((b - a) * j) / count));
    },
    n,
  );
const handle = (page: Page, i: number) =>
  page.getByRole("button", { name: new RegExp(`^Control point P${i} `) });
const undo = (page: Page) => page.getByRole("button", { name: "Undo" }).click();

function expectSameShape(a: [number, number][], b: [number, number][], tol = 1e-7): void {
  expect(a.length).toBe(b.length);
  a.forEach(([x, y], j) => {
    expect(Math.hypot(x - b[j][0], y - b[j][1]), `sample ${j}`).toBeLessThan(tol);
  });
}

describe("advanced mode", () => {
  it("is off by default and the lessons keep the notes' curve; on, the Degree select offers 1 to 7", async () => {
    const { page, errors, close } = await open(`#${SEVEN}&${LAYERS}`);
    const toggle = page.getByRole("checkbox", { name: "Advanced mode" });
    await expect(toggle.isChecked()).resolves.toBe(false);
    await expect(page.getByLabel("Degree").isVisible()).resolves.toBe(false);
    await toggle.check();
    const degree = page.getByRole("combobox", { name: "Degree" });
    await expect(degree.locator("option").allTextContents()).resolves.toEqual([
      "1",
      "2",
      "3",
      "4",
      "5",
      "6",
      "7",
    ]);
    // Seven points: degree 7 needs eight.
    await expect(degree.locator('option[value="7"]').isDisabled()).resolves.toBe(true);
    for (const p of [1, 2, 4, 6, 3]) {
      await degree.selectOption(String(p));
      await expect.poll(() => spline(page).then((s) => s.degree)).toBe(p);
      const [curveDegree, spans] = await onFigure(page, (f) => [f.curve?.degree, f.segmentCount]);
      expect(curveDegree).toBe(p);
      expect(spans).toBe(7 - p);
    }
    // Degree 3 with uniform knots is the notes' curve again: its panels come back.
    await expect(page.locator("section.weights").isVisible()).resolves.toBe(true);
    await degree.selectOption("2");
    await expect(page.locator("section.weights").isVisible()).resolves.toBe(false);
    await expect(page.locator(".adv-note").isVisible()).resolves.toBe(true);
    await undo(page);
    await expect.poll(() => spline(page).then((s) => s.degree)).toBe(3);
    // Off again: the notes' uniform cubic curve, one undoable step.
    await degree.selectOption("5");
    await toggle.uncheck();
    await expect
      .poll(() => spline(page))
      .toEqual({
        degree: 3,
        knots: null,
        weights: null,
        interpolate: false,
      });
    await undo(page);
    await expect.poll(() => spline(page).then((s) => s.degree)).toBe(5);
    await expect(toggle.isChecked()).resolves.toBe(true);
    expect(errors).toEqual([]);
    await close();
  });

  it("drags a knot with the pointer and moves one with the keyboard, each one undo step", async () => {
    const { page, errors, close } = await open();
    await page.getByRole("button", { name: "Clamped" }).click();
    await expect
      .poll(() => spline(page).then((s) => s.knots))
      .toEqual([0, 0, 0, 0, 1, 2, 3, 4, 4, 4, 4]);
    const before = await shape(page);
    const knot = page.getByRole("slider", { name: "Knot t5" });
    await expect(knot.getAttribute("aria-valuetext")).resolves.toBe("t5 = 2.00, multiplicity 1");
    await knot.scrollIntoViewIfNeeded();
    const box = await knot.boundingBox();
    if (!box) throw new Error("no knot handle");
    const x = box.x + box.width / 2;
    const y = box.y + box.height / 2;
    await page.mouse.move(x, y);
    await page.mouse.down();
    await page.mouse.move(x + 20, y, { steps: 4 });
    await page.mouse.move(x + 40, y, { steps: 4 });
    await page.mouse.up();
    const dragged = (await spline(page)).knots ?? [];
    expect(dragged[5]).toBeGreaterThan(2.2);
    expect(dragged[5]).toBeLessThan(3);
    // The curve changed, live, and one Undo brings back the knot and the curve.
    expect(await shape(page)).not.toEqual(before);
    await undo(page);
    await expect.poll(() => spline(page).then((s) => s.knots?.[5])).toBe(2);
    expectSameShape(await shape(page), before);

    // The keyboard: three steps of 0.1 on one visit of the slider are one undo step.
    await page.getByRole("slider", { name: "Knot t6" }).focus();
    for (let i = 0; i < 3; i++) await page.keyboard.press("ArrowRight");
    await expect.poll(() => spline(page).then((s) => s.knots?.[6])).toBeCloseTo(3.3, 9);
    // Home puts it onto its left neighbour: a double knot.
    await page.getByRole("slider", { name: "Knot t5" }).focus();
    await page.keyboard.press("End");
    await expect.poll(() => spline(page).then((s) => s.knots?.[5])).toBeCloseTo(3.3, 9);
    await expect(
      page.getByRole("slider", { name: "Knot t5" }).getAttribute("aria-valuetext"),
    ).resolves.toMatch(/multiplicity 2$/);
    await undo(page);
    await undo(page);
    await expect
      .poll(() => spline(page).then((s) => s.knots))
      .toEqual([0, 0, 0, 0, 1, 2, 3, 4, 4, 4, 4]);
    expect(errors).toEqual([]);
    await close();
  });

  it("the de Boor construction check box draws the levels, step by step or playing", async () => {
    const { page, errors, close } = await open();
    await page.getByRole("combobox", { name: "Degree" }).selectOption("3");
    await page.getByRole("button", { name: "Clamped" }).click();
    await onFigure(page, (f) => f.setParameter(1.5));
    const canvas = page.locator(".bspline-figure__canvas");
    const without = await canvas.screenshot();
    const box = page.getByRole("checkbox", { name: "de Boor construction" });
    await box.check();
    await expect.poll(() => onFigure(page, (f) => f.layers.deBoor)).toBe(true);
    const drawn = await canvas.screenshot();
    expect(drawn.equals(without)).toBe(false);
    // Its last level is Q(u), read through the page.
    const [last, q] = await onFigure(page, (f) => {
      const c = f.curve;
      if (!c) throw new Error("no curve");
      const levels = c.deBoorPoints(f.curveParameter);
      return [levels[levels.length - 1][0], c.pointAt(f.curveParameter)];
    });
    expect(Math.hypot(last[0] - q[0], last[1] - q[1])).toBeLessThan(1e-9);
    const readout = page.locator("#advanced-panel .de-boor-readout");
    await expect(readout.textContent()).resolves.toMatch(/^Level 3 of 3: Q\(/);
    await page.getByRole("button", { name: "Previous level" }).click();
    await expect(readout.textContent()).resolves.toMatch(/^Level 2 of 3: 2 points/);
    await page.getByRole("button", { name: "Previous level" }).click();
    await page.getByRole("button", { name: "Previous level" }).click();
    await expect(readout.textContent()).resolves.toMatch(/^Level 0 of 3: 4 points/);
    const level0 = await canvas.screenshot();
    expect(level0.equals(drawn)).toBe(false);
    await page.getByRole("button", { name: "Next level" }).click();
    await expect(readout.textContent()).resolves.toMatch(/^Level 1 of 3: 3 points/);
    await page.getByRole("button", { name: "Play the construction" }).click();
    await expect.poll(() => readout.textContent(), { timeout: 8000 }).toMatch(/^Level 3 of 3/);
    await page.screenshot({ path: join(SHOTS, "advanced-de-boor.png") });
    expect(errors).toEqual([]);
    await close();
  });

  it("'Weight of P3' pulls the curve towards P3, one undo step", async () => {
    const { page, errors, close } = await open();
    await page.getByRole("button", { name: "Clamped" }).click();
    const distanceToP3 = () =>
      onFigure(page, (f) => {
        const p = f.points[3];
        const s = f.curve?.sample(64) ?? new Float64Array();
        let best = Number.POSITIVE_INFINITY;
        for (let j = 0; j < s.length; j += 2)
          best = Math.min(best, Math.hypot(s[j] - p.x, s[j + 1] - p.y));
        return best;
      });
    const far = await distanceToP3();
    await expect(
      page.getByText("Select a control point to set its weight.").isVisible(),
    ).resolves.toBe(true);
    await handle(page, 3).click();
    const weight = page.getByRole("spinbutton", { name: "Weight of P3" });
    await expect(weight.inputValue()).resolves.toBe("1");
    await weight.fill("5");
    await expect.poll(() => spline(page).then((s) => s.weights)).toEqual([1, 1, 1, 5, 1, 1, 1]);
    const near = await distanceToP3();
    expect(near).toBeLessThan(far / 2);
    await expect(onFigure(page, (f) => f.curve?.weights?.[3])).resolves.toBe(5);
    // A weight that is not positive is refused, visibly.
    await weight.fill("-2");
    await expect(page.getByText("A weight must be a positive number.").isVisible()).resolves.toBe(
      true,
    );
    await expect(spline(page).then((s) => s.weights?.[3])).resolves.toBe(5);
    await undo(page);
    await expect.poll(() => spline(page).then((s) => s.weights)).toBeNull();
    expect(errors).toEqual([]);
    await close();
  });

  it("'Insert knot' at the current parameter: one more point around the same curve, one undo step", async () => {
    const { page, errors, close } = await open();
    await page.getByRole("combobox", { name: "Degree" }).selectOption("3");
    await page.getByRole("button", { name: "Clamped" }).click();
    await onFigure(page, (f) => f.setParameter(1.3));
    const u = await onFigure(page, (f) => f.curveParameter);
    const before = await shape(page);
    await page.getByRole("button", { name: "Insert knot" }).click();
    await expect.poll(() => pointCount(page)).toBe(8);
    await expect(page.getByRole("button", { name: /^Control point P7 / }).count()).resolves.toBe(1);
    expectSameShape(await shape(page), before);
    const knots = (await spline(page)).knots ?? [];
    expect(knots).toHaveLength(12);
    expect(knots.some((t) => Math.abs(t - u) < 1e-12)).toBe(true);
    await expect(onFigure(page, (f) => f.curveParameter)).resolves.toBeCloseTo(u, 12);
    await expect(
      page.getByText(/^Inserted the knot u = 1\.300: now 8 control points/).isVisible(),
    ).resolves.toBe(true);
    await page.screenshot({ path: join(SHOTS, "advanced-insert-knot.png") });
    await undo(page);
    await expect.poll(() => pointCount(page)).toBe(7);
    expectSameShape(await shape(page), before);
    expect(errors).toEqual([]);
    await close();
  });

  it("interpolation: the curve passes through the data; its control points and their distances", async () => {
    const { page, errors, close } = await open();
    await page.getByRole("checkbox", { name: "Interpolate the points" }).check();
    await expect.poll(() => spline(page).then((s) => s.interpolate)).toBe(true);
    const misses = await onFigure(page, (f) =>
      f.points.map((d, j) => {
        const q = f.curve?.pointAt(j) ?? [Number.NaN, Number.NaN];
        return Math.hypot(q[0] - d.x, q[1] - d.y);
      }),
    );
    expect(misses).toHaveLength(7);
    for (const m of misses) expect(m).toBeLessThan(1e-9);
    await expect(page.getByRole("button", { name: /^Data point D3 at / }).count()).resolves.toBe(1);
    await expect(onFigure(page, (f) => f.curve?.pointCount)).resolves.toBe(9);
    const rows = page.locator("#advanced-panel table tbody tr");
    await expect(rows.count()).resolves.toBe(7);
    await expect(rows.first().textContent()).resolves.toMatch(/^D₀P₁\d/);
    await expect(
      page
        .getByText(/^7 data points, 9 control points\. Distance from D_j to P_\{j\+1\}: largest/)
        .isVisible(),
    ).resolves.toBe(true);
    // Dragging a data point keeps the curve through it.
    await page.getByRole("button", { name: /^Data point D2 at / }).focus();
    await page.keyboard.press("Shift+ArrowDown");
    const miss = await onFigure(page, (f) => {
      const q = f.curve?.pointAt(2) ?? [0, 0];
      return Math.hypot(q[0] - f.points[2].x, q[1] - f.points[2].y);
    });
    expect(miss).toBeLessThan(1e-9);
    await page.screenshot({ path: join(SHOTS, "advanced-interpolation.png") });
    // Its control points as the figure's points: the same curve, uniform cubic.
    const before = await shape(page);
    await page.getByRole("button", { name: "Use these control points" }).click();
    await expect.poll(() => pointCount(page)).toBe(9);
    await expect(spline(page).then((s) => s.interpolate)).resolves.toBe(false);
    expectSameShape(await shape(page), before);
    await undo(page);
    await expect.poll(() => pointCount(page)).toBe(7);
    expect(errors).toEqual([]);
    await close();
  });

  it("the Exact circle (lesson and preset): every sample at distance r from the centre", async () => {
    const { page, errors, close } = await open(`#${SEVEN}&${LAYERS}`);
    const lessons = page.getByRole("combobox", { name: "Go to lesson" });
    const label = (await lessons.locator("option").allTextContents()).find((t) =>
      /Exact circle/i.test(t),
    );
    expect(label).toBeDefined();
    await lessons.selectOption({ label: label as string });
    const radii = () =>
      onFigure(page, (f) => {
        const s = f.curve?.sample(64) ?? new Float64Array();
        const r: number[] = [];
        for (let j = 0; j < s.length; j += 2) r.push(Math.hypot(s[j] - 320, s[j + 1] - 180));
        return r;
      });
    let r = await radii();
    expect(r.length).toBeGreaterThan(200);
    for (const v of r) expect(Math.abs(v - 140)).toBeLessThan(1e-9);
    await expect(spline(page)).resolves.toMatchObject({
      degree: 2,
      knots: [0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4],
    });
    await expect(page.getByRole("checkbox", { name: "Advanced mode" }).isChecked()).resolves.toBe(
      true,
    );
    await page.screenshot({ path: join(SHOTS, "advanced-exact-circle.png") });
    // Back to a lesson of the notes: the uniform cubic curve.
    await page.getByRole("button", { name: "← Previous" }).click();
    await expect.poll(() => spline(page).then((s) => s.degree)).toBe(3);
    await expect(spline(page).then((s) => s.weights)).resolves.toBeNull();
    // The preset button does the same, as one undoable step.
    await page.getByRole("button", { name: "Exact circle" }).click();
    r = await radii();
    for (const v of r) expect(Math.abs(v - 140)).toBeLessThan(1e-9);
    await undo(page);
    await expect.poll(() => spline(page).then((s) => s.weights)).toBeNull();
    expect(errors).toEqual([]);
    await close();
  });

  it("keyboard only: Advanced mode, Degree, a preset, a knot, a point's weight, Insert knot, Ctrl+Z", async () => {
    const { page, errors, close } = await open(`#${SEVEN}&${LAYERS}&u=1.5`);
    const focusedName = () =>
      page.evaluate(() => {
        const el = document.activeElement as HTMLElement | null;
        const label =
          el?.getAttribute("aria-label") ||
          (el?.id && document.querySelector(`label[for="${el.id}"]`)?.textContent) ||
          el?.textContent ||
          "";
        const style = el ? getComputedStyle(el) : undefined;
        const visible =
          !!el &&
          el.matches(":focus-visible") &&
          style?.outlineStyle !== "none" &&
          Number.parseFloat(style?.outlineWidth ?? "0") >= 2;
        return { name: label.replace(/\s+/g, " ").trim(), visible };
      });
    const tabTo = async (name: RegExp, key = "Tab", max = 120) => {
      for (let i = 0; i < max; i++) {
        await page.keyboard.press(key);
        const f = await focusedName();
        if (name.test(f.name)) {
          expect(f.visible, `focus ring on ${f.name}`).toBe(true);
          return;
        }
      }
      throw new Error(`never reached ${name}`);
    };
    await tabTo(/Advanced mode/);
    await page.keyboard.press("Space");
    await expect
      .poll(() => page.getByRole("checkbox", { name: "Advanced mode" }).isChecked())
      .toBe(true);
    await tabTo(/^Degree/);
    await page.keyboard.press("ArrowUp");
    await expect.poll(() => spline(page).then((s) => s.degree)).toBe(2);
    await tabTo(/^Clamped$/);
    await page.keyboard.press("Enter");
    await expect
      .poll(() => spline(page).then((s) => s.knots))
      .toEqual([0, 0, 0, 1, 2, 3, 4, 5, 5, 5]);
    await tabTo(/^Knot t4$/);
    await page.keyboard.press("Shift+ArrowRight");
    await expect.poll(() => spline(page).then((s) => s.knots?.[4])).toBe(3);
    // Back to the figure: Shift+Tab to P3's handle, Enter selects it.
    await tabTo(/^Control point P3 /, "Shift+Tab", 200);
    await page.keyboard.press("Enter");
    await tabTo(/^Weight of P3$/);
    await page.keyboard.press("ArrowUp");
    await expect.poll(() => spline(page).then((s) => s.weights?.[3])).toBeCloseTo(1.1, 9);
    await tabTo(/^Insert knot$/);
    await page.keyboard.press("Enter");
    await expect.poll(() => pointCount(page)).toBe(8);
    await page.keyboard.press("Control+z");
    await expect.poll(() => pointCount(page)).toBe(7);
    await page.keyboard.press("Control+z");
    await expect.poll(() => spline(page).then((s) => s.weights)).toBeNull();
    expect(errors).toEqual([]);
    await close();
  });

  it("keeps degree, knots, weights and the mode in the link and across a reload", async () => {
    const { page, errors, close } = await open();
    await page.getByRole("combobox", { name: "Degree" }).selectOption("2");
    await page.getByRole("button", { name: "Clamped" }).click();
    await handle(page, 2).click();
    await page.getByRole("spinbutton", { name: "Weight of P2" }).fill("0.7071067811865476");
    await expect
      .poll(() => page.evaluate(() => location.hash))
      .toMatch(/&deg=2&k=0,0,0,1,2,3,4,5,5,5&w=1,1,0\.7071067811865476,1/);
    const saved = await spline(page);
    await page.reload();
    await page.waitForSelector("html[data-ready='true']");
    await expect(spline(page)).resolves.toEqual(saved);
    await expect(page.getByRole("checkbox", { name: "Advanced mode" }).isChecked()).resolves.toBe(
      true,
    );
    await page.getByRole("checkbox", { name: "Interpolate the points" }).check();
    await expect.poll(() => page.evaluate(() => location.hash)).toMatch(/&ip=1/);
    await page.reload();
    await page.waitForSelector("html[data-ready='true']");
    await expect(spline(page).then((s) => s.interpolate)).resolves.toBe(true);
    expect(errors).toEqual([]);
    await close();
  });

  it("a link with bad fields opens with the rest, and says what it ignored", async () => {
    for (const [hash, why] of [
      [
        `#${SEVEN}&a=1&deg=9`,
        /Ignored from the link or the saved session: the degree \(an integer from 1 to 7, got "9"\)/,
      ],
      [`#${SEVEN}&a=1&deg=2&k=0,0,x`, /Ignored from the link or the saved session: the knots/],
      [`#${SEVEN}&a=1&w=1,0,1,1,1,1,1`, /the weights \(a list of positive numbers\)/],
      [
        `#${SEVEN}&a=1&deg=2&k=0,1,2`,
        /degree, knots and weights \(knots must have n \+ degree \+ 1 = 10/,
      ],
    ] as const) {
      const { page, errors, close } = await open(hash);
      await expect(page.locator("#message").textContent(), hash).resolves.toMatch(why);
      await expect(pointCount(page)).resolves.toBe(7);
      await expect(onFigure(page, (f) => f.segmentCount)).resolves.toBeGreaterThan(0);
      expect(errors).toEqual([]);
      await close();
    }
  });

  it("imports degree, knots and weights from JSON, and ignores a bad field visibly", async () => {
    const { page, errors, close } = await open();
    const text = page.getByLabel("…or paste JSON");
    const points = [
      [40, 300],
      [120, 60],
      [240, 300],
      [360, 60],
      [480, 300],
    ];
    await text.fill(
      JSON.stringify({
        points,
        degree: 2,
        knots: [0, 0, 0, 1, 2, 3, 3, 3],
        weights: [1, 2, 1, 2, 1],
      }),
    );
    await page.getByRole("button", { name: "Import pasted JSON" }).click();
    await expect
      .poll(() => spline(page))
      .toEqual({
        degree: 2,
        knots: [0, 0, 0, 1, 2, 3, 3, 3],
        weights: [1, 2, 1, 2, 1],
        interpolate: false,
      });
    await text.fill(JSON.stringify({ points, degree: 2, weights: [1, -1, 1, 1, 1] }));
    await page.getByRole("button", { name: "Import pasted JSON" }).click();
    await expect(page.locator("#io-message").textContent()).resolves.toMatch(
      /Ignored: the weights/,
    );
    await expect(spline(page)).resolves.toMatchObject({ degree: 2, weights: null });
    expect(errors).toEqual([]);
    await close();
  });

  it("has no serious or critical axe violations; screenshots light, dark and on a phone", async () => {
    for (const colorScheme of ["light", "dark"] as const) {
      const { page, errors, close } = await open(
        `#${SEVEN}&${LAYERS}.deBoor&a=1&deg=2&k=0,0,0,1,2,2,4,5,5,5&u=2.4`,
        {
          colorScheme,
        },
      );
      await handle(page, 3).click();
      const results = await new AxeBuilder({ page }).analyze();
      const bad = results.violations.filter(
        (v) => v.impact === "serious" || v.impact === "critical",
      );
      expect(
        bad.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(" ")).join(", ")}`),
        colorScheme,
      ).toEqual([]);
      await page.screenshot({ path: join(SHOTS, `advanced-${colorScheme}.png`) });
      await page
        .locator("#advanced-panel")
        .screenshot({ path: join(SHOTS, `advanced-panel-${colorScheme}.png`) });
      expect(errors).toEqual([]);
      await close();
    }
    const { page, errors, close } = await open(
      `#${SEVEN}&${LAYERS}&a=1&deg=2&k=0,0,0,1,2,3,4,5,5,5`,
      {
        viewport: { width: 390, height: 844 },
        hasTouch: true,
        isMobile: true,
        deviceScaleFactor: 2,
      },
    );
    const overflow = await page.evaluate(
      () => document.documentElement.scrollWidth - window.innerWidth,
    );
    expect(overflow).toBeLessThanOrEqual(0);
    await page.screenshot({ path: join(SHOTS, "advanced-phone.png") });
    await page
      .locator("#advanced-panel")
      .screenshot({ path: join(SHOTS, "advanced-panel-phone.png") });
    expect(errors).toEqual([]);
    await close();
  });
});
