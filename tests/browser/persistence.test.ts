/**
 * Nothing lost across reloads (#8): a figure grown by clicking past the demo's old limit of 500
 * points comes back after a reload (from the link and from the saved session); a damaged link
 * leaves the saved session as it was and says so; a bad field of a good link is named.
 * Needs the built site: `node scripts/build.mjs`.
 */
import type { Browser, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import {
  collectErrors,
  launchBrowser,
  newPage,
  type StaticServer,
  sharedServer,
} from "./harness.js";

let server: StaticServer;
let browser: Browser;

beforeAll(async () => {
  server = sharedServer("site");
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
});

const points = (page: Page) =>
  page.evaluate(
    () =>
      (window as unknown as { bsplineDemo: { figure: { points: { x: number; y: number }[] } } })
        .bsplineDemo.figure.points,
  );
const ready = (page: Page) => page.waitForSelector("html[data-ready='true']");
/** The saved session's text. */
const saved = (page: Page) => page.evaluate(() => localStorage.getItem("bspline-lab:demo:2") ?? "");

/** 500 points on a small spiral in the middle of the figure: the corners stay empty. */
const SPIRAL = Array.from({ length: 500 }, (_, i) => {
  const a = i * 0.15;
  const r = 20 + i * 0.2;
  return `${Math.round(320 + r * Math.cos(a))},${Math.round(180 + r * 0.5 * Math.sin(a))}`;
}).join(";");

describe("the demo keeps what was built", () => {
  it("a figure grown by clicking past 500 points comes back after a reload", async () => {
    const { context, page } = await newPage(browser, { reducedMotion: "reduce" });
    const errors = collectErrors(page);
    await page.goto(`${server.url}/index.html#p=${SPIRAL}&l=polygon.curve`);
    await ready(page);
    expect(await points(page)).toHaveLength(500);
    const box = await page.locator(".bspline-figure__canvas").boundingBox();
    if (!box) throw new Error("no canvas");
    const s = box.width / 640;
    // Empty spots near the corners: each click adds a point at the nearer end.
    const spots = [
      [20, 20],
      [620, 20],
      [620, 340],
      [20, 340],
      [320, 14],
    ];
    for (const [i, [x, y]] of spots.entries()) {
      await page.mouse.click(box.x + x * s, box.y + y * s);
      await expect.poll(() => points(page).then((p) => p.length)).toBe(501 + i);
    }
    // The link and the session hold coordinates to 0.1 (a click lands between pixels).
    const tenth = (list: { x: number; y: number }[]) =>
      list.map((p) => ({ x: Math.round(p.x * 10) / 10, y: Math.round(p.y * 10) / 10 }));
    const built = tenth(await points(page));
    await expect.poll(() => saved(page).then((t) => t.split(";").length)).toBe(505);
    await page.reload(); // from the link
    await ready(page);
    expect(await points(page)).toEqual(built);
    await page.goto(`${server.url}/index.html`); // from the saved session
    await ready(page);
    expect(await points(page)).toEqual(built);
    await expect(page.locator("#message").textContent()).resolves.toBe("");
    expect(errors).toEqual([]);
    await context.close();
  });

  it("a damaged link leaves the saved session as it was, and says so", async () => {
    const { context, page } = await newPage(browser, { reducedMotion: "reduce" });
    const errors = collectErrors(page);
    const mine = "p=60,280;120,90;230,70;300,250;420,290;500,100;590,170;600,300";
    await page.goto(`${server.url}/index.html#${mine}&c=1`);
    await ready(page);
    // An edit saves the session (P0 one pixel to the right).
    await page.getByRole("button", { name: /^Control point P0 / }).focus();
    await page.keyboard.press("ArrowRight");
    await expect.poll(() => saved(page)).toContain(mine.replace("p=60,", "p=61,"));
    const session = await saved(page);
    for (const link of ["#p=60,280;120,x&c=1", "#p=1e9,1;2,2;3,3;4,4", "#p=%E0%A4%A"]) {
      await page.goto(`${server.url}/index.html${link}`);
      await ready(page);
      await expect(page.locator("#message").textContent(), link).resolves.toMatch(
        /Ignored from the link or the saved session: the points \(.*your figure is as it was\)/,
      );
      expect(await points(page), link).toHaveLength(8);
      expect(await saved(page), link).toBe(session);
    }
    await page.goto(`${server.url}/index.html`);
    await ready(page);
    expect(await points(page)).toHaveLength(8);
    expect(errors).toEqual([]);
    await context.close();
  });

  it("a good link with a bad field opens, and names the field", async () => {
    const { context, page } = await newPage(browser, { reducedMotion: "reduce" });
    const errors = collectErrors(page);
    await page.goto(
      `${server.url}/index.html#p=60,280;120,90;230,70;300,250;420,290&d=abc&sel=p99x&lang=xx`,
    );
    await ready(page);
    expect(await points(page)).toHaveLength(5);
    const text = (await page.locator("#message").textContent()) ?? "";
    for (const part of ['d="abc"', 'sel="p99x"', 'lang="xx"']) expect(text).toContain(part);
    expect(errors).toEqual([]);
    await context.close();
  });
});
