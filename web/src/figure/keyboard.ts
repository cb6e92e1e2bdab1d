/**
 * The figure's keys: Ctrl/⌘+Z undoes, Ctrl/⌘+Shift+Z and Ctrl/⌘+Y redo (anywhere in the figure);
 * Escape ends the move mode, else clears the selection; on a point's handle the arrow keys move
 * the point by 1 (×10 with Shift; one undo step per run of presses) and Delete / Backspace
 * remove it.
 * @module
 */
import type { InteractionHost } from "./interaction.js";

/** Arrow keys move a point by one world unit (×10 with Shift). */
const ARROW_STEPS: Readonly<Record<string, readonly [number, number]>> = {
  ArrowLeft: [-1, 0],
  ArrowRight: [1, 0],
  ArrowUp: [0, -1],
  ArrowDown: [0, 1],
};

/**
 * The history shortcut of a key press: Ctrl/⌘+Z undoes, Ctrl/⌘+Shift+Z and Ctrl/⌘+Y redo (not
 * with Alt). The one reading of these keys, for the figure and for pages that forward them.
 */
export function historyShortcut(e: KeyboardEvent): "undo" | "redo" | undefined {
  if (!(e.ctrlKey || e.metaKey) || e.altKey) return undefined;
  const key = e.key.toLowerCase();
  if (key === "z") return e.shiftKey ? "redo" : "undo";
  if (key === "y") return "redo";
  return undefined;
}

/** Handles a key press in the figure. */
export function handleKey(
  e: KeyboardEvent,
  host: InteractionHost,
  mode: { readonly inMoveMode: boolean; cancelMoveMode(): void },
): void {
  const { figure, doc, handles } = host;
  const shortcut = historyShortcut(e);
  if (shortcut) {
    e.preventDefault();
    if (shortcut === "undo") figure.undo();
    else figure.redo();
    return;
  }
  if (e.key === "Escape") {
    if (mode.inMoveMode) {
      mode.cancelMoveMode();
      e.preventDefault();
    } else if (host.display.selection) {
      figure.select(null);
      e.preventDefault();
    }
    return;
  }
  const i = handles.indexOf(e.target);
  if (i === undefined || e.ctrlKey || e.metaKey || e.altKey) return;
  const step = ARROW_STEPS[e.key];
  if (step) {
    e.preventDefault();
    if (figure.readOnly) return;
    const f = e.shiftKey ? 10 : 1;
    const p = doc.points[i];
    const target = host.view.viewport.clamp({ x: p.x + step[0] * f, y: p.y + step[1] * f });
    host.heat(i);
    doc.move(i, target, `key-move:${i}`);
    return;
  }
  if (e.key === "Delete" || e.key === "Backspace") {
    e.preventDefault();
    if (!figure.readOnly) figure.deletePoint(i);
  }
}
