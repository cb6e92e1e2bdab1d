/**
 * Localisation: one table of strings per language (`en.ts` is the reference), the lookup with
 * parameters, and numbers formatted for the locale with `Intl.NumberFormat`.
 *
 * ```ts
 * const say = translator("de");
 * say("language.name"); // "Deutsch"
 * ```
 * @module
 */
import { de } from "./de.js";
import { en, type StringKey } from "./en.js";

export type { StringKey } from "./en.js";

/** The languages with a complete table. */
export const LOCALES = { en, de } as const;

/** A language code of {@link LOCALES}. */
export type Locale = keyof typeof LOCALES;

/** Parameters of a string: numbers are formatted for the locale. */
export type Params = Readonly<Record<string, string | number>>;

/** The best supported locale for a BCP 47 tag (`"de-CH"` → `"de"`), English otherwise. */
export function resolveLocale(tag: string | null | undefined): Locale {
  const base = (tag ?? "").trim().toLowerCase().split(/[-_]/)[0];
  return base in LOCALES ? (base as Locale) : "en";
}

/** A function that looks strings up in `locale`'s table (falling back to English). */
export function translator(locale: Locale): (key: StringKey, params?: Params) => string {
  const table: Readonly<Record<StringKey, string>> = LOCALES[locale];
  const numbers = new Intl.NumberFormat(locale, { maximumFractionDigits: 2 });
  return (key, params) => {
    const text: string = table[key] ?? en[key];
    if (!params) return text;
    return text.replace(/\{(\w+)\}/g, (whole, name: string) => {
      const value = params[name];
      if (value === undefined) return whole;
      return typeof value === "number" ? numbers.format(value) : value;
    });
  };
}
