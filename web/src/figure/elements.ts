/**
 * The elements of a figure: the wrapper (part="figure", a labelled group), the canvas, the layer
 * of point handles, the too-few-points hint, the message area (a live region) and the keyboard
 * help the handles point to. Built with `createElement` and `textContent` only (CSP-safe).
 * @module
 */

import { element } from "./csp-dom.js";

let figureCount = 0;

export interface FigureElements {
  root: HTMLElement;
  canvas: HTMLCanvasElement;
  handleLayer: HTMLElement;
  hint: HTMLElement;
  message: HTMLElement;
  /** The keyboard help the handles point to (its text follows the figure's language). */
  help: HTMLElement;
  /** The id of the keyboard help (the handles' `aria-describedby`). */
  descriptionId: string;
}

/** Creates a figure's elements and appends the wrapper to `host`. */
export function buildFigureElements(
  host: HTMLElement,
  label: string,
  readOnly: boolean,
): FigureElements {
  const doc = host.ownerDocument;
  figureCount += 1;
  const descriptionId = `bspline-figure-${figureCount}-help`;

  const root = element(doc, "div", "bspline-figure", "figure");
  root.setAttribute("role", "group");
  root.setAttribute("aria-label", label);
  root.tabIndex = -1;
  if (readOnly) root.dataset.readOnly = "";

  const canvas = element(doc, "canvas", "bspline-figure__canvas", "canvas");
  canvas.setAttribute("role", "img");
  const handleLayer = element(doc, "div", "bspline-figure__handles", "handles");

  const help = element(doc, "span", "bspline-figure__sr");
  help.id = descriptionId;

  const hint = element(doc, "p", "bspline-figure__hint", "hint");
  const message = element(doc, "div", "bspline-figure__message", "message");
  message.setAttribute("role", "status");

  root.append(canvas, handleLayer, hint, message, help);
  host.append(root);
  return { root, canvas, handleLayer, hint, message, help, descriptionId };
}
