/**
 * The lecturer's half of issue #11 in Chromium: German through `lang` (the element's and an
 * ancestor's, followed when it changes) and through the demo's language menu (accessible names
 * included, numbers in German notation), lesson links by number and by name (a bad one keeps the
 * work and says so), printing (every figure drawn, the light theme), clean exports for slides,
 * the attribute reference page, the names of the parameter controls, status messages that never
 * outlive what they describe nor cover the figure, axe with every rule on the demo (light, dark,
 * German), the course page, the embed page and the reference page, and the phone layout.
 *
 * Screenshots for a person to look at: tests/.tmp/lecturer/*.png. Build first: `node scripts/build.mjs`.
 */
import { mkdirSync, readdirSync } from "node:fs";
import { join } from "node:path";
import { AxeBuilder } from "@axe-core/playwright";
import type { Browser, Page } from "playwright-core";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { LESSONS } from "../../web/src/demo/lessons.js";
import { loadLocale } from "../../web/src/i18n/demo.js";
import { demoDe } from "../../web/src/i18n/demo-de.js";
import { lessonText } from "../../web/src/i18n/lessons.js";
import {
  collectErrors,
  launchBrowser,
  newPage,
  ROOT,
  SEVEN_POINTS,
  SITE,
  type StaticServer,
  serveStatic,
} from "./harness.js";

const CSP = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'";
const cspHeaders = (path: string): Record<string, string> =>
  path.endsWith(".html") || path.endsWith("/") ? { "content-security-policy": CSP } : {};
const SHOTS = join(ROOT, "tests", ".tmp", "lecturer");
const SEVEN = SEVEN_POINTS;

const FIGURES = JSON.stringify([
  [60, 280],
  [140, 80],
  [300, 70],
  [360, 280],
  [500, 290],
  [590, 100],
]);
const ROUTES = {
  "/favicon.ico": { type: "image/x-icon", body: "" },
  // Small figures, all in view at once (they load lazily otherwise).
  "/t/small.css": {
    type: "text/css",
    body: "bspline-demo { display: inline-block; width: 380px; vertical-align: top; margin: 4px; }",
  },
  "/t/lang.html": {
    body: `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>lang</title>
<link rel="stylesheet" href="/t/small.css">
<script type="module" src="/standalone.js"></script></head><body><main>
<div id="section" lang="de-AT">
  <bspline-demo id="inherit" points='${FIGURES}' controls></bspline-demo>
</div>
<bspline-demo id="own" lang="de" points='[[10,10],[50,50]]' layers="+nonsense"></bspline-demo>
<bspline-demo id="english" points='${FIGURES}'></bspline-demo>
</main></body></html>`,
  },
};

let server: StaticServer;
let browser: Browser;

beforeAll(async () => {
  server = await serveStatic(SITE, { headers: cspHeaders, routes: ROUTES });
  browser = await launchBrowser();
  mkdirSync(SHOTS, { recursive: true });
});
afterAll(async () => {
  await browser?.close();
  await server?.close();
});

type Options = Parameters<Browser["newContext"]>[0];

async function openDemo(hash = `#${SEVEN}`, options: Options = {}) {
  const { context, page } = await newPage(browser, { reducedMotion: "reduce", ...options });
  const errors = collectErrors(page);
  await page.goto(`${server.url}/index.html${hash}`);
  await page.waitForSelector("html[data-ready='true']");
  return { context, page, errors };
}

/** What the demo's figure shows now. */
const figureState = (page: Page) =>
  page.evaluate(() => {
    const demo = (globalThis as unknown as { bsplineDemo: { state(): unknown } }).bsplineDemo;
    return demo.state() as { points: { x: number; y: number }[]; lesson?: number };
  });

/** Whether every canvas of the element figures on the page has painted something but background. */
const elementCanvasesDrawn = (page: Page) =>
  page.evaluate(() =>
    [...document.querySelectorAll("bspline-demo")].map((el) => {
      const canvas = el.shadowRoot?.querySelector("canvas.bspline-figure__canvas") as
        | HTMLCanvasElement
        | undefined;
      const ctx = canvas?.getContext("2d");
      if (!canvas || !ctx || canvas.width === 0) return false;
      const { data } = ctx.getImageData(0, 0, canvas.width, canvas.height);
      const [r0, g0, b0] = data;
      let differ = 0;
      for (let i = 0; i < data.length; i += 16) {
        if (Math.abs(data[i] - r0) + Math.abs(data[i + 1] - g0) + Math.abs(data[i + 2] - b0) > 60)
          differ++;
      }
      // Drawn: many pixels differ from the background, and the figure has its curve (ready).
      return (
        differ > 200 &&
        el.shadowRoot?.querySelector<HTMLElement>(".stage")?.dataset.state === "ready"
      );
    }),
  );

