/**
 * What `<bspline-demo>` says about its attributes: the current errors (each names its
 * attribute), shown as one message (in the figure's message area once there is a figure, in the
 * element's own before), and warned on the console once per distinct error.
 * @module
 */

import type { Figure } from "../figure/index.js";
import { type Translator, translator } from "../i18n/index.js";
import type { AttributeName } from "./attribute-table.js";
import { type AttributeError, type ElementConfig, tooFewPointsMessage } from "./attributes.js";

export class AttributeReport {
  readonly #message: HTMLElement;
  readonly #warned = new Set<string>();
  #errors: AttributeError[] = [];
  #queued = false;
  /** The language of the messages (the element's). */
  t: Translator = translator("en");

  /** @param message the element's own message area (used while there is no figure). */
  constructor(message: HTMLElement) {
    this.#message = message;
  }

  /** The errors of a fresh read of every attribute (or of points and lesson). */
  set errors(errors: AttributeError[]) {
    this.#errors = errors;
  }

  /**
   * After a change that did not come from the points attribute (the points may have been edited
   * since): what was said about the points stays, except a too-few message that no longer holds.
   */
  keep(
    changed: AttributeName,
    config: ElementConfig,
    errors: AttributeError[],
    points: { count: number; closed: boolean },
  ): void {
    const closed = changed === "closed" ? config.closed : points.closed;
    const few = tooFewPointsMessage(points.count, closed, this.t);
    const kept = this.#errors.filter((e) => e.attribute === "points" && !e.tooFew);
    if (few && this.#errors.some((e) => e.tooFew)) {
      kept.push({ attribute: "points", message: few, tooFew: true });
    }
    this.#errors = [...errors.filter((e) => e.attribute !== "points"), ...kept];
  }

  /**
   * The language changed: every message is said again in `fresh` (the same attributes read in the
   * new language), the too-few message for the points as they are now.
   */
  relocalize(fresh: AttributeError[], points: { count: number; closed: boolean }): void {
    this.#errors = this.#errors.map((e) => {
      if (e.tooFew) {
        return { ...e, message: tooFewPointsMessage(points.count, points.closed, this.t) };
      }
      return fresh.find((f) => f.attribute === e.attribute && !f.tooFew) ?? e;
    });
  }

  /** A programmatic or user change of the points replaces what the points attribute said. */
  dropPoints(): void {
    this.#errors = this.#errors.filter((e) => e.attribute !== "points");
  }

  /** Warns about new errors and shows them, in a microtask (once per task). */
  queue(element: HTMLElement, figure: () => Figure | undefined): void {
    if (this.#queued) return;
    this.#queued = true;
    queueMicrotask(() => {
      this.#queued = false;
      if (!element.isConnected) return;
      for (const error of this.#errors) {
        const key = `${error.attribute}\n${error.message}`;
        if (this.#warned.has(key)) continue;
        this.#warned.add(key);
        console.warn(`<bspline-demo> ${error.message}`, element);
      }
      this.render(figure());
    });
  }

  /** Shows the errors (and `extra`): in the figure's message area, sticky, or in the element's. */
  render(figure: Figure | undefined, extra?: string): void {
    const lines = this.#errors.map((e) => e.message);
    if (extra) lines.push(extra);
    if (figure) {
      // Through the figure's own area once there is one, so that two overlays never cover each
      // other; the element's own is for before (load errors).
      figure.showMessage(lines.join("\n"), "error", { sticky: true });
      this.#message.textContent = "";
      this.#message.hidden = true;
      return;
    }
    this.#message.textContent = lines.join("\n");
    this.#message.hidden = lines.length === 0;
  }
}
