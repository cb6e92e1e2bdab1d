import { join } from "node:path";
import type { Browser, Page } from "playwright-core";
import { expect } from "vitest";
import type { Figure } from "../../web/src/figure/index.js";
import {
  DEFAULT_LAYERS,
  handle,
  openDemoPage,
  ROOT,
  SEVEN_POINTS,
  startTestSite,
  type TestSite,
} from "./harness.js";

/** The server and browser of the running part, set by its beforeAll. */
export const site = {} as TestSite;

export const SEVEN = SEVEN_POINTS;
export const LAYERS = DEFAULT_LAYERS;
export const SHOTS = join(ROOT, "tests", ".tmp", "screenshots");

export async function open(
  hash = `#${SEVEN}&${LAYERS}&a=1`,
  options: Parameters<Browser["newContext"]>[0] = {},
): Promise<{ page: Page; errors: string[]; close: () => Promise<void> }> {
  return openDemoPage(site.browser, site.server.url, hash, options);
}

type Demo = { bsplineDemo: { figure: Figure } };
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
export const spline = (page: Page) => onFigure(page, (f) => f.spline);
export const pointCount = (page: Page) => onFigure(page, (f) => f.points.length);
/** The curve at n + 1 parameters spread over its domain. */
export const shape = (page: Page, n = 40) =>
  onFigure(
    page,
    (f, count) => {
      const curve = f.curve;
      if (!curve) return [];
      const [a, b] = curve.domain;
      return Array.from({ length: count + 1 }, (_, j) => curve.pointAt(a + ((b - a) * j) / count));
    },
    n,
  );
export const undo = (page: Page) => page.getByRole("button", { name: "Undo" }).click();

export function expectSameShape(a: [number, number][], b: [number, number][], tol = 1e-7): void {
  expect(a.length).toBe(b.length);
  a.forEach(([x, y], j) => {
    expect(Math.hypot(x - b[j][0], y - b[j][1]), `sample ${j}`).toBeLessThan(tol);
  });
}

/**
 * Starts the part's server and browser before its tests and stops them after: each
 * advanced-*.test.ts part calls it once, at its top.
 */
export function startSite(): void {
  startTestSite(site, "demo", SHOTS);
}

/** Shared with the other browser tests (harness.ts). */
export { handle };