/** Per element figure: how many paths its print copy (the vector stand-in for the canvas) has. */
const printCopies = (page: Page) =>
  page.evaluate(() =>
    [...document.querySelectorAll("bspline-demo")].map(
      (el) => el.shadowRoot?.querySelectorAll("svg.bspline-figure__print path").length ?? 0,
    ),
  );

async function axeViolations(page: Page): Promise<string[]> {
  const results = await new AxeBuilder({ page }).analyze();
  return results.violations.map(
    (v) => `${v.id} (${v.impact}): ${v.nodes.map((n) => n.target.join(" ")).join(", ")}`,
  );
}

describe("German", () => {
  it("the element follows its own lang and the nearest ancestor's, and follows changes", async () => {
    const { context, page } = await newPage(browser, { reducedMotion: "reduce" });
    const errors = collectErrors(page);
    await page.goto(`${server.url}/t/lang.html`);
    await page.evaluate(() =>
      Promise.all(
        ["inherit", "english"].map(
          (id) => (document.getElementById(id) as unknown as { ready: Promise<void> }).ready,
        ),
      ),
    );
    const inherit = page.locator("#inherit");
    // Accessible names of the handles and the controls, in German (from lang="de-AT" above).
    await expect(
      inherit.getByRole("button", { name: "Kontrollpunkt P1 bei (140; 80)" }).count(),
    ).resolves.toBe(1);
    await expect(inherit.getByRole("button", { name: "Abspielen" }).count()).resolves.toBe(1);
    await expect(
      inherit.getByRole("slider", { name: "Globaler Parameter u" }).count(),
    ).resolves.toBe(1);
    await expect(inherit.getByRole("img").first().getAttribute("aria-label")).resolves.toBe(
      "Offener uniformer kubischer B-Spline: 6 Kontrollpunkte, 3 Segmente (Q₃…Q₅)",
    );
    // Numbers in German notation in the readout.
    await inherit.getByRole("slider").fill("1.25");
    await expect(inherit.locator("output").textContent()).resolves.toBe("u = 1,25 · Q₄, t = 0,25");
    // The element's own lang: its messages in German too.
    await expect
      .poll(() =>
        page
          .locator("#own")
          .evaluate((el) => el.shadowRoot?.querySelector(".bspline-figure__message")?.textContent),
      )
      .toMatch(/unbekannter Name "\+nonsense".*\n.*2 Punkte ergeben kein Segment/s);
    // An English figure stays English.
    await expect(
      page
        .locator("#english")
        .getByRole("button", { name: /^Control point P0 at/ })
        .count(),
    ).resolves.toBe(1);
    // The ancestor's lang changes: the figure follows; removing it, the page's English is back.
    await page.evaluate(() => document.getElementById("section")?.setAttribute("lang", "en-GB"));
    await expect
      .poll(() => inherit.getByRole("button", { name: "Control point P1 at (140, 80)" }).count())
      .toBe(1);
    await expect(inherit.getByRole("button", { name: "Play" }).count()).resolves.toBe(1);
    await page.evaluate(() => document.documentElement.setAttribute("lang", "de"));
    await page.evaluate(() => document.getElementById("section")?.removeAttribute("lang"));
    await expect
      .poll(() => inherit.getByRole("button", { name: /^Kontrollpunkt P1 bei/ }).count())
      .toBe(1);
    await page.screenshot({ path: join(SHOTS, "element-german.png"), fullPage: true });
    expect(errors).toEqual([]);
    await context.close();
  });

  it("the demo's language menu switches everything, keeps the choice, and numbers read German", async () => {
    const { context, page, errors } = await openDemo();
    await page.getByRole("combobox", { name: "Language" }).selectOption("de");
    await page.waitForSelector("html[lang='de']"); // once the German table has loaded
    // Accessible names: the handles, the toolbar, the parameter controls, the layers.
    await expect(
      page.getByRole("button", { name: "Kontrollpunkt P2 bei (230; 70)" }).count(),
    ).resolves.toBe(1);
    for (const name of ["Rückgängig", "Punkt löschen", "Enden klemmen", "Abspielen"]) {
      await expect(page.getByRole("button", { name, exact: true }).count(), name).resolves.toBe(1);
    }
    await expect(page.getByRole("checkbox", { name: "Geschlossene Kurve" }).count()).resolves.toBe(
      1,
    );
    await expect(page.getByRole("checkbox", { name: "Krümmungskamm" }).count()).resolves.toBe(1);
    await expect(page.getByRole("slider", { name: "Globaler Parameter u" }).count()).resolves.toBe(
      1,
    );
    await expect(page.getByRole("combobox", { name: "Sprache" }).count()).resolves.toBe(1);
    // #9's panel, built again in German.
    await expect(
      page.getByRole("checkbox", { name: demoDe["advanced.toggle"] }).count(),
    ).resolves.toBe(1);
    await expect(
      page.getByRole("heading", { name: demoDe["advanced.heading"], level: 2 }).count(),
    ).resolves.toBe(1);
    await expect(
      page.getByRole("checkbox", { name: "de-Boor-Konstruktion" }).count(),
    ).resolves.toBe(1);
    // #11's panels and the exercises, built again in German (headings, controls, numbers).
    for (const key of [
      "plotting.heading",
      "differences.heading",
      "speed.heading",
      "derivation.heading",
    ] as const) {
      await expect(
        page.getByRole("heading", { name: demoDe[key], level: 2 }).count(),
        key,
      ).resolves.toBe(1);
    }
    await expect(page.locator("#exercises-heading").textContent()).resolves.toBe(
      demoDe["exercises.heading"],
    );
    await expect(
      page.getByRole("button", { name: "δ = 0,25", includeHidden: true }).count(),
    ).resolves.toBe(1);
    await expect(
      page.getByRole("button", { name: demoDe["speed.run"], includeHidden: true }).count(),
    ).resolves.toBe(1);
    await expect(page.locator("#counts").textContent()).resolves.toBe(
      "7 Kontrollpunkte (m = 6) · 4 Segmente (Q₃…Q₆)",
    );
    await page.getByRole("slider", { name: "Globaler Parameter u" }).fill("1.5");
    await expect(page.locator("#parameter-readout").textContent()).resolves.toMatch(
      /^u = 1,500 · Segment Q₄ · lokales t = 0,500 · Q\(u\) = \(\d+,\d; \d+,\d\)$/,
    );
    await expect(page.locator("title").textContent()).resolves.toContain("interaktiv");
    // The lesson in German: its title, and its text while the translation is of the current
    // English text (else the English, marked lang="en").
    await page.getByRole("button", { name: "Nächste →" }).click();
    await expect(page.locator("#lesson-title").textContent()).resolves.toBe(
      "Die Straklatte und lokale Kontrolle",
    );
    await expect(page.locator("#lesson-title").getAttribute("lang")).resolves.toBeNull();
    await loadLocale("de"); // the German lesson texts, here in Node too
    const fresh = lessonText("de", LESSONS[0].id, LESSONS[0].html)?.html;
    await expect(page.locator("#lesson-body").getAttribute("lang")).resolves.toBe(
      fresh ? null : "en",
    );
    if (fresh) {
      await expect(page.locator("#lesson-body").textContent()).resolves.toContain("Straklatte");
    }
    // A selection message in German, under the canvas (never over it).
    await page.getByRole("button", { name: /^Kontrollpunkt P3 bei/ }).click();
    const message = page.locator(".bspline-figure__message");
    await expect(message.textContent()).resolves.toBe("P₃ ausgewählt: er formt Q₃, Q₄, Q₅, Q₆.");
    const canvas = await page.locator(".bspline-figure__canvas").boundingBox();
    const box = await message.boundingBox();
    expect(box && canvas && box.y >= canvas.y + canvas.height - 0.5).toBe(true);
    await page.screenshot({ path: join(SHOTS, "demo-german.png") });
    expect(await axeViolations(page)).toEqual([]);
    // Persisted with the state: a reload is German again, and the link says so.
    await page.waitForTimeout(400);
    expect(page.url()).toContain("lang=de");
    await page.reload();
    await page.waitForSelector("html[data-ready='true']");
    await expect(page.locator("html").getAttribute("lang")).resolves.toBe("de");
    await expect(page.getByRole("button", { name: "Rückgängig" }).count()).resolves.toBe(1);
    expect(errors).toEqual([]);
    await context.close();
  });
});

