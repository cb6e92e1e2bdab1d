/**
 * The guided lessons: one per section of the lecture notes, in the notes' order. Each has a short
 * text (static markup written for this demo, never user data) and a canvas: a preset of
 * web/src/lessons/catalogue.ts (the same figures `<bspline-demo lesson="…">` shows), with the lesson's own
 * changes on top.
 * @module
 */
import type { Selection } from "../../figure/index.js";
import { t } from "../../i18n/demo-translator.js";
import {
  EXACT_CIRCLE_PRESET,
  LESSON_PRESETS,
  type LessonName,
  type LessonPreset,
} from "../../lessons/catalogue.js";
import type { Layers, SampleMethod, WorldPoint } from "../../model/model.js";

/** The canvas a lesson sets up (a preset with the lesson's changes applied). */
export interface LessonConfig {
  /** The preset it starts from (the exact circle is the demo's own, #9). */
  preset: LessonName | "exact-circle";
  points: WorldPoint[];
  closed: boolean;
  /** Every layer. */
  layers: Layers;
  selection: Selection;
  /** Global parameter u to put the cursor at. */
  parameter?: number;
  sampleStep?: number;
  sampleMethod?: SampleMethod;
  /** Degree, knots, weights of a lesson beyond the notes (#9); absent: the uniform cubic curve. */
  spline?: LessonPreset["spline"];
}

/** What a lesson changes on a preset; `layers` are merged over the preset's. */
export type PresetChanges = Partial<Omit<LessonPreset, "layers" | "caption" | "blending">> & {
  layers?: Partial<Layers>;
};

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

/** The exact circle's text (#9), from the string table. */
const EXACT_CIRCLE_HTML = `<p>${t("advanced.lesson.circle1")}</p>
<p>${t("advanced.lesson.circle2")}</p>
<p>${t("advanced.lesson.circle3")}</p>`;

/** Every lesson in the demo shows Q(t) as the weighted sum of its points (the player moves it). */
const DEMO_LAYERS: Partial<Layers> = { weights: true };

