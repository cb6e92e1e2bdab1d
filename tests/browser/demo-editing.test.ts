/**
 * The teaching demo page (dist/site/index.html) in Chromium: editing with pointer, touch and
 * keyboard, insert and delete, undo/redo, closed curves and triplication.
 * Build first: `node scripts/build.mjs`. DEMO_SITE=<dir> tests another build of the site.
 */
import { describe, expect, it } from "vitest";
import type { Figure } from "../../web/src/figure/index.js";
import { coords, handle, handles, open, screenOf, segments, startSite } from "./demo-helpers.js";

startSite();

describe("demo page", () => {
  it("works with touch on a phone: a tap appends a point, a finger drag moves one", async () => {
    const { page, errors, close } = await open({
      viewport: { width: 390, height: 844 },
      hasTouch: true,
      isMobile: true,
      deviceScaleFactor: 2,
    });
    const spot = await screenOf(page, 600, 40);
    await page.touchscreen.tap(spot.x, spot.y);
    await expect.poll(() => handles(page).count()).toBe(8);
    const [ax, ay] = await coords(page, 7);
    expect(Math.abs(ax - 600)).toBeLessThanOrEqual(3);
    expect(Math.abs(ay - 40)).toBeLessThanOrEqual(3);

    // A finger drag on P2 (raw touch events through the DevTools protocol, which Chromium turns
    // into pointer events with pointerType "touch").
    const before = await coords(page, 2);
    const from = await screenOf(page, before[0], before[1]);
    const to = await screenOf(page, before[0] + 60, before[1] + 40);
    const cdp = await page.context().newCDPSession(page);
    const touch = (type: "touchStart" | "touchMove" | "touchEnd", x: number, y: number) =>
      cdp.send("Input.dispatchTouchEvent", {
        type,
        touchPoints: type === "touchEnd" ? [] : [{ x, y, id: 1, radiusX: 8, radiusY: 8 }],
      });
    await touch("touchStart", from.x, from.y);
    for (let s = 1; s <= 6; s++) {
      await touch(
        "touchMove",
        from.x + ((to.x - from.x) * s) / 6,
        from.y + ((to.y - from.y) * s) / 6,
      );
    }
    await touch("touchEnd", to.x, to.y);
    await expect
      .poll(async () => {
        const [x, y] = await coords(page, 2);
        return Math.abs(x - (before[0] + 60)) <= 3 && Math.abs(y - (before[1] + 40)) <= 3;
      })
      .toBe(true);
    expect(await handles(page).count()).toBe(8);
    expect(errors).toEqual([]);
    await close();
  });

  it("adds a point by clicking an empty spot, drags, and moves with the keyboard", async () => {
    const { page, errors, close } = await open();
    const spot = await screenOf(page, 600, 40);
    await page.mouse.click(spot.x, spot.y);
    await expect.poll(() => handles(page).count()).toBe(8);
    const [ax, ay] = await coords(page, 7);
    expect(Math.abs(ax - 600)).toBeLessThanOrEqual(2);
    expect(Math.abs(ay - 40)).toBeLessThanOrEqual(2);
    expect(await segments(page)).toBe(5);

    // Drag P2 by about (+40, +30) world units.
    const before = await coords(page, 2);
    const from = await screenOf(page, before[0], before[1]);
    const to = await screenOf(page, before[0] + 40, before[1] + 30);
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    await page.mouse.move((from.x + to.x) / 2, (from.y + to.y) / 2, { steps: 4 });
    await page.mouse.move(to.x, to.y, { steps: 4 });
    await page.mouse.up();
    const after = await coords(page, 2);
    expect(Math.abs(after[0] - (before[0] + 40))).toBeLessThanOrEqual(2);
    expect(Math.abs(after[1] - (before[1] + 30))).toBeLessThanOrEqual(2);

    // Keyboard: ArrowRight → x + 1, Shift+ArrowDown → y + 10.
    await handle(page, 4).focus();
    const k0 = await coords(page, 4);
    await page.keyboard.press("ArrowRight");
    expect(await coords(page, 4)).toEqual([k0[0] + 1, k0[1]]);
    await page.keyboard.press("Shift+ArrowDown");
    expect(await coords(page, 4)).toEqual([k0[0] + 1, k0[1] + 10]);
    expect(errors).toEqual([]);
    await close();
  });

  it("inserts on the polygon, deletes by key and by the visible control, with undo and redo", async () => {
    const { page, errors, close } = await open();
    // Midpoint of the edge P0P1: (90, 185).
    const mid = await screenOf(page, 90, 185);
    await page.mouse.click(mid.x, mid.y);
    await expect.poll(() => handles(page).count()).toBe(8);
    const [ix, iy] = await coords(page, 1);
    expect(Math.abs(ix - 90)).toBeLessThanOrEqual(3);
    expect(Math.abs(iy - 185)).toBeLessThanOrEqual(3);

    // Delete key on the focused handle.
    await handle(page, 1).focus();
    await page.keyboard.press("Delete");
    await expect.poll(() => handles(page).count()).toBe(7);
    expect(await coords(page, 1)).toEqual([120, 90]);

    // The visible control: select P6 (Enter), then "Delete point".
    await handle(page, 6).focus();
    await page.keyboard.press("Enter");
    const del = page.getByRole("button", { name: "Delete point" });
    await expect(del.isEnabled()).resolves.toBe(true);
    await del.click();
    await expect.poll(() => handles(page).count()).toBe(6);

    await page.getByRole("button", { name: "Undo" }).click();
    await expect.poll(() => handles(page).count()).toBe(7);
    await page.getByRole("button", { name: "Undo" }).click();
    await expect.poll(() => handles(page).count()).toBe(8);
    await page.getByRole("button", { name: "Redo" }).click();
    await expect.poll(() => handles(page).count()).toBe(7);
    // Ctrl+Z from the page (focus outside text fields) undoes too.
    await page.locator("#counts").click();
    await page.keyboard.press("Control+z");
    await expect.poll(() => handles(page).count()).toBe(8);
    expect(errors).toEqual([]);
    await close();
  });

  it("moves a point with a single pointer: select it, Move point…, click the destination", async () => {
    const { page, errors, close } = await open();
    await handle(page, 5).click();
    await page.getByRole("button", { name: "Move point…" }).click();
    const dest = await screenOf(page, 560, 320);
    await page.mouse.click(dest.x, dest.y);
    const [x, y] = await coords(page, 5);
    expect(Math.abs(x - 560)).toBeLessThanOrEqual(2);
    expect(Math.abs(y - 320)).toBeLessThanOrEqual(2);
    await expect.poll(() => handles(page).count()).toBe(7);
    expect(errors).toEqual([]);
    await close();
  });

  it("the Closed curve checkbox changes the segment count from n − 3 to n", async () => {
    const { page, errors, close } = await open();
    expect(await segments(page)).toBe(4);
    await page.getByRole("checkbox", { name: /Closed/ }).check();
    expect(await segments(page)).toBe(7);
    await expect(
      page.getByRole("slider", { name: "Global parameter u" }).getAttribute("max"),
    ).resolves.toBe("7");
    await page.getByRole("button", { name: "Undo" }).click();
    expect(await segments(page)).toBe(4);
    expect(errors).toEqual([]);
    await close();
  });

  it("triplicating a point makes the curve pass through it (one undoable step)", async () => {
    const { page, errors, close } = await open();
    await handle(page, 3).focus();
    await page.keyboard.press("Enter");
    await page.getByRole("button", { name: "Triplicate point" }).click();
    await expect.poll(() => handles(page).count()).toBe(9);
    expect(await segments(page)).toBe(6);
    const distance = await page.evaluate(() => {
      const { figure } = (globalThis as unknown as { bsplineDemo: { figure: Figure } }).bsplineDemo;
      const p = figure.points[3];
      const curve = figure.curve;
      if (!curve) return Number.POSITIVE_INFINITY;
      let best = Number.POSITIVE_INFINITY;
      for (let u = 0; u <= curve.segmentCount; u++) {
        const [x, y] = curve.pointAt(u);
        best = Math.min(best, Math.hypot(x - p.x, y - p.y));
      }
      return best;
    });
    expect(distance).toBeLessThan(1e-9);
    await page.getByRole("button", { name: "Undo" }).click();
    await expect.poll(() => handles(page).count()).toBe(7);
    expect(errors).toEqual([]);
    await close();
  });
});
