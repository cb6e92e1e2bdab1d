import { beforeAll, describe, expect, it } from "vitest";
import { blendingTable } from "../../src/curve/blending-table.js";
import { init } from "../../src/node.js";

beforeAll(() => init());

describe("blendingTable", () => {
  it("the sampled blending functions are a partition of unity with the corrected B_{i−1}", () => {
    const v = blendingTable(10);
    expect(v).toHaveLength(4);
    for (let j = 0; j <= 10; j++) {
      expect(v[0][j] + v[1][j] + v[2][j] + v[3][j]).toBeCloseTo(1, 12);
      const t = j / 10;
      expect(v[2][j]).toBeCloseTo((-3 * t ** 3 + 3 * t ** 2 + 3 * t + 1) / 6, 12);
    }
    expect(blendingTable(10)).toBe(v);
  });
});
