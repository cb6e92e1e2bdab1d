import { describe, expect, it } from "vitest";
import { LAYERS, onFigure, open, SEVEN, spline, startSite, undo } from "./advanced-helpers.js";

startSite();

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
});
