import { join } from "node:path";
import type { Browser, Page } from "playwright-core";
import type { Figure } from "../../web/src/figure/index.js";
import {
  DEFAULT_LAYERS,
  handle,
  openDemoPage,
  ROOT,
  SEVEN_POINTS,
  screenOf,
  startTestSite,
  type TestSite,
} from "./harness.js";

/** The server and browser of the running part, set by its beforeAll. */
export const site = {} as TestSite;

export const SEVEN = SEVEN_POINTS;
export const LAYERS = DEFAULT_LAYERS;
export const SHOTS = join(ROOT, "tests", ".tmp");

export function open(
  options: Parameters<Browser["newContext"]>[0] = {},
  hash = `#${SEVEN}&${LAYERS}`,
) {
  return openDemoPage(site.browser, site.server.url, hash, options);
}

/** Runs `fn` on the demo's figure in the page. */
export function onFigure<T, A = undefined>(
  page: Page,
  fn: (f: Figure, arg: A) => T,
  arg?: A,
): Promise<T> {
  return page.evaluate(
    ([source, a]) => {
      const figure = (globalThis as unknown as { bsplineDemo: { figure: Figure } }).bsplineDemo
        .figure;
      return new Function("f", "a", `return (${source})(f, a);`)(figure, a) as T;
    },
    [fn.toString(), arg] as const,
  );
}

/** Opens a folded panel (its heading is the button). */
export async function unfold(page: Page, id: string): Promise<void> {
  const button = page.locator(`#${id} > h2 > button.fold`);
  if ((await button.getAttribute("aria-expanded")) !== "true") await button.click();
}

/** A number as the demo prints it (real minus sign). */
export const parse = (text: string) => Number(text.replace("−", "-"));

export async function shot(page: Page, name: string, selector?: string): Promise<void> {
  const path = join(SHOTS, `student-${name}.png`);
  if (selector) await page.locator(selector).first().screenshot({ path });
  else await page.screenshot({ path, fullPage: false });
}

/**
 * Starts the part's server and browser before its tests and stops them after: each
 * student-*.test.ts part calls it once, at its top.
 */
export function startSite(): void {
  startTestSite(site, "demo", SHOTS);
}

/** Shared with the other browser tests (harness.ts). */
export { handle, screenOf };
