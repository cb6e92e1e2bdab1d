/**
 * <bspline-demo> in a real browser (issue #4): the iframe route (embed.html).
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

describe("the iframe route (embed.html)", () => {
  it("configures one figure from the query", async () => {
    const points = JSON.stringify([
      [100, 100],
      [300, 80],
      [320, 260],
      [90, 250],
    ]);
    const query = `?points=${encodeURIComponent(points)}&closed&layers=polygon,curve,hulls&caption=${encodeURIComponent("From the <query>")}`;
    const { context, page, errors } = await open(`/embed.html${query}`, env.site, {
      viewport: { width: 640, height: 420 },
    });
    const result = await page.evaluate(async () => {
      const figures = document.querySelectorAll("bspline-demo");
      const el = figures[0] as HTMLElement & {
        ready: Promise<void>;
        segmentCount: number;
        closed: boolean;
        layers: string;
      };
      await el.ready;
      const rect = el.getBoundingClientRect();
      return {
        count: figures.length,
        closed: el.closed,
        segments: el.segmentCount,
        layers: el.layers,
        caption: el.shadowRoot?.querySelector("[part=caption]")?.textContent,
        fits: rect.bottom <= innerHeight + 1 && rect.width > 300,
      };
    });
    expect(result).toEqual({
      count: 1,
      closed: true,
      segments: 4,
      layers: "polygon,curve,hulls",
      caption: "From the <query>",
      fits: true,
    });
    expect(errors).toEqual([]);
    expect(await violations(page)).toEqual([]);
    await context.close();
  });
});
