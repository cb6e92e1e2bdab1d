import { join } from "node:path";
import { describe, expect, it } from "vitest";
import {
  expectSameShape,
  handle,
  LAYERS,
  onFigure,
  open,
  pointCount,
  SEVEN,
  SHOTS,
  shape,
  spline,
  startSite,
  undo,
} from "./advanced-helpers.js";

startSite();

describe("advanced mode", () => {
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
    // A weight that is not positive is refused, visibly, with the range.
    await weight.fill("-2");
    await expect(
      page.getByText("A weight is a number from 0.1 to 100", { exact: false }).isVisible(),
    ).resolves.toBe(true);
    await expect(spline(page).then((s) => s.weights?.[3])).resolves.toBe(5);
    await undo(page);
    await expect.poll(() => spline(page).then((s) => s.weights)).toBeNull();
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
});
