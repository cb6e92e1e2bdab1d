/**
 * The English strings of the teaching demo's own panels (`demo/`): everything the figure and
 * the element never show, so that `standalone.js` does not carry it. The figure's and the
 * element's strings, which the demo shows too, are in `en.ts`; the demo's translator
 * (`demo.ts`) looks keys up in both. The same rules as in `en.ts`: flat keys, one block per
 * feature, every key translated in `demo-de.ts` with the same `{parameters}` (a unit test checks
 * both parts), and no key in both files.
 * @module
 */
export const demoEn = {
  // ─── the language itself: its name in the demo's language menu, a list's separator ─
  "language.name": "English",
  /** Between the numbers of a list: "0, 0.5, 1". */
  "number.listSeparator": ", ",

  // ─── layers (the demo's check boxes; by the keys of model.ts's LAYERS) ────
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
  "demo.attributes": "The attributes of the <bspline-demo> element, with live examples",
  "demo.footer":
    "Follows the lecture notes “Uniform cubic B-splines” (after Foley & van Dam). The curve maths runs in Rust compiled to WebAssembly.",
  "demo.failed": "The demo could not start: {detail}",
  "demo.loading": "Loading the WebAssembly core…",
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

  // ── #9 advanced mode: the demo's panel "Beyond the notes" ────────────────────
  "advanced.heading": "Beyond the notes",
  /** The layer table's label of the de Boor layer (model.ts LAYERS), for the layer labels' conversion. */
  "advanced.layer.deBoor": "de Boor construction",
  "advanced.toggle": "Advanced mode",
  "advanced.offNote":
    "The notes stop at uniform cubic curves. Advanced mode adds any degree, knot vectors and weights (NURBS), de Boor's algorithm, knot insertion and interpolation. The lessons keep the notes' curve.",
  "advanced.intro":
    "Change the degree, the knots and the weights of the curve: every change is one undo step. The figure colours each non-empty knot span and names it Q_i after its last control point P_i, as the notes do.",
  "advanced.degree": "Degree",
  "advanced.degree.option": "{degree}",
  "advanced.presets": "Knot vector",
  "advanced.preset.uniform": "Uniform",
  "advanced.preset.clamped": "Clamped",
  "advanced.preset.bezier": "Bézier (n = degree + 1)",
  "advanced.preset.circle": "Exact circle",
  "advanced.preset.bezierCount":
    "A single Bézier curve has degree n − 1: with {points} points that is more than 7 here. Delete points until there are at most {max}.",
  "advanced.preset.bezierDone":
    "Bézier: {points} points, degree {degree}, clamped knots. The curve is the Bézier curve of the polygon (compare the layer “Bézier curve of the same polygon”).",
  "advanced.preset.circleDone":
    "The exact circle: a quadratic rational B-spline through P₀ = P₈, with weight √½ at the corners. Every point of it is at distance 140 from the centre.",
  "advanced.hiddenNote":
    "This curve is not the notes' uniform cubic curve of its points, so the panels written for that curve (Q(t) as a weighted sum, blending functions, matrix equation, affine invariance) are hidden, and the figure leaves out the convex hulls and the weighted sum. Undo, or degree 3 with uniform knots and weights 1, brings them back.",
  "advanced.noCurve": "No curve yet: add control points.",
  "advanced.knots.heading": "Knots and basis functions",
  "advanced.knots.caption":
    "The basis functions N_{i,p} over the whole knot range; shaded: the domain [t_p, t_n], where the curve lives. Drag a knot, or focus it and use the arrow keys (Shift: larger steps), Home and End (onto a neighbour: a repeated knot lowers the continuity there).",
  "advanced.knots.line": "Knot vector",
  "advanced.knots.plot": "Basis functions of degree {degree} over the knots {knots}",
  "advanced.knots.knot": "Knot t{index}",
  "advanced.knots.value": "t{index} = {value}, multiplicity {multiplicity}",
  "advanced.knots.vector": "t = ({knots}); domain [{start}, {end}]",
  "advanced.knots.closed":
    "A closed curve uses periodic knots (uniform, wrapped around): open the curve to edit its knot vector.",
  "advanced.knots.interpolation":
    "The interpolating curve is the notes' uniform cubic curve: its knots are uniform.",
  "advanced.knots.tooFew": "Degree {degree} needs at least {needed} control points.",
  "advanced.knots.rejected": "Not there: {reason}",
  "advanced.knots.locked": "These knots cannot be changed here.",
  "advanced.knots.held": "t{index} sits between two equal neighbours: move one of them first.",
  "advanced.weights.heading": "Weights (NURBS)",
  "advanced.weights.formula":
    "A rational curve: Q(u) = Σ wᵢ Nᵢ(u) Pᵢ / Σ wᵢ Nᵢ(u). A heavier point pulls the curve towards itself; all weights equal give the ordinary B-spline.",
  "advanced.weights.label": "Weight of P{index}",
  "advanced.weights.none": "Select a control point to set its weight.",
  "advanced.weights.interpolation": "An interpolation's data points have no weights.",
  "advanced.weights.reset": "All weights 1",
  "advanced.weights.wasReset": "Every weight is 1 again.",
  "advanced.weights.invalid": "A weight must be a positive number.",
  "advanced.deBoor.heading": "de Boor's algorithm",
  "advanced.deBoor.caption":
    "At the current parameter u, level 0 is the p + 1 control points of its span; each next level cuts every leg of the one before at the ratio α = (u − tᵢ)/(tᵢ₊ₚ₊₁₋ᵣ − tᵢ), and the last point is Q(u). The check box “de Boor construction” (Layers) shows it; Play moves u along the curve.",
  "advanced.deBoor.previous": "Previous level",
  "advanced.deBoor.next": "Next level",
  "advanced.deBoor.all": "All levels",
  "advanced.deBoor.play": "Play the construction",
  "advanced.deBoor.stop": "Stop the construction",
  "advanced.deBoor.level": "Level {level} of {degree}: {count} points {points}.",
  "advanced.deBoor.done": "Level {degree} of {degree}: Q({u}) = {point}.",
  "advanced.deBoor.layerOff": "(Turn on “de Boor construction” to see it.)",
  "advanced.insert.heading": "Knot insertion",
  "advanced.insert.button": "Insert knot",
  "advanced.insert.caption":
    "At u = {u}, the current parameter: one more control point and one more knot, the same curve (Boehm's algorithm).",
  "advanced.insert.done":
    "Inserted the knot u = {u}: now {points} control points around the same curve. Undo takes it back.",
  "advanced.insert.before": "the polygon before",
  "advanced.insert.failed":
    "No knot inserted: it needs an open curve of control points, and a knot may be repeated at most degree times.",
  "advanced.interp.heading": "Interpolation",
  "advanced.interp.toggle": "Interpolate the points",
  "advanced.interp.caption":
    "The points become data D₀…: the curve passes through every one (the uniform cubic B-spline with natural ends, BSplineCurve.interpolate). Squares: its control points; dotted: from each D_j to P_{j+1}, the control point behind it. Dash-dotted: the notes' trick, every point triplicated: it passes through the data too, but runs straight between them.",
  "advanced.interp.summary":
    "{data} data points, {control} control points. Distance from D_j to P_{j+1}: largest {max}, mean {mean}.",
  "advanced.interp.data": "Data point",
  "advanced.interp.control": "Control point",
  "advanced.interp.distance": "Distance",
  "advanced.interp.tooFew": "Add data points: the curve needs at least 2 (3 when closed).",
  "advanced.interp.use": "Use these control points",
  "advanced.interp.used":
    "The {count} control points are now the figure's points: the same curve, as the B-spline of its control points.",
  "advanced.counts": "{points} control points · degree {degree} · {spans} spans ({first}…{last})",
  "advanced.countsInterpolation":
    "{points} data points · {control} control points · {spans} segments",
  "advanced.readout": "u = {u} · span {span} · Q = ({x}, {y})",
  "advanced.readoutValue": "u = {u}, span {span}",
  "advanced.state.degree": "the degree (an integer from 1 to 7, got {value})",
  "advanced.state.knots": "the knots (a list of numbers)",
  "advanced.state.weights": "the weights (a list of positive numbers)",
  "advanced.state.interpolate": "“interpolate” (true or false)",
  "advanced.state.curve": "degree, knots and weights ({reason})",
  "advanced.state.rejected": "degree, knots and weights (they do not fit these points)",
  "advanced.state.ignored": "Ignored from the link or the saved session: {problems}.",

  // ─── the demo's link and saved session: what is not read, what is not written ─
  "demo.state.points":
    "the points (pairs x,y of numbers within ±{max}, at most {count} of them; your figure is as it was)",
  "demo.state.field": "the value {key}={value}",
  "demo.state.encoding": "{key}= (not URL-encoded text)",
  "demo.state.tooMany": "{count} points, more than the {max} a link holds",
  "demo.state.far": "P{index} beyond ±{max}",
  "demo.state.notSaved":
    "Not saved and not in the link: {problems}. The last saved figure is kept; undo the last change to save again.",
  "advanced.io.ignored": "Ignored: {problems}.",
  "advanced.lesson.circle1":
    "No polynomial curve is an exact circle, but a rational one is. This curve has degree 2, nine control points on a square around the centre (P₀ = P₈), the knots 0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4 (a double knot at each quarter) and the weights 1, √½, 1, √½, …: each quarter is the conic arc Q(u) = (w₀N₀P₀ + w₁N₁P₁ + w₂N₂P₂)/(w₀N₀ + w₁N₁ + w₂N₂).",
  "advanced.lesson.circle2":
    "Every point is at the same distance from the centre, to rounding. Change the weight of a corner (select it, then “Weight of P1” under Beyond the notes): heavier, the arc bulges towards the corner; lighter, it flattens; weight 1 gives an ordinary parabola.",
  "advanced.lesson.circle3":
    "The de Boor construction is on: press Play, or step through its two levels. At the double knots the curve is only C¹: its curvature comb is constant on the circle.",
  // ─── the student half of #11: plotting, forward differences, speed, derivation, exercises ───
  "plotting.heading": "Plotting: brute force, as the notes draw it",
  "plotting.intro":
    "The notes plot each segment by evaluating x(t) and y(t) at t = 0, δ, 2δ, … and joining the points with MoveTo/LineTo. With a coarse step the facets of the polyline show over the exact curve.",
  "plotting.polyline": "Join the samples with lines (MoveTo/LineTo)",
  "plotting.method": "Evaluate by",
  "plotting.method.direct": "Brute force (each point on its own)",
  "plotting.method.fd": "Forward differences",
  "plotting.steps": "Sample step δ",
  "plotting.loop": "The loop over t",
  "plotting.loop.robust": "The library's: t = j / n, exactly 1 at the end",
  "plotting.loop.notes": "The notes': t += δ, in floating point",
  "plotting.code.notes": "The notes' loop",
  "plotting.code.robust": "The library's loop (sample)",
  "plotting.facts.runs":
    "With δ = {delta} the notes' loop runs {runs} times; its last values of t are {tail}, and it stops at t = {exit}.",
  "plotting.facts.notWhole":
    "1/δ is not a whole number, so no step lands on t = 1 and the end of every segment is missed; the library takes n = round(1/δ) = {n} steps of {step} instead.",
  "plotting.facts.exact":
    "δ is a binary fraction, exact in floating point: the loop runs {intended} times and ends exactly at t = 1.",
  "plotting.facts.lost":
    "In exact arithmetic it would run {intended} times: rounding makes t overshoot 1, so t = 1, the knot at the end of each segment, is never drawn (the rings on the figure). The next segment starts there with MoveTo, so the polyline has a gap before every knot.",
  "plotting.facts.short":
    "Its last t is {last}, a hair short of 1: the end point is drawn, but only by the luck of the rounding.",
  "plotting.facts.robust":
    "The library's loop runs {runs} times (n = {n}) and ends exactly at t = 1.",
  "plotting.lost.label": "lost: t = 1",
  "plotting.legend.notes":
    "On the figure: the notes' loop, each segment's polyline from its MoveTo; rings mark the points it loses.",
  "plotting.legend.robust":
    "On the figure: the samples joined by lines (dark), over the exact curve.",
  "differences.heading": "Forward differences, with numbers",
  "differences.intro":
    "Brute force multiplies at every sample. Forward differences get the next value from the last one by additions only. For f(t) = a t³ + b t² + c t + d (each coordinate of a segment) the differences at step δ are:",
  "differences.atZero": "At t = 0 they are the start values:",
  "differences.step": "Start from f₀, Δf₀, Δ²f₀ and Δ³f, then each step is three additions:",
  "differences.none":
    "Add points to get a curve: the numbers are computed for one of its segments.",
  "differences.segment":
    "{segment} at δ = 1/{n} = {delta}, with a = {a}, b = {b}, c = {c}, d = {d} (x, y). Select another segment to see its numbers.",
  "differences.start.caption": "The start values, once per segment",
  "differences.formula": "formula",
  "differences.axis": "Coordinate",
  "differences.steps.caption":
    "Step by step for {axis} (Δ³f = {d3} throughout): each row is the row above plus its right-hand neighbour.",
  "differences.library": "library (Horner)",
  "differences.skipped": "… the same three additions for every row …",
  "differences.check":
    "Largest difference from the library's Horner values in this table: {worst} (rounding only).",
  "speed.heading": "Speed: counted and measured",
  "speed.intro":
    "How much work is one sample point? The operations below are counted by running each method over an arithmetic that counts (x and y together; the loop's own t = j/n is not counted).",
  "speed.ops.caption": "Operations per sample point (x and y)",
  "speed.ops.method": "method",
  "speed.ops.perSegment": "once per segment",
  "speed.ops.setUp": "{mul} ×, {add} +",
  "speed.method.brute-force": "Brute force (the notes: a·t·t·t + …)",
  "speed.method.horner": "Horner: ((a·t + b)·t + c)·t + d",
  "speed.method.forward-differences": "Forward differences",
  "speed.method.de-casteljau": "de Casteljau on the Bézier form",
  "speed.short.brute-force": "brute force",
  "speed.short.horner": "Horner",
  "speed.short.forward-differences": "forward differences",
  "speed.short.de-casteljau": "de Casteljau",
  "speed.ops.note":
    "Computing t² and t³ once for x and y brings brute force down to 8 multiplications. Counting operations is not timing them: reading and writing memory costs too, as the measurement shows.",
  "speed.run": "Measure on this device",
  "speed.stop": "Stop measuring",
  "speed.progress": "Measuring… {done} of {total} methods (the page stays usable).",
  "speed.caption":
    "Measured on this device, just now: {points} points per method, median of 5 runs. Shorter bars are faster; times vary from run to run.",
  "speed.time": "time",
  "speed.rate": "M points/s",
  "speed.bar": "relative",
  "speed.where.wasm": "WASM core",
  "speed.where.js": "JavaScript",
  "speed.stopped": "Stopped. The bars show the methods measured so far.",
  "speed.done": "Done: {cases} methods measured on this device.",
  "speed.failed": "The measurement failed: {message}",
  "derivation.heading": "Where d comes from: the derivation, interactively",
  "derivation.intro":
    "Each segment is Q(t) = a t³ + b t² + c t + d, so Q′(t) = 3a t² + 2b t + c and Q″(t) = 6a t + 2b. The four continuity conditions of the notes fix the derivatives at both ends (corrected as in the lesson):",
  "derivation.free":
    "d appears in none of them: they fix a, b and c and leave d free. Shift d and the selected segment slides as a whole (dashed on the figure); its tangents at both ends stay exactly those of the real segment, but it no longer meets its neighbours.",
  "derivation.shiftX": "Shift d: x",
  "derivation.shiftY": "y",
  "derivation.pin": "Pin d (the notes' condition)",
  "derivation.none": "Add points to get a curve, and select a segment.",
  "derivation.pinned":
    "{segment}: d = {d}, pinned by the notes' condition. Move a slider to set d free.",
  "derivation.sliding":
    "{segment} with d = {d} instead of {pinned}: Q′ at the start is still {start}, at the end still {end} (the arrows on the figure), but both joins are now {gap} px apart. Pin d to join the curve up.",
  "derivation.shifted.label": "{segment} with d shifted",
  "derivation.condition":
    "The notes pick the start of the segment: Pᵢ₋₂, the control point at the knot tᵢ, pulls 4 times as hard as its neighbours on either side:",
  "derivation.weights": "Show the knot's weights 1/6, 4/6, 1/6 on the figure",
  "derivation.pull.hint":
    "Drag Pᵢ₋₃, Pᵢ₋₂ or Pᵢ₋₁ of the selected segment (or move it with the arrow keys) and compare how far the knot moves.",
  "derivation.pull":
    "You moved {point} by {moved} px; the knot {at} moved {knot} px: {ratio} of it.",
  "exercises.heading": "Exercises",
  "exercises.hint": "Hint",
  "exercises.hideHint": "Hide the hint",
  "exercises.done": "Done",
  "exercises.todo": "Not done yet",
  "exercises.solved": "Exercise done: {task}",
  "exercises.progress": "{done} of {total} done in this lesson · {all} of {allTotal} in all",
  "exercises.reset": "Start this lesson's exercises again",
  "exercises.check": "Check",
  "exercises.wrong": "Not yet: try again.",
  "exercise.draftsman.four.task": "Drag one point so that exactly four segments change.",
  "exercise.draftsman.four.hint":
    "A point belongs to every segment whose four points include it. Select a point first: the highlighted segments are the ones it changes.",
  "exercise.draftsman.four.done":
    "Pᵢ belongs to Qᵢ, Qᵢ₊₁, Qᵢ₊₂ and Qᵢ₊₃: four segments, the most one point can change.",
  "exercise.draftsman.one.task": "Now move a point that changes only one segment.",
  "exercise.draftsman.one.hint": "Try one of the two ends of the control polygon.",
  "exercise.draftsman.one.done": "P₀ belongs only to Q₃, and Pₘ only to Qₘ.",
  "exercise.segments.six.task":
    "Give the open curve exactly six segments. How many control points does that take?",
  "exercise.segments.six.hint":
    "m + 1 points make m − 2 segments: click an empty spot of the figure to add a point.",
  "exercise.segments.six.done": "Nine points P₀…P₈ (m = 8) give the six segments Q₃…Q₈.",
  "exercise.segments.which.task": "Select the segment that is determined by P₂, P₃, P₄ and P₅.",
  "exercise.segments.which.hint":
    "Qᵢ is determined by Pᵢ₋₃ … Pᵢ: which i ends with P₅? Click that segment or choose it in the Segment list.",
  "exercise.segments.which.done": "Q₅: its last control point names it.",
  "exercise.matrix.d.task":
    "In the derivation panel, shift d and watch the tangents at both ends; then pin d again.",
  "exercise.matrix.d.hint":
    "Move the “Shift d” sliders (under the matrix equation), then press “Pin d”.",
  "exercise.matrix.d.done":
    "The four conditions never mention d: any d keeps the end derivatives. Only Q(0) = (Pᵢ₋₃ + 4Pᵢ₋₂ + Pᵢ₋₁)/6 fixes it, and then the segments join.",
  "exercise.matrix.pull.task":
    "Show the knot's weights and drag the control point that pulls four times as hard.",
  "exercise.matrix.pull.hint":
    "Tick “Show the knot's weights” in the derivation panel. For the selected segment Q₄ (i = 4) the point is Pᵢ₋₂.",
  "exercise.matrix.pull.done": "The knot moved 4/6 as far as Pᵢ₋₂: the middle weight of 1, 4, 1.",
  "exercise.blending.equal.task": "Find a t where Bᵢ₋₂ and Bᵢ₋₁ are equal.",
  "exercise.blending.equal.hint":
    "Pause, then move the parameter slider (or drag Q(u) along the curve) and watch the weights list.",
  "exercise.blending.equal.done":
    "At t = ½ both are 23/48: the two middle functions are mirror images of each other.",
  "exercise.blending.knot.task":
    "Put the cursor exactly on a knot. Which weights do the four points get there?",
  "exercise.blending.knot.hint":
    "Set the step to “1 (a segment)” and press Step ▶, or press Page Down on the slider.",
  "exercise.blending.knot.label": "The weights at a knot",
  "exercise.blending.knot.quarters": "1/4, 1/4, 1/4, 1/4",
  "exercise.blending.knot.141": "1/6, 4/6, 1/6, 0",
  "exercise.blending.knot.halves": "0, 1/2, 1/2, 0",
  "exercise.blending.knot.done":
    "1/6, 4/6, 1/6 and 0: at a knot only three points count, the middle one four times as much.",
  "exercise.plotting.facets.task":
    "Make the facets obvious: draw the polyline with only two lines per segment.",
  "exercise.plotting.facets.hint":
    "In the brute-force panel: δ = 0.5, and join the samples with lines.",
  "exercise.plotting.facets.done": "δ = 0.5: three samples per segment, two straight lines.",
  "exercise.plotting.count.task":
    "How many times does the notes' loop for (t = 0; t <= 1; t += δ) run for δ = 0.05?",
  "exercise.plotting.count.hint":
    "In the brute-force panel choose “The notes'” loop and δ = 0.05: it counts for you.",
  "exercise.plotting.count.label": "Number of runs",
  "exercise.plotting.count.done":
    "20, not 21: after 20 additions t = 1.0000000000000002 > 1, so t = 1, the knot, is never drawn.",
  "exercise.plotting.forward.task":
    "Plot the samples by forward differences and compare them with brute force.",
  "exercise.plotting.forward.hint":
    "Choose “Forward differences” under Sampling method (or in the brute-force panel).",
  "exercise.plotting.forward.done":
    "The largest distance between the two sets of points is rounding error: the same points, by additions only.",
  "exercise.closed.count.task": "Close the curve and count its segments.",
  "exercise.closed.count.hint":
    "Tick “Closed curve” and count the colours, or read the counts line.",
  "exercise.closed.count.label": "Segments",
  "exercise.closed.count.done":
    "A closed curve with n points has n segments: the indices wrap around.",
  "exercise.closed.three.task": "Make a closed curve from only three control points.",
  "exercise.closed.three.hint":
    "With “Closed curve” on, select points and delete them until three are left.",
  "exercise.closed.three.done": "Three points are the fewest a closed curve needs: three segments.",
  "exercise.interpolation.through.task": "Make the curve pass through P₁ without moving P₁.",
  "exercise.interpolation.through.hint": "Select P₁ and press “Triplicate point”.",
  "exercise.interpolation.through.done":
    "With P₁ three times, the knot between them is (P₁ + 4P₁ + P₁)/6 = P₁.",
  "exercise.interpolation.ends.task": "Make the curve start at P₀ and end at the last point.",
  "exercise.interpolation.ends.hint": "“Clamp the ends” triplicates the first and the last point.",
  "exercise.interpolation.ends.done":
    "Clamped: each end is a triple point, so the curve reaches it.",
  "exercise.properties.hull.task":
    "Drag points to make the selected segment leave the convex hull of its four points. You can't: why?",
  "exercise.properties.hull.hint":
    "Drag any of its four points as far as you like and watch the shaded hull; then think of the blending functions.",
  "exercise.properties.hull.label": "Why does the segment stay inside?",
  "exercise.properties.hull.straight": "Because the segment is nearly straight",
  "exercise.properties.hull.weights":
    "Because its weights are never negative and sum to 1: every point is an average of the four",
  "exercise.properties.hull.figure": "Because the figure keeps the points apart",
  "exercise.properties.hull.done":
    "Q(t) = Σ Bⱼ(t) Pⱼ with Bⱼ ≥ 0 and Σ Bⱼ = 1 is a convex combination: always inside the hull.",
  "exercise.properties.affine.task":
    "Apply an affine map to the points and check that the curve is transformed with them.",
  "exercise.properties.affine.hint":
    "Move a slider in the Affine invariance panel, compare the two curves, then press “Apply to the figure”.",
  "exercise.properties.affine.done":
    "The curve of the moved points is the moved curve: the weights do not depend on where the points are.",
  "exercise.bezier.degree.task":
    "Add points until the single Bézier curve has degree 9. What degree do the B-spline segments have?",
  "exercise.bezier.degree.hint": "n points make a Bézier curve of degree n − 1: add three points.",
  "exercise.bezier.degree.done":
    "Ten points: the Bézier curve has degree 9, every B-spline segment is still cubic.",
  "exercise.bezier.global.task": "Drag P₃ and watch both curves. Which one changes everywhere?",
  "exercise.bezier.global.hint": "Drag P₃ a long way and look at the two ends of the figure.",
  "exercise.bezier.global.label": "Which curve changes everywhere?",
  "exercise.bezier.global.bspline": "The B-spline",
  "exercise.bezier.global.bezier": "The Bézier curve",
  "exercise.bezier.global.both": "Both",
  "exercise.bezier.global.done":
    "The Bézier curve: every point weights the whole curve. The B-spline moves only in the four segments of P₃.",
  "exercise.circle.radius.task": "How far from the centre is each point of this curve?",
  "exercise.circle.radius.hint":
    "Press Play and watch the distance, or compare the curve with the circle drawn through its first point.",
  "exercise.circle.radius.label": "Each point of the curve is",
  "exercise.circle.radius.nearly": "nearly, but not exactly, the same distance away",
  "exercise.circle.radius.same": "exactly the same distance away: it is a circle",
  "exercise.circle.radius.depends": "closer at the corners of the square",
  "exercise.circle.radius.done":
    "Exactly the same: with the weights √½ at the corners each quarter is a conic arc, a piece of the circle. A polynomial curve can only come close.",
  "exercise.circle.weight.task":
    "Give one corner of the square a weight of 1 or more and watch its arc.",
  "exercise.circle.weight.hint":
    "Select a corner point (an odd index: P₁, P₃, …) and change its weight under “Beyond the notes”.",
  "exercise.circle.weight.done":
    "Weight 1 turns the quarter into a parabola; heavier weights pull the arc towards the corner.",
  "view.fit": "Fit to view",
  "view.design": "The view shows the figure's design area: every point is in it.",
  "view.all":
    "The view now shows all {count} points; Fit to view again returns to the design area once they are back in it.",
  "view.far":
    "The imported points reach {where}, far outside the {size} figure: the view was fitted to show them all. Check the coordinates if that is not what you meant.",
  "view.importFitted":
    "Some imported points lay outside the figure: the view was fitted to show them all.",
  "view.affineFitted":
    "The transformed points left the figure: the view was fitted to show them all.",
  "lesson.changed":
    "The figure is now yours: the text above describes it as the lesson set it up, and “Reset this lesson's figure” brings that back.",
  "lesson.tooFew":
    "The figure has {count} points now, too few for a curve (4 for an open curve, 3 for a closed one): the text above describes the lesson's own figure. Add points, or reset the lesson's figure.",
} as const;

/** The keys of the demo's own string tables. */
export type DemoStringKey = keyof typeof demoEn;
