/** Small DOM and formatting helpers shared by the demo panels. @module */

type Child = Node | string | null | undefined | false;

/** Creates an element; attributes are set with setAttribute, children appended as text or nodes. */
export function h<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  attrs: Record<string, string | number | boolean | undefined> = {},
  ...children: Child[]
): HTMLElementTagNameMap[K] {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === false) continue;
    if (k === "text") el.textContent = String(v);
    else el.setAttribute(k, v === true ? "" : String(v));
  }
  for (const c of children) {
    if (c === null || c === undefined || c === false) continue;
    el.append(c);
  }
  return el;
}

/** The element with this id, typed; throws when the page markup lacks it (a bug). */
export function byId<T extends HTMLElement = HTMLElement>(id: string): T {
  const el = document.getElementById(id);
  if (!el) throw new Error(`demo: #${id} is missing from index.html`);
  return el as T;
}

/** A number for display: fixed digits, a real minus sign, no "−0". */
export function fmt(v: number, digits = 2): string {
  if (!Number.isFinite(v)) return String(v);
  let s = v.toFixed(digits);
  if (/^-0(\.0+)?$/.test(s)) s = s.slice(1);
  return s.replace("-", "−");
}

/** A small number in scientific notation when tiny (for deviations that are rounding noise). */
export function fmtSmall(v: number): string {
  if (v === 0) return "0";
  if (Math.abs(v) < 1e-3) {
    const [mantissa, exponent] = v.toExponential(1).split("e");
    const sup = "⁰¹²³⁴⁵⁶⁷⁸⁹";
    const e = [...String(Number(exponent))].map((c) => (c === "-" ? "⁻" : sup[Number(c)])).join("");
    return `${mantissa.replace("-", "−")} × 10${e}`;
  }
  return fmt(v, 4);
}

const SUB = "₀₁₂₃₄₅₆₇₈₉";
export function sub(n: number): string {
  let out = "";
  for (const c of String(n)) out += c === "-" ? "₋" : (SUB[c.charCodeAt(0) - 48] ?? c);
  return out;
}
