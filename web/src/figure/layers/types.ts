/**
 * What the layers draw: the figure state handed to every layer ({@link RenderState}) and the
 * pointer feedback in it. Below the renderer (`render.ts`, which lists the layers) so that the
 * layers need nothing from above them.
 * @module
 */
import type { BSplineCurve } from "../../curve/bspline-curve.js";
import type { Translator } from "../../i18n/index.js";
import type { Layers, SampleMethod, WorldPoint } from "../../model/model.js";
import type { SplineSettings } from "../spline.js";
import type { OverlayPath, Selection } from "../types.js";
import type { Viewport } from "../viewport.js";

/** Transient pointer feedback. */
export type Hover =
  | { kind: "insert"; at: WorldPoint; index: number }
  | { kind: "segment"; index: number }
  | { kind: "point"; index: number }
  /** Over the current point Q(u), which can be dragged along the curve. */
  | { kind: "parameter" }
  | null;

/** What a moved point touches: the point and the (≤ 4) segments it shapes. */
export interface Hot {
  point?: number;
  segments: ReadonlySet<number>;
}

/**
 * Part of a figure, for drawing a big figure in two passes: `static` is everything the hot
 * point does not touch, without the current point and the pointer feedback (drawn once and
 * kept as a bitmap); `dynamic` is the rest, drawn over that bitmap each frame.
 */
export type RenderPart = { kind: "static"; hot: Hot } | { kind: "dynamic"; hot: Hot };

/** Everything the renderer (`renderFigure` in render.ts) draws. */
export interface RenderState {
  viewport: Viewport;
  points: readonly WorldPoint[];
  closed: boolean;
  /** The live curve, or undefined while there are too few points. */
  curve?: BSplineCurve;
  /** Degree, knots, weights, interpolation (absent: the notes' uniform cubic curve). */
  spline?: SplineSettings;
  /** Levels of the de Boor construction drawn (default all). */
  deBoorLevels?: number;
  layers: Layers;
  selection: Selection;
  /** The figure's parameter s ∈ [0, segmentCount] (derivatives, weights, de Boor layers): the
   * curve's u for the uniform cubic curve, else mapped span by span (`spans.ts`). */
  parameter: number;
  samplesPerSegment: number;
  sampleMethod: SampleMethod;
  hover?: Hover;
  /** Text drawn at the top left (the too-few-points hint in exports). */
  hint?: string;
  /** The host's extra paths (world coordinates), drawn above the curve; colours as given or theme names. */
  overlay?: readonly OverlayPath[] | null;
  /** The language of the text drawn (numbers, the hint); English if absent. */
  t?: Translator;
  /** No background fill (a transparent export). */
  transparent?: boolean;
  /** Draw only this part (default: the whole figure). */
  part?: RenderPart;
}
