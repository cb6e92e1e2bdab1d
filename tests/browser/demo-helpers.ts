/**
 * Shared by the demo-*.test.ts parts (the teaching demo page, dist/site/index.html, in Chromium):
 * the part's server and browser, opening the demo on the seven points, and reading its handles,
 * coordinates and segment count.
 */

import type { Browser, Page } from "playwright-core";
import {
  DEFAULT_LAYERS,
  handle,
  openDemoPage,
  SEVEN_POINTS,
  screenOf,
  startTestSite,
  type TestSite,
} from "./harness.js";

/** The server and browser of the running part, set by its beforeAll. */
export const site = {} as TestSite;

/** Opens the demo (the seven points, the default layers) in a fresh context and waits until it is ready. */
export function open(
  options: Parameters<Browser["newContext"]>[0] = {},
  hash = `#${SEVEN_POINTS}&${DEFAULT_LAYERS}`,
) {
  return openDemoPage(site.browser, site.server.url, hash, options);
}

// Counts are polled (expect.poll), because some edits (a file import) finish asynchronously.
export const handles = (page: Page) => page.getByRole("button", { name: /^Control point P\d+/ });
export async function coords(page: Page, i: number): Promise<[number, number]> {
  const name = (await handle(page, i).getAttribute("aria-label")) ?? "";
  const m = /\((-?\d+), (-?\d+)\)/.exec(name);
  if (!m) throw new Error(`no coordinates in ${JSON.stringify(name)}`);
  return [Number(m[1]), Number(m[2])];
}
export const segments = (page: Page) =>
  page.locator("#counts").getAttribute("data-segments").then(Number);

/**
 * Starts the part's server and browser before its tests and stops them after: each
 * demo-*.test.ts part calls it once, at its top.
 */
export function startSite(): void {
  startTestSite(site, "demo");
}

/** Shared with the other browser tests (harness.ts). */
export { handle, screenOf };
