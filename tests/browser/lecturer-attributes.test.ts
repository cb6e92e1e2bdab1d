/**
 * The lecturer's half of issue #11 in Chromium: the attribute reference page under its CSP.
 *
 * Screenshots for a person to look at: tests/.tmp/lecturer/*.png. Build first:
 * `node scripts/build.mjs`.
 */
import { mkdirSync } from "node:fs";
import { join } from "node:path";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { collectErrors, launchBrowser, newPage, SITE, serveStatic } from "./harness.js";
import {
  axeViolations,
  cspHeaders,
  elementCanvasesDrawn,
  ROUTES,
  SHOTS,
  site,
} from "./lecturer-helpers.js";

beforeAll(async () => {
  site.server = await serveStatic(SITE, { headers: cspHeaders, routes: ROUTES });
  site.browser = await launchBrowser();
  mkdirSync(SHOTS, { recursive: true });
});
afterAll(async () => {
  await site.browser?.close();
  await site.server?.close();
});

describe("the attribute reference page", () => {
  it("loads under its CSP with a live figure per attribute, every one drawn", async () => {
    const { context, page } = await newPage(site.browser, { reducedMotion: "reduce" });
    const errors = collectErrors(page);
    const csp: string[] = [];
    await page.addInitScript(() =>
      document.addEventListener("securitypolicyviolation", (e) =>
        console.error(`CSP ${e.violatedDirective}`),
      ),
    );
    page.on("console", (m) => m.type() === "error" && csp.push(m.text()));
    await page.goto(`${site.server.url}/attributes.html`);
    const sections = await page.locator("main section").count();
    expect(sections).toBeGreaterThanOrEqual(13);
    await expect(page.locator("main bspline-demo").count()).resolves.toBe(sections);
    await page.emulateMedia({ media: "print" }); // draws them all without scrolling
    await expect.poll(() => elementCanvasesDrawn(page).then((d) => d.every(Boolean))).toBe(true);
    await page.emulateMedia({ media: "screen" });
    // The lang example speaks German.
    await expect(
      page.locator("#lang bspline-demo").getByRole("button", { name: "Abspielen" }).count(),
    ).resolves.toBe(1);
    await page.screenshot({ path: join(SHOTS, "attributes.png"), fullPage: true });
    expect(await axeViolations(page)).toEqual([]);
    expect(errors).toEqual([]);
    expect(csp).toEqual([]);
    await context.close();
  });
});