describe("German, loaded when needed", () => {
  /** The German demo table's chunk of the build (i18n/demo-de-lazy.ts). */
  const GERMAN_CHUNK = readdirSync(join(SITE, "assets")).find((f) =>
    /^demo-de-lazy-.*\.js$/.test(f),
  );
  /** A new page that notes every URL it requests. */
  async function watched() {
    const { context, page } = await newPage(browser, { reducedMotion: "reduce" });
    const errors = collectErrors(page);
    const requested: string[] = [];
    page.on("request", (request) => requested.push(request.url()));
    const german = () => requested.filter((url) => url.endsWith(`/assets/${GERMAN_CHUNK}`));
    return { context, page, errors, requested, german };
  }

  it("an English visitor does not download the German table; the menu loads it, then switches", async () => {
    expect(GERMAN_CHUNK, "dist/site/assets/demo-de-lazy-*.js").toBeDefined();
    const { context, page, errors, requested, german } = await watched();
    await page.goto(`${server.url}/index.html#${SEVEN}`);
    await page.waitForSelector("html[data-ready='true']");
    await page.waitForLoadState("networkidle");
    expect(requested.some((url) => /\/assets\/index-[^/]*\.js$/.test(url))).toBe(true);
    expect(german()).toEqual([]);
    // Nor does the page preload it.
    await expect(
      page.locator(`link[href*="${GERMAN_CHUNK}"], script[src*="${GERMAN_CHUNK}"]`).count(),
    ).resolves.toBe(0);
    await expect(
      page.getByRole("heading", { name: demoDe["plotting.heading"], level: 2 }).count(),
    ).resolves.toBe(0);
    await page.getByRole("combobox", { name: "Language" }).selectOption("de");
    await page.waitForSelector("html[lang='de']");
    expect(german()).toHaveLength(1);
    await expect(
      page.getByRole("heading", { name: demoDe["plotting.heading"], level: 2 }).count(),
    ).resolves.toBe(1);
    await expect(page.getByRole("button", { name: "Rückgängig" }).count()).resolves.toBe(1);
    // Back to English and to German again: loaded once.
    await page.getByRole("combobox", { name: "Sprache" }).selectOption("en");
    await page.waitForSelector("html[lang='en']");
    await page.getByRole("combobox", { name: "Language" }).selectOption("de");
    await page.waitForSelector("html[lang='de']");
    expect(german()).toHaveLength(1);
    expect(errors).toEqual([]);
    await context.close();
  });

  it("a link that asks for German shows German at the first render", async () => {
    const { context, page, errors, german } = await watched();
    // Every value the page's lang takes, from the start (the markup says "en").
    await page.addInitScript(() => {
      const seen: (string | null)[] = [];
      Object.assign(globalThis, { langSeen: seen });
      // Before the markup is parsed: the whole document, the root element's changes only.
      new MutationObserver((records) => {
        for (const r of records) {
          if (r.target === document.documentElement) seen.push(document.documentElement.lang);
        }
      }).observe(document, { attributes: true, attributeFilter: ["lang"], subtree: true });
    });
    await page.goto(`${server.url}/index.html#${SEVEN}&lang=de`);
    await page.waitForSelector("html[data-ready='true']");
    await expect(
      page.evaluate(() => (globalThis as unknown as { langSeen: string[] }).langSeen),
    ).resolves.toEqual(["de"]);
    expect(german()).toHaveLength(1);
    await expect(
      page.getByRole("heading", { name: demoDe["plotting.heading"], level: 2 }).count(),
    ).resolves.toBe(1);
    await expect(page.getByRole("combobox", { name: "Sprache" }).inputValue()).resolves.toBe("de");
    await expect(page.getByRole("button", { name: "Rückgängig" }).count()).resolves.toBe(1);
    expect(errors).toEqual([]);
    await context.close();
  });

  it("when the German table does not load, the page says so and stays English", async () => {
    const { context, page, errors } = await watched();
    await page.route(`**/assets/${GERMAN_CHUNK}`, (route) => route.abort());
    await page.goto(`${server.url}/index.html#${SEVEN}`);
    await page.waitForSelector("html[data-ready='true']");
    const menu = page.getByRole("combobox", { name: "Language" });
    await menu.selectOption("de");
    const message = page.locator("#message");
    await expect.poll(() => message.textContent()).toMatch(/^The German texts did not load/);
    await expect(message.isVisible()).resolves.toBe(true);
    await expect(menu.inputValue()).resolves.toBe("en");
    await expect(page.locator("html").getAttribute("lang")).resolves.toBe("en");
    await expect(page.getByRole("button", { name: "Undo" }).count()).resolves.toBe(1);
    // Only the failed load was reported (the console error of the demo, the failed request).
    expect(
      errors.every((e) => /demo-de-lazy|dynamically imported module|Failed to load/.test(e)),
      errors.join("\n"),
    ).toBe(true);
    await context.close();
  });

  it("a German link whose table does not load starts English, says so, and keeps asking for German", async () => {
    const { context, page, errors } = await watched();
    await page.route(`**/assets/${GERMAN_CHUNK}`, (route) => route.abort());
    await page.goto(`${server.url}/index.html#${SEVEN}&lang=de`);
    await page.waitForSelector("html[data-ready='true']");
    await expect
      .poll(() => page.locator("#message").textContent())
      .toMatch(/^The German texts did not load/);
    await expect(page.locator("html").getAttribute("lang")).resolves.toBe("en");
    // An edit saves the state: the link and the session still ask for German, so that a reload
    // tries again.
    await page.getByRole("button", { name: /^Control point P2 / }).focus();
    await page.keyboard.press("ArrowRight");
    await expect
      .poll(() => page.evaluate(() => Object.values({ ...localStorage }).join(" ")))
      .toContain("lang=de");
    expect(page.url()).toContain("lang=de");
    expect(
      errors.every((e) => /demo-de-lazy|dynamically imported module|Failed to load/.test(e)),
      errors.join("\n"),
    ).toBe(true);
    await context.close();
  });
});

