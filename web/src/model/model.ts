/**
 * The shared names and tables of the web layer: every constant and rule that the figure, the
 * element, the embed page and the demo have in common is written here once. Plain data and pure
 * functions: no DOM and no WebAssembly, so it can be read before the core has loaded.
 * @module
 */
import type { SampleMethod, Vec2 } from "../curve/bspline-curve.js";
import type { PointObject, PointTuple } from "../curve/point-input.js";

export type { PointObject, PointTuple, SampleMethod, Vec2 };

// ─── points ─────────────────────────────────────────────────────────────────

/** Type-level tag that keeps world and screen coordinates apart (no runtime value). */
export declare const coordinateSpace: unique symbol;

/**
 * A point (or a vector) in world coordinates: the figure's own pixel coordinates at its design
 * size (x right, y down). A plain `{ x, y }` is a `WorldPoint`; a {@link ScreenPoint} is not.
 * The web layer's one name for a control point; the library's public `Vec2`, `PointTuple` and
 * `PointObject` are its array and read-only forms at the API.
 */
export type WorldPoint = { x: number; y: number; readonly [coordinateSpace]?: "world" };

/**
 * A point (or a vector) in screen coordinates: CSS pixels relative to the canvas' top-left corner.
 * Only the viewport and {@link screenPoint} make these, so they cannot be mixed up with world points.
 */
export type ScreenPoint = {
  readonly x: number;
  readonly y: number;
  readonly [coordinateSpace]: "screen";
};

/** Makes a {@link ScreenPoint} from CSS-pixel coordinates relative to the canvas. */
export function screenPoint(x: number, y: number): ScreenPoint {
  return { x, y } as ScreenPoint;
}

/**
 * An affine map of the plane in the DOMMatrix / canvas convention `[a, b, c, d, e, f]`:
 * x′ = a·x + c·y + e, y′ = b·x + d·y + f.
 */
export type Affine = [a: number, b: number, c: number, d: number, e: number, f: number];

// ─── the figure ─────────────────────────────────────────────────────────────

/** Default design size in world units: `points="[[40,200],…]"` are CSS pixels of a figure this wide. */
export const DESIGN_WIDTH = 640;
export const DESIGN_HEIGHT = 360;

/** Default δ of the samples layer (the notes' 0.05): samplesPerSegment = round(1/δ). */
export const DEFAULT_SAMPLE_STEP = 0.05;

/** Every sample method, in the order the UI lists them (see `BSplineCurve.sample`). */
export const SAMPLE_METHODS: readonly SampleMethod[] = Object.freeze([
  "direct",
  "forward-differences",
]);

/** Whether `value` names a sample method. */
export function isSampleMethod(value: unknown): value is SampleMethod {
  return (SAMPLE_METHODS as readonly unknown[]).includes(value);
}

/**
 * Fewest points that make a curve: 4 open, 3 closed. The core enforces the rule; the web layer
 * needs it before the core has loaded (hints, counts, the lazy element).
 */
export function minimumPoints(closed: boolean): number {
  return closed ? 3 : 4;
}

/** Segments of a curve with `count` points: open n − 3, closed n, and 0 with fewer than {@link minimumPoints}. */
export function segmentCountFor(count: number, closed: boolean): number {
  if (count < minimumPoints(closed)) return 0;
  return closed ? count : count - 3;
}

// ─── layers ─────────────────────────────────────────────────────────────────

/** Which parts of the figure are drawn. */
export interface Layers {
  /** The control polygon P₀P₁…P_m (dashed). */
  polygon: boolean;
  /** The B-spline curve. */
  curve: boolean;
  /** Each segment in its own colour (Okabe–Ito palette); otherwise one colour. */
  segmentColors: boolean;
  /** Point labels P₀…, segment labels Q₃…, knot labels t₃… (with `knots`). */
  labels: boolean;
  /** The knots (segment joins) as small filled circles. */
  knots: boolean;
  /**
   * Convex hulls. The hull of a selected segment is always drawn (selection shows it). With this
   * layer on, also: nothing selected → every segment's hull, faintly; a point selected → the
   * hulls of the segments it affects.
   */
  hulls: boolean;
  /** Dots at the sample step δ computed by the selected method. */
  samples: boolean;
  /** The samples at step δ joined by straight lines (the notes' MoveTo/LineTo): the brute-force picture. */
  polyline: boolean;
  /** Q′(u) and Q″(u) arrows at the current parameter u (scaled ×⅓). */
  derivatives: boolean;
  /** Curvature comb: teeth along the normal, length ∝ κ, and their envelope. */
  comb: boolean;
  /** The Bézier control points of each segment (squares) with their handle lines. */
  bezierPoints: boolean;
  /** The single Bézier curve of degree n − 1 whose control polygon is the whole polygon (dashed). */
  bezierCurve: boolean;
  /** The current point Q(u) as the weighted sum of its four control points. */
  weights: boolean;
  /** de Boor's construction at Q(u): the intermediate polygons, level by level (any degree). */
  deBoor: boolean;
}

