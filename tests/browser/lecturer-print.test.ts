import { join } from "node:path";
import { describe, expect, it } from "vitest";
import { collectErrors, newPage } from "./harness.js";
import {
  elementCanvasesDrawn,
  openDemo,
  printCopies,
  SEVEN,
  SHOTS,
  site,
  startSite,
} from "./lecturer-helpers.js";

startSite();

describe("print and slides", () => {
  it("the course page prints every figure drawn, also those never scrolled to", async () => {
    const { context, page } = await newPage(site.browser, {
      viewport: { width: 900, height: 700 },
      colorScheme: "dark",
    });
    const errors = collectErrors(page);
    await page.goto(`${site.server.url}/examples/course.html`);
    await page.waitForFunction(() => {
      const first = document.querySelector("bspline-demo");
      return first?.shadowRoot?.querySelector(".stage")?.getAttribute("data-state") === "ready";
    });
    const drawnBefore = await elementCanvasesDrawn(page);
    expect(drawnBefore.filter(Boolean).length).toBeLessThan(drawnBefore.length); // lazy
    await page.emulateMedia({ media: "print" });
    await expect.poll(() => elementCanvasesDrawn(page).then((d) => d.every(Boolean))).toBe(true);
    // On paper each figure is its vector copy (drawn after its curve, see above).
    await expect
      .poll(() => printCopies(page).then((n) => n.every((paths) => paths >= 2)))
      .toBe(true);
    await expect(
      page.locator("bspline-demo").first().locator("canvas.bspline-figure__canvas").isVisible(),
    ).resolves.toBe(false);
    // Light on paper, also for a reader in dark mode.
    const background = await page.evaluate(() => {
      const canvas = document
        .querySelector("bspline-demo")
        ?.shadowRoot?.querySelector("canvas") as HTMLCanvasElement;
      return [...(canvas.getContext("2d")?.getImageData(1, 1, 1, 1).data ?? [])];
    });
    expect(background.slice(0, 3)).toEqual([255, 255, 255]);
    await page.screenshot({ path: join(SHOTS, "course-print.png"), fullPage: true });
    const pdf = await page.pdf({ format: "A4" });
    expect(pdf.byteLength).toBeGreaterThan(50_000);
    // Back on screen: the canvases again, no copies.
    await page.emulateMedia({ media: "screen" });
    await expect.poll(() => printCopies(page).then((n) => n.every((p) => p === 0))).toBe(true);
    expect(errors).toEqual([]);
    await context.close();
  });

  it("the demo prints the figure and the lesson in the light theme, without the controls", async () => {
    const { context, page, errors } = await openDemo("#lesson=2", { colorScheme: "dark" });
    await page.emulateMedia({ media: "print" });
    await expect.poll(() => page.locator("html").getAttribute("data-theme")).toBe("light");
    const pixel = await page.evaluate(() => {
      const c = document.querySelector(".bspline-figure__canvas") as HTMLCanvasElement;
      return [...(c.getContext("2d")?.getImageData(2, 2, 1, 1).data ?? [])];
    });
    expect(pixel.slice(0, 3)).toEqual([255, 255, 255]);
    await expect(page.locator("#figure-host svg.bspline-figure__print").isVisible()).resolves.toBe(
      true,
    );
    for (const hidden of [".toolbar", ".top-actions", ".lesson-nav", ".player-row"]) {
      await expect(page.locator(hidden).first().isVisible(), hidden).resolves.toBe(false);
    }
    await expect(page.locator("#lesson-body").isVisible()).resolves.toBe(true);
    await page.screenshot({ path: join(SHOTS, "demo-print.png"), fullPage: true });
    await page.emulateMedia({ media: "screen" });
    await expect.poll(() => page.locator("html").getAttribute("data-theme")).toBeNull();
    expect(errors).toEqual([]);
    await context.close();
  });

  it("exports a clean figure for slides: no selection or preview, light or transparent, 2× and 4×", async () => {
    const { context, page, errors } = await openDemo(`#${SEVEN}`, { colorScheme: "dark" });
    // A selection and the affine preview (an overlay) on the page.
    await page.getByRole("combobox", { name: "Segment" }).selectOption({ label: "Q₄" });
    await page.locator("#affine-rotate").fill("20");
    const cleanSvg = await page.evaluate(() => {
      const { figure } = (globalThis as unknown as { bsplineDemo: { figure: Figure } }).bsplineDemo;
      type Figure = {
        toSVG(o?: object): string;
        select(s: null): void;
        setOverlay(o: null): void;
        selection: unknown;
        overlay: unknown;
      };
      const clean = figure.toSVG({ clean: true, background: "light" });
      const page = figure.toSVG();
      return { clean, page, selected: figure.selection !== null, overlay: figure.overlay !== null };
    });
    expect(cleanSvg.selected && cleanSvg.overlay).toBe(true);
    expect(cleanSvg.page).toContain("#16181d"); // the dark page's background
    expect(cleanSvg.clean).not.toContain("#16181d");
    expect(cleanSvg.clean).toContain("#ffffff");
    expect(cleanSvg.clean).not.toContain("moved curve"); // the preview's label
    expect(cleanSvg.page).toContain("moved curve");
    // The panel: clean, transparent, 4× PNG.
    await page.getByRole("combobox", { name: "Background" }).selectOption("transparent");
    await page.getByRole("combobox", { name: "PNG size" }).selectOption("4");
    const [download] = await Promise.all([
      page.waitForEvent("download"),
      page.getByRole("button", { name: "Download PNG" }).click(),
    ]);
    expect(download.suggestedFilename()).toBe("bspline@4x.png");
    const png = await page.evaluate(async () => {
      const { figure } = (
        globalThis as unknown as {
          bsplineDemo: { figure: { toPNGBlob(s: number, o: object): Promise<Blob> } };
        }
      ).bsplineDemo;
      const blob = await figure.toPNGBlob(4, { clean: true, background: "transparent" });
      const bitmap = await createImageBitmap(blob);
      const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
      const ctx = canvas.getContext("2d") as OffscreenCanvasRenderingContext2D;
      ctx.drawImage(bitmap, 0, 0);
      return {
        width: bitmap.width,
        height: bitmap.height,
        corner: [...ctx.getImageData(0, 0, 1, 1).data],
      };
    });
    expect(png).toEqual({ width: 2560, height: 1440, corner: [0, 0, 0, 0] });
    const [svgDownload] = await Promise.all([
      page.waitForEvent("download"),
      page.getByRole("button", { name: "Download SVG" }).click(),
    ]);
    expect(svgDownload.suggestedFilename()).toBe("bspline.svg");
    expect(errors).toEqual([]);
    await context.close();
  });
});
