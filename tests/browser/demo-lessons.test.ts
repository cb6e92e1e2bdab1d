/**
 * The teaching demo page (dist/site/index.html) in Chromium: the lessons: the first visit, a shared
 * link without a lesson, Previous/Next.
 * Build first: `node scripts/build.mjs`. DEMO_SITE=<dir> tests another build of the site.
 */
import { describe, expect, it } from "vitest";
import { LESSONS } from "../../web/src/demo/page/course.js";
import { coords, handles, open, segments, startSite } from "./demo-helpers.js";

startSite();

describe("demo page", () => {
  it("a first visit opens lesson 1 with nothing to undo", async () => {
    const { page, errors, close } = await open({}, "");
    await expect(page.locator("#lesson-title").textContent()).resolves.toMatch(/draftsman/i);
    await expect.poll(() => handles(page).count()).toBeGreaterThanOrEqual(4);
    await expect(page.getByRole("button", { name: "Undo" }).isDisabled()).resolves.toBe(true);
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
});
