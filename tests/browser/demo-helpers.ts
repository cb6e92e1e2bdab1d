/**
 * Shared by the demo-*.test.ts parts (the teaching demo page, dist/site/index.html, in Chromium):
 * the part's server and browser, opening the demo on the seven points, and reading its handles,
 * coordinates and segment count.
 */
import type { Browser, Page } from "playwright-core";
import { DEFAULT_LAYERS, openDemoPage, SEVEN_POINTS, type StaticServer } from "./harness.js";

/** The server and browser of the running part, set by its beforeAll. */
export const site = {} as { server: StaticServer; browser: Browser };

/** Opens the demo (the seven points, the default layers) in a fresh context and waits until it is ready. */
export function open(
  options: Parameters<Browser["newContext"]>[0] = {},
  hash = `#${SEVEN_POINTS}&${DEFAULT_LAYERS}`,
) {
  return openDemoPage(site.browser, site.server.url, hash, options);
}

// Counts are polled (expect.poll), because some edits (a file import) finish asynchronously.
export const handles = (page: Page) => page.getByRole("button", { name: /^Control point P\d+/ });
export const handle = (page: Page, i: number) =>
  page.getByRole("button", { name: new RegExp(`^Control point P${i} `) });
export async function coords(page: Page, i: number): Promise<[number, number]> {
  const name = (await handle(page, i).getAttribute("aria-label")) ?? "";
  const m = /\((-?\d+), (-?\d+)\)/.exec(name);
  if (!m) throw new Error(`no coordinates in ${JSON.stringify(name)}`);
  return [Number(m[1]), Number(m[2])];
}
export const segments = (page: Page) =>
  page.locator("#counts").getAttribute("data-segments").then(Number);

/** Screen position of a world point on the figure's canvas. */
export async function screenOf(
  page: Page,
  x: number,
  y: number,
): Promise<{ x: number; y: number }> {
  const box = await page.locator(".bspline-figure__canvas").boundingBox();
  if (!box) throw new Error("no canvas");
  const s = box.width / 640;
  return { x: box.x + x * s, y: box.y + y * s };
}
