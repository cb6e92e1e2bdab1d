// Shared by the lesson tests (web/test/lessons.test.ts, web/test/demo/lessons.test.ts): a lesson's
// canvas fits the 640 × 360 design size and its selection and cursor exist on its curve.
import { expect } from "vitest";
import type { Selection } from "../../src/figure/index.js";
import { BSplineCurve } from "../../src/node.js";

export interface Canvas {
  points: readonly (readonly [number, number])[];
  closed: boolean;
  selection?: Selection;
  parameter?: number;
  /** Degree, knots, weights of a lesson beyond the notes (#9). */
  spline?: {
    readonly degree: number;
    readonly knots: readonly number[] | null;
    readonly weights: readonly number[] | null;
  };
}

/** Checks `canvas` (wasm must be initialised); returns its segment count. */
export function expectValidCanvas(canvas: Canvas, name: string): number {
  const { points, closed, selection, parameter, spline } = canvas;
  for (const [x, y] of points) {
    expect(x >= 0 && x <= 640 && y >= 0 && y <= 360, `${name}: (${x}, ${y})`).toBe(true);
  }
  const curve = new BSplineCurve(
    points.map(([x, y]): [number, number] => [x, y]),
    spline
      ? {
          closed,
          degree: spline.degree,
          knots: spline.knots ?? undefined,
          weights: spline.weights ?? undefined,
        }
      : { closed },
  );
  try {
    const segments = curve.segmentCount;
    expect(segments, name).toBeGreaterThan(0);
    if (selection?.kind === "point") expect(selection.index, name).toBeLessThan(points.length);
    if (selection?.kind === "segment") expect(selection.index, name).toBeLessThan(segments);
    if (parameter !== undefined) expect(parameter, name).toBeLessThanOrEqual(segments);
    return segments;
  } finally {
    curve.free();
  }
}