describe("German with #9's advanced mode", () => {
  it("switches a general curve's page (degree 2) to German without errors", async () => {
    const { context, page, errors } = await openDemo(`#${SEVEN}&a=1&deg=2`);
    await page.getByRole("combobox", { name: "Language" }).selectOption("de");
    await page.waitForSelector("html[lang='de']");
    await expect(
      page.getByRole("checkbox", { name: demoDe["advanced.toggle"] }).isChecked(),
    ).resolves.toBe(true);
    await expect(page.locator("#parameter-readout").textContent()).resolves.toMatch(/Intervall/);
    expect(errors).toEqual([]);
    await context.close();
  });
});

describe("lesson links", () => {
  it("#lesson=6 opens lesson 6 as the list numbers it; the share link uses the same number", async () => {
    const { context, page, errors } = await openDemo("#lesson=6");
    await expect(page.locator("#lesson-counter").textContent()).resolves.toMatch(
      /^Lesson 6 of \d+$/,
    );
    await expect(page.locator("#lesson-title").textContent()).resolves.toBe("Closed curves");
    await expect(page.locator("#lesson-select option:checked").textContent()).resolves.toBe(
      "6. Closed curves",
    );
    await expect(page.locator(".bspline-figure__handle").count()).resolves.toBe(7);
    await page.getByRole("button", { name: "Copy share link" }).click();
    await expect
      .poll(() =>
        page
          .locator("#share-url")
          .inputValue()
          .catch(() => ""),
      )
      .toBeTruthy();
    const shared = await page.evaluate(() => location.hash);
    expect(shared).toMatch(/&lesson=6(&|$)/);
    // The share link opens the same lesson in a fresh browser.
    const other = await openDemo(shared);
    await expect(other.page.locator("#lesson-title").textContent()).resolves.toBe("Closed curves");
    await other.context.close();
    expect(errors).toEqual([]);
    await context.close();
  });

  it("#lesson=closed-curves opens it by name; in-page links open lessons too", async () => {
    const { context, page, errors } = await openDemo("#lesson=closed-curves");
    await expect(page.locator("#lesson-title").textContent()).resolves.toBe("Closed curves");
    await page.evaluate(() => {
      location.hash = "#lesson=forcing-interpolation";
    });
    await expect
      .poll(() => page.locator("#lesson-title").textContent())
      .toBe("Forcing interpolation");
    // One undo brings back the lesson before.
    await page.getByRole("button", { name: "Undo" }).click();
    await expect.poll(() => page.locator(".bspline-figure__handle").count()).toBe(7);
    expect(errors).toEqual([]);
    await context.close();
  });

  it("a link to a lesson that does not exist says so and keeps the work", async () => {
    const { context, page, errors } = await openDemo(`#${SEVEN}`);
    // Some work of one's own: move P2 by keyboard.
    await page.getByRole("button", { name: /^Control point P2 / }).focus();
    await page.keyboard.press("Shift+ArrowUp");
    await page.waitForTimeout(400);
    const before = await figureState(page);
    for (const bad of ["42", "no-such-lesson", "0"]) {
      await page.goto("about:blank");
      await page.goto(`${server.url}/index.html#lesson=${bad}`);
      await page.waitForSelector("html[data-ready='true']");
      const message = page.locator("#message");
      await expect(message.textContent(), bad).resolves.toContain(`lesson “${bad}”`);
      await expect(message.isVisible()).resolves.toBe(true);
      expect((await figureState(page)).points, bad).toEqual(before.points);
    }
    // … also when followed within the page.
    await page.evaluate(() => {
      location.hash = "#lesson=nonsense";
    });
    await expect.poll(() => page.locator("#message").textContent()).toContain("“nonsense”");
    expect((await figureState(page)).points).toEqual(before.points);
    expect(errors).toEqual([]);
    await context.close();
  });
});

