/**
 * The lecturer's half of issue #11 in Chromium: the German table loaded only when needed (by the
 * menu or a German link), and a load that fails.
 * Build first: `node scripts/build.mjs`.
 */
import { readdirSync } from "node:fs";
import { join } from "node:path";
import { describe, expect, it } from "vitest";
import { demoDe } from "../../web/src/i18n/de/demo.js";
import { collectErrors, newPage, SITE } from "./harness.js";
import { SEVEN, site, startSite } from "./lecturer-helpers.js";

startSite();

describe("German, loaded when needed", () => {
  /** The German demo table's chunk of the build (i18n/demo-de-lazy.ts). */
  const GERMAN_CHUNK = readdirSync(join(SITE, "assets")).find((f) =>
    /^demo-de-lazy-.*\.js$/.test(f),
  );
  /** A new page that notes every URL it requests. */
  async function watched() {
    const { context, page } = await newPage(site.browser, { reducedMotion: "reduce" });
    const errors = collectErrors(page);
    const requested: string[] = [];
    page.on("request", (request) => requested.push(request.url()));
    const german = () => requested.filter((url) => url.endsWith(`/assets/${GERMAN_CHUNK}`));
    return { context, page, errors, requested, german };
  }

  it("an English visitor does not download the German table; the menu loads it, then switches", async () => {
    expect(GERMAN_CHUNK, "dist/site/assets/demo-de-lazy-*.js").toBeDefined();
    const { context, page, errors, requested, german } = await watched();
    await page.goto(`${site.server.url}/index.html#${SEVEN}`);
    await page.waitForSelector("html[data-ready='true']");
    await page.waitForLoadState("networkidle");
    expect(requested.some((url) => /\/assets\/index-[^/]*\.js$/.test(url))).toBe(true);
    expect(german()).toEqual([]);
    // Nor does the page preload it.
    await expect(
      page.locator(`link[href*="${GERMAN_CHUNK}"], script[src*="${GERMAN_CHUNK}"]`).count(),
    ).resolves.toBe(0);
    await expect(
      page.getByRole("heading", { name: demoDe["plotting.heading"], level: 2 }).count(),
    ).resolves.toBe(0);
    await page.getByRole("combobox", { name: "Language" }).selectOption("de");
    await page.waitForSelector("html[lang='de']");
    expect(german()).toHaveLength(1);
    await expect(
      page.getByRole("heading", { name: demoDe["plotting.heading"], level: 2 }).count(),
    ).resolves.toBe(1);
    await expect(page.getByRole("button", { name: "Rückgängig" }).count()).resolves.toBe(1);
    // Back to English and to German again: loaded once.
    await page.getByRole("combobox", { name: "Sprache" }).selectOption("en");
    await page.waitForSelector("html[lang='en']");
    await page.getByRole("combobox", { name: "Language" }).selectOption("de");
    await page.waitForSelector("html[lang='de']");
    expect(german()).toHaveLength(1);
    expect(errors).toEqual([]);
    await context.close();
  });

  it("a link that asks for German shows German at the first render", async () => {
    const { context, page, errors, german } = await watched();
    // Every value the page's lang takes, from the start (the markup says "en").
    await page.addInitScript(() => {
      const seen: (string | null)[] = [];
      Object.assign(globalThis, { langSeen: seen });
      // Before the markup is parsed: the whole document, the root element's changes only.
      new MutationObserver((records) => {
        for (const r of records) {
          if (r.target === document.documentElement) seen.push(document.documentElement.lang);
        }
      }).observe(document, { attributes: true, attributeFilter: ["lang"], subtree: true });
    });
    await page.goto(`${site.server.url}/index.html#${SEVEN}&lang=de`);
    await page.waitForSelector("html[data-ready='true']");
    await expect(
      page.evaluate(() => (globalThis as unknown as { langSeen: string[] }).langSeen),
    ).resolves.toEqual(["de"]);
    expect(german()).toHaveLength(1);
    await expect(
      page.getByRole("heading", { name: demoDe["plotting.heading"], level: 2 }).count(),
    ).resolves.toBe(1);
    await expect(page.getByRole("combobox", { name: "Sprache" }).inputValue()).resolves.toBe("de");
    await expect(page.getByRole("button", { name: "Rückgängig" }).count()).resolves.toBe(1);
    expect(errors).toEqual([]);
    await context.close();
  });

  it("when the German table does not load, the page says so and stays English", async () => {
    const { context, page, errors } = await watched();
    await page.route(`**/assets/${GERMAN_CHUNK}`, (route) => route.abort());
    await page.goto(`${site.server.url}/index.html#${SEVEN}`);
    await page.waitForSelector("html[data-ready='true']");
    const menu = page.getByRole("combobox", { name: "Language" });
    await menu.selectOption("de");
    const message = page.locator("#message");
    await expect.poll(() => message.textContent()).toMatch(/^The German texts did not load/);
    await expect(message.isVisible()).resolves.toBe(true);
    await expect(menu.inputValue()).resolves.toBe("en");
    await expect(page.locator("html").getAttribute("lang")).resolves.toBe("en");
    await expect(page.getByRole("button", { name: "Undo" }).count()).resolves.toBe(1);
    // Only the failed load was reported (the console error of the demo, the failed request).
    expect(
      errors.every((e) => /demo-de-lazy|dynamically imported module|Failed to load/.test(e)),
      errors.join("\n"),
    ).toBe(true);
    await context.close();
  });

  it("a German link whose table does not load starts English, says so, and keeps asking for German", async () => {
    const { context, page, errors } = await watched();
    await page.route(`**/assets/${GERMAN_CHUNK}`, (route) => route.abort());
    await page.goto(`${site.server.url}/index.html#${SEVEN}&lang=de`);
    await page.waitForSelector("html[data-ready='true']");
    await expect
      .poll(() => page.locator("#message").textContent())
      .toMatch(/^The German texts did not load/);
    await expect(page.locator("html").getAttribute("lang")).resolves.toBe("en");
    // An edit saves the state: the link and the session still ask for German, so that a reload
    // tries again.
    await page.getByRole("button", { name: /^Control point P2 / }).focus();
    await page.keyboard.press("ArrowRight");
    await expect
      .poll(() => page.evaluate(() => Object.values({ ...localStorage }).join(" ")))
      .toContain("lang=de");
    expect(page.url()).toContain("lang=de");
    expect(
      errors.every((e) => /demo-de-lazy|dynamically imported module|Failed to load/.test(e)),
      errors.join("\n"),
    ).toBe(true);
    await context.close();
  });
});
