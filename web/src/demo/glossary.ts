/**
 * Terms whose meaning differs between sources. Static markup written for this demo.
 * @module
 */
import { h } from "./dom.js";

export interface GlossaryEntry {
  term: string;
  html: string;
}

export const GLOSSARY: readonly GlossaryEntry[] = [
  {
    term: "Open, clamped, closed",
    html: `<p><strong>Here and in the notes</strong>, an <em>open</em> curve is simply not closed: n points give
n − 3 segments and the curve starts near P₁ and ends near P<sub>n−2</sub>, not at the end points.</p>
<p>In many textbooks (e.g. Hearn &amp; Baker, Rogers) an <em>open uniform</em> B-spline instead has repeated
end knots, so it <em>does</em> start at P₀ and end at P<sub>m</sub>; CAD and NURBS literature calls that
<em>clamped</em>. This demo's “Clamp the ends” gets end interpolation the notes' way, by triplicating the end
points: it passes through the same end points but is not the same curve as the clamped-knot one.</p>
<p><em>Closed</em> (also <em>periodic</em>) curves wrap around: indices are taken mod n, n points give n
segments, which equals repeating the first three points at the end.</p>`,
  },
  {
    term: "Knot",
    html: `<p>The notes call the <em>join point</em> of two segments on the curve a knot. In general B-spline
theory a knot is a <em>parameter value</em> t<sub>i</sub> (an entry of the knot vector); the point
Q(t<sub>i</sub>) is then a <em>knot point</em> or <em>joint</em>. Both meanings are used; this demo marks
the points on the curve and labels the parameter values u = 0, 1, 2, ….</p>`,
  },
  {
    term: "Segment",
    html: `<p>A segment is the piece of the curve between two consecutive knots: one cubic polynomial. The notes
number segments Q₃…Q<sub>m</sub> by their <em>last</em> control point; other texts number them from 0 or
by their first control point. The library's API uses 0-based k: k = i − 3, segment k uses
P<sub>k</sub>…P<sub>k+3</sub>.</p>`,
  },
  {
    term: "Control point vs de Boor point",
    html: `<p>The same thing: the points P<sub>i</sub> that shape the curve. Graphics texts say control points
(or control vertices); CAGD texts often say de Boor points, after Carl de Boor's evaluation algorithm; the
polygon through them is the control polygon or de Boor polygon. A Bézier curve's control points are a
different set: each B-spline segment has its own four Bézier points (Layers → Bézier control points).</p>`,
  },
  {
    term: "Uniform",
    html: `<p><em>Uniform</em> means equally spaced knots: t<sub>i+1</sub> = t<sub>i</sub> + 1, so every segment
uses the same matrix M<sub>BS</sub> and the same blending functions. <em>Non-uniform</em> B-splines (and
NURBS) allow any non-decreasing knot vector. Some books write “uniform periodic” for what is here just
“uniform”, and “open uniform” for uniform with repeated end knots (see Open, clamped, closed).</p>`,
  },
  {
    term: "Order and degree",
    html: `<p>The subscript 4 in the notes' B<sub>i,4</sub> is the <em>order</em> (number of coefficients); the
polynomials are of <em>degree</em> 3. “Cubic B-spline” and “B-spline of order 4” are the same thing.</p>`,
  },
];

/** Fills `host` with one `<details>` per term. */
export function mountGlossary(host: HTMLElement): void {
  host.replaceChildren(
    ...GLOSSARY.map((g) => {
      const body = h("div", { class: "glossary-text" });
      body.innerHTML = g.html; // static markup from this module
      return h("details", {}, h("summary", { text: g.term }), body);
    }),
  );
}
