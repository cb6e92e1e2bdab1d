/**
 * The teaching demo page (dist/site/index.html) in Chromium: the parameter animation: playing,
 * pausing and starting paused under reduced motion.
 * Build first: `node scripts/build.mjs`. DEMO_SITE=<dir> tests another build of the site.
 */
import { describe, expect, it } from "vitest";
import { open, startSite } from "./demo-helpers.js";

startSite();

describe("demo page", () => {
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
});
