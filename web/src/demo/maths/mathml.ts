/**
 * MathML built with DOM APIs (no markup strings, so it runs under the site's strict CSP and
 * carries data safely): the demo's formulas are real mathematics that screen readers read as
 * such and that scale with the text. Native MathML Core (Chromium 109+, Firefox, Safari).
 * @module
 */

export const MATHML_NS = "http://www.w3.org/1998/Math/MathML";

/** A child of a MathML element: an element, or text (wrapped as `<mi>`, `<mn>` or `<mo>`). */
export type MathChild = Element | string | number;

function el(tag: string, attrs: Record<string, string> = {}, children: MathChild[] = []): Element {
  const e = document.createElementNS(MATHML_NS, tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  for (const c of children) e.append(wrap(c));
  return e;
}

const OPERATORS = new Set([
  "+",
  "−",
  "-",
  "=",
  "·",
  "×",
  "(",
  ")",
  "[",
  "]",
  ",",
  "⇒",
  "/",
  "′",
  "″",
  "‴",
  "…",
  "Σ",
  "≈",
  "≤",
  "<",
  ">",
]);

/** Text becomes `<mn>` (a number), `<mo>` (an operator) or `<mi>` (a name). */
function wrap(c: MathChild): Element {
  if (typeof c === "number") return num(c);
  if (typeof c !== "string") return c;
  if (/^[0-9.]+$/.test(c)) return mn(c);
  if (OPERATORS.has(c)) return mo(c);
  return mi(c);
}

/** A `<math>` element; `block` displays it on its own line. */
export function math(display: "block" | "inline", ...children: MathChild[]): Element {
  return el("math", display === "block" ? { display: "block" } : {}, children);
}

export const mi = (name: string, attrs: Record<string, string> = {}): Element => {
  const e = el("mi", attrs);
  e.textContent = name;
  return e;
};
export const mn = (value: string): Element => {
  const e = el("mn");
  e.textContent = value;
  return e;
};
export const mo = (op: string, attrs: Record<string, string> = {}): Element => {
  const e = el("mo", attrs);
  e.textContent = op;
  return e;
};
export const mtext = (text: string): Element => {
  const e = el("mtext");
  e.textContent = text;
  return e;
};
export const mrow = (...children: MathChild[]): Element => el("mrow", {}, children);
export const msub = (base: MathChild, sub: MathChild): Element => el("msub", {}, [base, sub]);
export const msup = (base: MathChild, sup: MathChild): Element => el("msup", {}, [base, sup]);
export const msubsup = (base: MathChild, sub: MathChild, sup: MathChild): Element =>
  el("msubsup", {}, [base, sub, sup]);
export const mfrac = (num: MathChild, den: MathChild): Element => el("mfrac", {}, [num, den]);
export const munderover = (base: MathChild, under: MathChild, over: MathChild): Element =>
  el("munderover", {}, [base, under, over]);

/** A number with a real minus sign, rounded to `digits` decimals (no "−0"). */
export function num(v: number, digits?: number): Element {
  let text = digits === undefined ? String(v) : v.toFixed(digits);
  if (/^-0(\.0+)?$/.test(text)) text = text.slice(1);
  if (text.startsWith("-")) return mrow(mo("−"), mn(text.slice(1)));
  return mn(text);
}

/** `( … )` or `[ … ]` around `content`, stretching with it. */
export function fenced(open: string, content: MathChild, close: string): Element {
  return mrow(mo(open, { fence: "true" }), content, mo(close, { fence: "true" }));
}

/** A table of cells (a matrix body, without brackets). */
export function mtable(rows: MathChild[][], attrs: Record<string, string> = {}): Element {
  return el(
    "mtable",
    attrs,
    rows.map((row) =>
      el(
        "mtr",
        {},
        row.map((cell) => el("mtd", {}, [cell])),
      ),
    ),
  );
}

/** A matrix in square brackets, its numbers aligned on the right (CSS class "matrix"). */
export function matrix(rows: MathChild[][], attrs: Record<string, string> = {}): Element {
  return fenced("[", mtable(rows, { class: "matrix", ...attrs }), "]");
}

/** A column vector in square brackets, its entries aligned on the left (CSS class "column"). */
export function column(cells: MathChild[]): Element {
  return matrix(
    cells.map((c) => [c]),
    { class: "column" },
  );
}

/** Terms joined by + and −: a term with a negative `sign` gets "−" (the first one a leading "−"). */
export function sum(terms: { sign: 1 | -1; term: MathChild }[]): Element {
  const out: MathChild[] = [];
  terms.forEach(({ sign, term }, k) => {
    if (k > 0 || sign < 0) out.push(sign < 0 ? "−" : "+");
    out.push(term);
  });
  return mrow(...out);
}
