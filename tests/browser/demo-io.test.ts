/**
 * The teaching demo page (dist/site/index.html) in Chromium: export (SVG, PNG, JSON) and import,
 * bad and too small imports, the state across a reload and in the link.
 * Build first: `node scripts/build.mjs`. DEMO_SITE=<dir> tests another build of the site.
 */
import { describe, expect, it } from "vitest";
import {
  coords,
  handle,
  handles,
  open,
  screenOf,
  segments,
  site,
  startSite,
} from "./demo-helpers.js";

startSite();

describe("demo page", () => {
  it("exports SVG, PNG and JSON, and the JSON imports again", async () => {
    const { page, errors, close } = await open();
    const read = async (button: string) => {
      const [download] = await Promise.all([
        page.waitForEvent("download"),
        page.getByRole("button", { name: button }).click(),
      ]);
      // A stream, not download.path(): the browser is the shared one, connected to remotely.
      const { buffer } = await import("node:stream/consumers");
      return {
        name: download.suggestedFilename(),
        bytes: await buffer(await download.createReadStream()),
      };
    };
    const svg = await read("Download SVG");
    expect(svg.name).toBe("bspline.svg");
    expect(svg.bytes.toString("utf8")).toMatch(/^<svg|<\?xml/);
    const png = await read("Download PNG");
    expect([...png.bytes.subarray(1, 4)].map((c) => String.fromCharCode(c)).join("")).toBe("PNG");
    const json = await read("Download points (JSON)");
    const text = json.bytes.toString("utf8");
    expect(JSON.parse(text).points).toHaveLength(7);
    // Change the figure, then import the exported file: the points come back.
    await handle(page, 0).focus();
    await page.keyboard.press("Delete");
    await expect.poll(() => handles(page).count()).toBe(6);
    await page
      .locator("#import-file")
      .setInputFiles({ name: "p.json", mimeType: "application/json", buffer: json.bytes });
    await expect.poll(() => handles(page).count()).toBe(7);
    expect(await coords(page, 0)).toEqual([60, 280]);
    expect(errors).toEqual([]);
    await close();
  });

  it("keeps the state across a reload and in the link", async () => {
    const { page, errors, close } = await open();
    await handle(page, 0).focus();
    await page.keyboard.press("Shift+ArrowRight");
    await page.getByRole("checkbox", { name: /Closed/ }).check();
    await page.waitForTimeout(400);
    expect(page.url()).toContain("p=70,280;");
    expect(page.url()).toContain("c=1");
    await page.reload();
    await page.waitForSelector("html[data-ready='true']");
    expect(await coords(page, 0)).toEqual([70, 280]);
    expect(await segments(page)).toBe(7);
    // Without the hash, localStorage restores it.
    await page.goto(`${site.server.url}/index.html`);
    await page.waitForSelector("html[data-ready='true']");
    expect(await coords(page, 0)).toEqual([70, 280]);
    expect(errors).toEqual([]);
    await close();
  });

  it("rejects bad JSON visibly, keeps the work, and imports good JSON undoably", async () => {
    const { page, errors, close } = await open();
    await page.getByLabel("…or paste JSON").fill("[[1, 2], [3]");
    await page.getByRole("button", { name: "Import pasted JSON" }).click();
    await expect(page.locator("#io-message").textContent()).resolves.toMatch(
      /Could not import.*unchanged/,
    );
    await expect.poll(() => handles(page).count()).toBe(7);
    await page
      .getByLabel("…or paste JSON")
      .fill("[[100, 100], [200, 300], [300, 100], [400, 300], [500, 100]]");
    await page.getByRole("button", { name: "Import pasted JSON" }).click();
    await expect.poll(() => handles(page).count()).toBe(5);
    await page.getByRole("button", { name: "Undo" }).click();
    await expect.poll(() => handles(page).count()).toBe(7);
    expect(errors).toEqual([]);
    await close();
  });

  it("copes with too few points for a curve (no errors, the panels say so)", async () => {
    const { page, errors, close } = await open({ reducedMotion: "no-preference" });
    await page.getByLabel("…or paste JSON").fill("[[100, 100], [200, 200]]");
    await page.getByRole("button", { name: "Import pasted JSON" }).click();
    await expect.poll(() => handles(page).count()).toBe(2);
    expect(await segments(page)).toBe(0);
    await expect(page.locator("#parameter-readout").textContent()).resolves.toContain(
      "No curve yet",
    );
    await page.getByRole("checkbox", { name: /Closed/ }).check();
    expect(await segments(page)).toBe(0);
    const spot = await screenOf(page, 300, 300);
    await page.mouse.click(spot.x, spot.y);
    expect(await segments(page)).toBe(3);
    await page.getByLabel("…or paste JSON").fill("[]");
    await page.getByRole("button", { name: "Import pasted JSON" }).click();
    await expect.poll(() => handles(page).count()).toBe(0);
    await page.waitForTimeout(300);
    expect(errors).toEqual([]);
    await close();
  });
});
