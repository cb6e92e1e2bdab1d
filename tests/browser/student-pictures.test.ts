import { describe, expect, it } from "vitest";
import { handle, LAYERS, onFigure, open, SEVEN, shot, startSite } from "./student-helpers.js";

startSite();

describe("the student half of #11", () => {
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
});
