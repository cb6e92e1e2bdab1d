/**
 * Affine invariance: transform the control points, build the curve of the transformed points (wasm)
 * and compare it with the transformed samples of the original curve (a dashed ghost). The maximum
 * deviation is rounding noise. While the map is not the identity the demo previews both on the main
 * figure ({@link affineOverlay}); "Apply" hands the map to the figure (one undoable edit).
 * @module
 */

import type { OverlayPath } from "../figure/index.js";
import { BSplineCurve } from "../index.js";
import type { WorldPoint } from "../model.js";
import {
  type Affine,
  type AffineControls,
  applyAffineFlat,
  composeAffine,
  maxDeviation,
} from "./affine.js";

export const AFFINE_SAMPLES_PER_SEGMENT = 16;

export interface AffineComparison {
  matrix: Affine;
  /** Control points after the map, interleaved. */
  transformedPoints: Float64Array;
  /** Samples of the curve of the transformed points. */
  curveOfTransformed: Float64Array;
  /** The original curve's samples, transformed. */
  transformedCurve: Float64Array;
  original: Float64Array;
  deviation: number;
}

export function centroid(points: readonly WorldPoint[]): WorldPoint {
  if (points.length === 0) return { x: 0, y: 0 };
  let x = 0;
  let y = 0;
  for (const p of points) {
    x += p.x;
    y += p.y;
  }
  return { x: x / points.length, y: y / points.length };
}

/** Needs the wasm core. Returns undefined when there are too few points for a curve. */
export function compareAffine(
  points: readonly WorldPoint[],
  closed: boolean,
  controls: AffineControls,
): AffineComparison | undefined {
  if (points.length < (closed ? 3 : 4)) return undefined;
  const matrix = composeAffine(controls, centroid(points));
  const flat = new Float64Array(points.flatMap((p) => [p.x, p.y]));
  const transformedPoints = applyAffineFlat(matrix, flat);
  const a = new BSplineCurve(flat, { closed });
  const b = new BSplineCurve(transformedPoints, { closed });
  try {
    const original = a.sample(AFFINE_SAMPLES_PER_SEGMENT);
    const transformedCurve = applyAffineFlat(matrix, original);
    const curveOfTransformed = b.sample(AFFINE_SAMPLES_PER_SEGMENT);
    return {
      matrix,
      transformedPoints,
      curveOfTransformed,
      transformedCurve,
      original,
      deviation: maxDeviation(curveOfTransformed, transformedCurve),
    };
  } finally {
    a.free();
    b.free();
  }
}

/**
 * The preview drawn on the main figure while the affine controls are not the identity (with
 * `Figure.setOverlay`): the transformed control polygon (thin), the curve of the transformed points
 * (wide, translucent-looking hull colour) and, dashed on top of it, the original curve's samples
 * transformed. Where the two agree the dashes run along the middle of the wide line.
 */
export function affineOverlay(cmp: AffineComparison, closed: boolean): OverlayPath[] {
  return [
    { points: cmp.transformedPoints, closed, color: "--bspline-polygon", width: 1 },
    { points: cmp.curveOfTransformed, color: "--bspline-hull", width: 6 },
    {
      points: cmp.transformedCurve,
      color: "--bspline-accent",
      width: 2,
      dash: [6, 5],
      label: "moved curve = curve of the moved points",
    },
  ];
}
