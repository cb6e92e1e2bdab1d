/**
 * The demo's strings: the figure's and the element's tables (`en/strings.ts`, `de/strings.ts`) together with
 * those of the demo's own panels (`en/demo.ts`, `de/demo.ts`), and their translator. Code under
 * `demo/` imports from here; the figure and the element import from `index.ts`, so that the
 * standalone element does not carry the demo's text.
 *
 * English is always here. Another language's demo table (and its lesson texts) is a chunk of its
 * own, loaded by {@link loadLocale} when the demo first shows that language; until then
 * {@link translator} gives the English translator for it. Once loaded, the translator is
 * synchronous as before.
 *
 * {@link t} is the demo's one translation function: every panel, the advanced mode and the page
 * ask it (`t("plotting.heading")`, `t("speed.caption", { points: 1e6 })`, `t.num(…)`), and it
 * answers in the current language, which the page's language code (`demo/page/locale.ts`)
 * switches with {@link switchTranslator}.
 * @module
 */
import { de } from "./de/strings.js";
import { type DemoStringKey, demoEn } from "./en/demo.js";
import { en, type StringKey as FigureStringKey } from "./en/strings.js";
import {
  type Locale,
  type Params,
  type PluralOf,
  type Tables,
  type Translator as TranslatorOf,
  translators,
} from "./index.js";
import { addLessonTexts } from "./lesson-texts.js";

export type { Locale, Params } from "./index.js";
export { isLocale, LOCALE_CODES, resolveLocale } from "./index.js";

/** Every key of the demo: the figure's and the element's, and the demo panels' own. */
export type StringKey = FigureStringKey | DemoStringKey;

/** The base names of the demo's plural keys. */
export type PluralKey = PluralOf<StringKey>;

/** A translator that knows every key of the demo. */
export type Translator = TranslatorOf<StringKey>;

/** One locale's whole table (the figure's keys and the demo's own, no key in both). */
export type DemoTable = Readonly<Record<StringKey, string>>;

/** Each language in its own name, for the language menu (known before its table is loaded). */
export const LANGUAGE_NAMES: { readonly [L in Locale]: string } = {
  en: "English",
  de: "Deutsch",
};

/**
 * The tables loaded so far: English from the start, the others once {@link loadLocale} has
 * loaded them. {@link translators} reads a locale's table when it first makes its translator,
 * which {@link translator} asks for only once the table is here.
 */
const TABLES: Partial<Record<Locale, DemoTable>> = { en: { ...en, ...demoEn } };

/** How each locale but English is loaded: a dynamic import, a chunk of the build. */
const LOADERS: { readonly [L in Exclude<Locale, "en">]: () => Promise<void> } = {
  de: async () => {
    const { demoDe, LESSONS_DE } = await import("./de/demo-de-lazy.js");
    TABLES.de = { ...de, ...demoDe };
    addLessonTexts("de", LESSONS_DE);
  },
};

const loading = new Map<Locale, Promise<void>>();

/** Whether `locale`'s tables are here (English always is). */
export function isLoaded(locale: Locale): boolean {
  return TABLES[locale] !== undefined;
}

/**
 * Loads `locale`'s demo table and lesson texts, if they are not here yet; resolves once
 * {@link translator} translates into `locale`. Rejects when the chunk did not load; a later call
 * asks again, but browsers keep a failed module import for the page's life, so only a reload
 * (which the page's message suggests) really fetches it again.
 */
export function loadLocale(locale: Locale): Promise<void> {
  if (locale === "en" || isLoaded(locale)) return Promise.resolve();
  let pending = loading.get(locale);
  if (!pending) {
    pending = LOADERS[locale]().finally(() => loading.delete(locale));
    loading.set(locale, pending);
  }
  return pending;
}

/** `locale`'s whole table, once loaded (else undefined). */
export function demoTable(locale: Locale): DemoTable | undefined {
  return TABLES[locale];
}

const cached = translators(TABLES as Tables<StringKey>);

/**
 * The demo's translator for `locale` (cached); the English one while `locale`'s table is not
 * loaded yet ({@link loadLocale}).
 */
export function translator(locale: Locale = "en"): Translator {
  return cached(isLoaded(locale) ? locale : "en");
}

let current: Translator = translator("en");

/** The demo's strings in its current language, with `{name}` parameters filled in. */
export const t: Translator = Object.defineProperties(
  ((key: StringKey, params?: Params) => current(key, params)) as Translator,
  {
    locale: { get: () => current.locale, enumerable: true },
    plural: { value: (key: PluralKey, n: number, p?: Params) => current.plural(key, n, p) },
    num: { value: (v: number, digits?: number) => current.num(v, digits) },
    short: { value: (v: number, digits?: number) => current.short(v, digits) },
    pair: { value: (x: number, y: number, digits?: number) => current.pair(x, y, digits) },
    int: { value: (v: number) => current.int(v) },
    count: { value: (v: number) => current.count(v) },
    lookup: { value: (key: string, p?: Params) => current.lookup(key, p) },
  },
);

/**
 * Makes {@link t} translate into `locale` (English while `locale`'s table is not loaded,
 * {@link loadLocale}); returns the locale it translates into now.
 */
export function switchTranslator(locale: Locale): Locale {
  current = translator(locale);
  return current.locale;
}
