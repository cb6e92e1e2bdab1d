/**
 * The figure's keys: Ctrl/⌘+Z undoes, Ctrl/⌘+Shift+Z and Ctrl/⌘+Y redo (anywhere in the figure);
 * Escape ends the move mode, else clears the selection; on a point's handle the arrow keys move
 * the point by 1 (×10 with Shift; one undo step per run of presses) and Delete / Backspace
 * remove it; on the roving handle of a big figure Page Up / Page Down go to the neighbours.
 * @module
 */
import { HANDLE_CLASS } from "./handles.js";
import type { InteractionHost } from "./hosts.js";

/** The move mode as the keys see it (interaction.ts keeps it). */
interface MoveModeKeys {
  readonly inMoveMode: boolean;
  cancelMoveMode(): void;
}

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

/**
 * Adds the figure's key listeners, removed when `signal` aborts: the keys, and a handle losing
 * the focus ends its run of arrow-key moves (the next press is a new undo step).
 */
export function listenKeys(host: InteractionHost, mode: MoveModeKeys, signal: AbortSignal): void {
  const { root, doc } = host;
  root.addEventListener("keydown", (e) => handleKey(e, host, mode), { signal });
  root.addEventListener(
    "focusout",
    (e) => {
      if (!(e.target as Element).classList?.contains(HANDLE_CLASS)) return;
      doc.breakCoalescing();
      host.cool();
    },
    { signal },
  );
}

/** Handles a key press in the figure. */
function handleKey(e: KeyboardEvent, host: InteractionHost, mode: MoveModeKeys): void {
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
  if ((e.key === "PageUp" || e.key === "PageDown") && handles.roving) {
    e.preventDefault();
    handles.step(e.key === "PageUp" ? -1 : 1, host.root);
    return;
  }
  if (e.key === "Delete" || e.key === "Backspace") {
    e.preventDefault();
    if (!figure.readOnly) figure.deletePoint(i);
  }
}
