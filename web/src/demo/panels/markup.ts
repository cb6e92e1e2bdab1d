/** Small DOM and formatting helpers shared by the demo panels. @module */
import { t } from "../../i18n/demo-translator.js";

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

/** A number for display in the page's language: fixed digits, a real minus sign, no "−0". */
export function fmt(v: number, digits = 2): string {
  return t.num(v, digits);
}

/** A small number in scientific notation when tiny (for deviations that are rounding noise). */
export function fmtSmall(v: number): string {
  if (v === 0) return "0";
  if (Math.abs(v) < 1e-3) {
    const [mantissa, exponent] = v.toExponential(1).split("e");
    const sup = "⁰¹²³⁴⁵⁶⁷⁸⁹";
    const e = [...String(Number(exponent))].map((c) => (c === "-" ? "⁻" : sup[Number(c)])).join("");
    return `${fmt(Number(mantissa), 1)} × 10${e}`;
  }
  return fmt(v, 4);
}

const TEXT_INPUTS = new Set(["text", "search", "url", "email", "tel", "password", "number"]);

/** Whether `target` edits text (and so has its own Ctrl+Z): a textarea, a text-like input, contenteditable. */
export function isTextField(target: EventTarget | null): boolean {
  const el = target as HTMLElement | null;
  if (!el || typeof el.closest !== "function") return false;
  if (el.closest("textarea, [contenteditable]:not([contenteditable='false'])")) return true;
  return el instanceof HTMLInputElement && TEXT_INPUTS.has(el.type);
}

const FOCUSABLE =
  "a[href], button:not(:disabled), input:not(:disabled), select:not(:disabled), textarea:not(:disabled), summary, [tabindex]:not([tabindex='-1'])";

/**
 * Enables or disables a control without losing the keyboard focus: a focused control that becomes
 * disabled hands the focus to the next enabled control in its group (fieldset, row or panel),
 * else the previous one, instead of dropping it to the page.
 */
export function setDisabled(el: HTMLButtonElement | HTMLInputElement, disabled: boolean): void {
  if (el.disabled === disabled) return;
  const hadFocus = disabled && document.activeElement === el;
  el.disabled = disabled;
  // After the caller's other updates (e.g. Undo disabled, then Redo enabled), so that the focus
  // can go to a control that is enabled in the same render.
  if (hadFocus) queueMicrotask(() => handFocusOn(el));
}

function handFocusOn(el: HTMLElement): void {
  const active = document.activeElement;
  if (active && active !== el && active !== document.body) return; // moved elsewhere meanwhile
  const group = el.closest("fieldset, .row, .lesson-nav, section") ?? document.body;
  const all = [...group.querySelectorAll<HTMLElement>(FOCUSABLE)];
  const after = all.filter(
    (c) => el.compareDocumentPosition(c) & Node.DOCUMENT_POSITION_FOLLOWING && isShown(c),
  );
  const before = all.filter(
    (c) => el.compareDocumentPosition(c) & Node.DOCUMENT_POSITION_PRECEDING && isShown(c),
  );
  const next = after[0] ?? before[before.length - 1];
  next?.focus();
}

function isShown(el: HTMLElement): boolean {
  return el.getClientRects().length > 0;
}
