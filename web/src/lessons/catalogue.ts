/**
 * The lesson presets: the figures that illustrate the claims of the lecture notes, keyed by name.
 * ONE set, used both by the `lesson` attribute of `<bspline-demo>` (and `embed.html?lesson=…`) and
 * by the teaching demo's guided lessons (web/src/demo/page/course.ts adds their longer texts and, where
 * a lesson needs it, a few changes on top of a preset).
 *
 * Plain data, no DOM and no WebAssembly. Points are in the default 640 × 360 design size
 * (world coordinates: x right, y down).
 * @module
 */
import type { Selection } from "../figure/index.js";
import { DEFAULT_LAYERS, type Layers, type PointTuple, type SampleMethod } from "../model/model.js";

/** A preset: the canvas of one lesson. */
export interface LessonPreset {
  /** P₀…P_m. */
  readonly points: readonly PointTuple[];
  readonly closed: boolean;
  /** Every layer, on or off (the figure's {@link DEFAULT_LAYERS} with the lesson's changes). */
  readonly layers: Readonly<Layers>;
  /** One sentence: the claim the figure shows (the element's caption). */
  readonly caption: string;
  /** Selected at the start: a point (its segments are emphasised) or a segment (its hull shown). */
  readonly selection?: Selection;
  /** The global parameter u the cursor starts at. */
  readonly parameter?: number;
  /** Show the blending-function plot (the element's `blending` option). */
  readonly blending?: boolean;
  readonly sampleMethod?: SampleMethod;
  /** δ of the samples layer. */
  readonly sampleStep?: number;
  /** A curve beyond the notes (#9): its degree, knots and weights (absent: uniform cubic). */
  readonly spline?: {
    readonly degree: number;
    readonly knots: readonly number[] | null;
    readonly weights: readonly number[] | null;
  };
}

/** The figure's default layers with `changes`. */
function layers(changes: Partial<Layers>): Readonly<Layers> {
  return Object.freeze({ ...DEFAULT_LAYERS, ...changes });
}

/** Seven points P₀…P₆ (m = 6): four segments Q₃…Q₆, the demo's first figure. */
export const SEVEN_POINTS: readonly PointTuple[] = [
  [60, 280],
  [120, 90],
  [230, 70],
  [300, 250],
  [420, 290],
  [500, 100],
  [590, 170],
];

const A: PointTuple = [190, 80];
const B: PointTuple = [470, 70];
const C: PointTuple = [540, 280];
const D: PointTuple = [130, 290];

/** Centre (320, 180), radius 140: the control points of the exact circle, P₀ = P₈. */
export const EXACT_CIRCLE = { cx: 320, cy: 180, r: 140 } as const;
const EXACT_CIRCLE_POINTS: readonly PointTuple[] = [
  [1, 0],
  [1, -1],
  [0, -1],
  [-1, -1],
  [-1, 0],
  [-1, 1],
  [0, 1],
  [1, 1],
  [1, 0],
].map(
  ([x, y]): PointTuple => [
    EXACT_CIRCLE.cx + EXACT_CIRCLE.r * x,
    EXACT_CIRCLE.cy + EXACT_CIRCLE.r * y,
  ],
);

const definePresets = <T extends Record<string, LessonPreset>>(presets: T) =>
  Object.freeze(presets) as Readonly<T>;

