/**
 * No link costs the visitor's saved work (issue #20, items 2–6 and 17): an empty or damaged
 * `p=`, a repeated key, knots with subnormal spans and a saved session of an older format leave
 * the saved figure as it was and say so; a good link with points over a saved figure keeps it one
 * Undo away and says so; the link's messages cut what they echo and name what they ignore.
 * Needs the built site: `node scripts/build.mjs`.
 */
import type { Page } from "playwright-core";
import { describe, expect, it } from "vitest";
import { newPage, startTestSite, type TestSite } from "./harness.js";

const site = {} as TestSite;
startTestSite(site, "site");

const KEY = "bspline-lab:demo:2";
const OLD_KEY = "bspline-lab:demo";
/** The visitor's own figure: nine points. */
const MINE = "p=60,280;120,90;230,70;300,250;420,290;500,100;590,170;600,300;320,330";
const SESSION = `${MINE}&c=1&l=polygon.curve&d=0.05&m=bf&s=0.5&u=0`;

const points = (page: Page) =>
  page.evaluate(
    () =>
      (window as unknown as { bsplineDemo: { figure: { points: unknown[] } } }).bsplineDemo.figure
        .points.length,
  );
const message = (page: Page) =>
  page
    .locator("#message")
    .textContent()
    .then((t) => t ?? "");
const saved = (page: Page, key = KEY) => page.evaluate((k) => localStorage.getItem(k) ?? "", key);

/**
 * A page whose storage holds `session` (under `key`), then opened at `hash`; waits until the
 * demo is ready (a demo that stopped never is: the wait fails within 20 s).
 */
async function openOver(hash: string, session: Record<string, string> = { [KEY]: SESSION }) {
  const { context, page } = await newPage(site.browser, { reducedMotion: "reduce" });
  // The site's origin without the demo (a static docs page: no script, no request that fails,
  // so no console message of it can arrive late and count as the demo's).
  await page.goto(`${site.server.url}/docs/index.html`);
  await page.evaluate((entries) => {
    for (const [k, v] of Object.entries(entries)) localStorage.setItem(k, v);
  }, session);
  const errors = demoErrors(page);
  await page.goto(`${site.server.url}/index.html${hash}`);
  await page.waitForSelector("html[data-ready='true']", { timeout: 20_000 });
  return { page, errors, close: () => context.close() };
}

/**
 * The page's errors, with each failed request named by its address (the console's "Failed to load
 * resource" line names none). The browser's own request for /favicon.ico is not the demo's (the
 * site's icon is favicon.svg; under load the browser may ask before the page has named it).
 */
function demoErrors(page: Page): string[] {
  const errors: string[] = [];
  page.on("console", (msg) => {
    if (msg.type() === "error" && !msg.text().startsWith("Failed to load resource")) {
      errors.push(`console.error: ${msg.text()}`);
    }
  });
  page.on("pageerror", (err) => errors.push(`pageerror: ${err.message}`));
  page.on("response", (response) => {
    const path = new URL(response.url()).pathname;
    if (response.status() >= 400 && path !== "/favicon.ico") {
      errors.push(`failed request: ${response.status()} ${path}`);
    }
  });
  return errors;
}

/** The page opened again without a link: what the saved session holds. */
async function reopen(page: Page): Promise<void> {
  await page.goto("about:blank");
  await page.goto(`${site.server.url}/index.html`);
  await page.waitForSelector("html[data-ready='true']", { timeout: 20_000 });
}

