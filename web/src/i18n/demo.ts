/**
 * The demo's strings: the figure's and the element's tables (`en.ts`, `de.ts`) together with
 * those of the demo's own panels (`demo-en.ts`, `demo-de.ts`), and their translator. Code under
 * `demo/` imports from here; the figure and the element import from `index.ts`, so that the
 * standalone element does not carry the demo's text.
 * @module
 */
import { de } from "./de.js";
import { demoDe } from "./demo-de.js";
import { type DemoStringKey, demoEn } from "./demo-en.js";
import { en, type StringKey as FigureStringKey } from "./en.js";
import {
  type Locale,
  type PluralOf,
  type Tables,
  type Translator as TranslatorOf,
  translators,
} from "./index.js";

export type { Locale, Params } from "./index.js";
export { isLocale, LOCALE_CODES, resolveLocale } from "./index.js";

/** Every key of the demo: the figure's and the element's, and the demo panels' own. */
export type StringKey = FigureStringKey | DemoStringKey;

/** The base names of the demo's plural keys. */
export type PluralKey = PluralOf<StringKey>;

/** A translator that knows every key of the demo. */
export type Translator = TranslatorOf<StringKey>;

/** The demo's whole table per locale (the figure's keys and the demo's own, no key in both). */
export const DEMO_LOCALES: Tables<StringKey> = {
  en: { ...en, ...demoEn },
  de: { ...de, ...demoDe },
};

/** The demo's translator for `locale` (cached). */
export const translator: (locale?: Locale) => Translator = translators(DEMO_LOCALES);
