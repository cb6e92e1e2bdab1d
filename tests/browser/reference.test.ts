// The API reference in the built site (#12): from the demo's header a reader reaches any public
// member in two clicks (the reference, then a search result), and the Rust core's docs are linked.
import type { Browser, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import {
  collectErrors,
  launchBrowser,
  newPage,
  type StaticServer,
  sharedServer,
} from "./harness.js";

let browser: Browser;
let server: StaticServer;

beforeAll(async () => {
  browser = await launchBrowser();
  server = sharedServer("site");
});

afterAll(async () => {
  await browser?.close();
});

/** Types `query` into TypeDoc's search and returns the result links' texts and targets. */
async function search(page: Page, query: string): Promise<{ text: string; href: string }[]> {
  await page.click("#tsd-search-trigger");
  await page.fill("#tsd-search-input", query);
  await page.waitForSelector("#tsd-search-results li a");
  return page.$$eval("#tsd-search-results li a", (links) =>
    links.map((a) => ({ text: a.textContent ?? "", href: (a as HTMLAnchorElement).href })),
  );
}

describe("the API reference", () => {
  it("is linked from the demo's header and finds a curve method by search", async () => {
    const { context, page } = await newPage(browser);
    const errors = collectErrors(page);
    await page.goto(`${server.url}/index.html`);
    await page.click("header >> text=API reference");
    await page.waitForURL(/\/api\/index\.html$/);
    const results = await search(page, "pointAt");
    const hit = results.find((r) => /BSplineCurve\.html#pointat$/i.test(r.href));
    expect(hit, JSON.stringify(results)).toBeTruthy();
    await page.goto(hit?.href ?? "");
    const member = page.locator("#pointat").locator("xpath=..");
    await expect.poll(() => member.textContent()).toMatch(/Horner/);
    await context.close();
    expect(errors).toEqual([]);
  });

  it("has a page for every entry point, the element's events and the examples", async () => {
    const { context, page } = await newPage(browser);
    for (const name of ["BSplineDemoElement", "BSplineDemoEventMap", "Examples"]) {
      await page.goto(`${server.url}/api/index.html`);
      const results = await search(page, name);
      expect(results.map((r) => r.text).join(" "), name).toContain(name);
    }
    for (const module of ["bspline-lab", "bspline-lab_element", "bspline-lab_standalone"]) {
      const response = await page.goto(`${server.url}/api/modules/${module}.html`);
      expect(response?.status(), module).toBe(200);
    }
    await context.close();
  });

  it("links the Rust core's docs (cargo doc), which open on the crate's page", async () => {
    const { context, page } = await newPage(browser);
    await page.goto(`${server.url}/api/index.html`);
    await page.click("text=The Rust core");
    await page.waitForURL(/\/api\/rust\/bspline_core\/index\.html$/);
    expect(await page.title()).toMatch(/bspline_core/);
    await context.close();
  });
});
