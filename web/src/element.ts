/**
 * `<bspline-demo>`: a live B-spline figure for a plain HTML page. A thin custom element around the
 * figure layer's `Figure` (the same drawing and interaction code as the demo), in an open
 * shadow root.
 *
 * ```html
 * <bspline-demo points="[[40,280],[120,80],[320,60],[400,290],[600,120]]" caption="…"></bspline-demo>
 * ```
 *
 * - Attributes (see README.md, "Embed in a course page"): points, closed, lesson, layers, blending, controls, autoplay,
 *   speed, readonly, width, height, caption. Bad values show a message naming the attribute, warn
 *   once on the console and fall back to the default.
 * - Properties: `points` (a copy as `[x, y][]`; setting re-renders), `closed`, `segmentCount`
 *   (read-only), `ready` (a promise), and one reflecting property per simple attribute.
 * - Event: `change` (bubbles, composed) after each user edit, `detail: { points, closed }`.
 * - Lazy: the WebAssembly core is loaded when a figure first comes within 200px of the viewport;
 *   all figures share one instance.
 * - Language: the `lang` attribute, or the nearest ancestor's (as HTML resolves it), followed when
 *   either changes: the names of the point handles and controls, messages, numbers.
 * - Print: before printing (`beforeprint`, or the print media query) every figure is drawn, also
 *   those that never came near the viewport.
 * - CSP-safe: constructable style sheets only, `textContent` only.
 * @module
 */
// The entry of `bspline-lab/element` (dist/element.js): the element lives in element/, by layer.
// Importing this module defines `<bspline-demo>` (package.json's `sideEffects` names both files).
import type { BSplineDemoEventMap } from "./element/types.js";

export * from "./element/element.js";

// The element's typed `change` listener. Here rather than in element/types.ts, which the element
// imports: an augmentation of the element's module is an import of it (and would close a cycle).
// The standalone entry imports this module, so its types have the listener too.
declare module "./element/element.js" {
  interface BSplineDemoElement {
    addEventListener<K extends keyof BSplineDemoEventMap>(
      type: K,
      listener: (this: BSplineDemoElement, event: BSplineDemoEventMap[K]) => unknown,
      options?: boolean | AddEventListenerOptions,
    ): void;
    addEventListener(
      type: string,
      listener: EventListenerOrEventListenerObject,
      options?: boolean | AddEventListenerOptions,
    ): void;
    removeEventListener<K extends keyof BSplineDemoEventMap>(
      type: K,
      listener: (this: BSplineDemoElement, event: BSplineDemoEventMap[K]) => unknown,
      options?: boolean | EventListenerOptions,
    ): void;
    removeEventListener(
      type: string,
      listener: EventListenerOrEventListenerObject,
      options?: boolean | EventListenerOptions,
    ): void;
  }
}
