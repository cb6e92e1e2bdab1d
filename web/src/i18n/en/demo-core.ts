/**
 * The English strings of one part of the demo's own panels: the page and its header, the stage,
 * the lessons, the selection and matrix, blending, layers and sampling, affine invariance, export
 * and import, the glossary, the link's and the saved session's messages, the view. One of the
 * parts `en/demo.ts` joins into `demoEn`; `de/demo-core.ts` has the same keys in German.
 * @module
 */
export const demoEnCore = {
  // ─── the language itself: a list's separator, a language that did not load ─
  // (The menu names each language in its own words: LANGUAGE_NAMES in demo.ts, known before
  // the language's table is loaded.)
  /** Between the numbers of a list: "0, 0.5, 1". */
  "number.listSeparator": ", ",
  /** The German table is a chunk of its own (i18n/demo-translator.ts loadLocale), which can fail to load. */
  "demo.language.failed":
    "The German texts did not load ({detail}), so the page stays in English. Reload the page to try again.",

  // ─── layers (the demo's check boxes; by the keys of model/model.ts's LAYERS) ────
  "layer.polygon": "Control polygon",
  "layer.curve": "Curve",
  "layer.segmentColors": "Segment colours",
  "layer.labels": "Labels (Pᵢ, Qᵢ, knots)",
  "layer.knots": "Knots",
  "layer.hulls": "Convex hulls",
  "layer.samples": "Sample points at step δ",
  "layer.polyline": "Samples joined by lines (MoveTo/LineTo)",
  "layer.derivatives": "Tangent Q′ and second derivative Q″",
  "layer.comb": "Curvature comb",
  "layer.bezierPoints": "Bézier control points of each segment",
  "layer.bezierCurve": "Bézier curve of the same polygon",
  "layer.weights": "Q(u) as a weighted sum (on the canvas)",
  "layer.deBoor": "de Boor construction",

  // ─── the demo: page and header ────────────────────────────────────────────
  "demo.title": "bspline-lab — uniform cubic B-splines, interactively",
  "demo.description":
    "Interactive lessons on uniform cubic B-spline curves: local control, the basis matrix, blending functions, forward differences, closed curves and interpolation.",
  "demo.skip": "Skip to the curve",
  "demo.tagline": "Uniform cubic B-spline curves, interactively",
  "demo.language": "Language",
  "demo.theme": "Theme",
  "demo.theme.auto": "Auto (system)",
  "demo.theme.light": "Light",
  "demo.theme.dark": "Dark",
  "demo.share": "Copy share link",
  "demo.share.copied": "The share link is on the clipboard: it holds the points and the settings.",
  "demo.share.manual": "Copy the share link from the Export & import panel.",
  "demo.shareLink": "Share link",
  "demo.api": "API reference",
  "demo.docs": "Documentation",
  "demo.attributes": "The attributes of the <bspline-demo> element, with live examples",
  "demo.footer":
    "Follows the lecture notes “Uniform cubic B-splines” (after Foley & van Dam). The curve maths runs in Rust compiled to WebAssembly.",
  "demo.failed": "The demo could not start: {detail}",
  "demo.loading": "Loading the WebAssembly core…",
  "demo.link.replaced.one":
    "The link opened its own figure in place of yours: Undo brings back your figure ({count} point).",
  "demo.link.replaced.other":
    "The link opened its own figure in place of yours: Undo brings back your figure ({count} points).",
  "demo.link.badLesson":
    "This link asks for lesson “{value}”, which does not exist: lessons are numbered 1 to {count}, or named as in links such as #lesson=closed-curves. Your figure is as it was.",

  // ─── the demo: the stage (toolbar, figure, player) ───────────────────────
  "demo.stage": "Curve editor",
  "demo.figureLabel": "B-spline curve editor",
  "demo.toolbar": "Edit",
  "demo.undo": "Undo",
  "demo.redo": "Redo",
  "demo.delete": "Delete point",
  "demo.move": "Move point…",
  "demo.triplicate": "Triplicate point",
  "demo.clamp": "Clamp the ends",
  "demo.closed": "Closed curve",
  "demo.help":
    "Click or tap an empty spot to add a point, click the polygon to insert one, drag points to move them. With the keyboard: Tab to a point, arrow keys move it (Shift: 10×), Delete removes it.",
  "demo.counts.closed": "closed",
  "demo.segment": "Segment",
  "demo.segment.none": "none",
  "demo.player": "Animation of the global parameter u",
  "demo.play": "Play",
  "demo.pause": "Pause",
  "demo.stepBack": "◀ Back",
  "demo.stepBack.label": "Step u back by Δu",
  "demo.stepForward": "Forward ▶",
  "demo.stepForward.label": "Step u forward by Δu",
  "demo.speed": "Speed",
  "demo.stepSize": "Step size Δu",
  "demo.stepSize.segment": "1 (a segment)",
  "demo.parameter": "Global parameter u",
  "demo.readout": "u = {u} · segment {segment} · local t = {t} · Q(u) = {q}",
  "demo.readout.value": "u = {u}, segment {segment}, local t = {t}",
  "demo.readout.none": "No curve yet: add control points.",
  "demo.weights": "Q(u) as a weighted sum",

  // ─── the demo: lessons ────────────────────────────────────────────────────
  "demo.lesson": "Lesson",
  "demo.lesson.goto": "Go to lesson",
  "demo.lesson.prev": "← Previous",
  "demo.lesson.next": "Next →",
  "demo.lesson.reset": "Reset this lesson's figure",
  "demo.lesson.counter": "Lesson {n} of {count}",
  "demo.lesson.count.one": "{count} lesson",
  "demo.lesson.count.other": "{count} lessons",
  "demo.lesson.notes": "Notes:",
  "demo.lesson.own": "Your figure",
  "demo.lesson.ownOption": "Your figure (no lesson)",
  "demo.lesson.own.where":
    "This figure is not one of the lessons: it comes from a shared link, a saved session or an import.",
  "demo.lesson.own.how":
    "Choose a lesson in the list or press Next to start with lesson 1. Loading a lesson replaces these points; Undo brings them back.",

  // ─── the demo: selection and matrix equation ─────────────────────────────
  "demo.selection": "Selection & matrix equation",
  "demo.matrix.noCurve":
    "Add control points to get a curve (4 for an open curve, 3 for a closed one).",
  "demo.matrix.none":
    "Select a segment (click it, or choose it above) to see its matrix equation with the actual numbers; select a control point to see which segments it affects.",
  "demo.matrix.pointNone": "This point affects no segment yet.",
  "demo.matrix.point.one":
    "Local control: it affects only {count} segment: {segments} (highlighted). A point affects at most 4 segments.",
  "demo.matrix.point.other":
    "Local control: it affects only {count} segments: {segments} (highlighted). A point affects at most 4 segments.",
  "demo.matrix.segment": "Segment {segment}",
  "demo.matrix.segment.open":
    " (i = {i}) is determined by Pᵢ₋₃…Pᵢ = {points}; it stays inside their convex hull (shaded).",
  "demo.matrix.segment.closed":
    " (i = {i}) is determined by Pᵢ₋₃…Pᵢ = {points} (indices mod n); it stays inside their convex hull (shaded).",
  "demo.matrix.caption": "The matrix equation of the notes, for x and for y:",
  "demo.matrix.general": "The matrix equation",
  "demo.matrix.equation": "Equation for {axis}",
  "demo.matrix.typoCell": "The notes print −1 here; it is +1 (a typo)",
  "demo.matrix.typo":
    "The highlighted 1 in the last row: the notes print −1 there, a typo. d = (Pᵢ₋₃ + 4Pᵢ₋₂ + Pᵢ₋₁)/6.",
  "demo.join.summary":
    "At knot {knot} (u = {u}, where {left} meets {right}): Q′ left = {d1l}, right = {d1r}; Q″ left = {d2l}, right = {d2r}; Q‴ jumps by {jump} (left {d3l}, right {d3r}).",
  "demo.join.detail":
    "Q = {q} on both sides. Largest left/right difference in Q, Q′, Q″: {difference} (rounding only): C² continuity. The jump of Q‴ is {formula}.",
  "demo.join.detail.closed":
    "Q = {q} on both sides. Largest left/right difference in Q, Q′, Q″: {difference} (rounding only): C² continuity. The jump of Q‴ is {formula} (indices mod n).",

  // ─── the demo: blending functions ────────────────────────────────────────
  "demo.blending": "Blending functions",
  "demo.blending.local":
    "B<sub>i−3</sub>(t) … B<sub>i</sub>(t) over one segment, t ∈ [0, 1]; dots: the weights at the current t.",
  "demo.blending.global":
    "Each control point's basis function over the whole curve: a bump spanning four segments. The four that make the current point are coloured.",
  "demo.blending.typo":
    'The notes print <span data-formula="blending-printed">B<sub>i−1</sub> = (−3t³ + 3t² − 3t + 1)/6</span>; the correct function is <span data-formula="blending-correct">(−3t³ + 3t² + 3t + 1)/6</span> (with −3t the four would not sum to 1).',

  // ─── the demo: layers and sampling ───────────────────────────────────────
  "demo.layers": "Layers",
  "demo.layers.legend": "Show on the figure",
  "demo.sampleStep": "Sample step δ",
  "demo.method": "Sampling method",
  "demo.method.direct": "Brute force",
  "demo.method.fd": "Forward differences",
  "demo.difference.steps.one": "{count} step per segment.",
  "demo.difference.steps.other": "{count} steps per segment.",
  "demo.difference": "Largest distance between brute-force and forward-difference points: {d} px.",

  // ─── the demo: affine invariance ─────────────────────────────────────────
  "demo.affine": "Affine invariance",
  "demo.affine.caption":
    "Transform the control points: the curve of the transformed points (wide line) is the transformed curve (dashed).",
  "demo.affine.rotate": "Rotate (°)",
  "demo.affine.scaleX": "Scale x",
  "demo.affine.scaleY": "Scale y",
  "demo.affine.shear": "Shear",
  "demo.affine.jump": "See the preview on the figure ↑",
  "demo.affine.apply": "Apply to the figure",
  "demo.affine.reset": "Reset transform",
  "demo.affine.overlay": "moved curve = curve of the moved points",
  "demo.affine.noCurve": "Add points to get a curve.",
  "demo.affine.idle": "Move a slider: the figure previews the map until you apply or reset it.",
  "demo.affine.preview":
    "Previewed on the figure. Wide line: the curve of the transformed points. Dashed: the original curve's samples, transformed. Largest deviation: {d} px (rounding only).",

  // ─── the demo: export and import ─────────────────────────────────────────
  "demo.io": "Export & import",
  "demo.export.legend": "Figure for slides and handouts",
  "demo.export.clean": "Clean: no selection, hover or preview",
  "demo.export.background": "Background",
  "demo.export.background.light": "Light",
  "demo.export.background.transparent": "Transparent",
  "demo.export.background.page": "As on the page",
  "demo.export.scale": "PNG size",
  "demo.export.svg": "Download SVG",
  "demo.export.png": "Download PNG",
  "demo.export.json": "Download points (JSON)",
  "demo.export.pngFailed": "Could not make the PNG: {detail}",
  "demo.import.file": "Import points from a JSON file",
  "demo.import.paste": "…or paste JSON",
  "demo.import.button": "Import pasted JSON",
  "demo.import.pasted": "the pasted text",
  "demo.import.failed": "Could not import {source}: {error}. Your points are unchanged.",
  "demo.import.done.one":
    "Imported {count} point from {source}. Undo brings back the previous ones.",
  "demo.import.done.other":
    "Imported {count} points from {source}. Undo brings back the previous ones.",
  "io.json": "not valid JSON ({detail})",
  "io.closed": '"closed" must be true or false',
  "io.shape": 'expected an array of points or an object with "points"',
  "io.pointsArray": '"points" must be an array',
  "io.tooMany": "too many points (at most {max})",
  "io.point.count": "point {i} must have exactly 2 numbers, has {n}",
  "io.point.shape": 'point {i} must be [x, y] or {"x": …, "y": …}',
  "io.point.notNumber": "point {i} has a non-number coordinate",
  "io.point.notFinite": "point {i} has a non-finite coordinate",
  "io.point.range": "point {i} is out of range (|coordinate| ≤ {max})",

  // ─── the demo: glossary (trusted static markup) ──────────────────────────
  "demo.glossary": "Glossary: terms that differ between sources",
  "glossary.open.term": "Open, clamped, closed",
  "glossary.open.html": `<p><strong>Here and in the notes</strong>, an <em>open</em> curve is simply not closed: n points give
n − 3 segments and the curve starts near P₁ and ends near P<sub>n−2</sub>, not at the end points.</p>
<p>In many textbooks (e.g. Hearn &amp; Baker, Rogers) an <em>open uniform</em> B-spline instead has repeated
end knots, so it <em>does</em> start at P₀ and end at P<sub>m</sub>; CAD and NURBS literature calls that
<em>clamped</em>. This demo's “Clamp the ends” gets end interpolation the notes' way, by triplicating the end
points: it passes through the same end points but is not the same curve as the clamped-knot one.</p>
<p><em>Closed</em> (also <em>periodic</em>) curves wrap around: indices are taken mod n, n points give n
segments, which equals repeating the first three points at the end.</p>`,
  "glossary.knot.term": "Knot",
  "glossary.knot.html": `<p>The notes call the <em>join point</em> of two segments on the curve a knot. In general B-spline
theory a knot is a <em>parameter value</em> t<sub>i</sub> (an entry of the knot vector); the point
Q(t<sub>i</sub>) is then a <em>knot point</em> or <em>joint</em>. Both meanings are used; this demo marks
the points on the curve and labels the parameter values u = 0, 1, 2, ….</p>`,
  "glossary.segment.term": "Segment",
  "glossary.segment.html": `<p>A segment is the piece of the curve between two consecutive knots: one cubic polynomial. The notes
number segments Q₃…Q<sub>m</sub> by their <em>last</em> control point; other texts number them from 0 or
by their first control point. The library's API uses 0-based k: k = i − 3, segment k uses
P<sub>k</sub>…P<sub>k+3</sub>.</p>`,
  "glossary.controlPoint.term": "Control point vs de Boor point",
  "glossary.controlPoint.html": `<p>The same thing: the points P<sub>i</sub> that shape the curve. Graphics texts say control points
(or control vertices); CAGD texts often say de Boor points, after Carl de Boor's evaluation algorithm; the
polygon through them is the control polygon or de Boor polygon. A Bézier curve's control points are a
different set: each B-spline segment has its own four Bézier points (Layers → Bézier control points).</p>`,
  "glossary.uniform.term": "Uniform",
  "glossary.uniform.html": `<p><em>Uniform</em> means equally spaced knots: t<sub>i+1</sub> = t<sub>i</sub> + 1, so every segment
uses the same matrix M<sub>BS</sub> and the same blending functions. <em>Non-uniform</em> B-splines (and
NURBS) allow any non-decreasing knot vector. Some books write “uniform periodic” for what is here just
“uniform”, and “open uniform” for uniform with repeated end knots (see Open, clamped, closed).</p>`,
  "glossary.order.term": "Order and degree",
  "glossary.order.html": `<p>The subscript 4 in the notes' B<sub>i,4</sub> is the <em>order</em> (number of coefficients); the
polynomials are of <em>degree</em> 3. “Cubic B-spline” and “B-spline of order 4” are the same thing.</p>`,

  // ─── the demo's link and saved session: what is not read, what is not written ─
  "demo.state.points":
    "the points (pairs x,y of plain decimal numbers within ±{max}, 1 to {count} of them; your figure is as it was)",
  "demo.state.repeated": "the key {key}, given {count} times (neither value is used)",
  "demo.state.knotSpans":
    "the knots (every span is 0 or at least {min}: a shorter one cannot be drawn; your figure is as it was)",
  "demo.state.noPoints": "a figure without points",
  "demo.state.withoutPoints":
    "{keys} (a link without points opens only a lesson= and a lang=; your figure is as it was)",
  "demo.state.field": "the value {key}={value}",
  "demo.state.encoding": "{key}= (not URL-encoded text)",
  "demo.state.tooMany": "{count} points, more than the {max} a link holds",
  "demo.state.far": "P{index} beyond ±{max}",
  "demo.state.notSaved":
    "Not saved and not in the link: {problems}. The last saved figure is kept; undo the last change to save again.",

  // ─── the view and the lesson's figure ──────────────────────────────────────
  "view.fit": "Fit to view",
  "view.design": "The view shows the figure's design area: every point is in it.",
  "view.all":
    "The view now shows all {count} points; Fit to view again returns to the design area once they are back in it.",
  "view.far":
    "The imported points reach {where}, far outside the {size} figure: the view was fitted to show them all. Check the coordinates if that is not what you meant.",
  "view.importFitted":
    "Some imported points lay outside the figure: the view was fitted to show them all.",
  "view.controlPointsFitted":
    "Some of these control points lay outside the figure: the view was fitted to show them all.",
  "view.affineFitted":
    "The transformed points left the figure: the view was fitted to show them all.",
  "lesson.changed":
    "The figure is now yours: the text above describes it as the lesson set it up, and “Reset this lesson's figure” brings that back.",
  "lesson.tooFew":
    "The figure has {count} points now, too few for a curve (4 for an open curve, 3 for a closed one): the text above describes the lesson's own figure. Add points, or reset the lesson's figure.",
} as const;

/** The keys of this part. */
export type DemoCoreKey = keyof typeof demoEnCore;
