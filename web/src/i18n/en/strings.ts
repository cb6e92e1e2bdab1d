/**
 * The English strings of the figure and the element (`figure/`, `element/`, `element/embed.ts`): the
 * default and the reference table, and all that `standalone.js` carries. Every user-visible
 * string (accessible names included) has a key here or, for the demo's own panels, in
 * `en/demo.ts`; `{name}` marks a parameter (numbers in it are formatted for the locale). A plural
 * is two keys, `….one` and `….other` (`t.plural(key, count)`).
 *
 * Add a key here and its translation to every other table (`de/strings.ts`); a unit test checks that
 * the tables have the same keys and parameters. Keep the keys flat and one block per feature,
 * so that work on different features merges without conflicts. Only keys that code outside
 * `demo/` uses belong here (the demo's translator, `demo.ts`, sees both tables): every key here
 * costs every page that loads the standalone element.
 * @module
 */
export const en = {
  // ─── the language itself ──────────────────────────────────────────────────
  /** Between the two numbers of a coordinate pair: "(1.5, 2)". */
  "number.pairSeparator": ", ",

  // ─── counts ───────────────────────────────────────────────────────────────
  "count.points.one": "{count} control point",
  "count.points.other": "{count} control points",
  "count.segments.one": "{count} segment",
  "count.segments.other": "{count} segments",

  // ─── the figure (shared by the demo and the element) ──────────────────────
  "figure.label": "B-spline figure",
  "figure.help":
    "Arrow keys move the point by 1 (with Shift by 10). Delete removes it. Enter selects it. Ctrl+Z undoes.",
  "figure.helpRoving":
    "Arrow keys move the point by 1 (with Shift by 10). Delete removes it. Enter selects it. Ctrl+Z undoes. Page Up and Page Down go to the previous and the next point.",
  "figure.canvasReduced":
    "This figure is larger than a browser can draw at full resolution: it is drawn at {percent} % of it. A smaller width or height draws it sharp.",
  "figure.limit.points":
    "A figure here holds at most {max} control points: nothing was added. Delete points first, or start a new figure.",
  "figure.limit.coordinate":
    "Points stay within ±{max} here: that edit would take one beyond, so it was not made.",
  "figure.handle": "Control point P{index} at {position}",
  "figure.hint.open.one": "Add {count} more point to see the first segment Q₃",
  "figure.hint.open.other": "Add {count} more points to see the first segment Q₃",
  "figure.hint.closed.one": "Add {count} more point to see the closed curve",
  "figure.hint.closed.other": "Add {count} more points to see the closed curve",
  "figure.description.open": "Open uniform cubic B-spline: {points}, {segments}{range}",
  "figure.description.closed": "Closed uniform cubic B-spline: {points}, {segments}{range}",
  "figure.selected.point": "{point} selected.",
  "figure.selected.pointShapes": "{point} selected: it shapes {segments}.",
  "figure.selected.segment": "{segment} selected: made by {points}, inside their convex hull.",
  "figure.movePrompt": "Click where {point} should go. Escape cancels.",
  "figure.readOnly": "This figure is read-only.",
  "figure.deleteMissing": "There is no control point P{index} to delete.",
  "figure.clamp.closed": "Clamping the ends applies to open curves only.",
  "figure.clamp.few": "Add at least 2 points before clamping the ends.",
  "figure.clamp.done": "The ends are already clamped.",

  // ─── <bspline-demo> ───────────────────────────────────────────────────────
  "element.play": "Play",
  "element.pause": "Pause",
  "element.parameter": "Global parameter u",
  "element.parameterValue": "u = {u}, segment {segment}, local t = {t}",
  "element.readout": "u = {u} · {segment}, t = {t}",
  "element.blendingWeights": "Blending functions at t = {t}: {weights}",

  // ─── a failed load of the WebAssembly core (the demo and every element) ──
  "load.csp":
    "The B-spline core (WebAssembly) was blocked by this page's Content-Security-Policy. To allow it, add 'wasm-unsafe-eval' to script-src: script-src 'self' 'wasm-unsafe-eval'.",
  "load.http":
    "The B-spline core could not be loaded: {url} answered HTTP {status}. Put the .wasm file at that address (or allow the server to send it).",
  "load.network":
    "The B-spline core could not be fetched from {url} ({detail}). Check the address; under a Content-Security-Policy, connect-src must allow it.",
  "load.compile":
    "The file at {url} is not the B-spline core (WebAssembly): it did not compile ({detail}).",
  "load.compile.inline": "The B-spline core (WebAssembly) did not compile ({detail}).",
  "load.unknown": "The B-spline core (WebAssembly) could not be loaded ({detail}).",

  // ─── the element's attribute messages (the attribute names stay as written) ─
  "attr.points.json": "points: expected a JSON array of [x, y] pairs ({detail})",
  "attr.points.notArray": "expected an array of [x, y] pairs, got {value}",
  "attr.points.length.one": "P{index} has {count} value, expected an [x, y] pair",
  "attr.points.length.other": "P{index} has {count} values, expected an [x, y] pair",
  "attr.points.tooMany": "{count} points, more than the {max} a figure holds",
  "attr.points.notPair": "P{index} is {value}, expected an [x, y] pair",
  "attr.coordinate.notNumber": "{where} is {value}, expected a number",
  "attr.coordinate.notFinite": "{where} is {value}, expected a finite number",
  "attr.value.array": "an array",
  "attr.value.object": "an object",
  "attr.value.text": "the text {text}",
  "attr.value.type": "a {type}",
  "attr.tooFew.open.one":
    "points: {count} point makes no segment; an open curve needs at least {need}",
  "attr.tooFew.open.other":
    "points: {count} points make no segment; an open curve needs at least {need}",
  "attr.tooFew.closed.one":
    "points: {count} point makes no segment; a closed curve needs at least {need}",
  "attr.tooFew.closed.other":
    "points: {count} points make no segment; a closed curve needs at least {need}",
  "attr.number.nan": "{name}: expected a number of {unit}, got {text}",
  "attr.number.range": "{name}: {value} is outside {min}…{max} {unit}",
  "attr.unit.pixels": "pixels",
  "attr.unit.speed": "segments per second",
  "attr.layers.mixed":
    "layers: use either a list of names or only +name/-name changes, not both ({text})",
  "attr.layers.unknown.one": "layers: unknown name {names} (known: {known})",
  "attr.layers.unknown.other": "layers: unknown names {names} (known: {known})",
  "attr.lesson.unknown": "lesson: unknown lesson {name} (known: {known})",

  // ─── the lesson presets' captions (the element's `lesson`), by preset name ─
  "preset.local-control.caption":
    "Local control: P₄ shapes only Q₄…Q₇, the four segments it belongs to. Select or drag it: Q₃ and Q₈ do not move.",
  "preset.segments.caption":
    "Seven points, four segments Q₃…Q₆: Q₃ is selected, determined by P₀…P₃ alone; the knots are where the segments meet.",
  "preset.continuity.caption":
    "At the knot t₄, where Q₃ ends and Q₄ begins, both segments have the same Q′ and Q″: the conditions that fix the basis matrix.",
  "preset.convex-hull.caption":
    "Each segment lies inside the convex hull of its four control points.",
  "preset.closed-m6.caption":
    "Closed curve, m = 6: P₄ = P₀, P₅ = P₁, P₆ = P₂, so the segments Q₃…Q₆ join into a loop. Drag P₄ off P₀ to open it.",
  "preset.triplicate.caption":
    "P₃ = P₄ = P₅: a control point repeated three times is interpolated.",
  "preset.bezier-vs-bspline.caption":
    "The same seven points as a uniform cubic B-spline (four segments, local) and as one Bézier curve of degree 6 (dashed, global).",
  "preset.forward-differences.caption":
    "Samples at δ = 0.05 computed by forward differences: three additions per point.",
  "preset.smoothness.caption":
    "Level-2 continuity: the curvature comb changes smoothly across every knot, even when you drag a point.",
  "preset.blending.caption":
    "Q(t) = Σ B(t)·P: the four blending functions weight the four control points of a segment.",

  // ── #9 advanced mode: the figure's words for general curves ──────────────────
  "advanced.figure.dataHandle": "Data point D{index} at ({x}, {y})",
  "advanced.figure.describe":
    "Open B-spline of degree {degree}: {points} control points, {spans} spans",
  "advanced.figure.describeClosed":
    "Closed B-spline of degree {degree}: {points} control points, {spans} spans",
  "advanced.figure.describeRational":
    "Open rational B-spline (NURBS) of degree {degree}: {points} control points, {spans} spans",
  "advanced.figure.describeRationalClosed":
    "Closed rational B-spline (NURBS) of degree {degree}: {points} control points, {spans} spans",
  "advanced.figure.describeInterpolation":
    "Uniform cubic B-spline through {points} data points: {spans} segments",
  "advanced.figure.describeInterpolationClosed":
    "Closed uniform cubic B-spline through {points} data points: {spans} segments",
  "advanced.figure.dataSelected":
    "{point} selected: the curve passes through it; moving it moves every control point.",
  "advanced.figure.pointShapes": "{point} selected: it shapes {spans}.",
  "advanced.figure.pointSelected": "{point} selected.",
  "advanced.figure.spanSelected": "{span} selected: made by {points}, inside their convex hull.",
} as const;

/** The keys of the string tables. */
export type StringKey = keyof typeof en;
