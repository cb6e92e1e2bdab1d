/**
 * What some of the `Figure`'s members do beyond one part's call: the ones that answer in the
 * message area instead of throwing (deleting a missing point, clamping ends that cannot be
 * clamped, move mode while read-only), where the focus goes after a deletion, what read-only
 * changes on the page, and the vector copy shown while printing.
 * @module
 */
import { focusAfterDelete } from "./edits.js";
import { type PrintSketch, showPrintCopy } from "./export.js";
import type { FigureCallbacks } from "./hosts.js";
import { RENDER_SIZES } from "./layers/sizes.js";
import type { FigureParts } from "./parts.js";
import { sketchPathData } from "./print-sketch.js";
import { Viewport } from "./viewport.js";

/** `Figure.deletePoint`: never throws; the focus stays on a handle next to the deleted one. */
export function deletePoint(p: FigureParts, i: number): void {
  const n = p.doc.points.length;
  if (!Number.isInteger(i) || i < 0 || i >= n) {
    p.figure.showMessage(p.t("figure.deleteMissing", { index: String(i) }), "error");
    return;
  }
  const { handles } = p;
  const focused = handles.focusedIndex(p.root);
  if (p.doc.remove(i) && focused !== undefined)
    handles.focus(focusAfterDelete(focused, i, n - 1), p.root);
}

/** `Figure.clampEnds`: why not, as a message. */
export function clampEnds(p: FigureParts): void {
  const why = p.doc.clampEnds();
  if (why) p.figure.showMessage(p.t(why), "info");
}

/** `Figure.beginMoveMode` after its index check: a message instead while read-only. */
export function beginMoveMode(p: FigureParts, i: number, readOnly: boolean): void {
  if (readOnly) p.figure.showMessage(p.t("figure.readOnly"), "info");
  else p.input.beginMoveMode(i);
}

/** What `Figure.readOnly` changes: the root's `data-read-only`, and a lock on the input. */
export function showReadOnly(p: FigureParts, readOnly: boolean): void {
  if (readOnly) {
    p.root.dataset.readOnly = "";
    p.input.lock();
  } else {
    delete p.root.dataset.readOnly;
  }
}

/**
 * `Figure.setPrinting`: draws, then shows (or removes) the vector copy of `figure`. Before the
 * core has loaded, the copy of the notes' curve gets the curve sketched in plain arithmetic
 * (print-sketch.ts): a printout never lacks its curve (the host sets the copy again once the
 * core is there).
 */
export function setPrinting(p: FigureParts, figure: FigureCallbacks, printing: boolean): void {
  if (p.destroyed) return;
  p.view.draw();
  if (!printing) {
    showPrintCopy(p.root, undefined);
    return;
  }
  showPrintCopy(p.root, figure.toSVG({ background: "light" }), curveSketch(p));
}

/** The curve of the copy while there is no live curve, for the notes' uniform cubic curve. */
function curveSketch(p: FigureParts): PrintSketch | undefined {
  const s = p.doc.spline;
  const notes = s.degree === 3 && !s.knots && !s.weights && !s.interpolate;
  if (p.doc.curve || !notes || !p.display.layers.curve) return undefined;
  const source = p.exportSource("", { background: "light" });
  const vp = new Viewport({
    worldWidth: source.width,
    worldHeight: source.height,
    window: source.window,
  });
  const d = sketchPathData(p.doc.points, p.doc.closed, (q) => vp.toScreen(q));
  return d ? { d, stroke: source.theme.curve, width: RENDER_SIZES.curveWidth } : undefined;
}