/** The canvas of preset `name` with `changes`: fresh copies, safe to hand to the figure. */
export function fromPreset(
  name: LessonName | "exact-circle",
  changes: PresetChanges = {},
): LessonConfig {
  const preset: LessonPreset = name === "exact-circle" ? EXACT_CIRCLE_PRESET : LESSON_PRESETS[name];
  const c = { ...preset, ...changes };
  return {
    preset: name,
    points: c.points.map(([x, y]) => ({ x, y })),
    closed: c.closed,
    layers: { ...preset.layers, ...DEMO_LAYERS, ...changes.layers },
    selection: c.selection ?? null,
    parameter: c.parameter,
    sampleStep: c.sampleStep,
    sampleMethod: c.sampleMethod,
    spline: preset.spline,
  };
}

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
    config: fromPreset("local-control", { layers: { hulls: false } }),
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
    config: fromPreset("segments"),
  },
  {
    id: "matrix",
    title: "The basis matrix, derived from the continuity conditions",
    notesSection: "Uniform Cubic B-Splines · Continuity Conditions · Solution",
    html: `<p>In the uniform case t<sub>i+1</sub> = t<sub>i</sub> + 1, so each segment is a cubic in the
local t = t − t<sub>i</sub> ∈ [0, 1], with its first two derivatives:</p>
<div class="formula" data-formula="polynomial"></div>
<p>Four conditions on the ends of the segment fix a, b and c: the tangents are the slopes of the chords
P<sub>i−3</sub>P<sub>i−1</sub> and P<sub>i−2</sub>P<sub>i</sub>, the second derivatives the changes of slope
along the polygon:</p>
<div class="formula" data-formula="conditions"></div>
<p>Solving them gives a, b and c. None of the conditions involves d; choosing
Q(0) = (P<sub>i−3</sub> + 4P<sub>i−2</sub> + P<sub>i−1</sub>)/6 gives d, the last row [1 4 1 0]:</p>
<div class="formula" data-formula="solution"></div>
<div class="formula" data-formula="matrix-equation"></div>
<p class="typo"><strong>Typos in the notes:</strong> the matrix there has last row [−1 4 1 0]; it must be
[1 4 1 0] (the d above). The wording of conditions 3 and 4 also mixes up the points (“P<sub>i−2</sub> −
P<sub>i</sub>”) and the order of the difference; the equations given here (and in the notes' own
“Condition 3/4” lines) are the right ones.</p>
<p>See it in the <a href="#derivation-panel">derivation panel</a>: shifting d slides Q₄ as a whole, its end
tangents unchanged, until the extra condition pins it; and at the knot P<sub>i−2</sub> pulls four times as hard
as its neighbours. The matrix panel shows the equation for the selected segment with the actual numbers;
drag a point and watch them change.</p>`,
    config: fromPreset("continuity"),
  },
  {
    id: "blending",
    title: "Blending functions",
    notesSection: "Uniform Cubic B-Spline Coefficient Matrix Equation",
    html: `<p>Multiplying out [t³ t² t 1] · M<sub>BS</sub> writes the segment as a weighted sum of its four
points, one blending function per point:</p>
<div class="formula" data-formula="blending"></div>
<p class="typo"><strong>Typo in the notes:</strong> they print
<span data-formula="blending-printed">B<sub>i−1</sub> with −3t</span>; it is
<span data-formula="blending-correct">+3t</span> (otherwise the four would not add up to 1).</p>
<p>The weights are never negative and always sum to 1. Press <strong>Play</strong>: the point Q(t) moves
along the curve and the panel shows the four weights; in the lower plot every control point's weight over
the whole curve is a bump four segments wide.</p>`,
    config: fromPreset("blending", { layers: { knots: true }, parameter: 1.5 }),
  },
  {
    id: "plotting",
    title: "Plotting: brute force and forward differences",
    notesSection: "Plotting Uniform Cubic B-Splines · Brute Force Algorithm",
    html: `<p>The notes' brute force evaluates x = a<sub>x</sub>t³ + b<sub>x</sub>t² + c<sub>x</sub>t +
d<sub>x</sub> (and y) at t = 0, δ, 2δ, … in every segment and joins the points with MoveTo/LineTo. Here
δ = 0.25: the polyline (dark) is visibly faceted over the exact curve. The
<a href="#brute-force-panel">brute-force panel</a> runs the notes' own loop
<code>for (t = 0; t &lt;= 1; t += δ)</code>: with δ = 0.05 floating point runs it 20 times, not 21, and the
knot at the end of every segment is never drawn. The library counts t = j/n instead.</p>
<p><strong>Forward differences</strong> get the same points with three additions per coordinate and step,
after f₀, Δf₀, Δ²f₀ and Δ³f have been computed once per segment:</p>
<div class="formula" data-formula="difference-step"></div>
<p>The <a href="#differences-panel">forward-differences panel</a> derives them and lists the first steps for
the selected segment, with the numbers to follow by hand; switch the method and the largest distance
between the two sets of points is printed (only rounding error). The <a href="#speed-panel">speed panel</a>
counts the operations of each method and measures them on your device.</p>`,
    config: fromPreset("forward-differences", {
      layers: { segmentColors: true, polyline: true },
      sampleStep: 0.25,
      sampleMethod: undefined,
    }),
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
    config: fromPreset("closed-m6"),
    variant: {
      label: "Show the same loop: 4 points with Closed curve",
      config: fromPreset("closed-m6", {
        points: LESSON_PRESETS["closed-m6"].points.slice(0, 4),
        closed: true,
      }),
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
    config: fromPreset("triplicate", { selection: { kind: "point", index: 4 } }),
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
<li><strong>Very smooth</strong>: C² everywhere; the curvature comb (on) changes without jumps at the knots.
Its teeth stand on the outside of each bend, away from the centre of curvature (the CAD convention), and
are longer where the curve bends more.</li>
<li><strong>More computation</strong> than the “equivalent” Bézier curve: every segment needs its own
matrix product, and each point is used by four segments.</li>
</ol>`,
    config: fromPreset("smoothness", {
      layers: { labels: true },
      selection: { kind: "segment", index: 2 },
    }),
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
    config: fromPreset("bezier-vs-bspline", {
      layers: { segmentColors: true, knots: true, bezierPoints: true },
    }),
  },
  // ── #9: beyond the notes ───────────────────────────────────────────────────
  {
    id: "exact-circle",
    title: "Beyond the notes: an exact circle",
    notesSection: "(beyond the notes: rational B-splines)",
    html: EXACT_CIRCLE_HTML,
    config: fromPreset("exact-circle", { layers: { deBoor: true }, parameter: 0.5 }),
  },
];