describe("print and slides", () => {
  it("the course page prints every figure drawn, also those never scrolled to", async () => {
    const { context, page } = await newPage(browser, {
      viewport: { width: 900, height: 700 },
      colorScheme: "dark",
    });
    const errors = collectErrors(page);
    await page.goto(`${server.url}/examples/course.html`);
    await page.waitForFunction(() => {
      const first = document.querySelector("bspline-demo");
      return first?.shadowRoot?.querySelector(".stage")?.getAttribute("data-state") === "ready";
    });
    const drawnBefore = await elementCanvasesDrawn(page);
    expect(drawnBefore.filter(Boolean).length).toBeLessThan(drawnBefore.length); // lazy
    await page.emulateMedia({ media: "print" });
    await expect.poll(() => elementCanvasesDrawn(page).then((d) => d.every(Boolean))).toBe(true);
    // On paper each figure is its vector copy (drawn after its curve, see above).
    await expect
      .poll(() => printCopies(page).then((n) => n.every((paths) => paths >= 2)))
      .toBe(true);
    await expect(
      page.locator("bspline-demo").first().locator("canvas.bspline-figure__canvas").isVisible(),
    ).resolves.toBe(false);
    // Light on paper, also for a reader in dark mode.
    const background = await page.evaluate(() => {
      const canvas = document
        .querySelector("bspline-demo")
        ?.shadowRoot?.querySelector("canvas") as HTMLCanvasElement;
      return [...(canvas.getContext("2d")?.getImageData(1, 1, 1, 1).data ?? [])];
    });
    expect(background.slice(0, 3)).toEqual([255, 255, 255]);
    await page.screenshot({ path: join(SHOTS, "course-print.png"), fullPage: true });
    const pdf = await page.pdf({ format: "A4" });
    expect(pdf.byteLength).toBeGreaterThan(50_000);
    // Back on screen: the canvases again, no copies.
    await page.emulateMedia({ media: "screen" });
    await expect.poll(() => printCopies(page).then((n) => n.every((p) => p === 0))).toBe(true);
    expect(errors).toEqual([]);
    await context.close();
  });

  it("the demo prints the figure and the lesson in the light theme, without the controls", async () => {
    const { context, page, errors } = await openDemo("#lesson=2", { colorScheme: "dark" });
    await page.emulateMedia({ media: "print" });
    await expect.poll(() => page.locator("html").getAttribute("data-theme")).toBe("light");
    const pixel = await page.evaluate(() => {
      const c = document.querySelector(".bspline-figure__canvas") as HTMLCanvasElement;
      return [...(c.getContext("2d")?.getImageData(2, 2, 1, 1).data ?? [])];
    });
    expect(pixel.slice(0, 3)).toEqual([255, 255, 255]);
    await expect(page.locator("#figure-host svg.bspline-figure__print").isVisible()).resolves.toBe(
      true,
    );
    for (const hidden of [".toolbar", ".top-actions", ".lesson-nav", ".player-row"]) {
      await expect(page.locator(hidden).first().isVisible(), hidden).resolves.toBe(false);
    }
    await expect(page.locator("#lesson-body").isVisible()).resolves.toBe(true);
    await page.screenshot({ path: join(SHOTS, "demo-print.png"), fullPage: true });
    await page.emulateMedia({ media: "screen" });
    await expect.poll(() => page.locator("html").getAttribute("data-theme")).toBeNull();
    expect(errors).toEqual([]);
    await context.close();
  });

  it("exports a clean figure for slides: no selection or preview, light or transparent, 2× and 4×", async () => {
    const { context, page, errors } = await openDemo(`#${SEVEN}`, { colorScheme: "dark" });
    // A selection and the affine preview (an overlay) on the page.
    await page.getByRole("combobox", { name: "Segment" }).selectOption({ label: "Q₄" });
    await page.locator("#affine-rotate").fill("20");
    const cleanSvg = await page.evaluate(() => {
      const { figure } = (globalThis as unknown as { bsplineDemo: { figure: Figure } }).bsplineDemo;
      type Figure = {
        toSVG(o?: object): string;
        select(s: null): void;
        setOverlay(o: null): void;
        selection: unknown;
        overlay: unknown;
      };
      const clean = figure.toSVG({ clean: true, background: "light" });
      const page = figure.toSVG();
      return { clean, page, selected: figure.selection !== null, overlay: figure.overlay !== null };
    });
    expect(cleanSvg.selected && cleanSvg.overlay).toBe(true);
    expect(cleanSvg.page).toContain("#16181d"); // the dark page's background
    expect(cleanSvg.clean).not.toContain("#16181d");
    expect(cleanSvg.clean).toContain("#ffffff");
    expect(cleanSvg.clean).not.toContain("moved curve"); // the preview's label
    expect(cleanSvg.page).toContain("moved curve");
    // The panel: clean, transparent, 4× PNG.
    await page.getByRole("combobox", { name: "Background" }).selectOption("transparent");
    await page.getByRole("combobox", { name: "PNG size" }).selectOption("4");
    const [download] = await Promise.all([
      page.waitForEvent("download"),
      page.getByRole("button", { name: "Download PNG" }).click(),
    ]);
    expect(download.suggestedFilename()).toBe("bspline@4x.png");
    const png = await page.evaluate(async () => {
      const { figure } = (
        globalThis as unknown as {
          bsplineDemo: { figure: { toPNGBlob(s: number, o: object): Promise<Blob> } };
        }
      ).bsplineDemo;
      const blob = await figure.toPNGBlob(4, { clean: true, background: "transparent" });
      const bitmap = await createImageBitmap(blob);
      const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
      const ctx = canvas.getContext("2d") as OffscreenCanvasRenderingContext2D;
      ctx.drawImage(bitmap, 0, 0);
      return {
        width: bitmap.width,
        height: bitmap.height,
        corner: [...ctx.getImageData(0, 0, 1, 1).data],
      };
    });
    expect(png).toEqual({ width: 2560, height: 1440, corner: [0, 0, 0, 0] });
    const [svgDownload] = await Promise.all([
      page.waitForEvent("download"),
      page.getByRole("button", { name: "Download SVG" }).click(),
    ]);
    expect(svgDownload.suggestedFilename()).toBe("bspline.svg");
    expect(errors).toEqual([]);
    await context.close();
  });
});

