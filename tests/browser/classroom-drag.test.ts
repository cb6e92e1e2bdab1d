/**
 * Issue 19, lesson 8: releasing a drag of one of the selected segment's points keeps the segment
 * selected (its hull stays). Build first: `node scripts/build.mjs`.
 */
import { describe, expect, it } from "vitest";
import { onFigure, openDemo, startClassroomSite } from "./classroom-site.js";
import { handle } from "./harness.js";

startClassroomSite();

describe("classroom: dragging", () => {
  it("lesson 8: a drag of a point of the selected segment leaves the segment selected", async () => {
    const { page, errors, close } = await openDemo("#lesson=8");
    await expect(onFigure(page, (f) => f.selection)).resolves.toEqual({
      kind: "segment",
      index: 2,
    });
    const before = await onFigure(page, (f) => ({ ...f.points[3] }));
    const box = await handle(page, 3).boundingBox();
    if (!box) throw new Error("no handle");
    const x = box.x + box.width / 2;
    const y = box.y + box.height / 2;
    await page.mouse.move(x, y);
    await page.mouse.down();
    await page.mouse.move(x + 20, y - 30, { steps: 5 });
    await page.mouse.up();
    await expect.poll(() => onFigure(page, (f) => f.points[3].x)).not.toBe(before.x);
    await expect(onFigure(page, (f) => f.selection)).resolves.toEqual({
      kind: "segment",
      index: 2,
    });
    expect(errors).toEqual([]);
    await close();
  });
});
