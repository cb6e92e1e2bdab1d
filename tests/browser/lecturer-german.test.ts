import { join } from "node:path";
import { describe, expect, it } from "vitest";
import { LESSONS } from "../../web/src/demo/page/course.js";
import { demoDe } from "../../web/src/i18n/de/demo.js";
import { loadLocale } from "../../web/src/i18n/demo-translator.js";
import { lessonText } from "../../web/src/i18n/lesson-texts.js";
import { collectErrors, newPage } from "./harness.js";
import { axeViolations, openDemo, SEVEN, SHOTS, site, startSite } from "./lecturer-helpers.js";

startSite();

describe("German", () => {
  it("the element follows its own lang and the nearest ancestor's, and follows changes", async () => {
    const { context, page } = await newPage(site.browser, { reducedMotion: "reduce" });
    const errors = collectErrors(page);
    await page.goto(`${site.server.url}/t/lang.html`);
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
      // Both messages, one a line (the attributes are read together, in one update).
      .toMatch(
        /^(?=[\s\S]*unbekannter Name "\+nonsense")(?=[\s\S]*2 Punkte ergeben kein Segment)[^\n]*\n[^\n]*$/,
      );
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
