// The examples of web/examples/ run as written against the PACKED package (#12): each is copied
// into a temp project with the tarball installed, then the Node script is run, the Vite app is
// type-checked, built and loaded in Chromium, and the plain page is loaded under the strict CSP
// with the installed standalone.js, so that an example cannot rot.
import { execFileSync } from "node:child_process";
import { cpSync, mkdirSync, readdirSync, rmSync } from "node:fs";
import { join } from "node:path";
import type { Browser } from "playwright-core";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { collectErrors, launchBrowser, ROOT, serveStatic } from "../browser/harness.js";
import { deBoor } from "../reference.js";
import { installTarball, packTarball } from "./tarball.js";

type P = [number, number];
const EXAMPLES = join(ROOT, "web", "examples");
const WORK = join(ROOT, "tests", ".tmp", "examples");
const CSP = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'";
let tarball: string;
let browser: Browser;

/** A temp copy of web/examples/<name> with the tarball installed (and its own pinned devDependencies). */
function project(name: string): string {
  const dir = join(WORK, name);
  cpSync(join(EXAMPLES, name), dir, { recursive: true });
  installTarball(dir, tarball);
  return dir;
}

beforeAll(async () => {
  rmSync(WORK, { recursive: true, force: true });
  tarball = packTarball(WORK);
  browser = await launchBrowser();
}, 120_000);

afterAll(async () => {
  await browser?.close();
});

/** The numbers of an SVG path's `d`: [[x, y], …] of its M/L/C coordinates. */
const pathPoints = (svg: string, id: string): P[] => {
  const d = new RegExp(`id="${id}" d="([^"]+)"`).exec(svg)?.[1] ?? "";
  const numbers = d.match(/-?[\d.]+/g)?.map(Number) ?? [];
  return Array.from({ length: numbers.length / 2 }, (_, i) => [numbers[2 * i], numbers[2 * i + 1]]);
};

describe("web/examples/node-plot (Node.js, sampling for a plot)", () => {
  // The control points of plot.mjs.
  const POINTS: P[] = [
    [40, 300],
    [120, 60],
    [300, 40],
    [380, 300],
    [560, 320],
    [600, 80],
    [440, 120],
  ];

  it("writes an SVG whose sample path is the curve (de Boor), open and closed", () => {
    const dir = project("node-plot");
    for (const [args, closed, perSegment] of [
      [[], false, 16],
      [["8", "closed"], true, 8],
    ] as const) {
      const svg = execFileSync("node", ["plot.mjs", ...args], { cwd: dir, encoding: "utf8" });
      expect(svg).toMatch(/^<svg /);
      const segments = closed ? POINTS.length : POINTS.length - 3;
      const samples = pathPoints(svg, "samples");
      expect(samples).toHaveLength(segments * perSegment + 1);
      samples.forEach(([x, y], j) => {
        const [wx, wy] = deBoor(POINTS, closed, j / perSegment);
        expect(Math.abs(x - wx)).toBeLessThan(1e-3);
        expect(Math.abs(y - wy)).toBeLessThan(1e-3);
      });
      // The exact Bézier path: one start point and three per segment.
      expect(pathPoints(svg, "bezier")).toHaveLength(3 * segments + 1);
    }
  });
});

