/**
 * <bspline-demo> in a real browser (issue #4): the ESM element build (dist/element.js).
 *
 * Needs the built site: `node scripts/build.mjs`.
 */
import { existsSync } from "node:fs";
import { join } from "node:path";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { cspHeaders, env, open, ROUTES, violations } from "./element-helpers.js";
import { launchBrowser, ROOT, SITE, serveStatic } from "./harness.js";

beforeAll(async () => {
  if (!existsSync(join(SITE, "standalone.js")) || !existsSync(join(ROOT, "dist", "element.js"))) {
    throw new Error("dist/ is not built: run `node scripts/build.mjs` first");
  }
  env.site = await serveStatic(SITE, { headers: cspHeaders, routes: ROUTES });
  env.dist = await serveStatic(join(ROOT, "dist"), { headers: cspHeaders, routes: ROUTES });
  env.browser = await launchBrowser();
});

afterAll(async () => {
  await env.browser?.close();
  await env.site?.close();
  await env.dist?.close();
});

describe("bspline-lab/element (dist/element.js, ESM)", () => {
  it("defines <bspline-demo> once, loads the core next to the module, and tolerates a second copy", async () => {
    const { context, page, errors, requests } = await open("/t/esm.html", env.dist);
    await page.waitForFunction(
      () => (window as unknown as { __imported?: boolean }).__imported === true,
    );
    const result = await page.evaluate(async () => {
      const el = document.getElementById("esm") as HTMLElement & {
        ready: Promise<void>;
        segmentCount: number;
      };
      await el.ready;
      return {
        sameClass: (window as unknown as { __sameClass: boolean }).__sameClass,
        segments: el.segmentCount,
        canvas: el.shadowRoot?.querySelectorAll("canvas[part=canvas]").length,
      };
    });
    expect(result).toEqual({ sameClass: true, segments: 3, canvas: 1 });
    expect(requests).toContain("/wasm/bspline_wasm_bg.wasm");
    expect(errors).toEqual([]);
    expect(await violations(page)).toEqual([]);
    await context.close();
  });
});
