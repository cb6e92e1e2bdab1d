/**
 * A failed load of the WebAssembly core (#8), in the demo and in <bspline-demo> (standalone.js
 * and the module build): a .wasm that 404s or does not compile, and a page policy without
 * 'wasm-unsafe-eval'. Each says the cause where the figure would be (an element: in each one,
 * role="alert"), what to allow, and the rest of the page keeps working.
 * Needs the built site: `node scripts/build.mjs`.
 */
import { readdirSync, readFileSync } from "node:fs";
import { join } from "node:path";
import { gzipSync } from "node:zlib";
import type { Browser, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { LESSONS } from "../../web/src/demo/page/course.js";
import { launchBrowser, newPage, ROOT, SITE, type StaticServer, serveStatic } from "./harness.js";

const STRICT = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'";
/** A policy as a course platform might send it: scripts from itself, no WebAssembly. */
const NO_WASM = "default-src 'self'; script-src 'self'; style-src 'self'";
const WASM_ASSET = `/assets/${readdirSync(join(SITE, "assets")).find((f) => f.endsWith(".wasm"))}`;

const figures = (script: string) => ({
  body: `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>figures</title>
<script type="module" src="${script}"></script><script type="module" src="/t/counter.js"></script></head><body>
<p id="text">The lecture's own text.</p>
<bspline-demo id="a" lesson="local-control"></bspline-demo>
<bspline-demo id="b" points="[[60,280],[150,70],[300,60],[330,290],[470,300]]" lang="de"></bspline-demo>
<button type="button" id="count">0</button></body></html>`,
});

/** standalone.js whose inlined core is not WebAssembly (it inflates, then fails to compile). */
function brokenStandalone(): string {
  const source = readFileSync(join(SITE, "standalone.js"), "utf8");
  const broken = gzipSync(Buffer.from("this is not a WebAssembly module")).toString("base64");
  const patched = source.replace(/"H4sI[A-Za-z0-9+/=]+"/, JSON.stringify(broken));
  if (patched === source) throw new Error("no inlined core found in standalone.js");
  return patched;
}

const ROUTES = {
  "/t/standalone.html": figures("/standalone.js"),
  "/t/broken.html": figures("/t/broken-standalone.js"),
  "/t/module.html": figures("/element.js"),
  "/t/broken-standalone.js": { type: "text/javascript", body: brokenStandalone() },
  // The page's own script still runs: the button counts.
  "/t/counter.js": {
    type: "text/javascript",
    body: `const b = document.getElementById("count"); b.addEventListener("click", () => { b.textContent = String(Number(b.textContent) + 1); });`,
  },
};
const policy =
  (csp: string) =>
  (path: string): Record<string, string> =>
    path.endsWith(".html") || path.endsWith("/") ? { "content-security-policy": csp } : {};

let browser: Browser;
const servers: StaticServer[] = [];
async function server(
  dir: string,
  csp: string,
  routes: Record<string, { body: string; type?: string; status?: number }> = {},
) {
  const s = await serveStatic(dir, { headers: policy(csp), routes: { ...ROUTES, ...routes } });
  servers.push(s);
  return s;
}

beforeAll(async () => {
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
  await Promise.all(servers.map((s) => s.close()));
});

async function open(
  url: string,
): Promise<{ page: Page; pageErrors: string[]; close(): Promise<void> }> {
  const { context, page } = await newPage(browser);
  const pageErrors: string[] = [];
  page.on("pageerror", (e) => pageErrors.push(e.message));
  await page.goto(url);
  return { page, pageErrors, close: () => context.close() };
}

/** The demo: the alert where the figure would be, and the lessons' text still there. */
async function expectDemoFailure(page: Page, words: (string | RegExp)[]): Promise<void> {
  await page.waitForSelector("html[data-ready='failed']");
  const alert = page.locator("#figure-host [role='alert']");
  await expect(alert.isVisible()).resolves.toBe(true);
  const text = (await alert.textContent()) ?? "";
  for (const w of words) expect(text).toMatch(w);
  await expect(page.locator("#figure-fallback").count()).resolves.toBe(0);
  // The lesson's text is readable and the lessons can be walked.
  const title = page.locator("#lesson-title");
  await expect(title.textContent()).resolves.toBe(LESSONS[1].title); // the link's lesson
  await expect(page.locator("#lesson-body p").count()).resolves.toBeGreaterThan(0);
  await page.getByRole("button", { name: "Next →" }).click();
  await expect.poll(() => title.textContent()).toBe(LESSONS[2].title);
  // The language menu relabels the page and the alert.
  await page.getByRole("combobox", { name: "Language" }).selectOption("de");
  await expect.poll(() => alert.textContent()).toMatch(/B-Spline-Kern/);
  // The figure's controls are off: there is no figure.
  await expect(page.locator("#undo-button").isDisabled()).resolves.toBe(true);
}

describe("the demo when the core does not load", () => {
  it("a .wasm that 404s: the alert names the address", async () => {
    const s = await server(SITE, STRICT, {
      [WASM_ASSET]: { status: 404, body: "not found", type: "text/plain" },
    });
    const { page, pageErrors, close } = await open(`${s.url}/index.html#lesson=2`);
    await expectDemoFailure(page, [`${s.url}${WASM_ASSET}`, "HTTP 404"]);
    expect(pageErrors).toEqual([]);
    await close();
  });

  it("a .wasm that is not the core: the alert names the file", async () => {
    const s = await server(SITE, STRICT, {
      [WASM_ASSET]: { body: "<!doctype html>", type: "application/wasm" },
    });
    const { page, pageErrors, close } = await open(`${s.url}/index.html#lesson=2`);
    await expectDemoFailure(page, [`${s.url}${WASM_ASSET}`, /not the B-spline core/]);
    expect(pageErrors).toEqual([]);
    await close();
  });

  it("a policy without 'wasm-unsafe-eval': the alert says to add it to script-src", async () => {
    const s = await server(SITE, NO_WASM);
    const { page, pageErrors, close } = await open(`${s.url}/index.html#lesson=2`);
    await expectDemoFailure(page, [
      /Content-Security-Policy/,
      /add 'wasm-unsafe-eval' to script-src/,
    ]);
    expect(pageErrors).toEqual([]);
    await close();
  });
});

/** Each element says it in its own role="alert", in its own language; the page goes on. */
async function expectElementFailures(
  page: Page,
  en: (string | RegExp)[],
  de: (string | RegExp)[],
): Promise<void> {
  for (const [id, words] of [
    ["a", en],
    ["b", de],
  ] as const) {
    const el = page.locator(`#${id}`);
    await expect
      .poll(() =>
        el.evaluate((e) => e.shadowRoot?.querySelector(".stage")?.getAttribute("data-state")),
      )
      .toBe("failed");
    const alert = el.locator("[role='alert']");
    await expect(alert.isVisible()).resolves.toBe(true);
    const text = (await alert.textContent()) ?? "";
    for (const w of words) expect(text, id).toMatch(w);
    // The figure keeps its points (they need no core), and `ready` rejects.
    await expect(
      el.getByRole("button", { name: /^(Control point|Kontrollpunkt) P0 / }).count(),
    ).resolves.toBe(1);
    const rejected = await el.evaluate((e) =>
      (e as unknown as { ready: Promise<void> }).ready.then(
        () => false,
        () => true,
      ),
    );
    expect(rejected).toBe(true);
  }
  await expect(page.locator("#text").isVisible()).resolves.toBe(true);
  await page.locator("#count").click();
  await expect(page.locator("#count").textContent()).resolves.toBe("1");
}

describe("<bspline-demo> when the core does not load", () => {
  it("standalone.js under a policy without 'wasm-unsafe-eval'", async () => {
    const s = await server(SITE, NO_WASM);
    const { page, pageErrors, close } = await open(`${s.url}/t/standalone.html`);
    await expectElementFailures(
      page,
      [/add 'wasm-unsafe-eval' to script-src/],
      [/ergänzen Sie 'wasm-unsafe-eval' in script-src/],
    );
    expect(pageErrors).toEqual([]);
    await close();
  });

  it("standalone.js whose inlined core does not compile", async () => {
    const s = await server(SITE, STRICT);
    const { page, pageErrors, close } = await open(`${s.url}/t/broken.html`);
    await expectElementFailures(page, [/did not compile/], [/nicht kompilieren/]);
    expect(pageErrors).toEqual([]);
    await close();
  });

  it("the module build under a policy without 'wasm-unsafe-eval'", async () => {
    const s = await server(join(ROOT, "dist"), NO_WASM);
    const { page, pageErrors, close } = await open(`${s.url}/t/module.html`);
    await expectElementFailures(
      page,
      [/add 'wasm-unsafe-eval' to script-src/],
      [/'wasm-unsafe-eval'/],
    );
    expect(pageErrors).toEqual([]);
    await close();
  });

  it("the module build whose .wasm 404s: the alert names the address", async () => {
    const wasm = "/wasm/bspline_wasm_bg.wasm";
    const s = await server(join(ROOT, "dist"), STRICT, {
      [wasm]: { status: 404, body: "", type: "text/plain" },
    });
    const { page, pageErrors, close } = await open(`${s.url}/t/module.html`);
    const words = [`${s.url}${wasm}`, "HTTP 404"];
    await expectElementFailures(page, words, words);
    expect(pageErrors).toEqual([]);
    await close();
  });
});
