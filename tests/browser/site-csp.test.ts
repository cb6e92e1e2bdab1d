/**
 * The built site under its own Content-Security-Policy (#8): every page of dist/site/ (the API
 * reference aside, see README) carries the strict policy as a <meta>, and the demo works under it
 * with no violation: drag, play, exports, import, a lesson switch, the language and advanced mode.
 * The same run under the policy as a header too (what the README tells servers to send).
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
  serveStatic,
} from "./harness.js";

const CSP = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'";

let browser: Browser;
let plain: StaticServer;
let withHeader: StaticServer;

beforeAll(async () => {
  plain = await serveStatic(SITE);
  withHeader = await serveStatic(SITE, {
    headers: (path): Record<string, string> =>
      path.endsWith(".html") || path.endsWith("/") ? { "content-security-policy": CSP } : {},
  });
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
  await plain?.close();
  await withHeader?.close();
});

/** Every HTML file of the built site, but the generated API reference (TypeDoc, rustdoc). */
function sitePages(dir = SITE): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((entry) => {
    const path = join(dir, entry.name);
    if (entry.isDirectory()) return relative(SITE, path) === "api" ? [] : sitePages(path);
    return entry.name.endsWith(".html") ? [path] : [];
  });
}

/** Records `securitypolicyviolation` events from the start of the page. */
async function openDemo(
  server: StaticServer,
): Promise<{ page: Page; errors: string[]; close(): Promise<void> }> {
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
  await page.goto(`${server.url}/index.html#lesson=1`);
  await page.waitForSelector("html[data-ready='true']");
  return { page, errors, close: () => context.close() };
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
  it("every page of dist/site/ (but the API reference) carries the strict policy as a <meta>", () => {
    const pages = sitePages();
    expect(pages.map((p) => relative(SITE, p))).toEqual(
      expect.arrayContaining(["index.html", "embed.html", "attributes.html"]),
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
});
