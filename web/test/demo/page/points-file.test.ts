import { describe, expect, it } from "vitest";
import { parsePointsJSON, pointsToJSON } from "../../../src/demo/page/points-file.js";

describe("points JSON", () => {
  it("round-trips export → import", () => {
    const pts = [
      { x: 10, y: 20 },
      { x: 30.123, y: 40 },
    ];
    const r = parsePointsJSON(pointsToJSON(pts, true));
    expect(r).toEqual({
      ok: true,
      value: {
        points: [
          { x: 10, y: 20 },
          { x: 30.12, y: 40 },
        ],
        closed: true,
      },
    });
  });

  it("accepts bare arrays of pairs and of {x, y}", () => {
    expect(parsePointsJSON("[[1,2],[3,4]]")).toEqual({
      ok: true,
      value: {
        points: [
          { x: 1, y: 2 },
          { x: 3, y: 4 },
        ],
      },
    });
    expect(parsePointsJSON('[{"x":1,"y":2}]')).toEqual({
      ok: true,
      value: { points: [{ x: 1, y: 2 }] },
    });
  });

  it.each([
    ["{not json", /not valid JSON/],
    ['"hello"', /expected an array/],
    ['{"points": 3}', /must be an array/],
    ["[[1,2],[3]]", /point 1 must have exactly 2/],
    ['[[1,"2"]]', /point 0 has a non-number/],
    ["[[1,2],[1e999,0]]", /point 1 has a non-finite/],
    ["[[1,2],[1e7,0]]", /point 1 is out of range/],
    ['{"points": [], "closed": "yes"}', /"closed" must be/],
    ["[5]", /point 0 must be/],
  ])("reports %s", (text, message) => {
    const r = parsePointsJSON(text);
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.error).toMatch(message);
  });
});