describe("the attribute reference page", () => {
  it("loads under its CSP with a live figure per attribute, every one drawn", async () => {
    const { context, page } = await newPage(browser, { reducedMotion: "reduce" });
    const errors = collectErrors(page);
    const csp: string[] = [];
    await page.addInitScript(() =>
      document.addEventListener("securitypolicyviolation", (e) =>
        console.error(`CSP ${e.violatedDirective}`),
      ),
    );
    page.on("console", (m) => m.type() === "error" && csp.push(m.text()));
    await page.goto(`${server.url}/attributes.html`);
    const sections = await page.locator("main section").count();
    expect(sections).toBeGreaterThanOrEqual(13);
    await expect(page.locator("main bspline-demo").count()).resolves.toBe(sections);
    await page.emulateMedia({ media: "print" }); // draws them all without scrolling
    await expect.poll(() => elementCanvasesDrawn(page).then((d) => d.every(Boolean))).toBe(true);
    await page.emulateMedia({ media: "screen" });
    // The lang example speaks German.
    await expect(
      page.locator("#lang bspline-demo").getByRole("button", { name: "Abspielen" }).count(),
    ).resolves.toBe(1);
    await page.screenshot({ path: join(SHOTS, "attributes.png"), fullPage: true });
    expect(await axeViolations(page)).toEqual([]);
    expect(errors).toEqual([]);
    expect(csp).toEqual([]);
    await context.close();
  });
});