describe("a link never costs the saved work", () => {
  for (const hash of [
    "#p=",
    "#p=&lesson=2",
    "#p=zz&p=1,1;2,2;3,3;4,4",
    "#a=1&deg=3&k=0,0,0,0,5e-324,5e-324,5e-324,5e-324&p=40,250;100,110;180,70;250,200",
  ]) {
    it(`${hash.slice(0, 40)} leaves the saved figure and says why`, async () => {
      const { page, errors, close } = await openOver(hash);
      expect(await points(page), hash).toBe(9);
      expect(await message(page), hash).toMatch(/^Ignored from the link or the saved session: /);
      expect(await message(page), hash).toMatch(/your figure is as it was/);
      expect(await saved(page), hash).toBe(SESSION);
      await reopen(page);
      expect(await points(page), hash).toBe(9);
      expect(errors, hash).toEqual([]);
      await close();
    });
  }

  it("a saved session without points is refused as a damaged one (the older key's figure is used)", async () => {
    const { page, errors, close } = await openOver("", { [KEY]: "p=", [OLD_KEY]: SESSION });
    expect(await points(page)).toBe(9);
    expect(await message(page)).toMatch(/the points/);
    expect(errors).toEqual([]);
    await close();
  });

  it("a saved session under the older key with lesson=10 or 99 opens, and names the lesson", async () => {
    for (const lesson of ["10", "99"]) {
      const { page, errors, close } = await openOver("", {
        [OLD_KEY]: `${SESSION}&lesson=${lesson}`,
      });
      expect(await points(page), lesson).toBe(9);
      expect(await message(page), lesson).toContain(`lesson="${lesson}"`);
      expect(errors, lesson).toEqual([]);
      await close();
    }
  });

  it("a truncated link replaces the figure one Undo away, says so, and Undo saves the figure again", async () => {
    const { page, errors, close } = await openOver("#p=40,250;100,110;180,7");
    expect(await points(page)).toBe(3);
    expect(await message(page)).toMatch(/Undo brings back your figure \(9 points\)/);
    await page.getByRole("button", { name: "Undo", exact: true }).click();
    expect(await points(page)).toBe(9);
    await expect.poll(() => saved(page)).toContain(MINE);
    await reopen(page);
    expect(await points(page)).toBe(9);
    expect(errors).toEqual([]);
    await close();
  });

  it("a good link while playing (the autoplay saves it) keeps the saved figure one Undo away", async () => {
    const { context, page } = await newPage(site.browser);
    await page.goto(`${site.server.url}/docs/index.html`); // the origin, no failed request
    await page.evaluate((s) => localStorage.setItem("bspline-lab:demo:2", s), SESSION);
    const errors = demoErrors(page);
    const link = "p=40,250;100,110;180,70;250,200;400,100";
    await page.goto(`${site.server.url}/index.html#${link}`);
    await page.waitForSelector("html[data-ready='true']");
    await expect.poll(() => saved(page)).toContain(link); // the autoplay's save
    expect(await points(page)).toBe(5);
    await page.getByRole("button", { name: "Undo", exact: true }).click();
    expect(await points(page)).toBe(9);
    await expect.poll(() => saved(page)).toContain(MINE);
    expect(errors).toEqual([]);
    await context.close();
  });
});

describe("the link's messages", () => {
  it("cut a 1,000,000-character lesson name", async () => {
    const { page, errors, close } = await openOver(`#lesson=${"x".repeat(1_000_000)}`);
    const said = await message(page);
    expect(said).toContain("xxxx");
    expect(said.length).toBeLessThan(400);
    expect(errors).toEqual([]);
    await close();
  });

  it("name a bad lang= without p=, and a selection the figure does not have", async () => {
    for (const [hash, part] of [
      [`#lang=${encodeURIComponent("<img src=x onerror=alert(1)>")}`, 'lang="<img src=x onerro'],
      ["#lang=constructor", 'lang="constructor"'],
      ["#lang=__proto__&lesson=2", 'lang="__proto__"'],
      ["#p=1,1;2,2;3,3;4,4&sel=p999999", 'sel="p999999"'],
    ] as const) {
      const { page, errors, close } = await openOver(hash);
      expect(await message(page), hash).toContain(part);
      expect(await page.evaluate(() => document.documentElement.lang), hash).toBe("en");
      expect(errors, hash).toEqual([]);
      await close();
    }
  });
});
