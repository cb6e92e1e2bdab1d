/**
 * The English strings of one part of the demo's own panels: the student half of #11: the panels on
 * plotting (brute force), forward differences, speed, the derivation of d, and the exercises. One
 * of the parts `en/demo.ts` joins into `demoEn`; `de/demo-classroom.ts` has the same keys in
 * German.
 * @module
 */
export const demoEnClassroom = {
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
    "Set “Step size Δu” to “1 (a segment)” and press “Forward ▶”: u goes to the next knot. Then read the weights list.",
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
    "The centre is (320, 180). Move the parameter slider and read Q in the readout under it: work out √((x − 320)² + (y − 180)²) at several u and compare.",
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
} as const;

/** The keys of this part. */
export type DemoClassroomKey = keyof typeof demoEnClassroom;
