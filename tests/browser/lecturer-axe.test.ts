import { join } from "node:path";
import { describe, expect, it } from "vitest";
import { collectErrors, newPage } from "./harness.js";
import { axeViolations, openDemo, SEVEN, SHOTS, site, startSite } from "./lecturer-helpers.js";

startSite();

describe("axe: every rule", () => {
  it("0 violations on the demo, light and dark, with a segment selected (German: see the language test)", async () => {
    for (const colorScheme of ["light", "dark"] as const) {
      const { context, page, errors } = await openDemo(`#${SEVEN}`, { colorScheme });
      await page.getByRole("combobox", { name: "Segment" }).selectOption({ label: "Q₄" });
      expect(await axeViolations(page), colorScheme).toEqual([]);
      await page.screenshot({ path: join(SHOTS, `demo-${colorScheme}.png`) });
      expect(errors).toEqual([]);
      await context.close();
    }
  });

  it("0 violations on the course page and on embed.html (a main landmark and a heading)", async () => {
    for (const path of [
      "/examples/course.html",
      "/embed.html?lesson=blending&blending",
      "/embed.html?points=%5B%5B190,80%5D,%5B470,70%5D,%5B540,280%5D,%5B130,290%5D%5D&closed&lang=de",
    ]) {
      const { context, page } = await newPage(site.browser, { reducedMotion: "reduce" });
      const errors = collectErrors(page);
      await page.goto(site.server.url + path);
      await page.evaluate(
        () => (document.querySelector("bspline-demo") as unknown as { ready: Promise<void> }).ready,
      );
      expect(await axeViolations(page), path).toEqual([]);
      if (path.includes("embed")) {
        await expect(page.getByRole("main").count()).resolves.toBe(1);
        await expect(page.getByRole("heading", { level: 1 }).count()).resolves.toBe(1);
      }
      if (path.includes("lang=de")) {
        await expect(page.locator("html").getAttribute("lang")).resolves.toBe("de");
        await expect(
          page.getByRole("button", { name: /^Kontrollpunkt P0 bei/ }).count(),
        ).resolves.toBe(1);
        await page.screenshot({ path: join(SHOTS, "embed-german.png") });
      }
      expect(errors, path).toEqual([]);
      await context.close();
    }
  });
});
