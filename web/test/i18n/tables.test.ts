// The string tables (web/src/i18n/): the same keys and parameters in every language, German
// complete, in each part (the figure's and the element's, en/strings.ts, de/strings.ts, which standalone.js
// carries; the demo's own, in parts by feature, demo-en-*.ts/demo-de-*.ts), the figure's part
// holding only what code outside demo/ can name, the page's markup naming only keys that exist,
// and the translator's formatting.
import { readdirSync, readFileSync } from "node:fs";
import { join } from "node:path";
import { beforeAll, describe, expect, it } from "vitest";
import { LESSONS } from "../../src/demo/page/course.js";
import { markupKeys } from "../../src/demo/page/locale.js";
import { DEMO_DE_PARTS, demoDe } from "../../src/i18n/de/demo.js";
import { LESSONS_DE } from "../../src/i18n/de/lesson-translations.js";
import {
  type StringKey as DemoStringKey,
  demoTable,
  translator as demoTranslator,
  isLoaded,
  loadLocale,
} from "../../src/i18n/demo-translator.js";
import { DEMO_EN_PARTS, demoEn } from "../../src/i18n/en/demo.js";
import { en } from "../../src/i18n/en/strings.js";
import { LOCALES, parametersOf, resolveLocale, translator } from "../../src/i18n/index.js";
import { fingerprint, lessonText } from "../../src/i18n/lesson-texts.js";
import { LESSON_PRESETS } from "../../src/lessons/catalogue.js";
import { LAYERS } from "../../src/model/model.js";
import { DEMO_LOCALES } from "./demo-tables.js";

const keys = (table: object) => Object.keys(table).sort();

/** The parts of the tables, each complete in every language on its own. */
const PARTS: Record<string, Readonly<Record<string, Readonly<Record<string, string>>>>> = {
  "figure and element (en/strings.ts, de/strings.ts)": LOCALES,
  ...Object.fromEntries(
    Object.entries(DEMO_EN_PARTS).map(([name, table]) => [
      `demo's ${name} (en/demo-${name}.ts, de/demo-${name}.ts)`,
      { en: table, de: DEMO_DE_PARTS[name as keyof typeof DEMO_EN_PARTS] },
    ]),
  ),
  "demo, joined (en/demo.ts, de/demo.ts)": { en: demoEn, de: demoDe },
};

/** The TypeScript sources outside demo/ and i18n/: what the figure, the element and embed.html run. */
function sharedSources(): string {
  const src = new URL("../../src/", import.meta.url).pathname;
  const files = (readdirSync(src, { recursive: true }) as string[]).filter(
    (f) => f.endsWith(".ts") && !/^(demo|i18n)[\\/]/.test(f),
  );
  return files.map((f) => readFileSync(join(src, f), "utf8")).join("\n");
}

describe("loading German on demand (i18n/demo-translator.ts)", () => {
  it("gives the English translator until it is loaded, then the whole German table and the lesson texts", async () => {
    // Nothing this file imports loads it (the page's script does not either).
    expect(isLoaded("de")).toBe(false);
    expect(demoTranslator("de").locale).toBe("en");
    expect(demoTranslator("de")("demo.lesson.counter", { n: 2, count: 9 })).toBe("Lesson 2 of 9");
    expect(lessonText("de", LESSONS[0].id)).toBeUndefined();
    await Promise.all([loadLocale("de"), loadLocale("de")]); // one load
    expect(isLoaded("de")).toBe(true);
    expect(demoTable("de")).toEqual(DEMO_LOCALES.de);
    expect(demoTable("en")).toEqual(DEMO_LOCALES.en);
    expect(demoTranslator("de").locale).toBe("de");
    expect(lessonText("de", LESSONS[0].id)?.title).toBe(LESSONS_DE[LESSONS[0].id].title);
  });
});

