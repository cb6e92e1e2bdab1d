/**
 * The teaching demo page (dist/site/index.html) in Chromium: the teaching panels: affine
 * invariance, the blending plots, the matrix equation and the join at a knot.
 * Build first: `node scripts/build.mjs`. DEMO_SITE=<dir> tests another build of the site.
 */
import { describe, expect, it } from "vitest";
import type { Figure } from "../../web/src/figure/index.js";
import { coords, handle, open, screenOf, startSite } from "./demo-helpers.js";

startSite();

describe("demo page", () => {
  it("affine invariance: previewed on the figure, deviation is rounding noise, Apply is one undo step", async () => {
    const { page, errors, close } = await open();
    const overlay = () =>
      page.evaluate(() => {
        const d = (globalThis as unknown as { bsplineDemo: { figure: Figure } }).bsplineDemo;
        const o = d.figure.overlay;
        return o
          ? o.map((p) => ({ n: p.points.length, dash: p.dash ?? [], label: p.label }))
          : null;
      });
    // No second canvas: the preview is on the main figure, and only while the map is not the identity.
    await expect(page.locator("#affine-plot").count()).resolves.toBe(0);
    expect(await overlay()).toBeNull();
    await page.getByLabel("Rotate (°)").fill("30");
    await page.getByLabel("Shear").fill("0.5");
    await expect(page.locator("#affine-deviation").textContent()).resolves.toMatch(
      /Largest deviation: (0|\d\.\d × 10⁻(⁹|¹[⁰¹²³⁴⁵⁶⁷⁸⁹])) px/,
    );
    const paths = await overlay();
    expect(paths).toHaveLength(3); // transformed polygon, curve of the transformed points, dashed ghost
    expect(paths?.[0].n).toBe(14); // the 7 transformed control points
    expect(paths?.[2].dash.length).toBeGreaterThan(0);
    expect(paths?.[1].n).toBe(paths?.[2].n);
    // The figure itself is unchanged until Apply: the preview is no edit.
    const before = await coords(page, 0);
    await expect(page.getByRole("button", { name: "Undo" }).isDisabled()).resolves.toBe(true);
    // Escape in the panel cancels the preview; Apply then is disabled.
    await page.getByLabel("Shear").press("Escape");
    expect(await overlay()).toBeNull();
    await expect(
      page.getByRole("button", { name: "Apply to the figure" }).isDisabled(),
    ).resolves.toBe(true);
    await page.getByLabel("Rotate (°)").fill("30");
    expect(await overlay()).toHaveLength(3);
    await page.getByRole("button", { name: "Apply to the figure" }).click();
    expect(await coords(page, 0)).not.toEqual(before);
    expect(await overlay()).toBeNull(); // the controls are back to neutral, no stale ghost
    await expect(page.getByLabel("Rotate (°)").inputValue()).resolves.toBe("0");
    await page.getByRole("button", { name: "Undo" }).click();
    expect(await coords(page, 0)).toEqual(before);
    await expect(page.getByRole("button", { name: "Undo" }).isDisabled()).resolves.toBe(true);
    expect(errors).toEqual([]);
    await close();
  });

  it("the blending plots follow their canvas's size when the window resizes, with no edit", async () => {
    const { page, errors, close } = await open({ viewport: { width: 1280, height: 900 } });
    // Each plot's bitmap is its CSS box × devicePixelRatio (width at least 200 CSS px).
    const mismatched = () =>
      page.evaluate(() =>
        ["local-plot", "global-plot"].filter((id) => {
          const c = document.getElementById(id) as HTMLCanvasElement;
          const want = Math.round(Math.max(200, Math.round(c.clientWidth)) * devicePixelRatio);
          return c.clientWidth > 0 && c.width !== want;
        }),
      );
    const widths = () =>
      page.evaluate(() => (document.getElementById("local-plot") as HTMLCanvasElement).width);
    await expect.poll(mismatched).toEqual([]);
    const wide = await widths();
    await page.setViewportSize({ width: 800, height: 900 });
    await expect.poll(mismatched).toEqual([]);
    expect(await widths()).not.toBe(wide);
    expect(errors).toEqual([]);
    await close();
  });

  it("shows the live matrix equation of a selected segment", async () => {
    const { page, errors, close } = await open();
    await page.getByRole("combobox", { name: "Segment" }).selectOption({ label: "Q₄" });
    const body = page.locator("#selection-body");
    await expect(body.textContent()).resolves.toContain(
      "Segment Q₄ (i = 4) is determined by Pᵢ₋₃…Pᵢ = P₁, P₂, P₃, P₄",
    );
    // The equation is MathML (a <math> element, read as mathematics).
    await expect(page.getByRole("math", { name: "Matrix equation for x" }).count()).resolves.toBe(
      1,
    );
    // d_x of Q₄ = (P1 + 4 P2 + P3)/6 = (120 + 920 + 300)/6 = 223.33
    await expect(body.textContent()).resolves.toContain("dx=223.33");
    // Clicking the curve selects the segment under the pointer.
    const [qx, qy] = await page.evaluate(() => {
      const demo = (globalThis as unknown as { bsplineDemo: { figure: Figure } }).bsplineDemo;
      return demo.figure.curve?.pointAt(2.5) ?? [0, 0];
    });
    const q = await screenOf(page, qx, qy);
    await page.mouse.click(q.x, q.y);
    await expect(body.textContent()).resolves.toContain("Segment Q₅ (i = 5)");
    // A selected point lists the segments it affects.
    await handle(page, 0).focus();
    await page.keyboard.press("Enter");
    await expect(body.textContent()).resolves.toContain("it affects only 1 segment: Q₃");
    await handle(page, 3).focus();
    await page.keyboard.press("Enter");
    await expect(body.textContent()).resolves.toContain(
      "it affects only 4 segments: Q₃, Q₄, Q₅, Q₆",
    );
    expect(errors).toEqual([]);
    await close();
  });

  it("shows Q′, Q″ on both sides of the knot at the selected segment's start, and the Q‴ jump", async () => {
    const { page, errors, close } = await open();
    await expect(page.locator("#join-body").isHidden()).resolves.toBe(true);
    await page.getByRole("combobox", { name: "Segment" }).selectOption({ label: "Q₄" });
    const text = (await page.locator("#join-body").textContent()) ?? "";
    expect(text).toMatch(/^At knot t₄ \(u = 1, where Q₃ meets Q₄\): Q′ left = \(.+\), right = /);
    expect(text).toContain("Q‴ jumps by");
    expect(text).toContain("P₀ − 4P₁ + 6P₂ − 4P₃ + P₄");
    expect(errors).toEqual([]);
    await close();
  });
});
