/**
 * Shared by the element-*.test.ts parts (<bspline-demo> in a real browser, issue #4): the part's
 * browser and servers, the strict CSP and the test pages they add, and a page that records
 * warnings, CSP violations, dialogs, requests and change events.
 */
import { existsSync } from "node:fs";
import { join } from "node:path";
import type { Browser, Page } from "playwright-core";
import { afterAll, beforeAll } from "vitest";
import {
  collectErrors,
  cspHeaders,
  launchBrowser,
  newPage,
  ROOT,
  SITE,
  SIX_POINTS_JSON,
  type StaticServer,
  serveStatic,
} from "./harness.js";

/** The browser and the servers (dist/site/ and dist/) of the running part, set by its beforeAll. */
export const env = {} as { browser: Browser; site: StaticServer; dist: StaticServer };

const page = (body: string, script = "/standalone.js"): { body: string } => ({
  body: `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>test</title>
<link rel="stylesheet" href="/t/test.css">
<script type="module" src="${script}"></script></head><body>${body}</body></html>`,
});

const SIX = SIX_POINTS_JSON;

export const ROUTES = {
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

/** A page that records warnings, CSP violations, dialogs, requests and change events. */
export async function open(
  path: string,
  server = env.site,
  options: Parameters<typeof newPage>[1] = {},
) {
  const { context, page } = await newPage(env.browser, options);
  const errors = collectErrors(page);
  const warnings: string[] = [];
  const requests: string[] = [];
  const dialogs: string[] = [];
  page.on("console", (msg) => {
    if (msg.type() === "warning") warnings.push(msg.text());
  });
  page.on("request", (req) => requests.push(new URL(req.url()).pathname));
  page.on("dialog", async (d) => {
    dialogs.push(d.message());
    await d.dismiss();
  });
  await page.addInitScript(() => {
    const w = window as unknown as Record<string, unknown>;
    const violations: string[] = [];
    const changes: unknown[] = [];
    w.__violations = violations;
    w.__changes = changes;
    w.__wasmInstantiations = 0;
    document.addEventListener("securitypolicyviolation", (e) =>
      violations.push(`${e.violatedDirective} ${e.blockedURI}`),
    );
    document.addEventListener("change", (e) => {
      const ce = e as CustomEvent;
      changes.push({
        target: (e.target as Element).id,
        bubbles: e.bubbles,
        composed: e.composed,
        detail: ce.detail,
      });
    });
    for (const name of ["instantiate", "instantiateStreaming"] as const) {
      const original = WebAssembly[name] as (...args: unknown[]) => unknown;
      (WebAssembly as unknown as Record<string, unknown>)[name] = function (...args: unknown[]) {
        w.__wasmInstantiations = (w.__wasmInstantiations as number) + 1;
        return original.apply(this, args);
      };
    }
  });
  await page.goto(server.url + path);
  return { context, page, errors, warnings, requests, dialogs };
}

export const violations = (page: Page) =>
  page.evaluate(() => (window as unknown as { __violations: string[] }).__violations);
export const changes = (page: Page) =>
  page.evaluate(() => (window as unknown as { __changes: unknown[] }).__changes) as Promise<
    {
      target: string;
      bubbles: boolean;
      composed: boolean;
      detail: { points: [number, number][]; closed: boolean };
    }[]
  >;

/**
 * Starts the part's server and browser before its tests and stops them after: each
 * element-*.test.ts part calls it once, at its top.
 */
export function startSite(): void {
  beforeAll(async () => {
    if (!existsSync(join(SITE, "standalone.js")) || !existsSync(join(ROOT, "dist", "element.js"))) {
      throw new Error("dist/ is not built: run `node scripts/build.mjs` first");
    }
    env.site = await serveStatic(SITE, { headers: cspHeaders, routes: ROUTES });
    env.dist = await serveStatic(join(ROOT, "dist"), { headers: cspHeaders, routes: ROUTES });
    env.browser = await launchBrowser();
  });

  afterAll(async () => {
    await env.browser?.close();
    await env.site?.close();
    await env.dist?.close();
  });
}

/** Shared with the other browser tests (harness.ts). */
export { cspHeaders };
