/**
 * The teaching demo page (dist/site/index.html) in Chromium: editing with pointer and keyboard,
 * undo/redo, closed curves, triplication, the parameter animation, persistence, reduced motion,
 * import errors, accessibility (axe) and the phone layout. Build first: `node scripts/build.mjs`.
 * DEMO_SITE=<dir> tests another build of the site.
 */
import AxeBuilder from "@axe-core/playwright";
import type { Browser, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { LESSONS } from "../../web/src/demo/lessons.js";
import type { Figure } from "../../web/src/figure/index.js";
import {
  DEFAULT_LAYERS,
  launchBrowser,
  newPage,
  openDemoPage,
  SEVEN_POINTS,
  SITE,
  type StaticServer,
  serveStatic,
} from "./harness.js";

const SEVEN = SEVEN_POINTS;
const LAYERS = DEFAULT_LAYERS;

let server: StaticServer;
let browser: Browser;

beforeAll(async () => {
  server = await serveStatic(process.env.DEMO_SITE || SITE);
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
  await server?.close();
});

function open(options: Parameters<Browser["newContext"]>[0] = {}, hash = `#${SEVEN}&${LAYERS}`) {
  return openDemoPage(browser, server.url, hash, options);
}

// Counts are polled (expect.poll), because some edits (a file import) finish asynchronously.
const handles = (page: Page) => page.getByRole("button", { name: /^Control point P\d+/ });
const handle = (page: Page, i: number) =>
  page.getByRole("button", { name: new RegExp(`^Control point P${i} `) });
async function coords(page: Page, i: number): Promise<[number, number]> {
  const name = (await handle(page, i).getAttribute("aria-label")) ?? "";
  const m = /\((-?\d+), (-?\d+)\)/.exec(name);
  if (!m) throw new Error(`no coordinates in ${JSON.stringify(name)}`);
  return [Number(m[1]), Number(m[2])];
}
const segments = (page: Page) => page.locator("#counts").getAttribute("data-segments").then(Number);

/** Screen position of a world point on the figure's canvas. */
async function screenOf(page: Page, x: number, y: number): Promise<{ x: number; y: number }> {
  const box = await page.locator(".bspline-figure__canvas").boundingBox();
  if (!box) throw new Error("no canvas");
  const s = box.width / 640;
  return { x: box.x + x * s, y: box.y + y * s };
}

describe("demo page", () => {
  it("loads with the figure, the closed checkbox, Play and the global parameter u slider, without errors", async () => {
    const { page, errors, close } = await open();
    await expect.poll(() => handles(page).count()).toBe(7);
    await expect(page.getByRole("checkbox", { name: /Closed/ }).count()).resolves.toBe(1);
    await expect(page.getByRole("button", { name: /^(Play|Pause)/ }).count()).resolves.toBe(1);
    const slider = page.getByRole("slider", { name: "Global parameter u", exact: true });
    await expect(slider.getAttribute("max")).resolves.toBe("4");
    expect(await segments(page)).toBe(4);
    await expect(page.locator("#counts").textContent()).resolves.toContain("4 segments (Q₃…Q₆)");
    expect(errors).toEqual([]);
    await close();
  });

  it("a first visit opens lesson 1 with nothing to undo", async () => {
    const { page, errors, close } = await open({}, "");
    await expect(page.locator("#lesson-title").textContent()).resolves.toMatch(/draftsman/i);
    await expect.poll(() => handles(page).count()).toBeGreaterThanOrEqual(4);
    await expect(page.getByRole("button", { name: "Undo" }).isDisabled()).resolves.toBe(true);
    expect(errors).toEqual([]);
    await close();
  });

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

  it("exports SVG, PNG and JSON, and the JSON imports again", async () => {
    const { page, errors, close } = await open();
    const read = async (button: string) => {
      const [download] = await Promise.all([
        page.waitForEvent("download"),
        page.getByRole("button", { name: button }).click(),
      ]);
      const path = await download.path();
      const { readFile } = await import("node:fs/promises");
      return { name: download.suggestedFilename(), bytes: await readFile(path) };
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

  it("links a same-origin SVG favicon on the demo, the embed page and the course page (no 404)", async () => {
    for (const path of ["/index.html", "/embed.html?lesson=blending", "/examples/course.html"]) {
      const { context, page } = await newPage(browser);
      const failed: string[] = [];
      const icons: string[] = [];
      page.on("response", (r) => {
        if (r.status() >= 400) failed.push(`${r.status()} ${r.url()}`);
        if (/favicon/.test(r.url()) && r.ok()) icons.push(r.headers()["content-type"] ?? "");
      });
      await page.goto(`${server.url}${path}`);
      await page.waitForLoadState("networkidle");
      const href = await page.locator('link[rel="icon"]').getAttribute("href");
      expect(href, path).toMatch(/\.svg$/);
      expect(href, path).not.toMatch(/^(data:|https?:|\/)/);
      const status = await page.evaluate(
        async (h) => (await fetch(new URL(h, location.href))).status,
        href as string,
      );
      expect(status, path).toBe(200);
      expect(failed, path).toEqual([]);
      await context.close();
    }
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

  it("the theme toggle switches the page and the figure to dark and back", async () => {
    const { page, errors, close } = await open({ colorScheme: "light" });
    const bg = () =>
      page.evaluate(
        () =>
          getComputedStyle(document.querySelector(".bspline-figure") as Element).backgroundColor,
      );
    expect(await bg()).toBe("rgb(255, 255, 255)");
    await page.getByRole("combobox", { name: "Theme" }).selectOption("dark");
    await expect(page.locator("html").getAttribute("data-theme")).resolves.toBe("dark");
    expect(await bg()).toBe("rgb(22, 24, 29)");
    await page.reload();
    await page.waitForSelector("html[data-ready='true']");
    await expect(page.locator("html").getAttribute("data-theme")).resolves.toBe("dark");
    await page.getByRole("combobox", { name: "Theme" }).selectOption("auto");
    expect(await bg()).toBe("rgb(255, 255, 255)");
    expect(errors).toEqual([]);
    await close();
  });

  it("works keyboard-only: select a point with Enter, Shift+Tab back to Triplicate point, Enter", async () => {
    const { page, errors, close } = await open();
    await handle(page, 3).focus();
    await page.keyboard.press("Enter");
    for (let i = 0; i < 12; i++) {
      await page.keyboard.press("Shift+Tab");
      const text = await page.evaluate(() => document.activeElement?.textContent?.trim());
      if (text === "Triplicate point") break;
    }
    await expect(page.evaluate(() => document.activeElement?.textContent?.trim())).resolves.toBe(
      "Triplicate point",
    );
    await page.keyboard.press("Enter");
    await expect.poll(() => handles(page).count()).toBe(9);
    // The segment list selects a segment without a pointer.
    await page.getByRole("combobox", { name: "Segment" }).focus();
    await page.keyboard.press("ArrowDown");
    await expect(page.locator("#selection-body").textContent()).resolves.toContain("Segment Q₃");
    expect(errors).toEqual([]);
    await close();
  });

  it("keyboard only: handles, segment, triplicate, closed, play/pause, scrub, lesson, Ctrl+Z; focus always visible, no trap", async () => {
    const { page, errors, close } = await open({ viewport: { width: 1280, height: 800 } });
    /** The focused element: a short name, and whether it shows a focus indicator. */
    const focused = () =>
      page.evaluate(() => {
        const el = document.activeElement as HTMLElement | null;
        if (!el || el === document.body) return { name: "body", visible: false, tag: "BODY" };
        const label =
          el.getAttribute("aria-label") ||
          (el.id && document.querySelector(`label[for="${el.id}"]`)?.textContent) ||
          el.closest("label")?.textContent ||
          el.textContent ||
          el.id;
        const style = getComputedStyle(el);
        const outline = style.outlineStyle !== "none" && Number.parseFloat(style.outlineWidth) >= 2;
        const r = el.getBoundingClientRect();
        const onScreen = r.bottom > 0 && r.top < innerHeight && r.right > 0 && r.left < innerWidth;
        return {
          name: (label ?? "").replace(/\s+/g, " ").trim(),
          visible: outline && onScreen && el.matches(":focus-visible"),
          tag: el.tagName,
        };
      });
    const visited: string[] = [];
    /** Presses `key` until the focused element's name matches (at most `max` times). */
    const pressUntil = async (key: string, name: RegExp, max = 60) => {
      for (let i = 0; i < max; i++) {
        await page.keyboard.press(key);
        const f = await focused();
        visited.push(f.name);
        expect(f.visible, `focus on "${f.name}" (${f.tag}) is not visible`).toBe(true);
        if (name.test(f.name)) return;
      }
      throw new Error(`${key} never reached ${name}; visited: ${visited.slice(-max).join(" | ")}`);
    };
    const demo = () =>
      page.evaluate(() => {
        const d = (globalThis as unknown as { bsplineDemo: { figure: Figure } }).bsplineDemo;
        return { points: d.figure.points, closed: d.figure.closed };
      });

    // The skip link comes first and leads to the figure's handles.
    await pressUntil("Tab", /^Skip to the curve$/, 1);
    await page.keyboard.press("Enter");
    await pressUntil("Tab", /^Control point P0 /, 1);
    await pressUntil("Tab", /^Control point P2 /, 2);
    const p2 = await coords(page, 2);
    await page.keyboard.press("Shift+ArrowRight");
    expect(await coords(page, 2)).toEqual([p2[0] + 10, p2[1]]);
    // Mid-way picture of the focus ring on a handle, for a person to look at.
    const { mkdirSync } = await import("node:fs");
    const { join } = await import("node:path");
    const { ROOT } = await import("./harness.js");
    mkdirSync(join(ROOT, "tests", ".tmp", "screenshots"), { recursive: true });
    await page.screenshot({
      path: join(ROOT, "tests", ".tmp", "screenshots", "keyboard-handle.png"),
    });

    // Forward through the stage to the Segment list: the order follows the page.
    visited.length = 0;
    await pressUntil("Tab", /^Segment/);
    const order = [
      "Play",
      "Step u back",
      "Step u forward",
      "Speed",
      "Global parameter u",
      "Go to lesson",
      "Segment",
    ];
    const at = order.map((n) => visited.findIndex((v) => v.startsWith(n)));
    expect(
      at.every((i) => i >= 0),
      visited.join(" | "),
    ).toBe(true);
    expect([...at].sort((a, b) => a - b)).toEqual(at);
    await page.keyboard.press("ArrowDown");
    await expect(page.locator("#selection-body").textContent()).resolves.toContain("Segment Q₃");

    // Back to P3: Enter selects it, Shift+Tab to Triplicate point, Enter.
    await pressUntil("Shift+Tab", /^Control point P3 /);
    await page.keyboard.press("Enter");
    await pressUntil("Shift+Tab", /^Triplicate point$/);
    await page.keyboard.press("Enter");
    await expect(handles(page).count()).resolves.toBe(9);

    // Closed curve: Space on the check box.
    await pressUntil("Tab", /^Closed curve$/);
    await page.keyboard.press("Space");
    expect(await segments(page)).toBe(9);

    // Play, then pause.
    const slider = page.getByRole("slider", { name: "Global parameter u", exact: true });
    await pressUntil("Tab", /^Play$/);
    const u0 = Number(await slider.inputValue());
    await page.keyboard.press("Enter");
    await expect(page.locator("#play-button").textContent()).resolves.toBe("Pause");
    await page.waitForTimeout(400);
    await page.keyboard.press("Enter");
    await expect(page.locator("#play-button").textContent()).resolves.toBe("Play");
    const u1 = Number(await slider.inputValue());
    expect(u1).not.toBe(u0);
    await page.waitForTimeout(200);
    expect(Number(await slider.inputValue())).toBe(u1);

    // Scrub the global parameter u with the arrow keys: one Step (0.05) per press, a segment per Page Up.
    await pressUntil("Tab", /^Global parameter u$/);
    await page.keyboard.press("Home");
    expect(Number(await slider.inputValue())).toBe(0);
    for (let i = 0; i < 3; i++) await page.keyboard.press("ArrowRight");
    expect(Number(await slider.inputValue())).toBeCloseTo(0.15, 9);
    await page.keyboard.press("PageUp");
    expect(Number(await slider.inputValue())).toBeCloseTo(1.15, 9);
    await page.keyboard.press("ArrowLeft");
    expect(Number(await slider.inputValue())).toBeCloseTo(1.1, 9);
    await expect(page.locator("#parameter-readout").textContent()).resolves.toContain("u = 1.100");

    // Change the lesson with the list, then Ctrl+Z (focus still on the list) brings the figure back.
    const before = await demo();
    await pressUntil("Tab", /^Go to lesson/);
    await page.keyboard.press("ArrowDown");
    await expect(page.locator("#lesson-counter").textContent()).resolves.toBe(
      `Lesson 1 of ${LESSONS.length}`,
    );
    expect(await demo()).not.toEqual(before);
    await page.keyboard.press("Control+z");
    expect(await demo()).toEqual(before);
    expect(before.closed).toBe(true);
    expect(before.points[2].x).toBe(p2[0] + 10);

    // Nothing traps the focus: Tab runs through the rest of the page and leaves it (to the body
    // or the browser), every stop visibly focused, and Shift+Tab comes back.
    let left = false;
    for (let i = 0; i < 120 && !left; i++) {
      await page.keyboard.press("Tab");
      const f = await focused();
      if (f.tag === "BODY" || f.name === "Skip to the curve") left = true;
      else expect(f.visible, `focus on "${f.name}" (${f.tag}) is not visible`).toBe(true);
    }
    expect(left).toBe(true);
    await page.keyboard.press("Shift+Tab");
    expect((await focused()).tag).not.toBe("BODY");
    expect(errors).toEqual([]);
    await close();
  });

  it("a focused button that becomes disabled hands the focus on (Undo until nothing is left)", async () => {
    const { page, errors, close } = await open();
    await handle(page, 1).focus();
    await page.keyboard.press("ArrowRight");
    await page.getByRole("button", { name: "Undo" }).focus();
    for (let i = 0; i < 3; i++) {
      if (await page.getByRole("button", { name: "Undo" }).isDisabled()) break;
      await page.keyboard.press("Enter");
    }
    await expect(page.getByRole("button", { name: "Undo" }).isDisabled()).resolves.toBe(true);
    // The focus went to Redo (the next control), not to the page.
    await expect(page.evaluate(() => document.activeElement?.id)).resolves.toBe("redo-button");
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

  it("animates while playing and stands still when paused", async () => {
    const { page, errors, close } = await open({ reducedMotion: "no-preference" });
    const slider = page.getByRole("slider", { name: "Global parameter u", exact: true });
    const pause = page.getByRole("button", { name: /^Pause/ });
    await expect(pause.count()).resolves.toBe(1);
    const v0 = Number(await slider.inputValue());
    await page.waitForTimeout(400);
    const v1 = Number(await slider.inputValue());
    expect(v1).not.toBe(v0);
    await pause.click();
    await expect(page.getByRole("button", { name: /^Play/ }).count()).resolves.toBe(1);
    const p0 = await slider.inputValue();
    await page.waitForTimeout(500);
    expect(await slider.inputValue()).toBe(p0);
    expect(errors).toEqual([]);
    await close();
  });

  it("starts paused under prefers-reduced-motion", async () => {
    const { page, errors, close } = await open({ reducedMotion: "reduce" });
    await expect(page.getByRole("button", { name: /^Play/ }).count()).resolves.toBe(1);
    const slider = page.getByRole("slider", { name: "Global parameter u", exact: true });
    const v0 = await slider.inputValue();
    await page.waitForTimeout(500);
    expect(await slider.inputValue()).toBe(v0);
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
    await page.goto(`${server.url}/index.html`);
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

  it("a shared link without a lesson shows 'Your figure'; loading a lesson is one undo step", async () => {
    const { page, errors, close } = await open();
    await expect(page.locator("#lesson-title").textContent()).resolves.toBe("Your figure");
    await expect(page.locator("#lesson-select").inputValue()).resolves.toBe("");
    await expect(page.getByRole("button", { name: "← Previous" }).isDisabled()).resolves.toBe(true);
    await page.getByRole("button", { name: "Next →" }).click();
    await expect(page.locator("#lesson-counter").textContent()).resolves.toBe(
      `Lesson 1 of ${LESSONS.length}`,
    );
    await expect.poll(() => handles(page).count()).toBe(9);
    await page.getByRole("button", { name: "Undo" }).click();
    await expect.poll(() => handles(page).count()).toBe(7);
    expect(await coords(page, 1)).toEqual([120, 90]);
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

  it("walks the lessons with Previous/Next, each with its own figure", async () => {
    const { page, errors, close } = await open();
    await page.getByRole("combobox", { name: "Go to lesson" }).selectOption("5");
    await expect(page.locator("#lesson-title").textContent()).resolves.toBe("Closed curves");
    await expect.poll(() => handles(page).count()).toBe(7);
    expect(await segments(page)).toBe(4);
    await page.getByRole("button", { name: /4 points with Closed curve/ }).click();
    await expect.poll(() => handles(page).count()).toBe(4);
    expect(await segments(page)).toBe(4);
    await expect(page.getByRole("checkbox", { name: /Closed/ }).isChecked()).resolves.toBe(true);
    await page.getByRole("button", { name: "Next →" }).click();
    await expect(page.locator("#lesson-title").textContent()).resolves.toBe(
      "Forcing interpolation",
    );
    await expect.poll(() => handles(page).count()).toBe(9);
    await page.getByRole("button", { name: "← Previous" }).click();
    await expect(page.locator("#lesson-counter").textContent()).resolves.toBe(
      `Lesson 6 of ${LESSONS.length}`,
    );
    expect(errors).toEqual([]);
    await close();
  });

  it("has no serious or critical axe violations (light and dark)", async () => {
    for (const colorScheme of ["light", "dark"] as const) {
      const { page, errors, close } = await open({ colorScheme });
      await page.getByRole("combobox", { name: "Segment" }).selectOption({ label: "Q₄" });
      const results = await new AxeBuilder({ page }).analyze();
      const bad = results.violations.filter(
        (v) => v.impact === "serious" || v.impact === "critical",
      );
      expect(
        bad.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(" ")).join(", ")}`),
        colorScheme,
      ).toEqual([]);
      expect(errors).toEqual([]);
      await close();
    }
  });

  it("fits a phone (390 × 844) without horizontal overflow", async () => {
    const { page, errors, close } = await open({
      viewport: { width: 390, height: 844 },
      hasTouch: true,
      isMobile: true,
    });
    const overflow = await page.evaluate(
      () => document.documentElement.scrollWidth - window.innerWidth,
    );
    expect(overflow).toBeLessThanOrEqual(0);
    await expect.poll(() => handles(page).count()).toBe(7);
    expect(errors).toEqual([]);
    await close();
  });
});