describe("names and status messages", () => {
  it("the parameter is the global u with segment and local t; the step controls have distinct names", async () => {
    const { context, page, errors } = await openDemo();
    const slider = page.getByRole("slider", { name: "Global parameter u", exact: true });
    await slider.fill("2.25");
    await expect(slider.getAttribute("aria-valuetext")).resolves.toBe(
      "u = 2.25, segment Q5, local t = 0.25",
    );
    await expect(page.locator("#parameter-readout").textContent()).resolves.toMatch(
      /^u = 2\.250 · segment Q₅ · local t = 0\.250 · Q\(u\) = /,
    );
    const names = await Promise.all(
      ["#step-back-button", "#step-forward-button", "#step-select", "#delta-input"].map((sel) =>
        page.locator(sel).evaluate((el) => {
          const label = el.getAttribute("aria-label");
          return label ?? (el as HTMLInputElement).labels?.[0]?.textContent?.trim() ?? "";
        }),
      ),
    );
    expect(names[0]).toBe("Step u back by Δu");
    expect(names[1]).toBe("Step u forward by Δu");
    expect(names[2]).toMatch(/^Step size Δu/);
    expect(names[3]).toMatch(/^Sample step δ/);
    expect(new Set(names.map((n) => n.split(/\s+0/)[0])).size).toBe(4);
    expect(errors).toEqual([]);
    await context.close();
  });

  it("a status message describes the current state: it goes when its selection goes", async () => {
    const { context, page, errors } = await openDemo();
    const message = page.locator(".bspline-figure__message");
    await page.getByRole("button", { name: /^Control point P4 / }).click();
    await expect(message.textContent()).resolves.toMatch(/^P₄ selected/);
    await page.getByRole("combobox", { name: "Segment" }).selectOption({ label: "Q₃" });
    await expect.poll(() => message.textContent()).toBe("");
    await page.getByRole("button", { name: /^Control point P1 / }).click();
    await expect(message.textContent()).resolves.toMatch(/^P₁ selected/);
    await page.keyboard.press("Delete"); // P₁ is gone: so is the message about it
    await expect.poll(() => message.textContent()).not.toMatch(/P₁ selected/);
    // Move mode's prompt lasts as long as the mode, and ends with it.
    await page.getByRole("button", { name: /^Control point P2 / }).click();
    await page.getByRole("button", { name: "Move point…" }).click();
    await expect(message.textContent()).resolves.toMatch(/^Click where P₂ should go/);
    await page.waitForTimeout(5600); // longer than a transient message lasts
    await expect(message.textContent()).resolves.toMatch(/^Click where P₂ should go/);
    await page.keyboard.press("Escape");
    await expect.poll(() => message.textContent()).toBe("");
    expect(errors).toEqual([]);
    await context.close();
  });
});

