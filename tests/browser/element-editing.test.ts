import { describe, expect, it } from "vitest";
import { changes, open, startSite, violations } from "./element-helpers.js";

startSite();

describe("<bspline-demo> from standalone.js under a strict CSP", () => {
  it("edits with the keyboard inside the shadow root and fires change (bubbles, composed)", async () => {
    const { context, page, errors } = await open("/t/figures.html");
    await page.evaluate(
      () => (document.getElementById("good") as HTMLElement & { ready: Promise<void> }).ready,
    );
    const handle = page.locator("#good").getByRole("button", { name: /^Control point P1\b/ });
    await expect(handle.getAttribute("aria-label")).resolves.toBe("Control point P1 at (140, 80)");
    await handle.focus();
    await page.keyboard.press("ArrowRight");
    await page.waitForTimeout(50);
    const events = await changes(page);
    expect(events).toHaveLength(1);
    expect(events[0]).toMatchObject({ target: "good", bubbles: true, composed: true });
    expect(events[0].detail.closed).toBe(false);
    expect(events[0].detail.points[1]).toEqual([141, 80]);
    expect(Object.keys(events[0].detail).sort()).toEqual(["closed", "points"]);
    const after = await page.evaluate(() => ({
      good: (document.getElementById("good") as unknown as { points: number[][] }).points[1],
      other: (document.getElementById("closed") as unknown as { points: number[][] }).points[1],
    }));
    expect(after).toEqual({ good: [141, 80], other: [300, 80] });
    expect(errors).toEqual([]);
    expect(await violations(page)).toEqual([]);
    await context.close();
  });

  it("round-trips the properties, without change events for programmatic sets", async () => {
    const { context, page, errors } = await open("/t/figures.html");
    const result = await page.evaluate(async () => {
      type Demo = HTMLElement & {
        points: [number, number][];
        closed: boolean;
        segmentCount: number;
        ready: Promise<void>;
        layers: string;
        readOnly: boolean;
        height: number;
      };
      const el = document.getElementById("good") as Demo;
      await el.ready;
      const copy = el.points;
      copy[0][0] = -999;
      const untouched = el.points[0][0];
      el.points = [
        [10, 10],
        [100, 20],
        [200, 200],
        [300, 40],
        [400, 300],
      ];
      const open = { n: el.points.length, segments: el.segmentCount };
      el.closed = true;
      const closed = { segments: el.segmentCount, attr: el.hasAttribute("closed") };
      el.setAttribute("closed", "false");
      const viaAttribute = { closed: el.closed, segments: el.segmentCount };
      el.readOnly = true;
      el.layers = "polygon curve comb";
      el.height = 300;
      let throws = "";
      try {
        el.points = [[1, Number.NaN]] as [number, number][];
      } catch (e) {
        throws = `${(e as Error).name}: ${(e as Error).message}`;
      }
      // Before the core is ready (never connected): points and segmentCount still work.
      const early = document.createElement("bspline-demo") as Demo;
      early.points = [
        [0, 0],
        [1, 1],
        [2, 0],
        [3, 1],
        [4, 0],
      ];
      const earlyOpen = early.segmentCount;
      early.closed = true;
      const earlyClosed = early.segmentCount;
      early.points = [[0, 0]];
      return {
        untouched,
        open,
        closed,
        viaAttribute,
        readonlyAttr: el.getAttribute("readonly"),
        layersAttr: el.getAttribute("layers"),
        heightAttr: el.getAttribute("height"),
        handles: el.shadowRoot?.querySelectorAll("[part=handle]").length,
        throws,
        early: { earlyOpen, earlyClosed, few: early.segmentCount, points: early.points },
      };
    });
    expect(result).toEqual({
      untouched: 60,
      open: { n: 5, segments: 2 },
      closed: { segments: 5, attr: true },
      viaAttribute: { closed: false, segments: 2 },
      readonlyAttr: "",
      layersAttr: "polygon curve comb",
      heightAttr: "300",
      handles: 5,
      throws: "TypeError: <bspline-demo>.points: P0 y is NaN, expected a finite number",
      early: { earlyOpen: 2, earlyClosed: 5, few: 0, points: [[0, 0]] },
    });
    expect(await changes(page)).toEqual([]);
    expect(errors).toEqual([]);
    expect(await violations(page)).toEqual([]);
    await context.close();
  });
});
