/**
 * Issue 19, lessons and panels: a lesson switch leaves nothing of another lesson's panels on the
 * figure (lesson 3's shifted d and knot weights); "Use these control points" fits the view;
 * on a 390 px phone every number of the matrix equation is visible. Build first:
 * `node scripts/build.mjs`.
 */
import { join } from "node:path";
import { describe, expect, it } from "vitest";
import { onFigure, openDemo, SHOTS, slide, startClassroomSite } from "./classroom-site.js";

startClassroomSite();

describe("classroom: lessons and panels", () => {
  it("lesson 3's shifted d and knot weights leave the figure when another lesson opens", async () => {
    const { page, errors, close } = await openDemo("#lesson=3");
    for (const lesson of [4, 5, 8]) {
      await page.locator("#lesson-select").selectOption(String(2));
      await expect(page.locator("#lesson-select").inputValue()).resolves.toBe("2");
      await slide(page, "#derivation-shift-x", 40);
      await page.locator("#derivation-body input[type=checkbox]").check();
      await expect.poll(() => onFigure(page, (f) => f.overlay?.length ?? 0)).toBeGreaterThan(0);
      await page.locator("#lesson-select").selectOption(String(lesson - 1));
      await expect(page.locator("#lesson-select").inputValue()).resolves.toBe(String(lesson - 1));
      await expect(
        onFigure(page, (f) => f.overlay),
        `lesson ${lesson}`,
      ).resolves.toBeNull();
      await expect(page.locator("#derivation-shift-x").inputValue()).resolves.toBe("0");
    }
    expect(errors).toEqual([]);
    await close();
  }, 120_000);

  it("“Interpolate the points” → “Use these control points” fits the view to every point", async () => {
    // Data along the edges of the figure: the interpolation's control points overshoot them.
    const zigzag = Array.from({ length: 11 }, (_, j) => `${20 + j * 60},${j % 2 ? 10 : 350}`);
    const { page, errors, close } = await openDemo(`#p=${zigzag.join(";")}&a=1`);
    await page.getByRole("checkbox", { name: "Interpolate the points" }).check();
    await page.getByRole("button", { name: "Use these control points" }).click();
    await expect.poll(() => onFigure(page, (f) => f.points.length)).toBe(13);
    await expect(onFigure(page, (f) => f.pointsOutOfView)).resolves.toBe(0);
    await expect(page.locator("#advanced-panel").textContent()).resolves.toMatch(
      /the view was fitted to show them all/,
    );
    expect(errors).toEqual([]);
    await close();
  });

  for (const locale of ["en", "de"] as const) {
    it(`on a 390 px phone every number of the matrix equation is visible (${locale})`, async () => {
      const { page, errors, close } = await openDemo(`#lesson=3&lang=${locale}`, {
        viewport: { width: 390, height: 844 },
        isMobile: true,
        hasTouch: true,
      });
      const boxes = page.locator("#selection-body .equation");
      await expect.poll(() => boxes.count()).toBe(3);
      await boxes.nth(1).scrollIntoViewIfNeeded();
      // Every number inside its box, none behind its right (or left) edge.
      const cut = () =>
        boxes.evaluateAll((all) =>
          all.flatMap((box) => {
            const b = box.getBoundingClientRect();
            return [...box.querySelectorAll("mn")]
              .map((mn) => ({ text: mn.textContent, r: mn.getBoundingClientRect() }))
              .filter(({ r }) => r.right > b.right + 0.5 || r.left < b.left - 0.5)
              .map(
                ({ text, r }) =>
                  `${text} at ${Math.round(r.left)}–${Math.round(r.right)} of ${Math.round(b.left)}–${Math.round(b.right)}`,
              );
          }),
        );
      await expect.poll(cut).toEqual([]);
      await boxes.nth(1).screenshot({ path: join(SHOTS, `phone-matrix-${locale}.png`) });
      await page
        .locator("#selection-body")
        .screenshot({ path: join(SHOTS, `phone-selection-${locale}.png`) });
      expect(errors).toEqual([]);
      await close();
    });
  }
});
