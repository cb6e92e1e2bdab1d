/**
 * The vocabulary of the figure layer: coordinates, layers, selection and options.
 * @module
 */

import type { Layers, SampleMethod, WorldPoint } from "../model/model.js";

/** What is selected: a control point, a segment (0-based, the notes' Q_{index+3}) or nothing. */
export type Selection =
  | { kind: "point"; index: number }
  | { kind: "segment"; index: number }
  | null;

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
  sampleMethod?: SampleMethod;
  /** Accessible name of the figure region (default "B-spline figure", in the figure's language). */
  label?: string;
  /** Language of the figure's text, a BCP 47 tag (default and fallback "en"; see `Figure.locale`). */
  locale?: string;
  /** Degree, knots, weights or interpolation (default: the notes' uniform cubic curve); see
   * `Figure.setSpline`. Settings the core rejects fall back to the default, with a message. */
  spline?: SplineOptions | null;
  /**
   * What editing may build (default: what the library accepts). An edit past a limit is refused
   * with a message in the figure and changes nothing; a drag stops at the coordinate limit. Hosts
   * that save figures set these to what they can save, so that what a user builds is restored.
   */
  limits?: FigureLimits;
}

/** See {@link FigureOptions.limits}. */
export interface FigureLimits {
  /** The most control points an edit may leave (a positive integer). */
  points?: number;
  /** The largest |x| and |y| an edit may leave (a positive number). */
  coordinate?: number;
}

/** The curve's settings as hosts give and get them (see `spline.ts`). */
export interface SplineOptions {
  degree?: number;
  knots?: ArrayLike<number> | null;
  weights?: ArrayLike<number> | null;
  interpolate?: boolean;
}

/** Payload of the `edit` event. */
export interface EditDetail {
  points: WorldPoint[];
  closed: boolean;
  /** Degree, knots, weights, interpolation after the edit (a copy). */
  spline: {
    degree: number;
    knots: number[] | null;
    weights: number[] | null;
    interpolate: boolean;
  };
  /** "append" | "insert" | "move" | "delete" | "triplicate" | "clamp" | "transform" | "set" | "closed" | "spline" | "insert-knot" | "undo" | "redo", or the label of a `Figure.batch` */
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
