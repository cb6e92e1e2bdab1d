import { describe, expect, it } from "vitest";
import { figureState, openDemo, SEVEN, site, startSite } from "./lecturer-helpers.js";

startSite();

describe("lesson links", () => {
  it("#lesson=6 opens lesson 6 as the list numbers it; the share link uses the same number", async () => {
    const { context, page, errors } = await openDemo("#lesson=6");
    await expect(page.locator("#lesson-counter").textContent()).resolves.toMatch(
      /^Lesson 6 of \d+$/,
    );
    await expect(page.locator("#lesson-title").textContent()).resolves.toBe("Closed curves");
    await expect(page.locator("#lesson-select option:checked").textContent()).resolves.toBe(
      "6. Closed curves",
    );
    await expect(page.locator(".bspline-figure__handle").count()).resolves.toBe(7);
    await page.getByRole("button", { name: "Copy share link" }).click();
    await expect
      .poll(() =>
        page
          .locator("#share-url")
          .inputValue()
          .catch(() => ""),
      )
      .toBeTruthy();
    const shared = await page.evaluate(() => location.hash);
    expect(shared).toMatch(/&lesson=6(&|$)/);
    // The share link opens the same lesson in a fresh browser.
    const other = await openDemo(shared);
    await expect(other.page.locator("#lesson-title").textContent()).resolves.toBe("Closed curves");
    await other.context.close();
    expect(errors).toEqual([]);
    await context.close();
  });

  it("#lesson=closed-curves opens it by name; in-page links open lessons too", async () => {
    const { context, page, errors } = await openDemo("#lesson=closed-curves");
    await expect(page.locator("#lesson-title").textContent()).resolves.toBe("Closed curves");
    await page.evaluate(() => {
      location.hash = "#lesson=forcing-interpolation";
    });
    await expect
      .poll(() => page.locator("#lesson-title").textContent())
      .toBe("Forcing interpolation");
    // One undo brings back the lesson before.
    await page.getByRole("button", { name: "Undo" }).click();
    await expect.poll(() => page.locator(".bspline-figure__handle").count()).toBe(7);
    expect(errors).toEqual([]);
    await context.close();
  });

  it("a link to a lesson that does not exist says so and keeps the work", async () => {
    const { context, page, errors } = await openDemo(`#${SEVEN}`);
    // Some work of one's own: move P2 by keyboard.
    await page.getByRole("button", { name: /^Control point P2 / }).focus();
    await page.keyboard.press("Shift+ArrowUp");
    await page.waitForTimeout(400);
    const before = await figureState(page);
    for (const bad of ["42", "no-such-lesson", "0"]) {
      await page.goto("about:blank");
      await page.goto(`${site.server.url}/index.html#lesson=${bad}`);
      await page.waitForSelector("html[data-ready='true']");
      const message = page.locator("#message");
      await expect(message.textContent(), bad).resolves.toContain(`lesson “${bad}”`);
      await expect(message.isVisible()).resolves.toBe(true);
      expect((await figureState(page)).points, bad).toEqual(before.points);
    }
    // … also when followed within the page.
    await page.evaluate(() => {
      location.hash = "#lesson=nonsense";
    });
    await expect.poll(() => page.locator("#message").textContent()).toContain("“nonsense”");
    expect((await figureState(page)).points).toEqual(before.points);
    expect(errors).toEqual([]);
    await context.close();
  });
});
