import { describe, expect, it } from "vitest";
import {
  handle,
  onFigure,
  open,
  pointCount,
  SEVEN,
  spline,
  startSite,
} from "./advanced-helpers.js";

startSite();

describe("advanced mode", () => {
  it("keeps degree, knots, weights and the mode in the link and across a reload", async () => {
    const { page, errors, close } = await open();
    await page.getByRole("combobox", { name: "Degree" }).selectOption("2");
    await page.getByRole("button", { name: "Clamped" }).click();
    await handle(page, 2).click();
    await page.getByRole("spinbutton", { name: "Weight of P2" }).fill("0.7071067811865476");
    await expect
      .poll(() => page.evaluate(() => location.hash))
      .toMatch(/&deg=2&k=0,0,0,1,2,3,4,5,5,5&w=1,1,0\.7071067811865476,1/);
    const saved = await spline(page);
    await page.reload();
    await page.waitForSelector("html[data-ready='true']");
    await expect(spline(page)).resolves.toEqual(saved);
    await expect(page.getByRole("checkbox", { name: "Advanced mode" }).isChecked()).resolves.toBe(
      true,
    );
    await page.getByRole("checkbox", { name: "Interpolate the points" }).check();
    await expect.poll(() => page.evaluate(() => location.hash)).toMatch(/&ip=1/);
    await page.reload();
    await page.waitForSelector("html[data-ready='true']");
    await expect(spline(page).then((s) => s.interpolate)).resolves.toBe(true);
    expect(errors).toEqual([]);
    await close();
  });

  it("a link with bad fields opens with the rest, and says what it ignored", async () => {
    for (const [hash, why] of [
      [
        `#${SEVEN}&a=1&deg=9`,
        /Ignored from the link or the saved session: the degree \(an integer from 1 to 7, got "9"\)/,
      ],
      [`#${SEVEN}&a=1&deg=2&k=0,0,x`, /Ignored from the link or the saved session: the knots/],
      [`#${SEVEN}&a=1&w=1,0,1,1,1,1,1`, /the weights \(a list of positive numbers\)/],
      [
        `#${SEVEN}&a=1&deg=2&k=0,1,2`,
        /degree, knots and weights \(knots must have n \+ degree \+ 1 = 10/,
      ],
    ] as const) {
      const { page, errors, close } = await open(hash);
      await expect(page.locator("#message").textContent(), hash).resolves.toMatch(why);
      await expect(pointCount(page)).resolves.toBe(7);
      await expect(onFigure(page, (f) => f.segmentCount)).resolves.toBeGreaterThan(0);
      expect(errors).toEqual([]);
      await close();
    }
  });

  it("imports degree, knots and weights from JSON, and ignores a bad field visibly", async () => {
    const { page, errors, close } = await open();
    const text = page.getByLabel("…or paste JSON");
    const points = [
      [40, 300],
      [120, 60],
      [240, 300],
      [360, 60],
      [480, 300],
    ];
    await text.fill(
      JSON.stringify({
        points,
        degree: 2,
        knots: [0, 0, 0, 1, 2, 3, 3, 3],
        weights: [1, 2, 1, 2, 1],
      }),
    );
    await page.getByRole("button", { name: "Import pasted JSON" }).click();
    await expect
      .poll(() => spline(page))
      .toEqual({
        degree: 2,
        knots: [0, 0, 0, 1, 2, 3, 3, 3],
        weights: [1, 2, 1, 2, 1],
        interpolate: false,
      });
    await text.fill(JSON.stringify({ points, degree: 2, weights: [1, -1, 1, 1, 1] }));
    await page.getByRole("button", { name: "Import pasted JSON" }).click();
    await expect(page.locator("#io-message").textContent()).resolves.toMatch(
      /Ignored: the weights/,
    );
    await expect(spline(page)).resolves.toMatchObject({ degree: 2, weights: null });
    expect(errors).toEqual([]);
    await close();
  });
});
