/**
 * Independent references for cross-checking the library from tests: Cox–de Boor evaluation of a
 * uniform cubic B-spline (no basis matrix involved) and a recorder of d3-shape's `curveBasis*`
 * output (the Bézier form of uniform cubic B-splines, written by d3's authors, not by us).
 */
import { curveBasisClosed, curveBasisOpen, line } from "d3-shape";

type P = [number, number];

/**
 * de Boor's algorithm on the uniform knot vector t_j = j. Open: points P_0..P_{n-1}, u ∈ [0, n − 3]
 * corresponds to the notes' t ∈ [t_3, t_n]. Closed: indices wrap mod n, u ∈ [0, n].
 */
export function deBoor(points: readonly P[], closed: boolean, u: number): P {
  const n = points.length;
  const segments = closed ? n : n - 3;
  const k = Math.min(Math.floor(u), segments - 1);
  // Knot span [t_{k+3}, t_{k+4}] in the notes' numbering; local control points P_k..P_{k+3}.
  const x = k + 3 + (u - k); // parameter on the knot line where t_j = j
  const d: P[] = [0, 1, 2, 3].map((j) => {
    const p = points[(k + j) % n];
    return [p[0], p[1]];
  });
  const span = k + 3;
  for (let r = 1; r <= 3; r++) {
    for (let j = 3; j >= r; j--) {
      // alpha = (x − t_{j+s−3}) / (t_{j+1+s−r} − t_{j+s−3}) with s = span and t_i = i.
      const alpha = (x - (span - 3 + j)) / (4 - r);
      d[j] = [
        (1 - alpha) * d[j - 1][0] + alpha * d[j][0],
        (1 - alpha) * d[j - 1][1] + alpha * d[j][1],
      ];
    }
  }
  return d[3];
}

export interface BezierRecording {
  start: P;
  /** each cubic as [c1, c2, end] */
  cubics: [P, P, P][];
}

/** Runs d3-shape's curveBasisOpen (open) or curveBasisClosed (closed) and records the path. */
export function d3BasisBezier(points: readonly P[], closed: boolean): BezierRecording {
  const recording: BezierRecording = { start: [Number.NaN, Number.NaN], cubics: [] };
  const context = {
    moveTo(x: number, y: number) {
      recording.start = [x, y];
    },
    lineTo(x: number, y: number) {
      throw new Error(`unexpected lineTo(${x}, ${y}) from d3`);
    },
    bezierCurveTo(x1: number, y1: number, x2: number, y2: number, x: number, y: number) {
      recording.cubics.push([
        [x1, y1],
        [x2, y2],
        [x, y],
      ]);
    },
    closePath() {},
    quadraticCurveTo() {},
    arc() {},
    arcTo() {},
    rect() {},
  };
  line<P>()
    .curve(closed ? curveBasisClosed : curveBasisOpen)
    .context(context as unknown as CanvasRenderingContext2D)(points as P[]);
  return recording;
}

/** A small seeded generator so that failures can be replayed (seed printed in messages). */
export function mulberry32(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** Random curves including awkward ones: huge offsets, tiny scales, repeated points. */
export function randomCurve(
  random: () => number,
  kind: "plain" | "huge" | "tiny" | "repeated",
): P[] {
  const n = 4 + Math.floor(random() * 9);
  const offset = kind === "huge" ? 1e9 * (random() < 0.5 ? -1 : 1) : 0;
  const scale = kind === "tiny" ? 1e-9 : kind === "huge" ? 1e3 : 100;
  const points: P[] = [];
  for (let i = 0; i < n; i++) {
    if (kind === "repeated" && i > 0 && random() < 0.4) {
      points.push([...points[i - 1]] as P);
    } else {
      points.push([offset + (random() - 0.5) * scale, offset + (random() - 0.5) * scale]);
    }
  }
  return points;
}

/** |a − b| within `rel` of the magnitude of the inputs (plus an absolute floor). */
export function close(a: number, b: number, magnitude: number, rel = 1e-12): boolean {
  return Math.abs(a - b) <= rel * Math.max(1e-300, magnitude);
}

/** `max(1, max |coordinate|)`: the scale that turns a relative tolerance into an absolute one. */
export function magnitude(points: readonly P[]): number {
  return Math.max(1, ...points.flatMap((p) => [Math.abs(p[0]), Math.abs(p[1])]));
}
