import { describe, expect, it } from "vitest";
import { LAYERS, open, pointCount, SEVEN, spline, startSite } from "./advanced-helpers.js";

startSite();

describe("advanced mode", () => {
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
});
