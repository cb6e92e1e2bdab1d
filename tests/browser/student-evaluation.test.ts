import { describe, expect, it } from "vitest";
import { onFigure, open, parse, shot, startSite, unfold } from "./student-helpers.js";

startSite();

describe("the student half of #11", () => {
  it("brute force as the notes draw it: a faceted polyline, and the notes' loop losing the knots", async () => {
    const { page, errors, close } = await open();
    await expect(page.locator("#brute-force-panel .panel-body").isHidden()).resolves.toBe(true);
    await unfold(page, "brute-force-panel");
    await page.getByRole("button", { name: "δ = 0.25" }).click();
    const drawn = await onFigure(page, (f) => ({
      polyline: f.layers.polyline,
      n: f.samplesPerSegment,
      svg: f.toSVG(),
    }));
    expect(drawn).toMatchObject({ polyline: true, n: 4 });
    // One path of 4 segments × 4 lines: MoveTo then 16 LineTo.
    const lines = [...drawn.svg.matchAll(/<path d="([^"]*)"/g)].map(
      (m) => (m[1].match(/L/g) ?? []).length,
    );
    expect(lines).toContain(16);
    await shot(page, "brute-force-faceted", ".figure-host");
    for (const method of ["Forward differences", "Brute force (each point on its own)"]) {
      await page.getByLabel("Evaluate by").selectOption({ label: method });
      await expect(page.locator("#loop-facts").textContent()).resolves.toContain("runs 5 times");
    }

    await page.getByRole("button", { name: "δ = 0.05" }).click();
    await page.getByLabel("The notes': t += δ, in floating point").check();
    const facts = (await page.locator("#loop-facts").textContent()) ?? "";
    expect(facts).toContain("runs 20 times");
    expect(facts).toContain("1.0000000000000002");
    expect(facts).toContain("would run 21 times");
    expect(facts).toContain("The library's loop runs 21 times (n = 20)");
    await expect(page.locator("pre code").first().textContent()).resolves.toContain(
      "for (t = 0; t <= 1; t += δ)",
    );
    const overlay = await onFigure(page, (f) =>
      (f.overlay ?? []).map((p) => ({ n: p.points.length / 2, closed: Boolean(p.closed) })),
    );
    // Four segment polylines of 20 points (no t = 1), and a ring at each of the 4 lost knots.
    expect(overlay.filter((p) => !p.closed)).toEqual(Array(4).fill({ n: 20, closed: false }));
    expect(overlay.filter((p) => p.closed)).toHaveLength(4);
    await expect(onFigure(page, (f) => f.layers.polyline)).resolves.toBe(false);
    await shot(page, "brute-force-notes-loop", ".figure-host");
    await shot(page, "brute-force-panel", "#brute-force-panel");
    expect(errors).toEqual([]);
    await close();
  });

  it("forward differences with numbers: start values from a, b, c, d and a table to follow by hand", async () => {
    const { page, errors, close } = await open();
    await page.getByRole("combobox", { name: "Segment" }).selectOption({ label: "Q₄" });
    await unfold(page, "brute-force-panel");
    await unfold(page, "differences-panel");
    await page.getByRole("button", { name: "δ = 0.25" }).click();
    const c = await onFigure(page, (f) => [...(f.curve?.segmentCoefficients(1) ?? [])]);
    const [ax, bx, cx, dx] = c;
    const d = 0.25;
    const cells = async (table: string) =>
      page
        .locator(`${table} tbody tr`)
        .evaluateAll((rows) =>
          rows.map((r) => [...r.querySelectorAll("th, td")].map((c) => c.textContent ?? "")),
        );
    const start = await cells("#differences-start");
    expect(start.map((r) => r[0])).toEqual(["f₀", "Δf₀", "Δ²f₀", "Δ³f"]);
    const expected = [
      dx,
      ax * d ** 3 + bx * d ** 2 + cx * d,
      6 * ax * d ** 3 + 2 * bx * d ** 2,
      6 * ax * d ** 3,
    ];
    for (const [k, row] of start.entries()) expect(parse(row[2])).toBeCloseTo(expected[k], 3);
    // Each row is the row above plus its right-hand neighbour; f ends at the library's Q(1).
    const steps = await cells("#differences-steps");
    expect(steps).toHaveLength(5);
    for (let j = 1; j < steps.length; j++) {
      const [f0, d10, d20] = steps[j - 1].slice(2, 5).map(parse);
      const [f1, d11] = steps[j].slice(2, 4).map(parse);
      expect(f1).toBeCloseTo(f0 + d10, 3);
      expect(d11).toBeCloseTo(d10 + d20, 3);
    }
    for (const row of steps) expect(parse(row[2])).toBeCloseTo(parse(row[5]), 3);
    await expect(page.locator("#differences-panel math").count()).resolves.toBeGreaterThanOrEqual(
      3,
    );
    await shot(page, "differences-panel", "#differences-panel");
    expect(errors).toEqual([]);
    await close();
  });

  it("speed: operations counted per point, and a measurement on request that never blocks the page", async () => {
    const { page, errors, close } = await open();
    await unfold(page, "speed-panel");
    const ops = await page
      .locator("#operation-counts tbody tr")
      .evaluateAll((rows) =>
        rows.map((r) => [...r.querySelectorAll("th, td")].map((c) => c.textContent)),
      );
    expect(ops.map((r) => r.slice(1, 3))).toEqual([
      ["12", "6"],
      ["6", "6"],
      ["0", "6"],
      ["12", "24"],
    ]);
    // Watch the frame gaps while it measures: the page keeps painting.
    await page.evaluate(() => {
      const w = globalThis as unknown as { maxGap: number; last: number };
      w.maxGap = 0;
      w.last = performance.now();
      const tick = (t: number) => {
        w.maxGap = Math.max(w.maxGap, t - w.last);
        w.last = t;
        requestAnimationFrame(tick);
      };
      requestAnimationFrame(tick);
    });
    await page.getByRole("button", { name: "Measure on this device" }).click();
    await expect(page.getByRole("button", { name: "Stop measuring" }).count()).resolves.toBe(1);
    await page.waitForFunction(
      () => /Done/.test(document.querySelector("#speed-status")?.textContent ?? ""),
      null,
      { timeout: 60_000 },
    );
    const rows = page.locator("#speed-chart tbody tr");
    await expect(rows.count()).resolves.toBe(6);
    await expect(page.locator("#speed-chart caption").textContent()).resolves.toMatch(
      /Measured on this device.*1,000,00\d points per method/,
    );
    const widths = await page
      .locator("#speed-chart .bar")
      .evaluateAll((bars) => bars.map((b) => (b as HTMLElement).style.width));
    expect(widths.every((w) => /%$/.test(w))).toBe(true);
    const maxGap = await page.evaluate(() => (globalThis as unknown as { maxGap: number }).maxGap);
    expect(maxGap).toBeLessThan(1500); // one run of a million points at most, on a loaded machine
    await shot(page, "speed-panel", "#speed-panel");
    expect(errors).toEqual([]);
    await close();
  });
});
