/**
 * The English strings of one part of the demo's own panels: #9, advanced mode: the panel “Beyond
 * the notes” (general degree, knot vectors, weights, de Boor, knot insertion, interpolation) and
 * the exact-circle lesson. One of the parts `en/demo.ts` joins into `demoEn`;
 * `de/demo-advanced.ts` has the same keys in German.
 * @module
 */
export const demoEnAdvanced = {
  // ── #9 advanced mode: the demo's panel "Beyond the notes" ────────────────────
  "advanced.heading": "Beyond the notes",
  /** The layer table's label of the de Boor layer (model/model.ts LAYERS), for the layer labels' conversion. */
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
  "advanced.knots.some":
    "The plot draws every {stride}th of the {count} basis functions (N₀, {last}, …) and the selected point's: all of them would be a solid band.",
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
  "advanced.weights.invalid":
    "A weight is a number from {min} to {max}: this one is not used (the curve keeps the weight it had).",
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
  "advanced.interp.more": "… {count} more data points (the table lists the first {shown})",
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
  "advanced.io.ignored": "Ignored: {problems}.",
  "advanced.lesson.circle1":
    "No polynomial curve is an exact circle, but a rational one is. This curve has degree 2, nine control points on a square around the centre (P₀ = P₈), the knots 0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4 (a double knot at each quarter) and the weights 1, √½, 1, √½, …: each quarter is the conic arc Q(u) = (w₀N₀P₀ + w₁N₁P₁ + w₂N₂P₂)/(w₀N₀ + w₁N₁ + w₂N₂).",
  "advanced.lesson.circle2":
    "Every point is at the same distance from the centre, to rounding. Change the weight of a corner (select it, then “Weight of P1” under Beyond the notes): heavier, the arc bulges towards the corner; lighter, it flattens; weight 1 gives an ordinary parabola.",
  "advanced.lesson.circle3":
    "The de Boor construction is on: press Play, or step through its two levels. At the double knots the curve is only C¹: its curvature comb is constant on the circle.",
} as const;

/** The keys of this part. */
export type DemoAdvancedKey = keyof typeof demoEnAdvanced;
