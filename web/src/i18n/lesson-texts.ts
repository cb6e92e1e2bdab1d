/**
 * Translations of the demo's lesson texts, by lesson id (the English texts are in
 * web/src/demo/page/course.ts, next to each lesson's figure). Titles and variant labels are UI: the
 * lesson list shows them, so every lesson has a German title (a unit test checks it).
 *
 * A translated text (`html`) names the English text it translates by its fingerprint (`source`,
 * {@link fingerprint} of the English `html`): when the English text changes, the translation is
 * stale and the lesson panel shows the English text instead, marked `lang="en"`, until someone
 * translates it again (then updates `source`; the unit test prints the new fingerprint). A
 * translation without `source` follows its English by construction (built from the same tables).
 *
 * The translations themselves are in `de/lesson-translations.ts`, which the demo loads with its German table
 * when it first shows German (`demo.ts` `loadLocale` calls {@link addLessonTexts}); until
 * then a lesson has no German text here.
 * @module
 */
import type { Locale } from "./index.js";

/** One lesson's texts in one language. */
export interface LessonTranslation {
  readonly title: string;
  /** The label of the lesson's variant button, if it has one. */
  readonly variant?: string;
  /** The lesson's text (trusted static markup); absent: English. */
  readonly html?: string;
  /** The fingerprint of the English text `html` translates. */
  readonly source?: string;
}

/** FNV-1a (32 bits, hex) of a text: which English text a translation was made from. */
export function fingerprint(text: string): string {
  let h = 0x811c9dc5;
  for (let i = 0; i < text.length; i++) {
    h ^= text.charCodeAt(i);
    h = Math.imul(h, 0x01000193) >>> 0;
  }
  return h.toString(16).padStart(8, "0");
}

/** The translations loaded so far, by locale (English has none: the lessons' own text). */
const TABLES: Partial<Record<Locale, Readonly<Record<string, LessonTranslation>>>> = {};

/** Makes `texts` the lesson translations of `locale` (once its chunk has loaded). */
export function addLessonTexts(
  locale: Locale,
  texts: Readonly<Record<string, LessonTranslation>>,
): void {
  TABLES[locale] = texts;
}

/**
 * The texts of lesson `id` in `locale`, or undefined (English: the lesson's own). `html` is left
 * out when it translates another English text than `english` (stale).
 */
export function lessonText(
  locale: Locale,
  id: string,
  english?: string,
): LessonTranslation | undefined {
  const entry = TABLES[locale]?.[id];
  if (!entry?.html || entry.source === undefined || english === undefined) return entry;
  if (fingerprint(english) === entry.source) return entry;
  const { html: _stale, ...rest } = entry;
  return rest;
}
