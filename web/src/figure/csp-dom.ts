/**
 * Small DOM helpers shared by the figure, the element and the embed page: elements with a class
 * and a `part`, and constructable style sheets (CSP `style-src 'self'` allows them; no `<style>`
 * element, no style attribute).
 * @module
 */

/** A new element of `doc` with a class and, optionally, a `part` name (for `::part()`). */
export function element<K extends keyof HTMLElementTagNameMap>(
  doc: Document,
  tag: K,
  className: string,
  part?: string,
): HTMLElementTagNameMap[K] {
  const el = doc.createElement(tag);
  el.className = className;
  if (part) el.setAttribute("part", part);
  return el;
}

const sheets = new Map<string, CSSStyleSheet>();

/**
 * The constructable sheet of `css`, made once per text and shared (`undefined` where
 * `CSSStyleSheet` cannot be constructed, e.g. Node).
 */
export function constructedSheet(css: string): CSSStyleSheet | undefined {
  const cached = sheets.get(css);
  if (cached) return cached;
  if (typeof CSSStyleSheet === "undefined") return undefined;
  try {
    const s = new CSSStyleSheet();
    s.replaceSync(css);
    sheets.set(css, s);
    return s;
  } catch {
    return undefined;
  }
}

/** Adds `sheet` to `root.adoptedStyleSheets` unless it is there already. */
export function adoptSheet(root: Document | ShadowRoot, sheet: CSSStyleSheet | undefined): void {
  if (!sheet || !("adoptedStyleSheets" in root)) return;
  if (!root.adoptedStyleSheets.includes(sheet))
    root.adoptedStyleSheets = [...root.adoptedStyleSheets, sheet];
}