/** The name of one layer. */
export type LayerKey = keyof Layers;

/** One row of {@link LAYERS}. */
export interface LayerInfo {
  /** The figure's name (a key of {@link Layers}, a key of the demo's link). */
  readonly key: LayerKey;
  /** The name in the element's `layers="…"` attribute. */
  readonly attribute: string;
  /** The demo's check-box label. */
  readonly label: string;
  /** Shown by default. */
  readonly shown: boolean;
}

/** Every layer, in the order they are documented, listed in the demo and written in its link. */
export const LAYERS: readonly LayerInfo[] = Object.freeze([
  { key: "polygon", attribute: "polygon", label: "Control polygon", shown: true },
  { key: "curve", attribute: "curve", label: "Curve", shown: true },
  { key: "segmentColors", attribute: "segment-colors", label: "Segment colours", shown: true },
  { key: "labels", attribute: "labels", label: "Labels (Pᵢ, Qᵢ, knots)", shown: true },
  { key: "knots", attribute: "knots", label: "Knots", shown: true },
  { key: "hulls", attribute: "hulls", label: "Convex hulls", shown: false },
  { key: "samples", attribute: "samples", label: "Sample points at step δ", shown: false },
  {
    key: "polyline",
    attribute: "sample-polyline",
    label: "Samples joined by lines (MoveTo/LineTo)",
    shown: false,
  },
  {
    key: "derivatives",
    attribute: "derivatives",
    label: "Tangent Q′ and second derivative Q″",
    shown: false,
  },
  { key: "comb", attribute: "comb", label: "Curvature comb", shown: false },
  {
    key: "bezierPoints",
    attribute: "bezier-points",
    label: "Bézier control points of each segment",
    shown: false,
  },
  {
    key: "bezierCurve",
    attribute: "bezier-curve",
    label: "Bézier curve of the same polygon",
    shown: false,
  },
  {
    key: "weights",
    attribute: "weights",
    label: "Q(t) as weighted sum (on the canvas)",
    shown: false,
  },
  { key: "deBoor", attribute: "de-boor", label: "de Boor construction", shown: false },
] satisfies readonly LayerInfo[]);

/** The layer names in table order. */
export const LAYER_KEYS: readonly LayerKey[] = Object.freeze(LAYERS.map((l) => l.key));

function layersWhere(shown: (layer: LayerInfo) => boolean): Readonly<Layers> {
  return Object.freeze(
    Object.fromEntries(LAYERS.map((l) => [l.key, shown(l)])) as unknown as Layers,
  );
}

/** The layers a figure shows unless told otherwise: polygon, curve in segment colours, labels, knots. */
export const DEFAULT_LAYERS: Readonly<Layers> = layersWhere((l) => l.shown);

/** Every layer off (the element's `layers="none"`). */
export const NO_LAYERS: Readonly<Layers> = layersWhere(() => false);

// ─── the blending functions ─────────────────────────────────────────────────

/** One row of {@link BLENDING_FUNCTIONS}. */
export interface BlendingFunctionInfo {
  /** The notes' name, e.g. "Bᵢ₋₃". */
  readonly name: string;
  /** The index of the control point it weights, relative to i: "i−3" … "i". */
  readonly point: string;
  /** Colour-blind-safe colours (Okabe–Ito) on a light and on a dark page. */
  readonly light: string;
  readonly dark: string;
  /** Dash pattern, so the four curves differ without colour too. */
  readonly dash: readonly number[];
}

/** The four uniform cubic blending functions B_{i−3}(t) … B_i(t), in the order `blendingFunctions` returns them. */
export const BLENDING_FUNCTIONS: readonly BlendingFunctionInfo[] = Object.freeze([
  { name: "Bᵢ₋₃", point: "i−3", light: "#0072B2", dark: "#56B4E9", dash: [] },
  { name: "Bᵢ₋₂", point: "i−2", light: "#D55E00", dark: "#E69F00", dash: [6, 3] },
  { name: "Bᵢ₋₁", point: "i−1", light: "#009E73", dark: "#009E73", dash: [2, 3] },
  { name: "Bᵢ", point: "i", light: "#CC79A7", dark: "#CC79A7", dash: [8, 3, 2, 3] },
]);

// ─── notation ───────────────────────────────────────────────────────────────

const SUBSCRIPT_DIGITS = "₀₁₂₃₄₅₆₇₈₉";

/** An integer in Unicode subscript digits: 12 → "₁₂", −1 → "₋₁" (the fraction is dropped). */
export function subscript(n: number): string {
  let out = "";
  for (const c of String(Math.trunc(n)))
    out += c === "-" ? "₋" : (SUBSCRIPT_DIGITS[Number(c)] ?? c);
  return out;
}
