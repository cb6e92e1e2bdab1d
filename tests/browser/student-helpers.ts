/**
 * Shared by the student-*.test.ts parts (the student half of #11 in Chromium): the part's server
 * and browser, opening the demo, running code on its figure, screen positions, folded panels,
 * the demo's numbers, and screenshots in tests/.tmp/student-*.png.
 */
import { join } from "node:path";
import type { Browser, Page } from "playwright-core";
import type { Figure } from "../../web/src/figure/index.js";
import { DEFAULT_LAYERS, openDemoPage, ROOT, SEVEN_POINTS, type StaticServer } from "./harness.js";

/** The server and browser of the running part, set by its beforeAll. */
export const site = {} as { server: StaticServer; browser: Browser };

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

export const handle = (page: Page, i: number) =>
  page.getByRole("button", { name: new RegExp(`^Control point P${i} `) });

/** Screen position of a world point on the figure's canvas (the design window). */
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
