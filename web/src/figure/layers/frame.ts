/**
 * What one draw of the figure knows: the render state plus everything derived from it that more
 * than one layer needs (the selection's emphasis, the Bézier form, the current point Q(u), the
 * points on screen), each computed at most once per frame.
 * @module
 */
import type { BSplineCurve } from "../../curve/bspline-curve.js";
import type { Layers, ScreenPoint, WorldPoint } from "../../model/model.js";
import type { DrawingContext } from "../context.js";
import { fontSizeOf } from "../placement.js";
import { type SpanGeometry, spanGeometry } from "../spans.js";
import type { Theme } from "../theme.js";
import type { Viewport } from "../viewport.js";
import { RENDER_BUDGET, RENDER_SIZES } from "./sizes.js";
import type { RenderState } from "./types.js";

/** One weight line of the weights layer: from a control point to Q(u), width ∝ its weight. */
export interface WeightLine {
  p: ScreenPoint;
  weight: number;
  width: number;
}

/** One derivative arrow from Q(u). */
export interface Arrow {
  tip: ScreenPoint;
  label: string;
  colour: string;
}

/** The current point Q(u) and what hangs on it (weights and derivatives layers). */
export interface CurrentPoint {
  /** The curve's u at the figure's parameter (for the uniform cubic curve, the parameter
   * clamped to [0, segmentCount]). */
  u: number;
  q: ScreenPoint;
  weights?: { segment: number; t: number; indices: number[]; weights: number[] };
  weightLines: WeightLine[];
  arrows: Arrow[];
}

/** The label font size: the theme's, or ×0.85 (at least 10 px) on figures narrower than compactWidth. */
export function labelFontSize(font: string, cssWidth: number): number {
  const size = fontSizeOf(font);
  return cssWidth < RENDER_SIZES.compactWidth ? Math.max(10, Math.round(size * 0.85)) : size;
}

/** Segment colour k: cycles the palette, or the curve colour when segment colours are off. */
export function segmentColor(theme: Theme, layers: Layers, k: number): string {
  if (!layers.segmentColors || theme.palette.length === 0) return theme.curve;
  return theme.palette[k % theme.palette.length];
}

/** One layer of the figure: draws its part of a frame (layers are drawn in a fixed order). */
export interface Layer {
  readonly name: string;
  draw(frame: Frame): void;
}

/** `curve.deBoorPoints(u)`, or undefined where the core lacks it (the standalone element). */
function deBoorOrUndefined(curve: BSplineCurve, u: number): [number, number][][] | undefined {
  try {
    return curve.deBoorPoints(u);
  } catch {
    return undefined;
  }
}

/** A general curve sampled span by span (what its curve, knot and label layers share). */
export interface GeneralSamples {
  spans: SpanGeometry;
  /** Points per span: span k runs from point k·perSpan to (k + 1)·perSpan. */
  perSpan: number;
  samples: Float64Array;
}

/** The render state of one draw and what is derived from it. */
export class Frame {
  readonly ctx: DrawingContext;
  readonly state: RenderState;
  readonly theme: Theme;
  readonly vp: Viewport;
  readonly layers: Layers;
  readonly segmentCount: number;
  readonly fontSize: number;
  /** Segments the selection emphasises (the others are dimmed); undefined: none selected. */
  readonly emphasised: ReadonlySet<number> | undefined;
  /** The control points of a selected segment (ringed). */
  readonly selectedSegmentPoints: readonly number[];
  /** What layers over their budget say instead of drawing (shown at the top left). */
  readonly notes: string[] = [];
  /** The curve's spans (any curve), when there is a curve. */
  readonly spans: SpanGeometry | undefined;
  /** Whether the curve is a general one (other degree, knots or weights): the uniform cubic
   * members of BSplineCurve throw on it. */
  readonly general: boolean;
  /** Whether the points are an interpolation's data (the curve has control points of its own). */
  readonly interpolate: boolean;
  #bezier: Float64Array | undefined | null = null;
  #generalSamples: GeneralSamples | undefined | null = null;
  #deBoor: { levels: [number, number][][]; last: number } | undefined | null = null;
  #curvePoints: ScreenPoint[] | undefined;
  #current: CurrentPoint | undefined | null = null;
  #screenPoints: ScreenPoint[] | undefined;
  #flatPoints: Float64Array | undefined;
  #thin: boolean | undefined;

