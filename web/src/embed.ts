/**
 * web/embed.html: one full-bleed `<bspline-demo>` configured from the page's query, for course
 * platforms that allow an `<iframe>` but strip scripts:
 *
 *   embed.html?points=[[40,280],[120,80],[320,60],[400,290]]&closed&layers=polygon,curve&caption=…
 *
 * Every attribute of the element is a query parameter; a parameter without a value (`&closed`) is
 * a boolean that is on. The figure is as wide as the frame allows while the whole figure (with its
 * caption and controls) still fits the frame's height.
 * @module
 */

import { adoptSheet, constructedSheet } from "./dom.js";
import { defineBSplineDemo } from "./element.js";
import { attributesFromQuery } from "./element-attributes.js";

const PAGE_CSS = `
html, body { margin: 0; height: 100%; }
body {
  display: flex;
  align-items: center;
  justify-content: center;
  overflow: hidden;
  background: var(--bspline-background, Canvas);
  color-scheme: light dark;
}
bspline-demo { flex: 0 1 auto; width: 100%; }
bspline-demo::part(caption), bspline-demo::part(controls) { padding: 0 8px; }
`;
// An explicit call, not a bare import: package.json's `sideEffects` lets the bundler drop those.
defineBSplineDemo();

adoptSheet(document, constructedSheet(PAGE_CSS));

const { attributes, ignored } = attributesFromQuery(location.search);
if (ignored.length > 0) {
  console.warn(`bspline-lab embed: ignored unknown query parameter(s): ${ignored.join(", ")}`);
}
const figure = document.createElement("bspline-demo");
for (const [name, value] of Object.entries(attributes)) figure.setAttribute(name, value);
document.body.append(figure);

/** Widest figure whose drawing (width × height/width) plus caption and controls fits the frame. */
function fitToFrame(): void {
  const aspect = figure.height / figure.width;
  const extra = Math.max(0, figure.offsetHeight - figure.clientWidth * aspect);
  const fits = (innerHeight - extra) / aspect;
  figure.style.maxWidth = `${Math.max(120, Math.floor(Math.min(innerWidth, fits)))}px`;
}
const resize = new ResizeObserver(fitToFrame);
resize.observe(document.documentElement);
resize.observe(figure);
fitToFrame();