describe("the string tables", () => {
  for (const [part, tables] of Object.entries(PARTS)) {
    describe(part, () => {
      it("have identical keys in every language", () => {
        for (const [locale, table] of Object.entries(tables)) {
          expect(keys(table), locale).toEqual(keys(tables.en));
        }
      });

      it("have identical {parameters} for every key", () => {
        for (const [locale, table] of Object.entries(tables)) {
          for (const key of keys(tables.en)) {
            expect(parametersOf(table[key]), `${locale} ${key}`).toEqual(
              parametersOf(tables.en[key]),
            );
          }
        }
      });

      it("give every plural both forms", () => {
        const all = keys(tables.en);
        for (const key of all) {
          if (key.endsWith(".one")) expect(all, key).toContain(key.replace(/one$/, "other"));
          if (key.endsWith(".other")) expect(all, key).toContain(key.replace(/other$/, "one"));
        }
      });
    });
  }

  it("put no key in two parts, and the demo's translator sees them all", () => {
    const figure = new Set(keys(en));
    expect(keys(demoEn).filter((k) => figure.has(k))).toEqual([]);
    const parts = Object.values(DEMO_EN_PARTS).map(keys);
    expect(parts.flat().sort()).toEqual(keys(demoEn)); // the union, no key twice
    for (const [locale, table] of Object.entries(DEMO_LOCALES)) {
      expect(keys(table), locale).toEqual([...keys(en), ...keys(demoEn)].sort());
    }
  });

  it("keep in the figure's part only keys that code outside demo/ names (standalone.js carries them)", () => {
    // Static keys are checked by the types (StringKey); the one key made at run time outside
    // demo/ is a lesson preset's caption (`preset.${name}.caption`, element/attributes.ts).
    const text = sharedSources();
    const unnamed = keys(en).filter((key) => {
      if (/^preset\.[^.]+\.caption$/.test(key)) return false;
      const base = key.replace(/\.(one|other)$/, "");
      return !text.includes(`"${key}"`) && !text.includes(`"${base}"`);
    });
    expect(unnamed).toEqual([]);
  });

  it("translate German: only notation and loanwords read the same as in English", () => {
    const { en: english, de: german } = DEMO_LOCALES;
    const same = (keys(english) as DemoStringKey[]).filter((k) => german[k] === english[k]);
    expect(same.sort()).toEqual(
      [
        "advanced.degree.option", // "{degree}"
        "advanced.interp.heading", // "Interpolation"
        "advanced.preset.uniform", // "Uniform"
        "demo.export.background.transparent", // "Transparent"
        "demo.matrix.segment", // "Segment {segment}"
        "demo.segment", // "Segment"
        "element.readout", // notation only
        "glossary.segment.term", // "Segment"
        "glossary.uniform.term", // "Uniform"
        "derivation.shiftY", // "y"
        "exercise.blending.knot.141", // numbers: "1/6, 4/6, 1/6, 0"
        "exercise.blending.knot.halves", // numbers
        "exercise.blending.knot.quarters", // numbers
        "speed.method.horner", // a name and a formula
        "speed.ops.setUp", // "{mul} ×, {add} +"
        "speed.short.de-casteljau", // a name
        "speed.short.horner", // a name
        "speed.where.js", // "JavaScript"
      ].sort(),
    );
  });

  it("name every layer, lesson preset and glossary term of the page", () => {
    for (const { key } of LAYERS) expect(keys(demoEn)).toContain(`layer.${key}`);
    for (const name of Object.keys(LESSON_PRESETS))
      expect(keys(en)).toContain(`preset.${name}.caption`);
    for (const [name, preset] of Object.entries(LESSON_PRESETS)) {
      expect((en as Record<string, string>)[`preset.${name}.caption`], name).toBe(preset.caption);
    }
  });

  it("give every lesson a German title (and a variant label where it has a variant)", () => {
    for (const lesson of LESSONS) {
      const de = LESSONS_DE[lesson.id];
      expect(de?.title, lesson.id).toBeTruthy();
      if (lesson.variant) expect(de?.variant, lesson.id).toBeTruthy();
    }
    for (const id of Object.keys(LESSONS_DE)) expect(LESSONS.map((l) => l.id)).toContain(id);
  });

  it("contain every key that index.html names, with the markup's English as the English", () => {
    const html = readFileSync(new URL("../../index.html", import.meta.url), "utf8");
    const named = markupKeys(html);
    expect(named.length).toBeGreaterThan(50);
    const all = keys(DEMO_LOCALES.en);
    for (const key of named) expect(all, key).toContain(key);
    // The markup's text is the English table's (so that the page reads the same before and after).
    for (const m of html.matchAll(/data-i18n="([^"]+)"[^>]*>([^<]*)</g)) {
      const text = m[2]
        .replace(/\s+/g, " ")
        .trim()
        .replace(/&lt;/g, "<")
        .replace(/&gt;/g, ">")
        .replace(/&amp;/g, "&");
      if (text) expect(DEMO_LOCALES.en[m[1] as DemoStringKey], m[1]).toBe(text);
    }
  });
});

