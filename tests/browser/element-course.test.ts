/**
 * <bspline-demo> in a real browser (issue #4): the course page (examples/course.html).
 *
 * Needs the built site: `node scripts/build.mjs`.
 */
import { mkdirSync } from "node:fs";
import { join } from "node:path";
import { describe, expect, it } from "vitest";
import { env, open, startSite, violations } from "./element-helpers.js";
import { axeViolations, ROOT } from "./harness.js";

startSite();

describe("the course page (examples/course.html)", () => {
  it("loads every figure under its CSP, without errors; screenshot in tests/.tmp/screenshots/course.png", async () => {
    const { context, page, errors, requests, warnings } = await open(
      "/examples/course.html",
      env.site,
      {
        viewport: { width: 1000, height: 900 },
      },
    );
    const count = await page.locator("bspline-demo").count();
    expect(count).toBeGreaterThanOrEqual(6);
    for (let i = 0; i < count; i++)
      await page.locator("bspline-demo").nth(i).scrollIntoViewIfNeeded();
    await page.evaluate(() =>
      Promise.all(
        [...document.querySelectorAll("bspline-demo")].map(
          (el) => (el as unknown as { ready: Promise<void> }).ready,
        ),
      ),
    );
    await page.evaluate(() => window.scrollTo(0, 0));
    await page.waitForTimeout(200);
    const messages = await page.evaluate(() =>
      [...document.querySelectorAll("bspline-demo")].map((el) => {
        const root = el.shadowRoot as ShadowRoot;
        const own = root.querySelector(".message") as HTMLElement;
        const figure = root.querySelector(".bspline-figure__message");
        return own.hidden && !figure?.textContent;
      }),
    );
    expect(messages.every(Boolean)).toBe(true);
    // For a person to look at (tests/.tmp is gitignored; `npm run screenshots` refreshes the
    // committed pictures in screenshots/).
    mkdirSync(join(ROOT, "tests", ".tmp", "screenshots"), { recursive: true });
    await page.screenshot({
      path: join(ROOT, "tests", ".tmp", "screenshots", "course.png"),
      fullPage: true,
    });
    // The page's own files and its same-origin icon: no /favicon.ico 404, nothing else.
    expect([...new Set(requests)].sort()).toEqual(
      [
        "/examples/course.css",
        "/examples/course.html",
        "/examples/favicon.svg",
        "/standalone.js",
      ].sort(),
    );
    expect(warnings).toEqual([]);
    expect(errors).toEqual([]);
    expect(await violations(page)).toEqual([]);
    expect(await axeViolations(page)).toEqual([]);
    await context.close();
  });
});
