/**
 * The notes' formulas as MathML (see mathml.ts), derived afresh and with the notes' misprints
 * corrected: the segment polynomial and its derivatives, the four continuity conditions and
 * their solution, d from the extra condition, the matrix equation (symbolic and with numbers),
 * the blending functions and the forward differences. Lessons name them in their text
 * (`<div data-formula="conditions"></div>`), panels call them directly.
 * @module
 */
import { BASIS_MATRIX } from "../../index.js";
import {
  column,
  fenced,
  type MathChild,
  math,
  matrix,
  mfrac,
  mi,
  mn,
  mo,
  mrow,
  msub,
  msup,
  mtable,
  mtext,
  munderover,
  num,
  sum,
} from "./mathml.js";

/** i, i−1, i−2, i−3 as an index. */
function index(offset: number): Element {
  return offset === 0 ? mi("i") : mrow(mi("i"), mo("−"), mn(String(offset)));
}

/** P_{i−offset}. */
export const P = (offset: number): Element => msub(mi("P"), index(offset));
/** B_{i−offset}(t). */
const B = (offset: number): Element =>
  mrow(msub(mi("B"), index(offset)), fenced("(", mi("t"), ")"));
const t = (power: number): MathChild => (power === 1 ? mi("t") : msup(mi("t"), mn(String(power))));
const delta = (power: number): MathChild =>
  power === 1 ? mi("δ") : msup(mi("δ"), mn(String(power)));
const times = (k: number, ...factors: MathChild[]): Element =>
  mrow(...(k === 1 ? [] : [mn(String(k))]), ...factors);
const sixth = (content: MathChild): Element => mfrac(content, mn("6"));
const half = (content: MathChild): Element => mfrac(content, mn("2"));
const Q = (primes = "", arg: MathChild = mi("t")): Element =>
  mrow(primes ? msup(mi("Q"), mo(primes)) : mi("Q"), fenced("(", arg, ")"));
const eq = (...sides: MathChild[]): Element => {
  const out: MathChild[] = [];
  sides.forEach((s, k) => {
    if (k > 0) out.push(mo("="));
    out.push(s);
  });
  return mrow(...out);
};
const minus = (a: MathChild, b: MathChild) => mrow(a, mo("−"), b);
const plus = (a: MathChild, b: MathChild) => mrow(a, mo("+"), b);

/** Rows of equations aligned on their columns (a `<math display="block">` table). */
function aligned(rows: MathChild[][]): Element {
  return math("block", mtable(rows, { class: "aligned" }));
}

/** Q_i(t) = a t³ + b t² + c t + d, 0 ≤ t ≤ 1; and its first two derivatives. */
export function segmentPolynomial(): Element {
  return aligned([
    [
      eq(
        Q(),
        sum([
          { sign: 1, term: mrow(mi("a"), t(3)) },
          { sign: 1, term: mrow(mi("b"), t(2)) },
          { sign: 1, term: mrow(mi("c"), mi("t")) },
          { sign: 1, term: mi("d") },
        ]),
      ),
      mtext(", "),
      mrow(mn("0"), mo("≤"), mi("t"), mo("≤"), mn("1")),
    ],
    [
      eq(Q("′"), plus(plus(times(3, mi("a"), t(2)), times(2, mi("b"), mi("t"))), mi("c"))),
      mtext(""),
      mtext(""),
    ],
    [eq(Q("″"), plus(times(6, mi("a"), mi("t")), times(2, mi("b")))), mtext(""), mtext("")],
  ]);
}

/**
 * The four continuity conditions (the slopes of the chords P_{i−3}P_{i−1} and P_{i−2}P_i, and the
 * changes of slope at the ends) and what each says about a, b, c. d appears in none of them.
 */
export function continuityConditions(): Element {
  const impl = (result: MathChild) => mrow(mo("⇒"), result);
  const rows: [string, Element, Element][] = [
    ["1.", eq(Q("′", mn("0")), half(minus(P(1), P(3)))), eq(mi("c"), half(minus(P(1), P(3))))],
    [
      "2.",
      eq(Q("′", mn("1")), half(minus(P(0), P(2)))),
      eq(plus(plus(times(3, mi("a")), times(2, mi("b"))), mi("c")), half(minus(P(0), P(2)))),
    ],
    [
      "3.",
      eq(
        Q("″", mn("0")),
        minus(fenced("(", minus(P(1), P(2)), ")"), fenced("(", minus(P(2), P(3)), ")")),
      ),
      eq(
        times(2, mi("b")),
        sum([
          { sign: 1, term: P(3) },
          { sign: -1, term: times(2, P(2)) },
          { sign: 1, term: P(1) },
        ]),
      ),
    ],
    [
      "4.",
      eq(
        Q("″", mn("1")),
        minus(fenced("(", minus(P(0), P(1)), ")"), fenced("(", minus(P(1), P(2)), ")")),
      ),
      eq(
        plus(times(6, mi("a")), times(2, mi("b"))),
        sum([
          { sign: 1, term: P(2) },
          { sign: -1, term: times(2, P(1)) },
          { sign: 1, term: P(0) },
        ]),
      ),
    ],
  ];
  // Each condition on one line, what it says about a, b, c on the next: narrow enough for a panel.
  return aligned(
    rows.flatMap(([n, condition, result]) => [
      [mn(n), condition],
      [mtext(""), impl(result)],
    ]),
  );
}

