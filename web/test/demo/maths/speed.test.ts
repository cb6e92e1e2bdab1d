// The in-page speed measurement: every case runs, yields to the page before each run (so the
// page is never blocked for more than one run) and can be stopped.
import { beforeAll, describe, expect, it } from "vitest";
import {
  measureSpeed,
  RUNS,
  SPEED_CASES,
  samplesPerSegmentFor,
} from "../../../src/demo/maths/speed.js";
import { BSplineCurve, init } from "../../../src/node.js";

beforeAll(() => init());

const POINTS: [number, number][] = [
  [0, 0],
  [10, 20],
  [30, 20],
  [40, 0],
  [60, 10],
];

describe("speed measurement", () => {
  it("asks for about a million points", () => {
    expect(samplesPerSegmentFor(4)).toBe(250_000);
    expect(4 * samplesPerSegmentFor(4) + 1).toBeGreaterThanOrEqual(1_000_000);
    expect(samplesPerSegmentFor(0)).toBeGreaterThan(0);
  });

  it("runs every case, yielding before every run", async () => {
    const curve = new BSplineCurve(POINTS);
    let yields = 0;
    let clock = 0;
    const progress: number[] = [];
    const results = await measureSpeed(
      curve,
      {
        now: () => (clock += 1),
        yieldToPage: async () => {
          yields++;
        },
        progress: (done) => progress.push(done),
      },
      SPEED_CASES,
      1000,
    );
    expect(results.map((r) => r.case.id)).toEqual(SPEED_CASES.map((c) => c.id));
    expect(yields).toBe(SPEED_CASES.length * (RUNS + 1));
    expect(progress).toEqual(SPEED_CASES.map((_, i) => i + 1));
    for (const r of results) {
      expect(r.points).toBe(2 * samplesPerSegmentFor(2, 1000) + 1);
      expect(r.milliseconds).toBe(1);
    }
    curve.free();
  });

  it("stops at the next yield when cancelled", async () => {
    const curve = new BSplineCurve(POINTS);
    let runs = 0;
    const results = await measureSpeed(
      curve,
      {
        now: () => 0,
        yieldToPage: async () => {
          runs++;
        },
        cancelled: () => runs > RUNS + 2,
      },
      SPEED_CASES,
      1000,
    );
    expect(results).toHaveLength(1);
    curve.free();
  });
});
