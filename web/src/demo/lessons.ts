/**
 * The guided lessons: one per section of the lecture notes, in the notes' order. Each has a short
 * text (static markup written for this demo, never user data) and a canvas configuration.
 * @module
 */
import type { DemoPoint, LayerState } from "./state.js";

export type LessonSelection =
  | { kind: "point"; index: number }
  | { kind: "segment"; index: number }
  | null;

export interface LessonConfig {
  points: DemoPoint[];
  closed: boolean;
  /** Layers to switch on or off (others are left as the lesson's base: polygon, curve, colours, labels, knots). */
  layers: Partial<LayerState>;
  selection: LessonSelection;
  /** Global parameter u to put the cursor at. */
  parameter?: number;
  sampleStep?: number;
}

export interface Lesson {
  id: string;
  title: string;
  /** The heading of the notes this lesson follows. */
  notesSection: string;
  /** Trusted static markup. */
  html: string;
  config: LessonConfig;
  /** An optional second configuration, offered as a button under the text. */
  variant?: { label: string; config: LessonConfig };
}

/** Every lesson starts from these layers, then applies its own `layers`. */
export const LESSON_BASE_LAYERS: LayerState = {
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
  weights: true,
};

const P = (pairs: [number, number][]): DemoPoint[] => pairs.map(([x, y]) => ({ x, y }));

/** Nine points P₀…P₈: six segments, so that one point visibly leaves some segments alone. */
const WAVE = P([
  [40, 250],
  [90, 90],
  [170, 70],
  [230, 260],
  [320, 300],
  [390, 110],
  [470, 80],
  [540, 270],
  [610, 200],
]);

const SEVEN = P([
  [60, 280],
  [120, 90],
  [230, 70],
  [300, 250],
  [420, 290],
  [500, 100],
  [590, 170],
]);

/** The notes' closed example, m = 6: P₄ = P₀, P₅ = P₁, P₆ = P₂ (four distinct points). */
const CLOSED_M6 = P([
  [200, 90],
  [460, 80],
  [480, 280],
  [170, 290],
  [200, 90],
  [460, 80],
  [480, 280],
]);

/** P₃ repeated three times (P₃ = P₄ = P₅): the curve passes through it. */
const TRIPLE = P([
  [50, 270],
  [110, 80],
  [220, 90],
  [320, 250],
  [320, 250],
  [320, 250],
  [430, 80],
  [530, 110],
  [600, 280],
]);

