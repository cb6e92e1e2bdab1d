/**
 * The built site under its own Content-Security-Policy (#8): every page of dist/site/, the API
 * reference (TypeDoc, rustdoc) included, carries the strict policy as a <meta>, and the demo works
 * under it with no violation: drag, play, exports, import, a lesson switch, the language and
 * advanced mode. The same run under the policy as a header too (what the README tells servers to
 * send). The reference's pages, its two searches and rustdoc's Back link work under it too.
 * Needs the built site: `node scripts/build.mjs`.
 */
import { readdirSync, readFileSync } from "node:fs";
import { join, relative } from "node:path";
import type { Browser, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import {
  collectErrors,
  launchBrowser,
  newPage,
  SITE,
  type StaticServer,
  sharedServer,
} from "./harness.js";

const CSP = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'";

let browser: Browser;
let plain: StaticServer;
let withHeader: StaticServer;

beforeAll(async () => {
  plain = sharedServer("site");
  withHeader = sharedServer("siteCsp"); // the strict policy (CSP) as a header on every page
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
});

/** Every HTML file of the built site. */
function sitePages(dir = SITE): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((entry) => {
    const path = join(dir, entry.name);
    if (entry.isDirectory()) return sitePages(path);
    return entry.name.endsWith(".html") ? [path] : [];
  });
}

/** A page that records `securitypolicyviolation` events and CSP console errors from its start. */
async function recordingPage(): Promise<{ page: Page; errors: string[]; close(): Promise<void> }> {
  const { context, page } = await newPage(browser, { acceptDownloads: true });
  const errors = collectErrors(page);
  page.on("console", (msg) => {
    if (/content.security.policy|refused to/i.test(msg.text()))
      errors.push(`console: ${msg.text()}`);
  });
  await page.addInitScript(() => {
    const w = window as unknown as { __violations: string[] };
    w.__violations = [];
    document.addEventListener("securitypolicyviolation", (e) =>
      w.__violations.push(`${e.violatedDirective} ${e.blockedURI} ${e.sourceFile}:${e.lineNumber}`),
    );
  });
  return { page, errors, close: () => context.close() };
}

/** The demo, recording violations from the start. */
async function openDemo(
  server: StaticServer,
): Promise<{ page: Page; errors: string[]; close(): Promise<void> }> {
  const { page, errors, close } = await recordingPage();
  await page.goto(`${server.url}/index.html#lesson=1`);
  await page.waitForSelector("html[data-ready='true']");
  return { page, errors, close };
}

const violations = (page: Page) =>
  page.evaluate(() => (window as unknown as { __violations: string[] }).__violations);

async function download(page: Page, button: RegExp): Promise<string> {
  const [file] = await Promise.all([
    page.waitForEvent("download"),
    page.getByRole("button", { name: button }).click(),
  ]);
  return file.suggestedFilename();
}

/** What a student does in a few minutes, touching every part of the page that could need more. */
async function useTheDemo(page: Page): Promise<void> {
  const handles = page.getByRole("button", { name: /^Control point P\d+/ });
  await expect.poll(() => handles.count()).toBeGreaterThan(3);
  // Drag a point.
  const first = handles.first();
  const before = await first.getAttribute("aria-label");
  const box = await first.boundingBox();
  if (!box) throw new Error("no handle box");
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + 40, box.y + 30, { steps: 5 });
  await page.mouse.up();
  await expect.poll(() => first.getAttribute("aria-label")).not.toBe(before);
  // Play, then pause.
  const play = page.locator("#play-button");
  if ((await play.textContent()) === "Pause") await play.click();
  await play.click();
  await expect.poll(() => play.textContent()).toBe("Pause");
  await play.click();
  await expect.poll(() => play.textContent()).toBe("Play");
  // Exports and an import.
  expect(await download(page, /^Download SVG/)).toBe("bspline.svg");
  expect(await download(page, /^Download PNG/)).toMatch(/\.png$/);
  const json = {
    format: "bspline-lab/points",
    version: 1,
    closed: false,
    points: [
      [60, 280],
      [150, 70],
      [300, 60],
      [330, 290],
      [470, 300],
    ],
  };
  await page.locator("#import-file").setInputFiles({
    name: "p.json",
    mimeType: "application/json",
    buffer: Buffer.from(JSON.stringify(json)),
  });
  await expect.poll(() => handles.count()).toBe(5);
  // A lesson switch.
  const title = await page.locator("#lesson-title").textContent();
  await page.getByRole("button", { name: "Next →" }).click();
  await expect.poll(() => page.locator("#lesson-title").textContent()).not.toBe(title);
  // Advanced mode, a degree, the de Boor layer.
  await page.getByRole("checkbox", { name: "Advanced mode" }).check();
  await page.getByRole("combobox", { name: "Degree" }).selectOption("2");
  await page.getByRole("checkbox", { name: "de Boor construction" }).check();
  // The language.
  await page.getByRole("combobox", { name: "Language" }).selectOption("de");
  await expect.poll(() => page.evaluate(() => document.documentElement.lang)).toBe("de");
  await expect
    .poll(() => page.getByRole("button", { name: /^Kontrollpunkt P\d+/ }).count())
    .toBeGreaterThan(3);
  // Print emulation draws the vector copy of the figure.
  await page.emulateMedia({ media: "print" });
  await page.emulateMedia({ media: "screen" });
}

