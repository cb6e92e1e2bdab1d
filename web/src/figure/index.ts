/**
 * The figure layer of bspline-lab, as its hosts (the demo page, `<bspline-demo>`, the embed page)
 * use it: the interactive {@link Figure}, its options and events, the notes' labels, the theme
 * reader, the undo shortcut and the drawing-context interface. Everything else in `figure/` is
 * internal (tests import the modules they test directly).
 *
 * All curve maths comes from `../curve.js`; nothing here evaluates a spline itself.
 * @module
 */
export type { DrawingContext } from "./context.js";
export type { ExportOptions } from "./export.js";
export { Figure } from "./figure.js";
export { historyShortcut } from "./keyboard.js";
export { knotLabel, pointLabel, segmentLabel } from "./labels.js";
export { adoptFigureStyles } from "./styles.js";
export { readTheme, type Theme } from "./theme.js";
export type {
  EditDetail,
  FigureLimits,
  FigureOptions,
  MessageOptions,
  OverlayPath,
  Selection,
} from "./types.js";