export const LESSONS: readonly Lesson[] = [
  {
    id: "draftsman",
    title: "The draftsman's spline and local control",
    notesSection: "B-Spline Polynomials",
    html: `<p>A draftsman's spline is a thin, flexible strip bent through weights laid on the drawing. Bent
gently, it settles into a curve whose slope <em>and</em> curvature change without jumps: second-derivative
(C²) continuity.</p>
<p>B-spline curves imitate that smoothness with pieces of cubic polynomials, and add what the metal strip
cannot give: <strong>local control</strong>. <strong>P₄</strong> is selected: the highlighted segments are
the only ones it can change. Drag it (or press the arrow keys on it) and watch the rest of the curve stay
still.</p>`,
    config: { points: WAVE, closed: false, layers: {}, selection: { kind: "point", index: 4 } },
  },
  {
    id: "segments",
    title: "Segments, knots and the four points of a segment",
    notesSection: "Cubic B-Spline Polynomial Curves",
    html: `<p>With m + 1 control points P₀…P<sub>m</sub> the curve is made of m − 2 cubic segments, named
Q₃…Q<sub>m</sub> after their last control point. Segment Q<sub>i</sub> depends on exactly four points,
P<sub>i−3</sub>, P<sub>i−2</sub>, P<sub>i−1</sub>, P<sub>i</sub>, and runs from t<sub>i</sub> to
t<sub>i+1</sub>.</p>
<p>Where Q<sub>i</sub> ends, Q<sub>i+1</sub> begins: that join is a <strong>knot</strong> (marked on the
curve). The first segment Q₃ is selected; its four control points and their convex hull are shown, and the
matrix panel gives its coefficients. Each point affects at most four segments; each segment is affected by
only four points.</p>`,
    config: { points: SEVEN, closed: false, layers: {}, selection: { kind: "segment", index: 0 } },
  },
  {
    id: "matrix",
    title: "The basis matrix, derived from the continuity conditions",
    notesSection: "Uniform Cubic B-Splines · Continuity Conditions · Solution",
    html: `<p>In the uniform case t<sub>i+1</sub> = t<sub>i</sub> + 1, so each segment is
Q<sub>i</sub>(t) = a t³ + b t² + c t + d with the local t = t − t<sub>i</sub> ∈ [0, 1]. Four conditions on
the ends of the segment fix a, b, c (Q′ = 3a t² + 2b t + c, Q″ = 6a t + 2b):</p>
<ol class="conditions">
<li>Q′(0) = (P<sub>i−1</sub> − P<sub>i−3</sub>)/2 &nbsp;⇒&nbsp; c = (P<sub>i−1</sub> − P<sub>i−3</sub>)/2</li>
<li>Q′(1) = (P<sub>i</sub> − P<sub>i−2</sub>)/2 &nbsp;⇒&nbsp; 3a + 2b + c = (P<sub>i</sub> − P<sub>i−2</sub>)/2</li>
<li>Q″(0) = (P<sub>i−1</sub> − P<sub>i−2</sub>) − (P<sub>i−2</sub> − P<sub>i−3</sub>) &nbsp;⇒&nbsp; 2b = P<sub>i−3</sub> − 2P<sub>i−2</sub> + P<sub>i−1</sub></li>
<li>Q″(1) = (P<sub>i</sub> − P<sub>i−1</sub>) − (P<sub>i−1</sub> − P<sub>i−2</sub>) &nbsp;⇒&nbsp; 6a + 2b = P<sub>i−2</sub> − 2P<sub>i−1</sub> + P<sub>i</sub></li>
</ol>
<p>Solving: a = (−P<sub>i−3</sub> + 3P<sub>i−2</sub> − 3P<sub>i−1</sub> + P<sub>i</sub>)/6,
b = (3P<sub>i−3</sub> − 6P<sub>i−2</sub> + 3P<sub>i−1</sub>)/6, c = (−3P<sub>i−3</sub> + 3P<sub>i−1</sub>)/6.
None of the conditions involves d; choosing Q(0) = (P<sub>i−3</sub> + 4P<sub>i−2</sub> + P<sub>i−1</sub>)/6
gives d = (P<sub>i−3</sub> + 4P<sub>i−2</sub> + P<sub>i−1</sub>)/6, so the last row of M<sub>BS</sub> is
[1 4 1 0].</p>
<p class="typo"><strong>Typos in the notes:</strong> the matrix there has last row [−1 4 1 0]; it must be
[1 4 1 0] (the d above). The wording of conditions 3 and 4 also mixes up the points (“P<sub>i−2</sub> −
P<sub>i</sub>”) and the order of the difference; the equations given here (and in the notes' own
“Condition 3/4” lines) are the right ones.</p>
<p>The matrix panel shows [a b c d]ᵀ = M<sub>BS</sub> · [P<sub>i−3</sub> … P<sub>i</sub>]ᵀ for the selected
segment with the actual numbers; drag a point and watch them change.</p>`,
    config: {
      points: SEVEN,
      closed: false,
      layers: { derivatives: true },
      selection: { kind: "segment", index: 1 },
      parameter: 1,
    },
  },
  {
    id: "blending",
    title: "Blending functions",
    notesSection: "Uniform Cubic B-Spline Coefficient Matrix Equation",
    html: `<p>Multiplying out [t³ t² t 1] · M<sub>BS</sub> writes the segment as a weighted sum of its four
points, Q<sub>i</sub>(t) = B<sub>i−3</sub>(t)P<sub>i−3</sub> + B<sub>i−2</sub>(t)P<sub>i−2</sub> +
B<sub>i−1</sub>(t)P<sub>i−1</sub> + B<sub>i</sub>(t)P<sub>i</sub>, with</p>
<ul class="formulas">
<li>B<sub>i−3</sub>(t) = (1 − t)³/6</li>
<li>B<sub>i−2</sub>(t) = (3t³ − 6t² + 4)/6</li>
<li>B<sub>i−1</sub>(t) = (−3t³ + 3t² + 3t + 1)/6</li>
<li>B<sub>i</sub>(t) = t³/6</li>
</ul>
<p class="typo"><strong>Typo in the notes:</strong> they print B<sub>i−1</sub> with −3t; it is +3t (otherwise
the four would not add up to 1).</p>
<p>The weights are never negative and always sum to 1. Press <strong>Play</strong>: the point Q(t) moves
along the curve and the panel shows the four weights; in the lower plot every control point's weight over
the whole curve is a bump four segments wide.</p>`,
    config: {
      points: SEVEN,
      closed: false,
      layers: { weights: true, hulls: false },
      selection: null,
      parameter: 1.5,
    },
  },
  {
    id: "plotting",
    title: "Plotting: brute force and forward differences",
    notesSection: "Plotting Uniform Cubic B-Splines · Brute Force Algorithm",
    html: `<p>The brute-force plot evaluates x = a<sub>x</sub>t³ + b<sub>x</sub>t² + c<sub>x</sub>t + d<sub>x</sub>
(and y) at t = 0, δ, 2δ, … in every segment and joins the points with lines. The sample points for
δ = 0.1 are shown; change δ with the slider.</p>
<p><strong>Forward differences</strong> get the same points with three additions per coordinate per step:
after computing f(0) and its first three differences once per segment, each step does f += Δf,
Δf += Δ²f, Δ²f += Δ³f. Switch the method in the Layers panel: the largest distance between the two
sets of points is printed (only rounding error).</p>`,
    config: {
      points: SEVEN,
      closed: false,
      layers: { samples: true, hulls: false },
      selection: null,
      sampleStep: 0.1,
    },
  },
  {
    id: "closed",
    title: "Closed curves",
    notesSection: "Closed Cubic B-Splines",
    html: `<p>To close the curve, make the last three control points coincide with the first three:
P<sub>m−2</sub> = P₀, P<sub>m−1</sub> = P₁, P<sub>m</sub> = P₂. This is the notes' example with m = 6:
seven points P₀…P₆ of which P₄, P₅, P₆ lie on P₀, P₁, P₂, so the four segments Q₃…Q₆ form a loop.</p>
<p>The <strong>Closed curve</strong> checkbox does the same thing without the copies: the point indices
wrap around (mod n), so n points give n segments. The button below shows it on the four distinct points:
the same loop, now as four segments Q₃…Q₆ of a closed curve.</p>`,
    config: { points: CLOSED_M6, closed: false, layers: { hulls: false }, selection: null },
    variant: {
      label: "Show the same loop: 4 points with Closed curve",
      config: {
        points: CLOSED_M6.slice(0, 4),
        closed: true,
        layers: { hulls: false },
        selection: null,
      },
    },
  },
  {
    id: "interpolation",
    title: "Forcing interpolation",
    notesSection: "Forcing Interpolation",
    html: `<p>A B-spline curve approximates its control points; it does not normally pass through them. Repeat
a point three times and the curve goes through it: P₃ = P₄ = P₅ here. At the knot where Q₅ meets Q₆ the
weights (1, 4, 1)/6 all fall on that one point, so the curve reaches it; the two segments next to it become
straight lines, and the tangent vanishes there, so the curve may turn a corner.</p>
<p>Select any point and press <strong>Triplicate point</strong> to try it (one undoable step);
<strong>Clamp the ends</strong> triplicates the first and the last point so the curve starts at P₀ and ends
at P<sub>m</sub>.</p>`,
    config: {
      points: TRIPLE,
      closed: false,
      layers: { hulls: false },
      selection: { kind: "point", index: 4 },
    },
  },
  {
    id: "properties",
    title: "Properties of uniform B-splines",
    notesSection: "Properties of Uniform B-Splines",
    html: `<ol class="properties">
<li><strong>Local control</strong>: each segment depends on only four points (select a point to see which
segments it moves).</li>
<li><strong>Approximates, does not interpolate</strong> the control points, except triplicated ones.</li>
<li><strong>Convex hull</strong>: each segment lies inside the convex hull of its four points (shown for
the selected segment).</li>
<li><strong>Affine invariance</strong>: transforming the points transforms the curve; try the Affine panel,
where the maximum deviation stays at rounding level.</li>
<li><strong>Very smooth</strong>: C² everywhere; the curvature comb (on) changes without jumps at the knots.</li>
<li><strong>More computation</strong> than the “equivalent” Bézier curve: every segment needs its own
matrix product, and each point is used by four segments.</li>
</ol>`,
    config: {
      points: WAVE,
      closed: false,
      layers: { comb: true, derivatives: false },
      selection: { kind: "segment", index: 2 },
    },
  },
  {
    id: "bezier",
    title: "Bézier vs B-spline",
    notesSection: "Bezier vs. B-Spline Curves",
    html: `<p>A single Bézier curve of the same polygon (dashed) has one polynomial of degree n − 1: it
interpolates the end points, but every point moves the whole curve, and the degree grows with the number
of points. The B-spline stays cubic and local.</p>
<p>Each B-spline segment <em>is</em> a cubic Bézier curve: its Bézier control points are shown (join
points at the knots, inner ones on the thirds of the polygon edges). Drag a point and compare how much of
each curve moves.</p>`,
    config: {
      points: SEVEN,
      closed: false,
      layers: { bezierCurve: true, bezierPoints: true, hulls: false },
      selection: null,
    },
  },
];

/** The full layer set for a lesson. */
export function lessonLayers(lesson: Lesson | LessonConfig): LayerState {
  const config = "config" in lesson ? lesson.config : lesson;
  return { ...LESSON_BASE_LAYERS, ...config.layers };
}