/** a, b, c from the four conditions, and d from the notes' extra condition Q(0) = (P_{i−3} + 4P_{i−2} + P_{i−1})/6. */
export function solution(): Element {
  const row = (name: string, coefficients: readonly number[]) => {
    const terms = coefficients
      .map((k, j) => ({ k, j }))
      .filter(({ k }) => k !== 0)
      .map(({ k, j }) => ({
        sign: (k < 0 ? -1 : 1) as 1 | -1,
        term: times(Math.abs(k), P(3 - j)),
      }));
    return [eq(mi(name), sixth(sum(terms)))];
  };
  const m6 = BASIS_MATRIX.map((r) => r.map((v) => Math.round(v * 6)));
  return aligned([row("a", m6[0]), row("b", m6[1]), row("c", m6[2]), row("d", m6[3])]);
}

/** The extra condition that pins d: the segment starts at (P_{i−3} + 4P_{i−2} + P_{i−1})/6. */
export function knotCondition(): Element {
  return math(
    "block",
    eq(
      Q("", mn("0")),
      mi("d"),
      sixth(
        sum([
          { sign: 1, term: P(3) },
          { sign: 1, term: times(4, P(2)) },
          { sign: 1, term: P(1) },
        ]),
      ),
    ),
  );
}

/** M_BS × 6 as integers (the 1/6 is written in front). */
export function basisMatrixTimesSix(): number[][] {
  return BASIS_MATRIX.map((row) => row.map((v) => Math.round(v * 6)));
}

/** [a b c d]ᵀ = ⅙ M · [P_{i−3} … P_i]ᵀ, symbolic. */
export function matrixEquation(): Element {
  const m = basisMatrixTimesSix().map((row) => row.map((v) => num(v)));
  return math(
    "block",
    eq(
      column(["a", "b", "c", "d"].map((n) => mi(n))),
      mrow(mfrac(mn("1"), mn("6")), matrix(m), column([P(3), P(2), P(1), P(0)])),
    ),
  );
}

/** The matrix equation of one axis with the actual numbers. */
export function matrixEquationWithNumbers(
  axis: "x" | "y",
  coefficients: readonly number[],
  inputs: readonly number[],
  pointIndices: readonly number[],
): Element {
  const m = basisMatrixTimesSix().map((row) => row.map((v) => num(v)));
  const lhs = column(
    ["a", "b", "c", "d"].map((n, k) => eq(msub(mi(n), mi(axis)), num(coefficients[k], 2))),
  );
  const rhs = column(
    inputs.map((v, k) =>
      eq(msub(mi("P"), mrow(mn(String(pointIndices[k])), mo(","), mi(axis))), num(v, 1)),
    ),
  );
  const e = math("block", eq(lhs, mrow(mfrac(mn("1"), mn("6")), matrix(m), rhs)));
  e.setAttribute("aria-label", `Matrix equation for ${axis}`);
  return e;
}

/** Q_i(t) = Σ_{j=0}^{3} B_{i−j}(t) P_{i−j} and the four blending functions (B_{i−1} with +3t). */
export function blendingFunctionFormulas(): Element {
  const Bsum = mrow(
    munderover(mo("Σ"), eq(mi("j"), mn("0")), mn("3")),
    mrow(msub(mi("B"), mrow(mi("i"), mo("−"), mi("j"))), fenced("(", mi("t"), ")")),
    msub(mi("P"), mrow(mi("i"), mo("−"), mi("j"))),
  );
  const cubic = (terms: { sign: 1 | -1; term: MathChild }[]) => sixth(sum(terms));
  return aligned([
    [eq(mrow(msub(mi("Q"), mi("i")), fenced("(", mi("t"), ")")), Bsum)],
    [eq(B(3), sixth(msup(fenced("(", minus(mn("1"), mi("t")), ")"), mn("3"))))],
    [
      eq(
        B(2),
        cubic([
          { sign: 1, term: times(3, t(3)) },
          { sign: -1, term: times(6, t(2)) },
          { sign: 1, term: mn("4") },
        ]),
      ),
    ],
    [
      eq(
        B(1),
        cubic([
          { sign: -1, term: times(3, t(3)) },
          { sign: 1, term: times(3, t(2)) },
          { sign: 1, term: times(3, mi("t")) },
          { sign: 1, term: mn("1") },
        ]),
      ),
    ],
    [eq(B(0), sixth(t(3)))],
  ]);
}

/** Δ, upright (a name, not an operator). */
const delta_ = (_: 1): Element => mi("Δ", { mathvariant: "normal" });

const D = (order: number, at: MathChild = mi("t")): Element => {
  const symbol = order === 1 ? delta_(1) : msup(delta_(1), mn(String(order)));
  return mrow(symbol, mi("f"), fenced("(", at, ")"));
};

