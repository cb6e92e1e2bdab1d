import { join } from "node:path";
import { describe, expect, it } from "vitest";
import {
  expectSameShape,
  onFigure,
  open,
  pointCount,
  SHOTS,
  shape,
  spline,
  startSite,
  undo,
} from "./advanced-helpers.js";

startSite();

describe("advanced mode", () => {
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
});
