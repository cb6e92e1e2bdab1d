/**
 * Affine maps of the plane for the affine-invariance demo, in the DOMMatrix / canvas convention
 * `[a, b, c, d, e, f]`: x′ = a·x + c·y + e, y′ = b·x + d·y + f. This transforms *points*; it is not
 * curve maths (the curves on both sides of the comparison come from the wasm core).
 * @module
 */

import type { Affine } from "../../model/model.js";

export interface AffineControls {
  /** Rotation in degrees (y is down, so positive turns clockwise on screen). */
  rotate: number;
  scaleX: number;
  scaleY: number;
  /** Horizontal shear factor: x′ = x + shear·y. */
  shear: number;
}

export const IDENTITY: Affine = [1, 0, 0, 1, 0, 0];
export const NEUTRAL_CONTROLS: AffineControls = { rotate: 0, scaleX: 1, scaleY: 1, shear: 0 };

/** m1 · m2 (apply m2 first). */
export function multiply(m1: Affine, m2: Affine): Affine {
  const [a1, b1, c1, d1, e1, f1] = m1;
  const [a2, b2, c2, d2, e2, f2] = m2;
  return [
    a1 * a2 + c1 * b2,
    b1 * a2 + d1 * b2,
    a1 * c2 + c1 * d2,
    b1 * c2 + d1 * d2,
    a1 * e2 + c1 * f2 + e1,
    b1 * e2 + d1 * f2 + f1,
  ];
}

/** rotate · shear · scale, about `center`. */
export function composeAffine(c: AffineControls, center: { x: number; y: number }): Affine {
  const th = (c.rotate * Math.PI) / 180;
  const cos = Math.cos(th);
  const sin = Math.sin(th);
  const rotation: Affine = [cos, sin, -sin, cos, 0, 0];
  const shear: Affine = [1, 0, c.shear, 1, 0, 0];
  const scale: Affine = [c.scaleX, 0, 0, c.scaleY, 0, 0];
  const to: Affine = [1, 0, 0, 1, center.x, center.y];
  const from: Affine = [1, 0, 0, 1, -center.x, -center.y];
  return multiply(to, multiply(rotation, multiply(shear, multiply(scale, from))));
}

export function applyAffine(m: Affine, x: number, y: number): [number, number] {
  return [m[0] * x + m[2] * y + m[4], m[1] * x + m[3] * y + m[5]];
}

/** Applies `m` to interleaved `[x0, y0, …]`. */
export function applyAffineFlat(m: Affine, flat: ArrayLike<number>): Float64Array {
  const out = new Float64Array(flat.length);
  for (let i = 0; i + 1 < flat.length; i += 2) {
    const [x, y] = applyAffine(m, flat[i], flat[i + 1]);
    out[i] = x;
    out[i + 1] = y;
  }
  return out;
}

/** Largest distance between corresponding points of two interleaved lists of equal length. */
export function maxDeviation(a: ArrayLike<number>, b: ArrayLike<number>): number {
  if (a.length !== b.length) throw new RangeError(`lengths differ: ${a.length} vs ${b.length}`);
  let max = 0;
  for (let i = 0; i + 1 < a.length; i += 2) {
    max = Math.max(max, Math.hypot(a[i] - b[i], a[i + 1] - b[i + 1]));
  }
  return max;
}

export function isIdentity(c: AffineControls): boolean {
  return c.rotate === 0 && c.scaleX === 1 && c.scaleY === 1 && c.shear === 0;
}
