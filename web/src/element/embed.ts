/**
 * web/embed.html: one full-bleed `<bspline-demo>` configured from the page's query, for course
 * platforms that allow an `<iframe>` but strip scripts:
 *
 *   embed.html?points=[[40,280],[120,80],[320,60],[400,290]]&closed&layers=polygon,curve&caption=…
 *
 * Every attribute of the element is a query parameter; a parameter without a value (`&closed`) is
 * a boolean that is on. The figure is as wide as the frame allows while the whole figure (with its
 * caption and controls) still fits the frame's height. The page has a main landmark and a
 * level-one heading (visually hidden: the figure's caption, or "B-spline figure"), in the
 * language of `?lang=` (which sets the page's `lang`, so the figure follows it).
 * @module
 */

import { adoptSheet, constructedSheet } from "../figure/csp-dom.js";
import { resolveLocale, translator } from "../i18n/index.js";
import { lessonPreset } from "../lessons/catalogue.js";
import { attributesFromQuery, presetCaption } from "./attributes.js";
import { defineBSplineDemo } from "./element.js";

const PAGE_CSS = `
html, body { margin: 0; height: 100%; }
body {
  overflow: hidden;
  background: var(--bspline-background, Canvas);
  color-scheme: light dark;
}
main {
  display: flex;
  align-items: center;
  justify-content: center;
  height: 100%;
}
bspline-demo { flex: 0 1 auto; width: 100%; }
bspline-demo::part(caption), bspline-demo::part(controls) { padding: 0 8px; }
.visually-hidden {
  position: absolute; width: 1px; height: 1px; margin: -1px; padding: 0; border: 0;
  overflow: hidden; clip: rect(0 0 0 0); clip-path: inset(50%); white-space: nowrap;
}
`;
// An explicit call, not a bare import: package.json's `sideEffects` lets the bundler drop those.
defineBSplineDemo();

adoptSheet(document, constructedSheet(PAGE_CSS));

const { attributes, ignored } = attributesFromQuery(location.search);
if (ignored.length > 0) {
  console.warn(`bspline-lab embed: ignored unknown query parameter(s): ${ignored.join(", ")}`);
}
const locale = resolveLocale(attributes.lang ?? document.documentElement.lang);
document.documentElement.lang = locale;
const t = translator(locale);
const lesson = attributes.lesson ? lessonPreset(attributes.lesson.trim()) : undefined;
const name =
  attributes.caption ||
  (lesson && attributes.lesson ? presetCaption(attributes.lesson.trim(), lesson, t) : "") ||
  t("figure.label");
document.title = name;

const figure = document.createElement("bspline-demo");
for (const [key, value] of Object.entries(attributes)) figure.setAttribute(key, value);
const main = document.createElement("main");
const heading = document.createElement("h1");
heading.className = "visually-hidden";
heading.textContent = name;
main.append(heading, figure);
document.body.append(main);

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
