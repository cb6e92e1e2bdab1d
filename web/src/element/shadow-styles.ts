/**
 * The styles of `<bspline-demo>`'s shadow root, as one constructable sheet shared by every
 * element (CSP `style-src 'self'` allows it: no `<style>` element, no style attribute). The
 * figure inside brings its own sheet (figure/styles.ts). Page authors style the element through
 * the `--bspline-*` custom properties and `::part()`.
 * @module
 */

export const ELEMENT_CSS = `
:host {
  display: block;
  box-sizing: border-box;
  width: 100%;
  color-scheme: light dark;
  font: var(--bspline-font, 14px system-ui, sans-serif);
  color: var(--bspline-text, CanvasText);
}
:host([hidden]) { display: none; }
[hidden] { display: none !important; }
.outer { margin: 0; padding: 0; }
.frame { position: relative; width: 100%; }
.stage {
  position: relative;
  width: 100%;
  background: var(--bspline-background, Canvas);
}
.stage[data-state="ready"] { background: none; }
.message {
  /* Under the figure, never over it (it says what the figure cannot show). */
  margin: 4px 0 0;
  padding: 4px 8px;
  border-radius: 4px;
  border: 1px solid var(--bspline-accent, #D55E00);
  background: var(--bspline-background, Canvas);
  color: var(--bspline-text, CanvasText);
  font-size: 0.85em;
  white-space: pre-line;
  overflow-wrap: anywhere;
  pointer-events: none;
}
.below {
  display: flex;
  flex-wrap: wrap;
  align-items: center;
  gap: 6px 16px;
  margin-top: 6px;
}
.below:not(:has(> :not([hidden]))) { display: none; }
.controls {
  display: flex;
  align-items: center;
  gap: 8px;
  flex: 1 1 240px;
  min-width: 0;
}
.controls button {
  font: inherit;
  min-width: 5.5em;
  min-height: 32px;
  padding: 2px 10px;
  border-radius: 4px;
  border: 1px solid var(--bspline-polygon, GrayText);
  background: var(--bspline-background, ButtonFace);
  color: inherit;
  cursor: pointer;
}
.controls button:focus-visible, .controls input:focus-visible {
  outline: 2px solid var(--bspline-focus, Highlight);
  outline-offset: 2px;
}
.controls input { flex: 1 1 auto; min-width: 80px; accent-color: var(--bspline-curve, #0072B2); }
.controls output { font-variant-numeric: tabular-nums; white-space: nowrap; font-size: 0.9em; }
.blending {
  display: block;
  flex: 0 1 340px;
  width: 340px;
  max-width: 100%;
  height: 120px;
}
.caption { margin: 6px 0 0; font-size: 0.92em; line-height: 1.4; }
@media print {
  :host { break-inside: avoid; color: #000; }
  .controls, .message:not(.alert) { display: none !important; }
  .stage { background: #fff; }
}
`;
