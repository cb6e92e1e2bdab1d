import { describe, expect, it } from "vitest";
import { env, open, startSite, violations } from "./element-helpers.js";

startSite();

describe("<bspline-demo> from standalone.js under a strict CSP", () => {
  it("frees its figure when removed and rebuilds it, with the same points, when added again", async () => {
    const { context, page, errors } = await open("/t/figures.html");
    const result = await page.evaluate(async () => {
      const el = document.getElementById("good") as HTMLElement & {
        ready: Promise<void>;
        points: number[][];
      };
      await el.ready;
      el.points = [
        [10, 10],
        [100, 20],
        [200, 200],
        [300, 40],
      ];
      const parent = el.parentNode as Node;
      el.remove();
      await new Promise((r) => setTimeout(r, 50));
      const removed = el.shadowRoot?.querySelectorAll("canvas[part=canvas]").length;
      parent.appendChild(el);
      await new Promise((r) => setTimeout(r, 300));
      return {
        removed,
        again: el.shadowRoot?.querySelectorAll("canvas[part=canvas]").length,
        points: el.points,
      };
    });
    expect(result).toEqual({
      removed: 0,
      again: 1,
      points: [
        [10, 10],
        [100, 20],
        [200, 200],
        [300, 40],
      ],
    });
    expect(errors).toEqual([]);
    await context.close();
  });

  it("compiles the core only when a figure scrolls near the viewport, once for all figures", async () => {
    const { context, page, errors, requests } = await open("/t/lazy.html");
    await page.waitForTimeout(300);
    const before = await page.evaluate(() => ({
      wasm: (window as unknown as { __wasmInstantiations: number }).__wasmInstantiations,
      states: [...document.querySelectorAll("bspline-demo")].map(
        (el) =>
          ((el.shadowRoot as ShadowRoot).querySelector(".stage") as HTMLElement).dataset.state,
      ),
      canvases: [...document.querySelectorAll("bspline-demo")].map(
        (el) => el.shadowRoot?.querySelectorAll("canvas[part=canvas]").length,
      ),
      handles: [...document.querySelectorAll("bspline-demo")].map(
        (el) => el.shadowRoot?.querySelectorAll("[part~=handle]").length,
      ),
    }));
    // The shadow DOM is complete at once (canvas, polygon, one handle per point: no WebAssembly
    // needed); only the curve waits for the core.
    expect(before).toEqual({
      wasm: 0,
      states: ["waiting", "waiting"],
      canvases: [1, 1],
      handles: [6, 9],
    });
    expect(await page.evaluate(() => document.querySelectorAll(":state(ready)").length)).toBe(0);
    // Before the core is there, the points are kept in the element.
    expect(
      await page.evaluate(
        () => (document.getElementById("far1") as unknown as { segmentCount: number }).segmentCount,
      ),
    ).toBe(3);

    await page.locator("#far2").scrollIntoViewIfNeeded();
    await page.evaluate(() =>
      Promise.all(
        [...document.querySelectorAll("bspline-demo")].map(
          (el) => (el as unknown as { ready: Promise<void> }).ready,
        ),
      ),
    );
    const after = await page.evaluate(() => ({
      wasm: (window as unknown as { __wasmInstantiations: number }).__wasmInstantiations,
      canvases: [...document.querySelectorAll("bspline-demo")].map(
        (el) => el.shadowRoot?.querySelectorAll("canvas[part=canvas]").length,
      ),
      segments: [...document.querySelectorAll("bspline-demo")].map(
        (el) => (el as unknown as { segmentCount: number }).segmentCount,
      ),
    }));
    expect(after).toEqual({ wasm: 1, canvases: [1, 1], segments: [3, 6] });
    expect(await page.evaluate(() => document.querySelectorAll(":state(ready)").length)).toBe(2);
    expect(requests.filter((p) => p !== "/favicon.ico")).toEqual([
      "/t/lazy.html",
      "/t/test.css",
      "/standalone.js",
    ]);
    expect(errors).toEqual([]);
    expect(await violations(page)).toEqual([]);
    await context.close();
  });

  it("autoplays, but not with prefers-reduced-motion", async () => {
    const parameter = async (reducedMotion: "reduce" | "no-preference") => {
      const { context, page, errors } = await open("/t/motion.html", env.site, { reducedMotion });
      await page.evaluate(
        () => (document.getElementById("anim") as unknown as { ready: Promise<void> }).ready,
      );
      await page.waitForTimeout(400);
      const state = await page.evaluate(() => {
        const root = document.getElementById("anim")?.shadowRoot as ShadowRoot;
        return {
          u: Number((root.querySelector("input[type=range]") as HTMLInputElement).value),
          button: root.querySelector("[part=controls] button")?.textContent,
          blending: (root.querySelector("canvas[part=blending]") as HTMLCanvasElement).hidden,
        };
      });
      expect(errors).toEqual([]);
      expect(await violations(page)).toEqual([]);
      await context.close();
      return state;
    };
    const moving = await parameter("no-preference");
    expect(moving.u).toBeGreaterThan(0.1);
    expect(moving.u).toBeLessThan(2);
    expect(moving).toMatchObject({ button: "Pause", blending: false });
    expect(await parameter("reduce")).toEqual({ u: 0, button: "Play", blending: false });
  });
});
