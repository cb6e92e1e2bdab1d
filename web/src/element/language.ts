/**
 * The language of every `<bspline-demo>`: its own `lang` attribute or the nearest ancestor's, as
 * HTML resolves it, followed when it changes. One MutationObserver on the document watches every
 * `lang` attribute (a page that switches its language switches every figure); an element's own
 * `lang` also reaches it through `attributeChangedCallback`.
 * @module
 */
import { type Locale, languageOf } from "../i18n/index.js";

let observer: MutationObserver | undefined;
const listeners = new Map<Element, () => void>();

/** Calls `changed` whenever a `lang` attribute changes anywhere in `el`'s document. */
export function observeLanguage(el: Element, changed: () => void): void {
  listeners.set(el, changed);
  if (observer || typeof MutationObserver === "undefined") return;
  observer = new MutationObserver(() => {
    for (const callback of listeners.values()) callback();
  });
  observer.observe(el.ownerDocument.documentElement, {
    attributes: true,
    attributeFilter: ["lang"],
    subtree: true,
  });
}

export function unobserveLanguage(el: Element): void {
  listeners.delete(el);
  if (listeners.size === 0) {
    observer?.disconnect();
    observer = undefined;
  }
}

/** The locale of `el` now. */
export function localeOf(el: Element): Locale {
  return languageOf(el);
}
