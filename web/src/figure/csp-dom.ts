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

/** Constructed sheets by document and text (a constructed sheet can be adopted only in the
 * document it was made for, #20), and each sheet's text and document. */
const sheets = new WeakMap<object, Map<string, CSSStyleSheet>>();
const made = new WeakMap<CSSStyleSheet, { css: string; doc: object }>();
/** Stands for "no document" (Node) in the cache. */
const NO_DOCUMENT = {};

/** The document of a root: itself, or a shadow root's owner document. */
function documentOf(root: Document | ShadowRoot): Document {
  return root.nodeType === 9 ? (root as Document) : (root.ownerDocument ?? document);
}

/**
 * The constructable sheet of `css` for `doc` (the page's document by default), made once per
 * text and document and shared (`undefined` where `CSSStyleSheet` cannot be constructed, e.g.
 * Node).
 */
export function constructedSheet(
  css: string,
  doc: Document | undefined = globalThis.document,
): CSSStyleSheet | undefined {
  const key: object = doc ?? NO_DOCUMENT;
  let cache = sheets.get(key);
  const cached = cache?.get(css);
  if (cached) return cached;
  const view = doc?.defaultView as (Window & typeof globalThis) | null | undefined;
  const Sheet = view?.CSSStyleSheet ?? globalThis.CSSStyleSheet;
  if (typeof Sheet === "undefined") return undefined;
  try {
    const s = new Sheet();
    s.replaceSync(css);
    if (!cache) {
      cache = new Map();
      sheets.set(key, cache);
    }
    cache.set(css, s);
    made.set(s, { css, doc: key });
    return s;
  } catch {
    return undefined;
  }
}

/**
 * Adds `sheet` to `root.adoptedStyleSheets` unless it is there already. A sheet made for another
 * document (the element moved into an iframe's) is made again for the root's, and the root's
 * sheets of other documents are dropped (assigning them throws NotAllowedError).
 */
export function adoptSheet(root: Document | ShadowRoot, sheet: CSSStyleSheet | undefined): void {
  if (!sheet || !("adoptedStyleSheets" in root)) return;
  const doc = documentOf(root);
  const info = made.get(sheet);
  const own = info && info.doc !== doc ? constructedSheet(info.css, doc) : sheet;
  if (!own) return;
  const current = root.adoptedStyleSheets;
  const kept = current.filter((s) => {
    const i = made.get(s);
    return !i || i.doc === doc;
  });
  if (kept.length === current.length && kept.includes(own)) return;
  if (!kept.includes(own)) kept.push(own);
  root.adoptedStyleSheets = kept;
}
