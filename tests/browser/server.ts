/**
 * The browser tests' static file server over dist/site/ (optionally with extra response headers
 * such as a Content-Security-Policy, and in-memory test pages), and the strict policy. No Vitest
 * imports: tests/browser/global-setup.ts runs this in Vitest's main process.
 */
import { createReadStream, existsSync, statSync } from "node:fs";
import { createServer, type Server } from "node:http";
import type { AddressInfo } from "node:net";
import { extname, join, normalize, resolve } from "node:path";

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
    close: () =>
      new Promise((done) => {
        server.close(() => done());
        server.closeAllConnections();
      }),
  };
}

/** The strict policy the tests' servers send as a header with every page (README, the CSP). */
export const STRICT_CSP =
  "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'";
/** `serveStatic`'s headers: the strict policy on every HTML page. */
export const cspHeaders = (path: string): Record<string, string> =>
  path.endsWith(".html") || path.endsWith("/") ? { "content-security-policy": STRICT_CSP } : {};
