import { join } from "node:path";
import type { Page } from "playwright-core";
import { describe, expect, it } from "vitest";
import { axeViolations, type Options, openDemo, SHOTS, startSite } from "./lecturer-helpers.js";

startSite();

describe("phone (390 × 844)", () => {
  const phone: Options = {
    viewport: { width: 390, height: 844 },
    hasTouch: true,
    isMobile: true,
  };
  const inView = (page: Page, selector: string) =>
    page.locator(selector).evaluate((el) => {
      const r = el.getBoundingClientRect();
      return r.bottom > 0 && r.top < innerHeight && r.height > 0;
    });

  it("shows the lesson text and the figure together, also while reading further down", async () => {
    const { context, page, errors } = await openDemo("#lesson=3", phone);
    await expect(inView(page, ".bspline-figure__canvas")).resolves.toBe(true);
    await expect(inView(page, "#lesson-title")).resolves.toBe(true);
    await page.screenshot({ path: join(SHOTS, "phone.png") });
    // Reading on: the end of the lesson text, and the figure is still on the screen.
    await page
      .locator("#lesson-body > :last-child")
      .evaluate((el) => el.scrollIntoView({ block: "end" }));
    await page.waitForTimeout(200);
    await expect(inView(page, "#lesson-body > :last-child")).resolves.toBe(true);
    const figure = await page.locator(".bspline-figure__canvas").boundingBox();
    expect(figure && figure.y >= -1 && figure.y + figure.height <= 844).toBe(true);
    const text = await page.locator("#lesson-body > :last-child").boundingBox();
    expect(figure && text && text.y >= figure.y + figure.height - 1).toBe(true); // not under it
    await page.screenshot({ path: join(SHOTS, "phone-reading.png") });
    const overflow = await page.evaluate(
      () => document.documentElement.scrollWidth - window.innerWidth,
    );
    expect(overflow).toBeLessThanOrEqual(0);
    expect(await axeViolations(page)).toEqual([]);
    expect(errors).toEqual([]);
    await context.close();
  });
});
