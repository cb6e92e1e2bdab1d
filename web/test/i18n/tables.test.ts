// The string tables (web/src/i18n/): the same keys and parameters in every language, German
// complete, the page's markup naming only keys that exist, and the translator's formatting.
import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { LESSONS } from "../../src/demo/lessons.js";
import { markupKeys } from "../../src/demo/locale.js";
import { de } from "../../src/i18n/de.js";
import { en } from "../../src/i18n/en.js";
import {
  LOCALES,
  parametersOf,
  resolveLocale,
  type StringKey,
  translator,
} from "../../src/i18n/index.js";
import { fingerprint, LESSONS_DE, lessonText } from "../../src/i18n/lessons.js";
import { LESSON_PRESETS } from "../../src/lessons.js";
import { LAYERS } from "../../src/model.js";

const keys = (table: object) => Object.keys(table).sort();

describe("the string tables", () => {
  it("have identical keys in every language", () => {
    for (const [locale, table] of Object.entries(LOCALES)) {
      expect(keys(table), locale).toEqual(keys(en));
    }
  });

  it("have identical {parameters} for every key", () => {
    for (const [locale, table] of Object.entries(LOCALES)) {
      for (const key of keys(en) as StringKey[]) {
        expect(parametersOf(table[key]), `${locale} ${key}`).toEqual(parametersOf(en[key]));
      }
    }
  });

  it("give every plural both forms", () => {
    for (const key of keys(en)) {
      if (key.endsWith(".one")) expect(keys(en), key).toContain(key.replace(/one$/, "other"));
      if (key.endsWith(".other")) expect(keys(en), key).toContain(key.replace(/other$/, "one"));
    }
  });

  it("translate German: only notation and loanwords read the same as in English", () => {
    const same = (keys(en) as StringKey[]).filter((k) => de[k] === en[k]);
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
    for (const { key } of LAYERS) expect(keys(en)).toContain(`layer.${key}`);
    for (const name of Object.keys(LESSON_PRESETS))
      expect(keys(en)).toContain(`preset.${name}.caption`);
    for (const [name, preset] of Object.entries(LESSON_PRESETS)) {
      expect(en[`preset.${name}.caption` as StringKey], name).toBe(preset.caption);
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
    for (const key of named) expect(keys(en), key).toContain(key);
    // The markup's text is the English table's (so that the page reads the same before and after).
    for (const m of html.matchAll(/data-i18n="([^"]+)"[^>]*>([^<]*)</g)) {
      const text = m[2]
        .replace(/\s+/g, " ")
        .trim()
        .replace(/&lt;/g, "<")
        .replace(/&gt;/g, ">")
        .replace(/&amp;/g, "&");
      if (text) expect(en[m[1] as StringKey], m[1]).toBe(text);
    }
  });
});

describe("lesson texts", () => {
  it("show a translation only while it translates the current English text", () => {
    const fresh = LESSONS.filter((l) => lessonText("de", l.id, l.html)?.html);
    // Stale ones (the English changed since) fall back to English; print what to update.
    const stale = LESSONS.filter((l) => LESSONS_DE[l.id]?.html && !fresh.includes(l));
    for (const l of stale) {
      console.info(
        `i18n/lessons.ts: "${l.id}" translates an older English text (now ${fingerprint(l.html)})`,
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
    expect(de("demo.lesson.counter", { n: 2, count: 9 })).toBe("Lektion 2 von 9");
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