describe("the built site's Content-Security-Policy", () => {
  it("every page of dist/site/, the API reference's too, carries the strict policy as a <meta>", () => {
    const pages = sitePages();
    expect(pages.map((p) => relative(SITE, p))).toEqual(
      expect.arrayContaining([
        "index.html",
        "embed.html",
        "attributes.html",
        "api/index.html",
        "docs/index.html",
        "docs/embedding.html",
        "api/classes/bspline-lab.BSplineCurve.html",
        "api/rust/bspline_core/index.html",
        "api/rust/help.html",
      ]),
    );
    for (const path of pages) {
      const html = readFileSync(path, "utf8");
      const meta = /<meta\s+http-equiv="Content-Security-Policy"\s+content="([^"]*)"/i.exec(html);
      expect(meta?.[1], relative(SITE, path)).toBe(CSP);
      // Before any script or style sheet, so that it governs them.
      const at = html.indexOf(meta?.[0] ?? "");
      for (const tag of ["<script", '<link rel="stylesheet"', "<style"]) {
        const first = html.indexOf(tag);
        if (first >= 0) expect(at, `${relative(SITE, path)}: ${tag}`).toBeLessThan(first);
      }
    }
  });

  it("the meta is in force in the built demo (an inline style is refused)", async () => {
    const { page, close } = await openDemo(plain);
    const content = await page
      .locator('meta[http-equiv="Content-Security-Policy"]')
      .getAttribute("content");
    expect(content).toBe(CSP);
    await page.evaluate(() => {
      const style = document.createElement("style");
      style.textContent = "body { outline: 1px solid red; }";
      document.head.append(style);
    });
    await expect.poll(() => violations(page)).toEqual([expect.stringMatching(/^style-src/)]);
    await close();
  });

  for (const [name, server] of [
    ["as its <meta>", () => plain],
    ["as a header too", () => withHeader],
  ] as const) {
    it(`the demo works under it ${name}, with no violation and no CSP error`, async () => {
      const { page, errors, close } = await openDemo(server());
      await useTheDemo(page);
      expect(await violations(page)).toEqual([]);
      expect(errors).toEqual([]);
      await close();
    });
  }

  for (const [name, server] of [
    ["as its <meta>", () => plain],
    ["as a header too", () => withHeader],
  ] as const) {
    it(`the API reference works under it ${name}: pages, both searches, rustdoc's Back link`, async () => {
      const { page, errors, close } = await recordingPage();
      const url = server().url;
      // TypeDoc: a class page shows its members once its scripts have run; the search finds one.
      // Each page records its own violations: collect them before leaving it.
      const seen: string[] = [];
      const collect = async () => seen.push(...(await violations(page)));
      await page.goto(`${url}/api/classes/bspline-lab.BSplineCurve.html`);
      await expect.poll(() => page.locator("body").isVisible()).toBe(true);
      await expect
        .poll(() =>
          page
            .getByRole("heading", { name: /sampleInto/ })
            .first()
            .isVisible(),
        )
        .toBe(true);
      // Its member filters (inherited, external…) write their rules into a constructed sheet.
      await expect
        .poll(() =>
          page.evaluate(() =>
            document.adoptedStyleSheets.some((sheet) =>
              [...sheet.cssRules].some((rule) => rule.cssText.includes(".tsd-is-")),
            ),
          ),
        )
        .toBe(true);
      await collect();
      await page.goto(`${url}/api/index.html`);
      await page
        .locator("#tsd-search-trigger, #tsd-search input, #tsd-search-field")
        .first()
        .click();
      await page.keyboard.type("sampleInto");
      await expect
        .poll(() => page.locator("#tsd-search-results li, .results li").first().isVisible())
        .toBe(true);
      // rustdoc: the crate page, its search, the help page and its Back link.
      await collect();
      await page.goto(`${url}/api/rust/bspline_core/index.html`);
      await expect.poll(() => page.locator("h1").textContent()).toContain("bspline_core");
      await collect();
      await page.goto(`${url}/api/rust/bspline_core/index.html?search=sample`);
      await expect
        .poll(() => page.locator("#search .search-results a").first().isVisible())
        .toBe(true);
      await collect();
      await page.goto(`${url}/api/rust/bspline_core/index.html`);
      await collect();
      await page.goto(`${url}/api/rust/help.html`);
      await page.locator("#back").click();
      await expect.poll(() => page.url()).toMatch(/bspline_core\/index\.html$/);
      // A redirect page of rustdoc's still redirects (its script is a file now).
      await collect();
      await page.goto(`${url}/api/rust/bspline_core/limits/constant.MAX_POINT_COUNT.html`);
      await expect.poll(() => page.url()).toMatch(/bspline_core\/constant\.MAX_POINT_COUNT\.html$/);
      await collect();
      expect(seen).toEqual([]);
      expect(errors).toEqual([]);
      await close();
    });
  }
});