/** The presets, by name (the names of the `lesson` attribute). */
export const LESSON_PRESETS = definePresets({
  "local-control": {
    points: [
      [40, 250],
      [100, 110],
      [180, 70],
      [250, 230],
      [320, 300],
      [390, 120],
      [460, 80],
      [540, 240],
      [600, 130],
    ],
    closed: false,
    layers: layers({ hulls: true }),
    selection: { kind: "point", index: 4 },
    caption:
      "Local control: P₄ shapes only Q₄…Q₇, the four segments it belongs to. Select or drag it: Q₃ and Q₈ do not move.",
  },
  segments: {
    points: SEVEN_POINTS,
    closed: false,
    layers: layers({}),
    selection: { kind: "segment", index: 0 },
    caption:
      "Seven points, four segments Q₃…Q₆: Q₃ is selected, determined by P₀…P₃ alone; the knots are where the segments meet.",
  },
  continuity: {
    points: SEVEN_POINTS,
    closed: false,
    layers: layers({ derivatives: true }),
    selection: { kind: "segment", index: 1 },
    parameter: 1,
    caption:
      "At the knot t₄, where Q₃ ends and Q₄ begins, both segments have the same Q′ and Q″: the conditions that fix the basis matrix.",
  },
  "convex-hull": {
    points: [
      [60, 280],
      [150, 70],
      [300, 60],
      [330, 290],
      [470, 300],
      [520, 90],
      [600, 200],
    ],
    closed: false,
    layers: layers({ hulls: true, knots: false }),
    caption: "Each segment lies inside the convex hull of its four control points.",
  },
  "closed-m6": {
    points: [A, B, C, D, A, B, C],
    closed: false,
    layers: layers({}),
    caption:
      "Closed curve, m = 6: P₄ = P₀, P₅ = P₁, P₆ = P₂, so the segments Q₃…Q₆ join into a loop. Drag P₄ off P₀ to open it.",
  },
  triplicate: {
    points: [
      [50, 280],
      [120, 80],
      [250, 70],
      [320, 250],
      [320, 250],
      [320, 250],
      [400, 80],
      [530, 80],
      [600, 280],
    ],
    closed: false,
    layers: layers({}),
    caption: "P₃ = P₄ = P₅: a control point repeated three times is interpolated.",
  },
  "bezier-vs-bspline": {
    points: [
      [50, 290],
      [110, 70],
      [230, 60],
      [320, 280],
      [420, 290],
      [510, 70],
      [600, 200],
    ],
    closed: false,
    layers: layers({ bezierCurve: true, segmentColors: false, knots: false }),
    caption:
      "The same seven points as a uniform cubic B-spline (four segments, local) and as one Bézier curve of degree 6 (dashed, global).",
  },
  "forward-differences": {
    points: [
      [60, 270],
      [150, 80],
      [300, 70],
      [360, 280],
      [500, 290],
      [590, 100],
    ],
    closed: false,
    layers: layers({ samples: true, segmentColors: false }),
    sampleMethod: "forward-differences",
    sampleStep: 0.05,
    caption: "Samples at δ = 0.05 computed by forward differences: three additions per point.",
  },
  smoothness: {
    points: [
      [50, 260],
      [130, 80],
      [260, 90],
      [320, 270],
      [440, 280],
      [500, 90],
      [600, 150],
    ],
    closed: false,
    layers: layers({ comb: true, labels: false }),
    caption:
      "Level-2 continuity: the curvature comb changes smoothly across every knot, even when you drag a point.",
  },
  blending: {
    points: SEVEN_POINTS,
    closed: false,
    layers: layers({ weights: true, knots: false }),
    blending: true,
    caption:
      "Q(t) = Σ B(t)·P: the four blending functions weight the four control points of a segment.",
  },
});

/**
 * The exact circle (#9), a lesson of the demo only: a curve beyond the notes needs the package's
 * full core, which the standalone element does not carry, so it is not an element `lesson`.
 */
export const EXACT_CIRCLE_PRESET: LessonPreset = Object.freeze({
  // The quadratic rational circle (#9): the corners of a square around the centre (320, 180)
  // with weight √½, the midpoints of its sides with weight 1, a double knot at each quarter.
  points: EXACT_CIRCLE_POINTS,
  closed: false,
  layers: layers({ segmentColors: true, knots: true }),
  spline: {
    degree: 2,
    knots: [0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4],
    weights: [1, Math.SQRT1_2, 1, Math.SQRT1_2, 1, Math.SQRT1_2, 1, Math.SQRT1_2, 1],
  },
  caption:
    "An exact circle: a quadratic rational B-spline (NURBS), four quarter arcs with the corner weights √½.",
});

/** The name of a preset. */
export type LessonName = keyof typeof LESSON_PRESETS;

/**
 * Other names a preset answers to: the demo's lesson links spell Bézier vs B-spline
 * `bezier-vs-b-spline` (a slug of its title); the preset's own name, the documented one, is
 * `bezier-vs-bspline`. Both work in `lesson`.
 */
export const LESSON_ALIASES: Readonly<Record<string, LessonName>> = Object.freeze({
  "bezier-vs-b-spline": "bezier-vs-bspline",
});

/** The preset called `name` (or an alias of it), or undefined (names on `Object.prototype` are not presets). */
export function lessonPreset(name: string): LessonPreset | undefined {
  const own = Object.hasOwn(LESSON_ALIASES, name) ? LESSON_ALIASES[name] : name;
  return Object.hasOwn(LESSON_PRESETS, own) ? LESSON_PRESETS[own as LessonName] : undefined;
}
