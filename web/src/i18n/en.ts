/**
 * The English strings of the demo and the element: the default and the reference table. Every
 * user-visible string (accessible names included) has a key here; `{name}` marks a parameter.
 * Add a key here and its translation to every other table (`de.ts`); a unit test checks that
 * the tables have the same keys and parameters.
 * @module
 */
export const en = {
  "language.name": "English",
  // ── The student half of #11: plotting, forward differences, speed, derivation, exercises ──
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
  "speed.rate": "million points/s",
  "speed.bar": "time, relative",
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
} as const;

/** The keys of the string tables. */
export type StringKey = keyof typeof en;
