/**
 * Shared set-up of the browser tests. tests/browser/global-setup.ts starts, once per run, one
 * Chromium (playwright-core's `launchServer`) and the static servers over dist/site/ and dist/
 * (server.ts; the strict-CSP ones with the test pages of pages.ts); a test file connects to that
 * browser (`launchBrowser`, one connection per file, a fresh context per test) and reads the
 * servers' addresses (`sharedServer`) through Vitest's `inject`.
 */
import { mkdirSync } from "node:fs";
import { AxeBuilder } from "@axe-core/playwright";
import { type Browser, type BrowserContext, chromium, type Page } from "playwright-core";
import { afterAll, beforeAll, inject } from "vitest";
// The launch flags that work on these machines (shared with scripts/screenshots.mjs).
import CHROMIUM_FLAGS from "../../scripts/chromium-flags.json" with { type: "json" };
import { CHROMIUM, type StaticServer } from "./server.js";

export { SIX_POINTS_JSON } from "./pages.js";
export {
  CHROMIUM,
  cspHeaders,
  ROOT,
  SITE,
  STRICT_CSP,
  type StaticServer,
  serveStatic,
} from "./server.js";

/** The shared servers' addresses, provided by tests/browser/global-setup.ts. */
export interface SharedServers {
  /** dist/site/ as built. */
  site: string;
  /** The site the demo tests open: `DEMO_SITE` if set (another build of the demo), else `site`. */
  demo: string;
  /** dist/site/ with the strict CSP header on every page, and the test pages under /t/. */
  siteCsp: string;
  /** dist/ (the package's modules) with the strict CSP header, and the test pages under /t/. */
  distCsp: string;
}

declare module "vitest" {
  export interface ProvidedContext {
    /** The shared Chromium's address (`BrowserServer.wsEndpoint()`). */
    wsEndpoint: string;
    servers: SharedServers;
  }
}

/** One of the shared servers (closing it is left to the global setup). */
export function sharedServer(name: keyof SharedServers): StaticServer {
  return { url: inject("servers")[name], close: async () => {} };
}

/**
 * The shared Chromium (a connection of this test file's own; `close()` ends the connection and
 * its contexts), or, outside the browser tests' config, a Chromium of its own with the flags that
 * work on these machines.
 */
export function launchBrowser(): Promise<Browser> {
  const wsEndpoint = inject("wsEndpoint");
  if (wsEndpoint) return chromium.connect(wsEndpoint);
  return chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_FLAGS });
}

/** Collects console errors and uncaught page errors; tests assert the list stays empty. */
export function collectErrors(page: Page): string[] {
  const errors: string[] = [];
  page.on("console", (msg) => {
    if (msg.type() === "error") errors.push(`console.error: ${msg.text()}`);
  });
  page.on("pageerror", (err) => errors.push(`pageerror: ${err.message}`));
  return errors;
}

/** A new page in a fresh context (own storage), optionally emulating reduced motion or a phone. */
export async function newPage(
  browser: Browser,
  options: Parameters<Browser["newContext"]>[0] = {},
): Promise<{ context: BrowserContext; page: Page }> {
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 }, ...options });
  const page = await context.newPage();
  return { context, page };
}

/** The seven control points most demo tests start from, as the demo's link writes them. */
export const SEVEN_POINTS = "p=60,280;120,90;230,70;300,250;420,290;500,100;590,170";
/** The default layers, as the demo's link writes them. */
export const DEFAULT_LAYERS = "l=polygon.curve.segmentColors.labels.knots";

/**
 * Opens the demo at `siteUrl` with `hash` in a fresh context (reduced motion unless `options`
 * say otherwise) and waits until it is ready; `errors` collects its console errors.
 */
export async function openDemoPage(
  browser: Browser,
  siteUrl: string,
  hash: string,
  options: Parameters<Browser["newContext"]>[0] = {},
): Promise<{ page: Page; errors: string[]; close: () => Promise<void> }> {
  const { context, page } = await newPage(browser, { reducedMotion: "reduce", ...options });
  const errors = collectErrors(page);
  await page.goto(`${siteUrl}/index.html${hash}`);
  await page.waitForSelector("html[data-ready='true']");
  return { page, errors, close: () => context.close() };
}

/** The figure's handle of control point P_i (its accessible name starts "Control point P<i> "). */
export const handle = (page: Page, i: number) =>
  page.getByRole("button", { name: new RegExp(`^Control point P${i} `) });

/** Screen position of a world point on the figure's canvas (the design window, 640 wide). */
export async function screenOf(
  page: Page,
  x: number,
  y: number,
): Promise<{ x: number; y: number }> {
  const box = await page.locator(".bspline-figure__canvas").boundingBox();
  if (!box) throw new Error("no canvas");
  const s = box.width / 640;
  return { x: box.x + x * s, y: box.y + y * s };
}

/** The server and browser of a running test file (filled in by {@link startTestSite}). */
export interface TestSite {
  server: StaticServer;
  browser: Browser;
}

/**
 * Before the file's tests: `site` gets the shared server `server` and a connection to the shared
 * browser (and `shots`, if given, is made for its screenshots); after them the connection is
 * closed, with the contexts the file left open.
 */
export function startTestSite(
  site: TestSite,
  server: keyof SharedServers | (() => Promise<StaticServer>),
  shots?: string,
): void {
  beforeAll(async () => {
    if (shots) mkdirSync(shots, { recursive: true });
    site.server = typeof server === "function" ? await server() : sharedServer(server);
    site.browser = await launchBrowser();
  });
  afterAll(async () => {
    await site.browser?.close();
    // A file's own server (pages of its own as routes) closes with it; shared ones stay.
    if (typeof server === "function") await site.server?.close();
  });
}

/**
 * axe-core's violations on the page, one "id (impact): targets" line each; `seriousOnly` keeps
 * only the serious and critical ones.
 */
export async function axeViolations(page: Page, { seriousOnly = false } = {}): Promise<string[]> {
  const { violations } = await new AxeBuilder({ page }).analyze();
  return violations
    .filter((v) => !seriousOnly || v.impact === "serious" || v.impact === "critical")
    .map((v) => `${v.id} (${v.impact}): ${v.nodes.map((n) => n.target.join(" ")).join(", ")}`);
}
