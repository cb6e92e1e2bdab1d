import { describe, expect, it } from "vitest";
import { env, open, startSite, violations } from "./element-helpers.js";

startSite();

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