describe("lesson texts", () => {
  beforeAll(() => loadLocale("de"));

  it("show a translation only while it translates the current English text", () => {
    const fresh = LESSONS.filter((l) => lessonText("de", l.id, l.html)?.html);
    // Stale ones (the English changed since) fall back to English; print what to update.
    const stale = LESSONS.filter((l) => LESSONS_DE[l.id]?.html && !fresh.includes(l));
    for (const l of stale) {
      console.info(
        `i18n/lesson-texts.ts: "${l.id}" translates an older English text (now ${fingerprint(l.html)})`,
      );
    }
    const lesson = LESSONS[0];
    const changed = `${lesson.html}<p>A new paragraph.</p>`;
    const entry = LESSONS_DE[lesson.id];
    if (entry?.source) {
      expect(lessonText("de", lesson.id, changed)?.html).toBeUndefined();
      expect(lessonText("de", lesson.id, changed)?.title).toBe(entry.title);
    }
    expect(lessonText("en", lesson.id, lesson.html)).toBeUndefined();
  });

  it("keep the markup of the English text: the same formulas, tags and numbers", () => {
    for (const lesson of LESSONS) {
      const de = lessonText("de", lesson.id, lesson.html)?.html;
      if (!de) continue;
      const tags = (html: string) => [...html.matchAll(/<(\w+)/g)].map((m) => m[1]).join(" ");
      expect(tags(de), lesson.id).toBe(tags(lesson.html));
      const subs = (html: string) => [...html.matchAll(/<sub>([^<]*)<\/sub>/g)].map((m) => m[1]);
      expect(subs(de), lesson.id).toEqual(subs(lesson.html));
    }
  });
});

describe("translator", () => {
  beforeAll(() => loadLocale("de"));
  const en = translator("en");
  const de = translator("de");

  it("formats numbers for the locale in visible text", () => {
    expect(en.num(1.25, 2)).toBe("1.25");
    expect(de.num(1.25, 2)).toBe("1,25");
    expect(de.num(-0.5, 1)).toBe("−0,5");
    expect(en.num(-0.0001, 2)).toBe("0.00");
    expect(de.num(12345.678, 1)).toBe("12345,7"); // no grouping: coordinates read unambiguously
    expect(de.short(0.25)).toBe("0,25");
    expect(de.short(1)).toBe("1");
    expect(en.pair(1.5, -2, 1)).toBe("(1.5, −2.0)");
    expect(de.pair(1.5, -2, 1)).toBe("(1,5; −2,0)");
    expect(de.int(-3.4)).toBe("-3");
  });

  it("picks plural forms by Intl.PluralRules", () => {
    expect(en.plural("count.points", 1)).toBe("1 control point");
    expect(en.plural("count.points", 7)).toBe("7 control points");
    expect(de.plural("count.points", 1)).toBe("1 Kontrollpunkt");
    expect(de.plural("count.segments", 0)).toBe("0 Segmente");
  });

  it("fills parameters and falls back to English, then to the key", () => {
    expect(de("figure.handle", { index: "3", position: "(1; 2)" })).toBe(
      "Kontrollpunkt P3 bei (1; 2)",
    );
    expect(de.lookup("no.such.key")).toBeUndefined();
    expect(de.lookup("demo.lesson.counter")).toBeUndefined(); // the demo's own: not in the figure's
    expect(demoTranslator("de")("demo.lesson.counter", { n: 2, count: 9 })).toBe("Lektion 2 von 9");
  });

  it("resolves BCP 47 tags to a supported locale", () => {
    expect(resolveLocale("de-AT")).toBe("de");
    expect(resolveLocale("DE")).toBe("de");
    expect(resolveLocale("fr")).toBe("en");
    expect(resolveLocale("")).toBe("en");
    expect(resolveLocale(undefined)).toBe("en");
    expect(resolveLocale("constructor")).toBe("en");
  });
});
