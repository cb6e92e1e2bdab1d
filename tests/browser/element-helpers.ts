/**
 * Shared by the element-*.test.ts parts (<bspline-demo> in a real browser, issue #4): the part's
 * browser and servers, the strict CSP and the test pages they add, and a page that records
 * warnings, CSP violations, dialogs, requests and change events.
 */
import type { Browser, Page } from "playwright-core";
import { afterAll, beforeAll } from "vitest";
import {
  collectErrors,
  cspHeaders,
  launchBrowser,
  newPage,
  type StaticServer,
  sharedServer,
} from "./harness.js";

/** The browser and the servers (dist/site/ and dist/) of the running part, set by its beforeAll. */
export const env = {} as { browser: Browser; site: StaticServer; dist: StaticServer };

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
 * Before the part's tests: the shared servers (dist/site/ and dist/, under the strict CSP, with
 * the test pages of pages.ts) and a connection to the shared browser; after them the connection
 * is closed. Each element-*.test.ts part calls it once, at its top.
 */
export function startSite(): void {
  beforeAll(async () => {
    env.site = sharedServer("siteCsp");
    env.dist = sharedServer("distCsp");
    env.browser = await launchBrowser();
  });

  afterAll(async () => {
    await env.browser?.close();
  });
}

/** Shared with the other browser tests (harness.ts). */
export { cspHeaders };