describe("axe: every rule", () => {
  it("0 violations on the demo, light and dark, with a segment selected (German: see the language test)", async () => {
    for (const colorScheme of ["light", "dark"] as const) {
      const { context, page, errors } = await openDemo(`#${SEVEN}`, { colorScheme });
      await page.getByRole("combobox", { name: "Segment" }).selectOption({ label: "Q₄" });
      expect(await axeViolations(page), colorScheme).toEqual([]);
      await page.screenshot({ path: join(SHOTS, `demo-${colorScheme}.png`) });
      expect(errors).toEqual([]);
      await context.close();
    }
  });

  it("0 violations on the course page and on embed.html (a main landmark and a heading)", async () => {
    for (const path of [
      "/examples/course.html",
      "/embed.html?lesson=blending&blending",
      "/embed.html?points=%5B%5B190,80%5D,%5B470,70%5D,%5B540,280%5D,%5B130,290%5D%5D&closed&lang=de",
    ]) {
      const { context, page } = await newPage(browser, { reducedMotion: "reduce" });
      const errors = collectErrors(page);
      await page.goto(server.url + path);
      await page.evaluate(
        () => (document.querySelector("bspline-demo") as unknown as { ready: Promise<void> }).ready,
      );
      expect(await axeViolations(page), path).toEqual([]);
      if (path.includes("embed")) {
        await expect(page.getByRole("main").count()).resolves.toBe(1);
        await expect(page.getByRole("heading", { level: 1 }).count()).resolves.toBe(1);
      }
      if (path.includes("lang=de")) {
        await expect(page.locator("html").getAttribute("lang")).resolves.toBe("de");
        await expect(
          page.getByRole("button", { name: /^Kontrollpunkt P0 bei/ }).count(),
        ).resolves.toBe(1);
        await page.screenshot({ path: join(SHOTS, "embed-german.png") });
      }
      expect(errors, path).toEqual([]);
      await context.close();
    }
  });
});

describe("phone (390 × 844)", () => {
  const phone: Options = {
    viewport: { width: 390, height: 844 },
    hasTouch: true,
    isMobile: true,
  };
  const inView = (page: Page, selector: string) =>
    page.locator(selector).evaluate((el) => {
      const r = el.getBoundingClientRect();
      return r.bottom > 0 && r.top < innerHeight && r.height > 0;
    });

  it("shows the lesson text and the figure together, also while reading further down", async () => {
    const { context, page, errors } = await openDemo("#lesson=3", phone);
    await expect(inView(page, ".bspline-figure__canvas")).resolves.toBe(true);
    await expect(inView(page, "#lesson-title")).resolves.toBe(true);
    await page.screenshot({ path: join(SHOTS, "phone.png") });
    // Reading on: the end of the lesson text, and the figure is still on the screen.
    await page
      .locator("#lesson-body > :last-child")
      .evaluate((el) => el.scrollIntoView({ block: "end" }));
    await page.waitForTimeout(200);
    await expect(inView(page, "#lesson-body > :last-child")).resolves.toBe(true);
    const figure = await page.locator(".bspline-figure__canvas").boundingBox();
    expect(figure && figure.y >= -1 && figure.y + figure.height <= 844).toBe(true);
    const text = await page.locator("#lesson-body > :last-child").boundingBox();
    expect(figure && text && text.y >= figure.y + figure.height - 1).toBe(true); // not under it
    await page.screenshot({ path: join(SHOTS, "phone-reading.png") });
    const overflow = await page.evaluate(
      () => document.documentElement.scrollWidth - window.innerWidth,
    );
    expect(overflow).toBeLessThanOrEqual(0);
    expect(await axeViolations(page)).toEqual([]);
    expect(errors).toEqual([]);
    await context.close();
  });
});
