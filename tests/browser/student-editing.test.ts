import { describe, expect, it } from "vitest";
import { handle, onFigure, open, screenOf, shot, startSite } from "./student-helpers.js";

startSite();

describe("the student half of #11", () => {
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
