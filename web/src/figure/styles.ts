/**
 * The figure's CSS, as a constructable style sheet (works under CSP `style-src 'self'`: no
 * `<style>` element, no style attribute).
 *
 * Public theming hooks (set them on the host or any ancestor): `--bspline-curve`, `--bspline-point`,
 * `--bspline-hull`, `--bspline-background`, `--bspline-polygon`, `--bspline-text`, `--bspline-font`,
 * `--bspline-accent`, `--bspline-palette` (comma-separated segment colours). The wrapper resolves them
 * with light / dark (prefers-color-scheme) defaults into `--bspline-fig-*`, which the renderer reads.
 * Parts: figure, canvas, handles, handle, hint, message.
 * @module
 */

/** The layer's CSS text. */
export const FIGURE_CSS = `
.bspline-figure {
  --bspline-fig-background: var(--bspline-background, #ffffff);
  --bspline-fig-curve: var(--bspline-curve, #0072B2);
  --bspline-fig-point: var(--bspline-point, #1f2328);
  --bspline-fig-hull: var(--bspline-hull, #56B4E9);
  --bspline-fig-polygon: var(--bspline-polygon, #8c959f);
  --bspline-fig-text: var(--bspline-text, #1f2328);
  --bspline-fig-accent: var(--bspline-accent, #D55E00);
  --bspline-fig-font: var(--bspline-font, 13px system-ui, sans-serif);
  --bspline-fig-focus: var(--bspline-focus, #0969da);
  position: relative;
  display: block;
  width: 100%;
  max-width: 100%;
  box-sizing: border-box;
  background: var(--bspline-fig-background);
  color: var(--bspline-fig-text);
  font: var(--bspline-fig-font);
  line-height: 1.3;
  -webkit-user-select: none;
  user-select: none;
}
@media (prefers-color-scheme: dark) {
  .bspline-figure {
    --bspline-fig-background: var(--bspline-background, #16181d);
    --bspline-fig-curve: var(--bspline-curve, #56B4E9);
    --bspline-fig-point: var(--bspline-point, #e6edf3);
    --bspline-fig-hull: var(--bspline-hull, #56B4E9);
    --bspline-fig-polygon: var(--bspline-polygon, #7d8590);
    --bspline-fig-text: var(--bspline-text, #e6edf3);
    --bspline-fig-accent: var(--bspline-accent, #E69F00);
    --bspline-fig-focus: var(--bspline-focus, #58a6ff);
  }
}
.bspline-figure:focus { outline: none; }
.bspline-figure__canvas {
  display: block;
  touch-action: none;
  cursor: crosshair;
}
.bspline-figure[data-read-only] .bspline-figure__canvas { cursor: default; }
.bspline-figure[data-hover="segment"] .bspline-figure__canvas { cursor: pointer; }
.bspline-figure[data-hover="insert"] .bspline-figure__canvas { cursor: copy; }
.bspline-figure[data-hover="parameter"] .bspline-figure__canvas { cursor: grab; }
.bspline-figure[data-mode="move"] .bspline-figure__canvas { cursor: crosshair; }
.bspline-figure__handles {
  position: absolute;
  inset: 0;
  overflow: hidden;
  pointer-events: none;
  /* The handles' touch-action (an ancestor's applies to them): set on each of thousands of
     handles, every layout would rebuild thousands of touch regions. Containment keeps a moved
     handle from invalidating the page around the figure. */
  touch-action: none;
  contain: strict;
}
.bspline-figure__handle {
  position: absolute;
  left: 0;
  top: 0;
  box-sizing: border-box;
  width: 24px;
  height: 24px;
  min-width: 0;
  min-height: 0;
  margin: 0;
  padding: 0;
  border: 0;
  border-radius: 50%;
  background: transparent;
  color: inherit;
  font: inherit;
  cursor: grab;
  pointer-events: auto;
  -webkit-tap-highlight-color: transparent;
}
.bspline-figure__handle:active { cursor: grabbing; }
.bspline-figure[data-read-only] .bspline-figure__handle { cursor: default; }
.bspline-figure__handle:focus { outline: none; }
.bspline-figure__handle:focus-visible {
  outline: 2px solid var(--bspline-fig-focus);
  outline-offset: 1px;
  box-shadow: 0 0 0 4px var(--bspline-fig-background);
}
@media (pointer: coarse) {
  .bspline-figure__handle { width: 44px; height: 44px; }
}
.bspline-figure__hint {
  position: absolute;
  left: 12px;
  top: 10px;
  margin: 0;
  padding: 2px 6px;
  border-radius: 4px;
  background: var(--bspline-fig-background);
  color: var(--bspline-fig-text);
  pointer-events: none;
}
.bspline-figure__hint:empty { display: none; }
.bspline-figure__message {
  position: relative;
  margin: 0;
  padding: 4px 8px;
  border-top: 1px solid var(--bspline-fig-polygon);
  background: var(--bspline-fig-background);
  color: var(--bspline-fig-text);
  white-space: pre-line;
  overflow-wrap: anywhere;
}
.bspline-figure__message:empty { display: none; }
.bspline-figure__message[data-kind="error"] {
  border-top: 2px solid var(--bspline-fig-accent);
  font-weight: 600;
}
.bspline-figure__sr {
  position: absolute;
  width: 1px;
  height: 1px;
  margin: -1px;
  padding: 0;
  border: 0;
  overflow: hidden;
  clip: rect(0 0 0 0);
  clip-path: inset(50%);
  white-space: nowrap;
}
.bspline-figure__print { display: none; }
@media print {
  .bspline-figure {
    --bspline-fig-background: var(--bspline-print-background, #ffffff);
    --bspline-fig-curve: var(--bspline-curve, #0072B2);
    --bspline-fig-point: var(--bspline-point, #1f2328);
    --bspline-fig-hull: var(--bspline-hull, #56B4E9);
    --bspline-fig-polygon: var(--bspline-polygon, #8c959f);
    --bspline-fig-text: var(--bspline-print-text, #1f2328);
    --bspline-fig-accent: var(--bspline-accent, #D55E00);
    break-inside: avoid;
    print-color-adjust: exact;
  }
  /* The canvas is as wide as the printed column (its screen width is set in px); while a vector
     copy stands in for it (Figure.setPrinting), only the copy is printed. */
  .bspline-figure__canvas { width: 100% !important; height: auto !important; }
  .bspline-figure__print { display: block; width: 100%; height: auto; }
  .bspline-figure__print ~ .bspline-figure__canvas { display: none; }
  .bspline-figure__handles, .bspline-figure__message, .bspline-figure__hint { display: none; }
}
@media (forced-colors: active) {
  .bspline-figure__handle:focus-visible { outline-color: Highlight; }
}
`;

import { adoptSheet, constructedSheet } from "./csp-dom.js";

/**
 * The layer's CSS: the constructable `CSSStyleSheet` in a browser, the CSS text where
 * `CSSStyleSheet` cannot be constructed (e.g. Node).
 */
export const FIGURE_STYLES: CSSStyleSheet | string = constructedSheet(FIGURE_CSS) ?? FIGURE_CSS;

/** Adds the figure's sheet to `root.adoptedStyleSheets` (once per root). */
export function adoptFigureStyles(root: Document | ShadowRoot): void {
  const doc = root.nodeType === 9 ? (root as Document) : (root.ownerDocument ?? undefined);
  adoptSheet(root, constructedSheet(FIGURE_CSS, doc));
}
