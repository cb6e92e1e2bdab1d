/**
 * Issue 19: axe finds no serious violation in lesson 3 (the derivation and matrix panels open).
 * Build first: `node scripts/build.mjs`.
 */
import { describe, expect, it } from "vitest";
import { openDemo, slide, startClassroomSite } from "./classroom-site.js";
import { axeViolations } from "./harness.js";

startClassroomSite();

describe("classroom: accessibility", () => {
  it("lesson 3 has no serious axe violation", async () => {
    const { page, errors, close } = await openDemo("#lesson=3");
    await expect(page.locator("#derivation-body input[type=range]").count()).resolves.toBe(2);
    expect(await axeViolations(page, { seriousOnly: true })).toEqual([]);
    // And with what a student does there: d shifted, the knot's weights shown, the hints open.
    await slide(page, "#derivation-shift-x", 40);
    await page.locator("#derivation-body input[type=checkbox]").check();
    for (const hint of await page.getByRole("button", { name: "Hint" }).all()) await hint.click();
    expect(await axeViolations(page, { seriousOnly: true })).toEqual([]);
    expect(errors).toEqual([]);
    await close();
  });
});