  constructor(ctx: DrawingContext, state: RenderState, theme: Theme) {
    this.ctx = ctx;
    this.state = state;
    this.theme = theme;
    this.vp = state.viewport;
    this.layers = state.layers;
    const { curve, selection, points } = state;
    this.segmentCount = curve ? curve.segmentCount : 0;
    this.fontSize = labelFontSize(theme.font, this.vp.cssWidth);
    this.spans = curve ? spanGeometry(curve) : undefined;
    this.general = this.spans?.general ?? false;
    this.interpolate = state.spline?.interpolate ?? false;
    const spans = this.spans;
    let emphasised: Set<number> | undefined;
    let selectedSegmentPoints: number[] = [];
    if (curve && spans && selection?.kind === "point" && selection.index < points.length) {
      // An interpolation's data point moves the whole curve: nothing to emphasise.
      if (!this.interpolate) emphasised = new Set(spans.affectedBy(selection.index));
    } else if (
      curve &&
      spans &&
      selection?.kind === "segment" &&
      selection.index < this.segmentCount
    ) {
      emphasised = new Set([selection.index]);
      if (!this.interpolate) selectedSegmentPoints = spans.pointsOf(selection.index);
    }
    this.emphasised = emphasised;
    this.selectedSegmentPoints = selectedSegmentPoints;
  }

  /** A layer's note: what it did not draw and why ("Labels hidden: 10,000 points"). */
  note(text: string): void {
    this.notes.push(text);
  }

  /** Whether the parts that never change with u or the pointer are drawn (not a dynamic pass). */
  get drawsStatic(): boolean {
    return this.state.part?.kind !== "dynamic";
  }
  /** Whether the current point and the pointer feedback are drawn (not a static pass). */
  get drawsDynamic(): boolean {
    return this.state.part?.kind !== "static";
  }
  /** Whether segment k (its stroke, hull, samples, comb teeth, Bézier points) is drawn. */
  showsSegment(k: number): boolean {
    const part = this.state.part;
    return !part || part.hot.segments.has(k) === (part.kind === "dynamic");
  }
  /** Whether control point i is drawn. */
  showsPoint(i: number): boolean {
    const part = this.state.part;
    return !part || (part.hot.point === i) === (part.kind === "dynamic");
  }
  /** Whether the polygon edge from P_j to the next point is drawn. */
  showsEdge(j: number): boolean {
    const part = this.state.part;
    if (!part) return true;
    const n = this.state.points.length;
    const hot = part.hot.point;
    const touched = hot !== undefined && (j === hot || (j + 1) % n === hot);
    return touched === (part.kind === "dynamic");
  }
  /** Whether knot k (where segment k − 1 meets segment k) is drawn. */
  showsKnot(k: number): boolean {
    const part = this.state.part;
    if (!part) return true;
    const n = this.segmentCount;
    const hot = part.hot.segments;
    const touched = hot.has(k) || hot.has(this.state.closed ? (k - 1 + n) % n : k - 1);
    return touched === (part.kind === "dynamic");
  }

  /** World → screen. */
  toScreen(p: WorldPoint): ScreenPoint {
    return this.vp.toScreen(p);
  }

  /** Point j of interleaved world coordinates, on screen. */
  flatToScreen(flat: ArrayLike<number>, j: number): ScreenPoint {
    return this.vp.toScreen({ x: flat[2 * j], y: flat[2 * j + 1] });
  }

  /** The Bézier form of every segment (`curve.toBezier()`), when a layer that needs it is on. */
  get bezier(): Float64Array | undefined {
    if (this.#bezier === null) {
      const { curve } = this.state;
      const { layers } = this;
      this.#bezier =
        curve && !this.general && (layers.curve || layers.bezierPoints || layers.knots)
          ? curve.toBezier()
          : undefined;
    }
    return this.#bezier;
  }

  /** A general curve's samples per span ({@link generalSamplesPerSpan}), when a layer that
   * needs them is on. */
  get generalSamples(): GeneralSamples | undefined {
    if (this.#generalSamples === null) {
      const { curve } = this.state;
      const { layers, spans } = this;
      const needed = layers.curve || layers.knots || layers.labels;
      if (curve && spans && this.general && needed && spans.count > 0) {
        const perSpan = generalSamplesPerSpan(spans.count);
        this.#generalSamples = { spans, perSpan, samples: curve.sample(perSpan) };
      } else {
        this.#generalSamples = undefined;
      }
    }
    return this.#generalSamples;
  }

  /** de Boor's triangle at Q(u) and the last level drawn, while the de Boor layer is on. */
  get deBoor(): { levels: [number, number][][]; last: number } | undefined {
    if (this.#deBoor === null) {
      const { curve } = this.state;
      const { spans } = this;
      // The standalone element's core has the uniform cubic curve only: no de Boor triangle.
      const levels =
        curve && spans && this.layers.deBoor && this.segmentCount > 0
          ? deBoorOrUndefined(curve, spans.uAt(this.state.parameter))
          : undefined;
      if (levels) {
        const last = Math.min(
          levels.length - 1,
          this.state.deBoorLevels ?? Number.POSITIVE_INFINITY,
        );
        this.#deBoor = { levels, last };
      } else {
        this.#deBoor = undefined;
      }
    }
    return this.#deBoor;
  }

