/**
 * Translations of the demo's lesson texts, by lesson id (the English texts are in
 * web/src/demo/lessons.ts, next to each lesson's figure). Titles and variant labels are UI: the
 * lesson list shows them, so every lesson has a German title (a unit test checks it). The prose
 * (`html`) may be missing: the lesson panel then shows the English text marked `lang="en"`.
 * @module
 */
import { de } from "./de.js";
import type { Locale } from "./index.js";

/** One lesson's texts in one language. */
export interface LessonTranslation {
  readonly title: string;
  /** The label of the lesson's variant button, if it has one. */
  readonly variant?: string;
  /** The lesson's text (trusted static markup); absent: English. */
  readonly html?: string;
}

/** German lesson texts by lesson id. */
export const LESSONS_DE: Readonly<Record<string, LessonTranslation>> = {
  draftsman: { title: "Die Straklatte und lokale Kontrolle" },
  segments: { title: "Segmente, Knoten und die vier Punkte eines Segments" },
  matrix: { title: "Die Basismatrix, hergeleitet aus den Stetigkeitsbedingungen" },
  blending: { title: "Blending-Funktionen" },
  plotting: { title: "Zeichnen: Brute Force und Vorwärtsdifferenzen" },
  closed: {
    title: "Geschlossene Kurven",
    variant: "Dieselbe Schleife zeigen: 4 Punkte mit „Geschlossene Kurve“",
  },
  interpolation: { title: "Interpolation erzwingen" },
  properties: { title: "Eigenschaften uniformer B-Splines" },
  bezier: { title: "Bézier- und B-Spline-Kurven im Vergleich" },
  "exact-circle": {
    title: "Jenseits des Skripts: ein exakter Kreis",
    // #9 writes this lesson from the string tables: its German is there.
    html: ["circle1", "circle2", "circle3"]
      .map((k) => `<p>${de[`advanced.lesson.${k}` as keyof typeof de]}</p>`)
      .join("\n"),
  },
};

const TABLES: Partial<Record<Locale, Readonly<Record<string, LessonTranslation>>>> = {
  de: LESSONS_DE,
};

/** The texts of lesson `id` in `locale`, or undefined (English: the lesson's own). */
export function lessonText(locale: Locale, id: string): LessonTranslation | undefined {
  return TABLES[locale]?.[id];
}
