/**
 * The in-memory test pages the shared servers of tests/browser/global-setup.ts add to dist/site/
 * and dist/ (under /t/): the element tests' pages and the lecturer tests' (they were the
 * ROUTES of element-helpers.ts and lecturer-helpers.ts). No Vitest imports: the global setup
 * runs this in Vitest's main process.
 */
/** Six control points as a `points` attribute value (JSON), for the element's test pages. */
export const SIX_POINTS_JSON = JSON.stringify([
  [60, 280],
  [140, 80],
  [300, 70],
  [360, 280],
  [500, 290],
  [590, 100],
]);

const page = (body: string, script = "/standalone.js"): { body: string } => ({
  body: `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>test</title>
<link rel="stylesheet" href="/t/test.css">
<script type="module" src="${script}"></script></head><body>${body}</body></html>`,
});

const SIX = SIX_POINTS_JSON;

/** The element tests' pages (element-*.test.ts). */
export const ELEMENT_PAGES = {
  "/favicon.ico": { type: "image/x-icon", body: "" },
  // Small figures, so that all of them are in view at once (they load lazily otherwise).
  "/t/test.css": {
    type: "text/css",
    body: "bspline-demo { display: inline-block; width: 300px; vertical-align: top; margin: 4px; }\n#spacer { height: 4000px; }",
  },
  "/t/figures.html": page(`
    <bspline-demo id="good" points='${SIX}' caption="Good figure"></bspline-demo>
    <bspline-demo id="html" points='<img src=x onerror=alert(1)>'></bspline-demo>
    <bspline-demo id="json" points='[[1,2],[3,4'></bspline-demo>
    <bspline-demo id="few" points='[[10,10],[50,50]]'></bspline-demo>
    <bspline-demo id="text" points='[[1,"a"],[2,3],[4,5],[6,7]]'></bspline-demo>
    <bspline-demo id="caption" lesson="closed-m6" caption='<img src=y onerror=alert(2)>'></bspline-demo>
    <bspline-demo id="closed" points='[[100,100],[300,80],[320,260],[90,250]]' closed></bspline-demo>`),
  "/t/lazy.html": page(`
    <div id="spacer"></div>
    <bspline-demo id="far1" points='${SIX}'></bspline-demo>
    <bspline-demo id="far2" lesson="triplicate"></bspline-demo>`),
  "/t/motion.html": page(
    `<bspline-demo id="anim" lesson="blending" autoplay speed="1"></bspline-demo>`,
  ),
  "/t/esm.html": {
    body: `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>esm</title>
<script type="module" src="/t/esm.js"></script></head><body>
<bspline-demo id="esm" points='${SIX}'></bspline-demo></body></html>`,
  },
  "/t/esm.js": {
    type: "text/javascript",
    body: `import { BSplineDemoElement } from "/element.js";
await import("/standalone.js"); // a second copy on the page: must not throw
window.__sameClass = customElements.get("bspline-demo") === BSplineDemoElement;
window.__imported = true;`,
  },
};

const FIGURES = SIX_POINTS_JSON;
/** The lecturer tests' pages (lecturer-*.test.ts). */
export const LECTURER_PAGES = {
  "/favicon.ico": { type: "image/x-icon", body: "" },
  // Small figures, all in view at once (they load lazily otherwise).
  "/t/small.css": {
    type: "text/css",
    body: "bspline-demo { display: inline-block; width: 380px; vertical-align: top; margin: 4px; }",
  },
  "/t/lang.html": {
    body: `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>lang</title>
<link rel="stylesheet" href="/t/small.css">
<script type="module" src="/standalone.js"></script></head><body><main>
<div id="section" lang="de-AT">
  <bspline-demo id="inherit" points='${FIGURES}' controls></bspline-demo>
</div>
<bspline-demo id="own" lang="de" points='[[10,10],[50,50]]' layers="+nonsense"></bspline-demo>
<bspline-demo id="english" points='${FIGURES}'></bspline-demo>
</main></body></html>`,
  },
};

/** Every test page, as `serveStatic`'s `routes`. */
export const TEST_PAGES = { ...ELEMENT_PAGES, ...LECTURER_PAGES };
