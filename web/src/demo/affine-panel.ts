/**
 * Affine invariance: transform the control points, build the curve of the transformed points (wasm)
 * and compare it with the transformed samples of the original curve (a dashed ghost). The maximum
 * deviation is rounding noise. "Apply" hands the map to the figure (one undoable edit).
 * @module
 */
import { BSplineCurve } from "../index.js";
import {
  type Affine,
  type AffineControls,
  applyAffineFlat,
  composeAffine,
  maxDeviation,
} from "./affine.js";
import type { DemoPoint } from "./state.js";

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

export function centroid(points: readonly DemoPoint[]): DemoPoint {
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
  points: readonly DemoPoint[],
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

export interface PreviewColours {
  background: string;
  original: string;
  polygon: string;
  curve: string;
  ghost: string;
}

/** Draws the comparison into a canvas showing the world box [0, width] × [0, height]. */
export function drawAffinePreview(
  canvas: HTMLCanvasElement,
  cmp: AffineComparison | undefined,
  world: { width: number; height: number },
  colours: PreviewColours,
): void {
  const cssW = Math.max(160, Math.round(canvas.clientWidth || 320));
  const cssH = Math.round((cssW * world.height) / world.width);
  const dpr = globalThis.devicePixelRatio || 1;
  canvas.width = Math.round(cssW * dpr);
  canvas.height = Math.round(cssH * dpr);
  const ctx = canvas.getContext("2d");
  if (!ctx) return;
  const s = cssW / world.width;
  ctx.setTransform(dpr * s, 0, 0, dpr * s, 0, 0);
  ctx.fillStyle = colours.background;
  ctx.fillRect(0, 0, world.width, world.height);
  if (!cmp) return;
  const path = (flat: ArrayLike<number>) => {
    ctx.beginPath();
    for (let i = 0; i + 1 < flat.length; i += 2) {
      if (i === 0) ctx.moveTo(flat[i], flat[i + 1]);
      else ctx.lineTo(flat[i], flat[i + 1]);
    }
  };
  const px = 1 / s;
  ctx.lineWidth = 1.5 * px;
  ctx.strokeStyle = colours.original;
  ctx.setLineDash([]);
  path(cmp.original);
  ctx.stroke();
  ctx.strokeStyle = colours.polygon;
  ctx.lineWidth = 1 * px;
  path(cmp.transformedPoints);
  ctx.stroke();
  ctx.fillStyle = colours.polygon;
  for (let i = 0; i + 1 < cmp.transformedPoints.length; i += 2) {
    ctx.beginPath();
    ctx.arc(cmp.transformedPoints[i], cmp.transformedPoints[i + 1], 3 * px, 0, 2 * Math.PI);
    ctx.fill();
  }
  ctx.strokeStyle = colours.curve;
  ctx.lineWidth = 5 * px;
  path(cmp.curveOfTransformed);
  ctx.stroke();
  ctx.strokeStyle = colours.ghost;
  ctx.lineWidth = 2 * px;
  ctx.setLineDash([6 * px, 5 * px]);
  path(cmp.transformedCurve);
  ctx.stroke();
  ctx.setLineDash([]);
}
