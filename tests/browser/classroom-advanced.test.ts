/**
 * Issue 19, the smaller items of the advanced mode: the de Boor panel stops saying "Turn on …"
 * once its layer is on; the weight field refuses what lies outside its range and says the range.
 * Build first: `node scripts/build.mjs`.
 */
import { describe, expect, it } from "vitest";
import { onFigure, openDemo, startClassroomSite } from "./classroom-site.js";

startClassroomSite();

describe("classroom: advanced mode", () => {
  it("the de Boor readout says “Turn on …” only while its layer is off", async () => {
    const { page, errors, close } = await openDemo("#lesson=10");
    const turnOn = page.locator("#advanced-panel").getByText(/Turn on “de Boor construction”/);
    const box = page.getByRole("checkbox", { name: "de Boor construction" });
    await expect(box.isChecked()).resolves.toBe(true);
    await expect(turnOn.count()).resolves.toBe(0);
    await box.uncheck();
    await expect.poll(() => turnOn.count()).toBe(1);
    await box.check();
    await expect.poll(() => turnOn.count()).toBe(0);
    expect(errors).toEqual([]);
    await close();
  });

  it("the weight field refuses 0.05 and 1e9 with the range, and takes 2", async () => {
    const { page, errors, close } = await openDemo("#lesson=10");
    await onFigure(page, (f) => f.select({ kind: "point", index: 1 }));
    const field = page.getByLabel("Weight of P1");
    const weight = () => onFigure(page, (f) => f.spline.weights?.[1]);
    for (const typed of ["0.05", "1e9", "0"]) {
      await field.fill(typed);
      await expect(page.locator("#advanced-panel").textContent()).resolves.toContain(
        "A weight is a number from 0.1 to 100",
      );
      await expect(weight()).resolves.toBeCloseTo(Math.SQRT1_2, 12);
    }
    await field.fill("2");
    await expect.poll(weight).toBe(2);
    expect(errors).toEqual([]);
    await close();
  });
});
