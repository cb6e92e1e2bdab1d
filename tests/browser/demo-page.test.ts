import { describe, expect, it } from "vitest";
import { handles, open, segments, site, startSite } from "./demo-helpers.js";
import { axeViolations, newPage } from "./harness.js";

startSite();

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

  it("links a same-origin SVG favicon on the demo, the embed page and the course page (no 404)", async () => {
    for (const path of ["/index.html", "/embed.html?lesson=blending", "/examples/course.html"]) {
      const { context, page } = await newPage(site.browser);
      const failed: string[] = [];
      const icons: string[] = [];
      page.on("response", (r) => {
        if (r.status() >= 400) failed.push(`${r.status()} ${r.url()}`);
        if (/favicon/.test(r.url()) && r.ok()) icons.push(r.headers()["content-type"] ?? "");
      });
      await page.goto(`${site.server.url}${path}`);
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

  it("has no serious or critical axe violations (light and dark)", async () => {
    for (const colorScheme of ["light", "dark"] as const) {
      const { page, errors, close } = await open({ colorScheme });
      await page.getByRole("combobox", { name: "Segment" }).selectOption({ label: "Q₄" });
      expect(await axeViolations(page, { seriousOnly: true }), colorScheme).toEqual([]);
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
