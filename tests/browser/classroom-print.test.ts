/**
 * Issue 19, printing: a print started at any moment, right after the load event too, has every
 * curve. Each try is a fresh browser context (a race shows in a loop, not in one try): on the load
 * event the page prints at once (`beforeprint`, synchronously, as window.print() and Ctrl+P send
 * it) and the print copy of every figure is read in the same task; then print media is emulated.
 * Build first: `node scripts/build.mjs`.
 */
import { join } from "node:path";
import type { Page } from "playwright-core";
import { describe, expect, it } from "vitest";
import { SHOTS, site, startClassroomSite } from "./classroom-site.js";
import { newPage } from "./harness.js";

const THREE = `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>Three figures</title>
<script type="module" src="/standalone.js"></script></head><body>
<h1>Three figures</h1>
<bspline-demo lesson="segments"></bspline-demo>
<p style="height: 1400px">A long text between the figures.</p>
<bspline-demo lesson="closed-m6"></bspline-demo>
<bspline-demo points="[[60,280],[140,80],[300,70],[360,280],[500,290],[590,100]]"></bspline-demo>
</body></html>`;

startClassroomSite({ "/three.html": { body: THREE } });

/** Page-side: per figure of the page, the curve paths of its print copy (−1: no copy). */
const PRINT_COPIES = `[...document.querySelectorAll("bspline-demo")].map((el) => {
  const copy = el.shadowRoot && el.shadowRoot.querySelector(".bspline-figure__print");
  if (!copy) return -1;
  return [...copy.querySelectorAll("path")].filter(
    (p) => p.getAttribute("fill") === "none" && /C/.test(p.getAttribute("d") || ""),
  ).length;
})`;

/** Prints on the load event, reading the copies in the same task; returns them. */
async function printOnLoad(page: Page, url: string): Promise<number[]> {
  await page.addInitScript(`if (window === window.top) addEventListener("load", () => {
    dispatchEvent(new Event("beforeprint"));
    globalThis.atLoad = ${PRINT_COPIES};
    dispatchEvent(new Event("afterprint"));
  });`);
  await page.goto(url);
  return page.evaluate(() => (globalThis as unknown as { atLoad: number[] }).atLoad);
}

describe("classroom: printing", () => {
  for (const [path, figures, tries] of [
    ["/examples/course.html", 0, 10],
    ["/three.html", 3, 10],
  ] as const) {
    it(`${path}: printed right after load, ${tries} times, every figure has its curve`, async () => {
      for (let n = 0; n < tries; n++) {
        const { context, page } = await newPage(site.browser);
        const atLoad = await printOnLoad(page, `${site.server.url}${path}`);
        if (figures) expect(atLoad).toHaveLength(figures);
        expect(atLoad.length).toBeGreaterThan(0);
        for (const curves of atLoad)
          expect(curves, `try ${n + 1}, at load: ${atLoad}`).toBeGreaterThan(0);
        // The print media query (what Chromium's print emulation changes; its change event
        // comes with the next rendering update): every copy with its curve.
        await page.emulateMedia({ media: "print" });
        await expect
          .poll(
            async () => {
              const copies = (await page.evaluate(PRINT_COPIES)) as number[];
              return copies.every((curves) => curves > 0);
            },
            { message: `try ${n + 1}: print media` },
          )
          .toBe(true);
        if (n === 0)
          await page.screenshot({
            path: join(SHOTS, `print${path.replace(/\W+/g, "-")}.png`),
            fullPage: true,
          });
        await context.close();
      }
    }, 240_000);
  }
});
