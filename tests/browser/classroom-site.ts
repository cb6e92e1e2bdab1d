/**
 * Shared by the classroom-*.test.ts parts (issue 19: the classroom, tried as a student and a
 * lecturer would): the part's server and browser, opening the demo, and reading the demo's
 * figure and player. Only harness.ts's exported helpers, as they are. CLASSROOM_SITE=<dir>
 * (or DEMO_SITE) tests another build of the site, e.g. one of the code before a fix.
 */
import { join } from "node:path";
import type { Browser, Page } from "playwright-core";
import type { Figure } from "../../web/src/figure/index.js";
import { openDemoPage, ROOT, SITE, serveStatic, startTestSite, type TestSite } from "./harness.js";

export const site = {} as TestSite;
export const SITE_DIR = process.env.CLASSROOM_SITE || process.env.DEMO_SITE || SITE;
export const SHOTS = join(ROOT, "tests", ".tmp", "screenshots", "classroom");

/** Starts the part's own server (optionally with in-memory pages) and a connection to the shared
 * browser around its tests. */
export function startClassroomSite(
  routes: Record<string, { body: string; type?: string; status?: number }> = {},
): void {
  startTestSite(site, () => serveStatic(SITE_DIR, { routes }), SHOTS);
}

/** Opens the demo with `hash` in a fresh context (reduced motion unless `options` say otherwise). */
export async function openDemo(
  hash: string,
  options: Parameters<Browser["newContext"]>[0] = {},
): Promise<{ page: Page; errors: string[]; close: () => Promise<void> }> {
  return openDemoPage(site.browser, site.server.url, hash, options);
}

type Demo = { bsplineDemo: { figure: Figure; player: { u: number; playing: boolean } } };

/** Runs `fn` on the page's figure (the demo exposes it as `bsplineDemo.figure`). */
export function onFigure<T, A = undefined>(page: Page, fn: (figure: Figure, arg: A) => T, arg?: A) {
  return page.evaluate(
    ([source, a]) => {
      const figure = (globalThis as unknown as Demo).bsplineDemo.figure;
      return new Function("figure", "arg", `return (${source})(figure, arg)`)(figure, a) as T;
    },
    [fn.toString(), arg] as const,
  );
}

/** The ids of the exercises shown as done. */
export const ticked = (page: Page) =>
  page
    .locator("li.exercise[data-done='true']")
    .evaluateAll((li) => li.map((e) => (e as HTMLElement).dataset.exercise ?? ""));

/** Sets a range input to `value` as a reader's drag does (an input event). */
export async function slide(page: Page, selector: string, value: number): Promise<void> {
  await page.locator(selector).evaluate((el, v) => {
    const input = el as HTMLInputElement;
    input.value = String(v);
    input.dispatchEvent(new Event("input", { bubbles: true }));
  }, value);
}
