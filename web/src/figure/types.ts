/**
 * The vocabulary of the figure layer: coordinates, layers, selection and options.
 * @module
 */

/** Type-level tag that keeps world and screen coordinates apart (no runtime value). */
export declare const coordinateSpace: unique symbol;

/**
 * A point in world coordinates: the figure's own pixel coordinates at its design size
 * (x right, y down). A plain `{ x, y }` is a `WorldPoint`; a {@link ScreenPoint} is not.
 */
export type WorldPoint = { x: number; y: number; readonly [coordinateSpace]?: "world" };

/**
 * A point in screen coordinates: CSS pixels relative to the canvas' top-left corner.
 * Only {@link Viewport} makes these (or {@link screenPoint}), so they cannot be mixed up with world points.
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
}

/** The layers shown by default: polygon, curve in segment colours, labels, knots. */
export const DEFAULT_LAYERS: Readonly<Layers> = Object.freeze({
  polygon: true,
  curve: true,
  segmentColors: true,
  labels: true,
  knots: true,
  hulls: false,
  samples: false,
  derivatives: false,
  comb: false,
  bezierPoints: false,
  bezierCurve: false,
  weights: false,
});

/** What is selected: a control point, a segment (0-based, the notes' Q_{index+3}) or nothing. */
export type Selection =
  | { kind: "point"; index: number }
  | { kind: "segment"; index: number }
  | null;

/** How samples are computed (see `BSplineCurve.sample`). */
export type FigureSampleMethod = "direct" | "forward-differences";

/** Options of the `Figure` constructor. */
export interface FigureOptions {
  /** Design width in world units (default 640). The canvas scales uniformly to the host's width. */
  width?: number;
  /** Design height in world units (default 360). */
  height?: number;
  /** Initial control points (world coordinates). */
  points?: WorldPoint[] | [number, number][];
  /** Closed curve (default false). */
  closed?: boolean;
  /** Layers to show, merged over {@link DEFAULT_LAYERS}. */
  layers?: Partial<Layers>;
  /** No editing: handles stay focusable and named, but nothing moves, appends or deletes. */
  readOnly?: boolean;
  /** δ of the samples layer (default 0.05, as in the notes): samplesPerSegment = round(1/δ). */
  sampleStep?: number;
  /** Method of the samples layer (default "direct"). */
  sampleMethod?: FigureSampleMethod;
  /** Accessible name of the figure region (default "B-spline figure"). */
  label?: string;
}

/** Payload of the `edit` event. */
export interface EditDetail {
  points: WorldPoint[];
  closed: boolean;
  /** "append" | "insert" | "move" | "delete" | "triplicate" | "clamp" | "transform" | "set" | "closed" | "undo" | "redo", or the label of a `Figure.batch` */
  kind: string;
}

/**
 * One extra path drawn by the figure's renderer above the curve (so SVG/PNG exports include it),
 * set with `Figure.setOverlay`, e.g. a dashed ghost of the transformed original curve.
 */
export interface OverlayPath {
  /** Interleaved world coordinates x₀, y₀, x₁, y₁, … (at least 2 points to draw a line). */
  points: Float64Array;
  /** Join the last point to the first. */
  closed?: boolean;
  /** Dash pattern in CSS px (canvas `setLineDash`); solid if absent. */
  dash?: number[];
  /** Line width in CSS px (default 2). */
  width?: number;
  /**
   * A CSS colour ("#c00", "rgb(…)") or a custom property name ("--bspline-accent",
   * "--my-ghost"): theme names map to the figure's theme, others are read from the figure's
   * computed style. Default: the accent colour.
   */
  color?: string;
  /** Text placed next to the path (skipped where it would collide with other labels). */
  label?: string;
}

/** Options of `Figure.showMessage`. */
export interface MessageOptions {
  /** Stays until `clearMessage()` (or another sticky message); transient messages show over it and then give way to it again. */
  sticky?: boolean;
}