describe("web/examples/vite-animation (a Vite app, sampleInto in an animation loop)", () => {
  let dir: string;
  beforeAll(() => {
    dir = project("vite-animation");
  }, 120_000);

  it("type-checks against the packed package (tsc --noEmit, strict)", () => {
    let output = "";
    try {
      execFileSync("npx", ["tsc", "--noEmit", "-p", ".", "--pretty", "false"], {
        cwd: dir,
        encoding: "utf8",
        stdio: "pipe",
      });
    } catch (error) {
      output = String((error as { stdout?: string }).stdout ?? error);
    }
    expect(output).toBe("");
  });

  it("builds, loads and animates: every frame's samples are the moved curve", async () => {
    execFileSync("npx", ["vite", "build", "--logLevel", "error"], { cwd: dir, stdio: "pipe" });
    expect(readdirSync(join(dir, "dist", "assets")).some((f) => f.endsWith(".wasm"))).toBe(true);
    const server = await serveStatic(join(dir, "dist"));
    const page = await browser.newPage();
    const errors = collectErrors(page);
    try {
      await page.goto(`${server.url}/index.html`);
      // Frame 30 or later (the status is written every 30 frames), or the first page error.
      await Promise.race([
        page.waitForFunction(() =>
          /^frame \d+/.test(document.getElementById("status")?.textContent ?? ""),
        ),
        new Promise((_, failed) => page.on("pageerror", failed)),
      ]);
      const status = (await page.textContent("#status")) ?? "";
      const m = /P2 = \((-?[\d.]+), (-?[\d.]+)\), Q\(0\) = \((-?[\d.]+), (-?[\d.]+)\)/.exec(status);
      expect(m, status).not.toBeNull();
      const [x, y, qx, qy] = (m ?? []).slice(1).map(Number);
      // The example's points, with P2 where the status says it is (closed curve).
      const points: P[] = [
        [80, 300],
        [120, 70],
        [x, y],
        [380, 290],
        [560, 300],
        [590, 90],
      ];
      const [wx, wy] = deBoor(points, true, 0);
      expect(Math.abs(qx - wx)).toBeLessThan(2e-3);
      expect(Math.abs(qy - wy)).toBeLessThan(2e-3);
    } finally {
      await page.close();
      await server.close();
    }
    expect(errors).toEqual([]);
  });
});

describe("web/examples/figure-events.html (a plain page with the element, strict CSP)", () => {
  it("shows the points after a reader's edit and follows the closed checkbox", async () => {
    // The site's layout: the page in examples/, standalone.js one level up, here the installed one.
    const site = join(WORK, "site");
    mkdirSync(join(site, "examples"), { recursive: true });
    const installed = project("node-plot"); // any project with the tarball installed
    cpSync(
      join(installed, "node_modules", "bspline-lab", "dist", "standalone.js"),
      join(site, "standalone.js"),
    );
    for (const file of ["figure-events.html", "figure-events.js", "course.css", "favicon.svg"]) {
      cpSync(join(EXAMPLES, file), join(site, "examples", file));
    }
    const server = await serveStatic(site, { headers: () => ({ "content-security-policy": CSP }) });
    const page = await browser.newPage();
    const errors = collectErrors(page);
    const requests: string[] = [];
    page.on("request", (r) => requests.push(new URL(r.url()).pathname));
    try {
      await page.goto(`${server.url}/examples/figure-events.html`);
      await page.waitForFunction(
        () => document.getElementById("readout")?.textContent !== "loading",
      );
      expect(await page.textContent("#readout")).toMatch(/^4 segments, open\nP0 = \(60, 280\)/);

      // A reader's edit: focus P1's handle and press the right arrow (1 px).
      await page.locator("#figure [part~=handle]").nth(1).focus();
      await page.keyboard.press("ArrowRight");
      await page.waitForFunction(() =>
        document.getElementById("readout")?.textContent?.includes("P1 = (151, 70)"),
      );

      await page.check("#closed");
      expect(await page.textContent("#readout")).toMatch(/^7 segments, closed\n/);
      expect(await page.locator("#figure").evaluate((el) => el.hasAttribute("closed"))).toBe(true);
    } finally {
      await page.close();
      await server.close();
    }
    expect(errors).toEqual([]);
    expect([...new Set(requests)].filter((p) => p !== "/favicon.ico").sort()).toEqual([
      "/examples/course.css",
      "/examples/favicon.svg",
      "/examples/figure-events.html",
      "/examples/figure-events.js",
      "/standalone.js",
    ]);
  });
});
