import { join } from "node:path";
import type { Browser, Page } from "playwright-core";
import {
  axeViolations,
  collectErrors,
  cspHeaders,
  newPage,
  ROOT,
  SEVEN_POINTS,
  startTestSite,
  type TestSite,
} from "./harness.js";

/** The server and browser of the running part, set by its beforeAll. */
export const site = {} as TestSite;

export const SHOTS = join(ROOT, "tests", ".tmp", "lecturer");
export const SEVEN = SEVEN_POINTS;

export type Options = Parameters<Browser["newContext"]>[0];

export async function openDemo(hash = `#${SEVEN}`, options: Options = {}) {
  const { context, page } = await newPage(site.browser, { reducedMotion: "reduce", ...options });
  const errors = collectErrors(page);
  await page.goto(`${site.server.url}/index.html${hash}`);
  await page.waitForSelector("html[data-ready='true']");
  return { context, page, errors };
}

/** What the demo's figure shows now. */
export const figureState = (page: Page) =>
  page.evaluate(() => {
    const demo = (globalThis as unknown as { bsplineDemo: { state(): unknown } }).bsplineDemo;
    return demo.state() as { points: { x: number; y: number }[]; lesson?: number };
  });

/** Whether every canvas of the element figures on the page has painted something but background. */
export const elementCanvasesDrawn = (page: Page) =>
  page.evaluate(() =>
    [...document.querySelectorAll("bspline-demo")].map((el) => {
      const canvas = el.shadowRoot?.querySelector("canvas.bspline-figure__canvas") as
        | HTMLCanvasElement
        | undefined;
      const ctx = canvas?.getContext("2d");
      if (!canvas || !ctx || canvas.width === 0) return false;
      const { data } = ctx.getImageData(0, 0, canvas.width, canvas.height);
      const [r0, g0, b0] = data;
      let differ = 0;
      for (let i = 0; i < data.length; i += 16) {
        if (Math.abs(data[i] - r0) + Math.abs(data[i + 1] - g0) + Math.abs(data[i + 2] - b0) > 60)
          differ++;
      }
      // Drawn: many pixels differ from the background, and the figure has its curve (ready).
      return (
        differ > 200 &&
        el.shadowRoot?.querySelector<HTMLElement>(".stage")?.dataset.state === "ready"
      );
    }),
  );

/** Per element figure: how many paths its print copy (the vector stand-in for the canvas) has. */
export const printCopies = (page: Page) =>
  page.evaluate(() =>
    [...document.querySelectorAll("bspline-demo")].map(
      (el) => el.shadowRoot?.querySelectorAll("svg.bspline-figure__print path").length ?? 0,
    ),
  );

/**
 * Starts the part's server and browser before its tests and stops them after: each
 * lecturer-*.test.ts part calls it once, at its top.
 */
export function startSite(): void {
  startTestSite(site, "siteCsp", SHOTS);
}

/** Shared with the other browser tests (harness.ts). */
export { axeViolations, cspHeaders };