/** Δᵏf₀. */
const start = (order: number): Element => {
  const symbol = order === 1 ? delta_(1) : msup(delta_(1), mn(String(order)));
  return mrow(symbol, msub(mi("f"), mn("0")));
};

/**
 * The forward differences of f(t) = a t³ + b t² + c t + d, derived: each line is the definition,
 * then (on the next line) what it comes to.
 */
export function differenceFormulas(): Element {
  const f = (arg: MathChild) => mrow(mi("f"), fenced("(", arg, ")"));
  const tPlus = () => plus(mi("t"), mi("δ"));
  const is = (rhs: MathChild) => mrow(mo("="), rhs);
  return aligned([
    [D(1), is(minus(f(tPlus()), f(mi("t"))))],
    [
      mtext(""),
      is(
        sum([
          { sign: 1, term: mrow(mn("3"), mi("a"), mi("δ"), t(2)) },
          {
            sign: 1,
            term: mrow(
              fenced(
                "(",
                plus(mrow(mn("3"), mi("a"), delta(2)), mrow(mn("2"), mi("b"), mi("δ"))),
                ")",
              ),
              mi("t"),
            ),
          },
          { sign: 1, term: mrow(mi("a"), delta(3)) },
          { sign: 1, term: mrow(mi("b"), delta(2)) },
          { sign: 1, term: mrow(mi("c"), mi("δ")) },
        ]),
      ),
    ],
    [D(2), is(minus(D(1, tPlus()), D(1)))],
    [
      mtext(""),
      is(
        sum([
          { sign: 1, term: mrow(mn("6"), mi("a"), delta(2), mi("t")) },
          { sign: 1, term: mrow(mn("6"), mi("a"), delta(3)) },
          { sign: 1, term: mrow(mn("2"), mi("b"), delta(2)) },
        ]),
      ),
    ],
    [D(3), is(minus(D(2, tPlus()), D(2)))],
    [mtext(""), mrow(is(mrow(mn("6"), mi("a"), delta(3))), mtext("\u00a0(a constant)"))],
  ]);
}

/** The start values at t = 0: f₀ = d, Δf₀ = aδ³ + bδ² + cδ, Δ²f₀ = 6aδ³ + 2bδ², Δ³f = 6aδ³. */
export function differenceStartFormulas(): Element {
  return aligned([
    [eq(msub(mi("f"), mn("0")), mi("d"))],
    [
      eq(
        start(1),
        sum([
          { sign: 1, term: mrow(mi("a"), delta(3)) },
          { sign: 1, term: mrow(mi("b"), delta(2)) },
          { sign: 1, term: mrow(mi("c"), mi("δ")) },
        ]),
      ),
    ],
    [
      eq(
        start(2),
        sum([
          { sign: 1, term: mrow(mn("6"), mi("a"), delta(3)) },
          { sign: 1, term: mrow(mn("2"), mi("b"), delta(2)) },
        ]),
      ),
    ],
    [eq(mrow(msup(delta_(1), mn("3")), mi("f")), mrow(mn("6"), mi("a"), delta(3)))],
  ]);
}

/** One step of forward differences: three additions. */
export function differenceStep(): Element {
  const d = (order: number): Element =>
    order === 0
      ? mi("f")
      : mrow(order === 1 ? delta_(1) : msup(delta_(1), mn(String(order))), mi("f"));
  const step = (order: number) => mrow(d(order), mo("←"), d(order), mo("+"), d(order + 1));
  return math("block", mrow(step(0), mo(","), step(1), mo(","), step(2)));
}

/** B_{i−1}(t) as the notes print it (−3t) and as it is (+3t), inline. */
export function blendingMisprint(sign: 1 | -1): Element {
  return math(
    "inline",
    eq(
      B(1),
      sixth(
        sum([
          { sign: -1, term: times(3, t(3)) },
          { sign: 1, term: times(3, t(2)) },
          { sign, term: times(3, mi("t")) },
          { sign: 1, term: mn("1") },
        ]),
      ),
    ),
  );
}

/** The formulas a lesson can name in `data-formula`. */
export const FORMULAS: Readonly<Record<string, () => Element>> = Object.freeze({
  polynomial: segmentPolynomial,
  conditions: continuityConditions,
  solution: solution,
  "knot-condition": knotCondition,
  "matrix-equation": matrixEquation,
  blending: blendingFunctionFormulas,
  "blending-printed": () => blendingMisprint(-1),
  "blending-correct": () => blendingMisprint(1),
  differences: differenceFormulas,
  "difference-start": differenceStartFormulas,
  "difference-step": differenceStep,
});

/** Fills every `[data-formula]` element under `root` with its formula (unknown names stay empty). */
export function renderFormulas(root: ParentNode): void {
  for (const host of root.querySelectorAll<HTMLElement>("[data-formula]")) {
    const make = FORMULAS[host.dataset.formula ?? ""];
    if (make) host.replaceChildren(make());
  }
}
