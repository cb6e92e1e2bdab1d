/**
 * Types for `<bspline-demo>` in TypeScript pages: its events and attribute names.
 *
 * `document.querySelector("bspline-demo")` is a `BSplineDemoElement` (through the global
 * `HTMLElementTagNameMap`), and its `change` listener receives a
 * `CustomEvent<`{@link BSplineDemoChangeDetail}`>`. Both come with any import of
 * `bspline-lab/element` or `bspline-lab/standalone`, types only included:
 *
 * ```ts
 * import type {} from "bspline-lab/element"; // types only, when the page loads standalone.js itself
 *
 * const figure = document.querySelector("bspline-demo"); // BSplineDemoElement | null
 * figure?.addEventListener("change", (event) => {
 *   const [x0, y0] = event.detail.points[0]; // numbers
 *   console.log(x0, y0, event.detail.closed);
 * });
 * ```
 * @module
 */

import type { Vec2 } from "../model/model.js";
import type { AttributeName } from "./attribute-table.js";

/** `detail` of the `change` event. */
export interface BSplineDemoChangeDetail {
  points: Vec2[];
  closed: boolean;
}

/**
 * The events of `<bspline-demo>`: those of every HTML element, with `change` carrying its detail.
 * `change` fires after each edit by the reader (drag, keyboard, insert, delete), not after a
 * script assigns `points` or `closed`; it bubbles and is composed.
 */
export interface BSplineDemoEventMap extends HTMLElementEventMap {
  /**
   * After each edit by the reader: `detail.points` (a copy, `[x, y]` in design pixels) and
   * `detail.closed`.
   * @example
   * ```ts
   * figure.addEventListener("change", (event) => save(event.detail.points));
   * ```
   */
  change: CustomEvent<BSplineDemoChangeDetail>;
}

/**
 * The attributes `<bspline-demo>` observes: `points`, `closed`, `lesson`, `layers`, `blending`,
 * `controls`, `autoplay`, `speed`, `readonly`, `width`, `height`, `caption`, `lang`. Each has a
 * typed property of the same name (`readonly` is `readOnly`; `points` is an array of `[x, y]`
 * pairs; `lang` is HTML's own).
 */
export type BSplineDemoAttributeName =
  | "points"
  | "closed"
  | "lesson"
  | "layers"
  | "blending"
  | "controls"
  | "autoplay"
  | "speed"
  | "readonly"
  | "width"
  | "height"
  | "caption"
  | "lang";

/** Compiles only while the list above is the element's own table (`ATTRIBUTE_TABLE`). */
type SameAsTable = [AttributeName, BSplineDemoAttributeName] extends [
  BSplineDemoAttributeName,
  AttributeName,
]
  ? true
  : never;
true satisfies SameAsTable;
