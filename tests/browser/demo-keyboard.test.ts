/**
 * The teaching demo page (dist/site/index.html) in Chromium: keyboard-only use: every control in
 * page order, a visible focus everywhere, no focus trap.
 * Build first: `node scripts/build.mjs`. DEMO_SITE=<dir> tests another build of the site.
 */
import { describe, expect, it } from "vitest";
import { LESSONS } from "../../web/src/demo/page/course.js";
import type { Figure } from "../../web/src/figure/index.js";
import { coords, handle, handles, open, segments, startSite } from "./demo-helpers.js";

startSite();

describe("demo page", () => {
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
});
