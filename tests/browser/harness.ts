/**
 * Shared set-up of the browser tests: a static file server over dist/site/ (optionally with extra
 * response headers such as a Content-Security-Policy) and Debian's Chromium driven by playwright-core.
 */
import { createReadStream, existsSync, mkdirSync, statSync } from "node:fs";
import { createServer, type Server } from "node:http";
import type { AddressInfo } from "node:net";
import { extname, join, normalize, resolve } from "node:path";
import { AxeBuilder } from "@axe-core/playwright";
import { type Browser, type BrowserContext, chromium, type Page } from "playwright-core";
// The launch flags that work on these machines (shared with scripts/screenshots.mjs).
import { afterAll, beforeAll } from "vitest";
import CHROMIUM_FLAGS from "../../scripts/chromium-flags.json" with { type: "json" };

export const ROOT = resolve(import.meta.dirname, "../..");
export const SITE = join(ROOT, "dist", "site");
export const CHROMIUM = process.env.CHROMIUM_PATH || "/usr/bin/chromium";

const TYPES: Record<string, string> = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript; charset=utf-8",
  ".mjs": "text/javascript; charset=utf-8",
  ".css": "text/css; charset=utf-8",
  ".json": "application/json",
  ".wasm": "application/wasm",
  ".svg": "image/svg+xml",
  ".png": "image/png",
};

export interface StaticServer {
  url: string;
  close(): Promise<void>;
}

/**
 * Serves `dir` on 127.0.0.1 at a free port. `headers(path)` may add response headers per path;
 * `routes` may map a path to an in-memory page (for test pages that are not files), or to an
 * error status (a missing file).
 */
export async function serveStatic(
  dir: string,
  options: {
    headers?: (path: string) => Record<string, string>;
    routes?: Record<string, { body: string; type?: string; status?: number }>;
  } = {},
): Promise<StaticServer> {
  // Big enough for the longest URL a test uses (embed.html with 10,000 points in its query).
  const server: Server = createServer({ maxHeaderSize: 4 << 20 }, (req, res) => {
    const path = decodeURIComponent(new URL(req.url ?? "/", "http://x").pathname);
    const extra = options.headers?.(path) ?? {};
    const route = options.routes?.[path];
    if (route) {
      res.writeHead(route.status ?? 200, {
        "content-type": route.type ?? TYPES[".html"],
        ...extra,
      });
      res.end(route.body);
      return;
    }
    let file = normalize(join(dir, path));
    if (!file.startsWith(dir)) {
      res.writeHead(403).end();
      return;
    }
    if (existsSync(file) && statSync(file).isDirectory()) file = join(file, "index.html");
    if (!existsSync(file)) {
      res.writeHead(404, { "content-type": "text/plain" }).end("not found");
      return;
    }
    res.writeHead(200, {
      "content-type": TYPES[extname(file)] ?? "application/octet-stream",
      ...extra,
    });
    createReadStream(file).pipe(res);
  });
  await new Promise<void>((done) => server.listen(0, "127.0.0.1", done));
  const { port } = server.address() as AddressInfo;
  return {
    url: `http://127.0.0.1:${port}`,
    close: () => new Promise((done) => server.close(() => done())),
  };
}

/** Launches headless Chromium with the flags that work on these machines. */
export function launchBrowser(): Promise<Browser> {
  return chromium.launch({
    executablePath: CHROMIUM,
    args: CHROMIUM_FLAGS,
  });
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

/** The strict policy the tests' servers send as a header with every page (README, the CSP). */
export const STRICT_CSP =
  "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'";
/** `serveStatic`'s headers: the strict policy on every HTML page. */
export const cspHeaders = (path: string): Record<string, string> =>
  path.endsWith(".html") || path.endsWith("/") ? { "content-security-policy": STRICT_CSP } : {};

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
 * Before the file's tests: `serve()` starts its static server and a browser is launched into
 * `site` (and `shots`, if given, is made for its screenshots); after them both are closed.
 */
export function startTestSite(
  site: TestSite,
  serve: () => Promise<StaticServer>,
  shots?: string,
): void {
  beforeAll(async () => {
    if (shots) mkdirSync(shots, { recursive: true });
    site.server = await serve();
    site.browser = await launchBrowser();
  });
  afterAll(async () => {
    await site.browser?.close();
    await site.server?.close();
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

/** Six control points as a `points` attribute value (JSON), for the element's test pages. */
export const SIX_POINTS_JSON = JSON.stringify([
  [60, 280],
  [140, 80],
  [300, 70],
  [360, 280],
  [500, 290],
  [590, 100],
]);
