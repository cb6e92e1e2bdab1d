import { describe, expect, it } from "vitest";
import { env, open, startSite, violations } from "./element-helpers.js";

startSite();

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