  /** The curve's own control points on screen: the points, or an interpolation's control
   * points (which are not the figure's points). */
  get curvePoints(): readonly ScreenPoint[] {
    if (!this.#curvePoints) {
      const { curve } = this.state;
      if (this.interpolate && curve) {
        const flat = curve.getPoints();
        this.#curvePoints = [];
        for (let j = 0; j < flat.length / 2; j++)
          this.#curvePoints.push(this.flatToScreen(flat, j));
      } else {
        this.#curvePoints = [...this.screenPoints];
      }
    }
    return this.#curvePoints;
  }

  /** Knots drawn (segment joins): segmentCount open + 1, closed segmentCount; 0 with the layer off. */
  get knotCount(): number {
    if (!this.state.curve || !this.bezier || !this.layers.knots) return 0;
    return this.state.closed ? this.segmentCount : this.segmentCount + 1;
  }

  /** The control points on screen. */
  get screenPoints(): readonly ScreenPoint[] {
    this.#screenPoints ??= this.state.points.map((p) => this.vp.toScreen(p));
    return this.#screenPoints;
  }

  /** Whether the polygon and the curve are drawn as 1-px lines (see `RENDER_BUDGET.wideLineLength`). */
  get thin(): boolean {
    if (this.#thin === undefined) {
      const p = this.screenPoints;
      let length = 0;
      for (let i = 1; i < p.length && length <= RENDER_BUDGET.wideLineLength; i++)
        length += Math.hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y);
      this.#thin = length > RENDER_BUDGET.wideLineLength;
    }
    return this.#thin;
  }

  /** The control points as interleaved world coordinates. */
  get flatPoints(): Float64Array {
    if (!this.#flatPoints) {
      const { points } = this.state;
      const flat = new Float64Array(2 * points.length);
      points.forEach((p, i) => {
        flat[2 * i] = p.x;
        flat[2 * i + 1] = p.y;
      });
      this.#flatPoints = flat;
    }
    return this.#flatPoints;
  }

  /** Q(u) with its weights and derivative arrows, while the weights or derivatives layer is on. */
  get current(): CurrentPoint | undefined {
    if (this.#current === null) this.#current = this.#computeCurrent();
    return this.#current;
  }

  #computeCurrent(): CurrentPoint | undefined {
    const { curve } = this.state;
    const { layers, theme, spans } = this;
    if (!curve || !spans || !(layers.weights || layers.derivatives) || this.segmentCount === 0) {
      return undefined;
    }
    const u = spans.uAt(this.state.parameter);
    const [wx, wy] = curve.pointAt(u);
    const q = this.toScreen({ x: wx, y: wy });
    // Q(t) as the weighted sum of four points is the notes' uniform cubic curve's.
    const weights = layers.weights && !this.general ? curve.weightsAt(u) : undefined;
    const weightLines: WeightLine[] = [];
    if (weights) {
      const own = this.curvePoints;
      weights.indices.forEach((index, j) => {
        const weight = weights.weights[j];
        weightLines.push({ p: own[index], weight, width: 0.5 + 10 * weight });
      });
    }
    const arrows: Arrow[] = [];
    if (layers.derivatives) {
      const f = RENDER_SIZES.derivativeScale;
      const labels = ["Q′(u) × ⅓", "Q″(u) × ⅓"];
      const colours = [theme.derivative1, theme.derivative2];
      // A curve of degree p has derivatives of orders ≤ p only (degree 1: no Q″).
      for (let order = 1; order <= Math.min(2, spans.degree); order++) {
        const d = curve.derivativeAt(u, order);
        arrows.push({
          tip: this.toScreen({ x: wx + f * d[0], y: wy + f * d[1] }),
          label: labels[order - 1],
          colour: colours[order - 1],
        });
      }
    }
    return { u, q, weights, weightLines, arrows };
  }
}

/** A general curve's samples per span: 32, fewer for many spans (at most
 * `RENDER_BUDGET.generalSamples` in all, at least `RENDER_SIZES.generalMinSamplesPerSpan` each). */
export function generalSamplesPerSpan(spans: number): number {
  const most = RENDER_SIZES.generalSamplesPerSpan;
  const least = RENDER_SIZES.generalMinSamplesPerSpan;
  return Math.max(
    least,
    Math.min(most, Math.floor(RENDER_BUDGET.generalSamples / Math.max(1, spans))),
  );
}
