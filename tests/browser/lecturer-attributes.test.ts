import { join } from "node:path";
import { describe, expect, it } from "vitest";
import { collectErrors, newPage } from "./harness.js";
import { axeViolations, elementCanvasesDrawn, SHOTS, site, startSite } from "./lecturer-helpers.js";

startSite();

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
