// The published artefact, as a user gets it: `npm pack` at the root, the tarball installed into a
// fresh project (tests/.tmp/consumer), then used with no configuration from plain Node ESM, a Vite
// app (dev server and production build) and a plain <script type="module"> page.
import { type ChildProcess, execFileSync, spawn } from "node:child_process";
import { cpSync, existsSync, mkdirSync, readdirSync, rmSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import type { Browser } from "playwright-core";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { launchBrowser, ROOT, serveStatic } from "../browser/harness.js";
import { close, d3BasisBezier, deBoor, mulberry32, randomCurve } from "../reference.js";

type P = [number, number];
const TMP = join(ROOT, "tests", ".tmp");
const CONSUMER = join(TMP, "consumer");
const npm = (args: string[], cwd: string) =>
  execFileSync("npm", args, { cwd, encoding: "utf8", stdio: ["ignore", "pipe", "pipe"] });

let browser: Browser;

beforeAll(async () => {
  // Only this file's project: tests/.tmp/ also holds the other files' (they run in parallel).
  rmSync(CONSUMER, { recursive: true, force: true });
  mkdirSync(TMP, { recursive: true });
  const packed = JSON.parse(npm(["pack", "--json", "--pack-destination", TMP], ROOT));
  const tarball = join(TMP, packed[0].filename);
  cpSync(join(ROOT, "tests", "package", "consumer"), CONSUMER, { recursive: true });
  writeFileSync(
    join(CONSUMER, "package.json"),
    JSON.stringify({ name: "consumer", private: true, type: "module" }, null, 2),
  );
  // The same pinned versions as the root's lock file (d3-shape is the reference, vite the host).
  npm(
    [
      "install",
      "--no-audit",
      "--no-fund",
      "--prefer-offline",
      tarball,
      "d3-shape@3.2.1",
      "vite@8.4.2",
    ],
    CONSUMER,
  );
  browser = await launchBrowser();
}, 240_000);

afterAll(async () => {
  await browser?.close();
});

describe("the packed tarball", () => {
  it("ships the entry points, types and the wasm, and no site or sources", () => {
    const files = JSON.parse(npm(["pack", "--dry-run", "--json"], ROOT))[0].files.map(
      (f: { path: string }) => f.path,
    );
    for (const needed of [
      "dist/index.js",
      "dist/index.d.ts",
      "dist/node.js",
      "dist/element.js",
      "dist/standalone.js",
      "dist/wasm/bspline_wasm_bg.wasm",
      "package.json",
      "README.md",
    ]) {
      expect(files).toContain(needed);
    }
    expect(files.some((f: string) => f.startsWith("dist/site/"))).toBe(false);
    // The inlined core lives only inside the standalone bundle, not twice; the core's tables
    // (generated/core-abi, which the package's modules import) ship.
    expect(files.some((f: string) => f.startsWith("dist/generated/wasm-inline."))).toBe(false);
    expect(files).toContain("dist/generated/core-abi.js");
    expect(files.some((f: string) => f.startsWith("web/") || f.startsWith("crates/"))).toBe(false);
  });
});

describe("Node ESM, no configuration", () => {
  it("matches de Boor (points) and d3-shape curveBasisOpen/Closed (Bézier form)", () => {
    const random = mulberry32(2026);
    const curves = [
      ...Array.from({ length: 6 }, () => ({ points: randomCurve(random, "plain"), closed: false })),
      ...Array.from({ length: 3 }, () => ({ points: randomCurve(random, "huge"), closed: false })),
      ...Array.from({ length: 3 }, () => ({
        points: randomCurve(random, "repeated"),
        closed: true,
      })),
    ];
    const out = execFileSync("node", ["node-check.mjs", JSON.stringify(curves)], {
      cwd: CONSUMER,
      encoding: "utf8",
    });
    const { results, errors, blending, matrix } = JSON.parse(out);
    curves.forEach(({ points, closed }, c) => {
      const r = results[c];
      const m = Math.max(1, ...points.flat().map(Math.abs));
      expect(r.segmentCount).toBe(closed ? points.length : points.length - 3);
      r.pointAt.forEach((p: P, j: number) => {
        const want = deBoor(points, closed, (r.segmentCount * j) / 20);
        expect(close(p[0], want[0], m, 1e-13) && close(p[1], want[1], m, 1e-13)).toBe(true);
      });
      if (!closed) {
        const d3 = d3BasisBezier(points, false);
        const flat = [...d3.start, ...d3.cubics.flat(2)];
        expect(flat.length).toBe(r.bezier.length);
        flat.forEach((v, i) => {
          expect(close(v, r.bezier[i], m, 1e-12)).toBe(true);
        });
      }
      r.direct.forEach((v: number, i: number) => {
        expect(close(v, r.forwardDifferences[i], m, 1e-12)).toBe(true);
      });
    });
    expect(errors.map((e: { name: string } | null) => e?.name)).toEqual([
      "RangeError",
      "TypeError",
      "TypeError",
      "RangeError",
    ]);
    [1 / 48, 23 / 48, 23 / 48, 1 / 48].forEach((w, i) => {
      expect(blending[i]).toBeCloseTo(w, 15);
    });
    expect(matrix[3]).toEqual([1 / 6, 4 / 6, 1 / 6, 0]);
  });
});

/** What the consumer pages compute: Q(0.5) of a 4-point curve. */
const EXPECTED = deBoor(
  [
    [0, 0],
    [1, 2],
    [3, 2],
    [4, 0],
  ],
  false,
  0.5,
);

async function readResult(url: string): Promise<P> {
  const page = await browser.newPage();
  const errors: string[] = [];
  page.on("pageerror", (e) => errors.push(e.message));
  await page.goto(url);
  await page.waitForFunction(() => document.getElementById("result")?.textContent !== "loading");
  const text = (await page.textContent("#result")) ?? "";
  await page.close();
  expect(errors).toEqual([]);
  expect(text).not.toMatch(/^error/);
  return JSON.parse(text);
}

function expectExpected(p: P) {
  expect(p[0]).toBeCloseTo(EXPECTED[0], 12);
  expect(p[1]).toBeCloseTo(EXPECTED[1], 12);
}

describe("browsers, no configuration", () => {
  it("a plain <script type=module> page", async () => {
    const server = await serveStatic(CONSUMER);
    try {
      expectExpected(await readResult(`${server.url}/plain.html`));
    } finally {
      await server.close();
    }
  });

  it("the installed standalone module on a course page under the strict CSP", async () => {
    const csp = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'";
    const server = await serveStatic(CONSUMER, {
      headers: () => ({ "content-security-policy": csp }),
    });
    try {
      const page = await browser.newPage();
      const requests: string[] = [];
      const warnings: string[] = [];
      page.on("request", (r) => requests.push(new URL(r.url()).pathname));
      page.on("console", (m) => m.type() === "warning" && warnings.push(m.text()));
      await page.goto(`${server.url}/course.html`);
      await page.waitForFunction(
        () => document.getElementById("result")?.textContent !== "loading",
      );
      const result = JSON.parse((await page.textContent("#result")) ?? "{}");
      await page.close();
      expect(result.segmentCount).toBe(3);
      expect(result.points[0]).toEqual([40, 300]);
      expect(result.closed).toBe(false);
      expect(result.canvas).toBe(1);
      expect(result.handles).toHaveLength(6);
      expect(result.handles[1]).toMatch(/^Control point P1\b/);
      expect(result.badText).toBe(true);
      expect(result.violations).toEqual([]);
      expect(warnings).toHaveLength(1);
      expect(requests.filter((p) => p !== "/favicon.ico").sort()).toEqual([
        "/course-check.js",
        "/course.html",
        "/node_modules/bspline-lab/dist/standalone.js",
      ]);
    } finally {
      await server.close();
    }
  });

  it("a Vite app's production build", async () => {
    execFileSync("npx", ["vite", "build", "--logLevel", "error"], { cwd: CONSUMER, stdio: "pipe" });
    const assets = readdirSync(join(CONSUMER, "dist", "assets"));
    expect(assets.some((f) => f.endsWith(".wasm"))).toBe(true);
    const server = await serveStatic(join(CONSUMER, "dist"));
    try {
      expectExpected(await readResult(`${server.url}/index.html`));
    } finally {
      await server.close();
    }
  });

  it("a Vite app's dev server", async () => {
    const port = 5300 + Math.floor(Math.random() * 500);
    const dev: ChildProcess = spawn(
      "npx",
      ["vite", "--port", String(port), "--strictPort", "--host", "127.0.0.1"],
      { cwd: CONSUMER, stdio: "pipe", detached: true },
    );
    try {
      await new Promise<void>((ready, failed) => {
        const timer = setTimeout(() => failed(new Error("vite dev did not start")), 30_000);
        dev.stdout?.on("data", (chunk: Buffer) => {
          if (chunk.toString().includes(String(port))) {
            clearTimeout(timer);
            ready();
          }
        });
        dev.on("exit", (code) => failed(new Error(`vite dev exited with ${code}`)));
      });
      expectExpected(await readResult(`http://127.0.0.1:${port}/index.html`));
    } finally {
      if (dev.pid) process.kill(-dev.pid, "SIGTERM");
    }
    expect(existsSync(join(CONSUMER, "node_modules", ".vite"))).toBe(true);
  });
});
