/**
 * Localisation: one table of strings per language (`en.ts` is the reference), the lookup with
 * parameters, plural forms (`Intl.PluralRules`) and numbers formatted for the locale
 * (`Intl.NumberFormat`: "1.25" in English, "1,25" in German).
 *
 * ```ts
 * const t = translator("de");
 * t("figure.label");                         // "B-Spline-Abbildung"
 * t.plural("count.points", 3);               // "3 Kontrollpunkte"
 * t.num(-0.5, 2);                            // "−0,50"
 * t.pair(1.5, 2, 1);                         // "(1,5; 2,0)"
 * ```
 *
 * Keys are flat, one block per feature (`figure.…`, `element.…`, `demo.…`); a plural is a pair of
 * keys `name.one` / `name.other` (both languages here have these two categories). Visible text
 * uses the locale's numbers; JSON, links and attribute values never do.
 *
 * This module's {@link translator} knows the figure's and the element's strings (`en/strings.ts`, `de/strings.ts`),
 * which is all `standalone.js` carries; the demo's translator (`demo.ts`, made by
 * {@link translators}) adds the tables of the demo's own panels (`en/demo.ts`, `de/demo.ts`).
 * @module
 */
import { de } from "./de/strings.js";
import { en, type StringKey } from "./en/strings.js";

export type { StringKey } from "./en/strings.js";

/** The languages with a complete table, in the order the language menu lists them. */
export const LOCALES = { en, de } as const;

/** A language code of {@link LOCALES}. */
export type Locale = keyof typeof LOCALES;

/** Every supported locale. */
export const LOCALE_CODES: readonly Locale[] = Object.freeze(Object.keys(LOCALES) as Locale[]);

/** Parameters of a string: numbers are formatted for the locale (at most 2 decimals). */
export type Params = Readonly<Record<string, string | number>>;

/** The base names of the plural keys among `K`: `count.points` for `count.points.one` / `….other`. */
export type PluralOf<K extends string> = K extends `${infer Base}.other` ? Base : never;

/** The base names of the plural keys of the figure's and the element's tables. */
export type PluralKey = PluralOf<StringKey>;

/** Looks strings up in one locale's table (keys `K`: those of `en.ts` unless said otherwise). */
export interface Translator<K extends string = StringKey> {
  (key: K, params?: Params): string;
  /** The locale of the table. */
  readonly locale: Locale;
  /** `key.one` or `key.other` for `count` (with `{count}` formatted), by `Intl.PluralRules`. */
  plural(key: PluralOf<K>, count: number, params?: Params): string;
  /** A number with exactly `digits` decimals, a real minus sign and no "−0" ("−1,50" in German). */
  num(value: number, digits?: number): string;
  /** A number with at most `digits` decimals (no trailing zeros), a real minus sign: "0,5". */
  short(value: number, digits?: number): string;
  /** A coordinate pair in the locale's notation: "(1.5, 2)" in English, "(1,5; 2)" in German. */
  pair(x: number, y: number, digits?: number): string;
  /** An integer with ASCII digits and hyphen-minus, as accessible names use them ("-12"). */
  int(value: number): string;
  /** A count with the locale's digit grouping, for large numbers in prose: "1,000,000", "1.000.000". */
  count(value: number): string;
  /** The text of a key that may not exist (keys made at run time, e.g. per lesson); undefined if absent. */
  lookup(key: string, params?: Params): string | undefined;
}

/** The best supported locale for a BCP 47 tag (`"de-CH"` → `"de"`), English otherwise. */
export function resolveLocale(tag: string | null | undefined): Locale {
  const base = (tag ?? "").trim().toLowerCase().split(/[-_]/)[0];
  return Object.hasOwn(LOCALES, base) ? (base as Locale) : "en";
}

/** Whether `tag` names a supported locale exactly (`"de"`, not `"de-CH"` or `"xx"`). */
export function isLocale(tag: unknown): tag is Locale {
  return typeof tag === "string" && Object.hasOwn(LOCALES, tag);
}

function fill(text: string, params: Params | undefined, format: (n: number) => string): string {
  if (!params) return text;
  return text.replace(/\{(\w+)\}/g, (whole, name: string) => {
    const value = params[name];
    if (value === undefined) return whole;
    return typeof value === "number" ? format(value) : value;
  });
}

/** One string table per locale, each with the same keys `K`. */
export type Tables<K extends string> = { readonly [L in Locale]: Readonly<Record<K, string>> };

function makeTranslator<K extends string>(locale: Locale, tables: Tables<K>): Translator<K> {
  const table: Readonly<Record<string, string>> = tables[locale];
  const fallback: Readonly<Record<string, string>> = tables.en;
  const general = new Intl.NumberFormat(locale, { maximumFractionDigits: 2, useGrouping: false });
  const fixed = new Map<number, Intl.NumberFormat>();
  const upTo = new Map<number, Intl.NumberFormat>();
  const rules = new Intl.PluralRules(locale);
  const grouped = new Intl.NumberFormat(locale, { maximumFractionDigits: 0 });
  const format = (n: number) => minus(general.format(n));
  const num = (value: number, digits = 2): string => {
    if (!Number.isFinite(value)) return String(value);
    let f = fixed.get(digits);
    if (!f) {
      f = new Intl.NumberFormat(locale, {
        minimumFractionDigits: digits,
        maximumFractionDigits: digits,
        useGrouping: false,
      });
      fixed.set(digits, f);
    }
    // Rounded first, so that −0.0001 shows as "0.00", not "−0.00".
    const rounded = Math.round(value * 10 ** digits) / 10 ** digits;
    return minus(f.format(rounded === 0 ? 0 : rounded));
  };
  const lookup = (key: string, params?: Params): string | undefined => {
    const text = Object.hasOwn(table, key) ? table[key] : fallback[key];
    return text === undefined ? undefined : fill(text, params, format);
  };
  const t = ((key: K, params?: Params) => lookup(key, params) ?? key) as Translator<K>;
  return Object.assign(t, {
    locale,
    plural(key: PluralOf<K>, count: number, params?: Params): string {
      const category = rules.select(count);
      const text =
        lookup(`${key}.${category}`, { count, ...params }) ??
        lookup(`${key}.other`, { count, ...params });
      return text ?? key;
    },
    num,
    short(value: number, digits = 2): string {
      if (!Number.isFinite(value)) return String(value);
      let f = upTo.get(digits);
      if (!f) {
        f = new Intl.NumberFormat(locale, { maximumFractionDigits: digits, useGrouping: false });
        upTo.set(digits, f);
      }
      const rounded = Math.round(value * 10 ** digits) / 10 ** digits;
      return minus(f.format(rounded === 0 ? 0 : rounded));
    },
    pair(x: number, y: number, digits = 2): string {
      return `(${num(x, digits)}${table["number.pairSeparator"] ?? ", "}${num(y, digits)})`;
    },
    int(value: number): string {
      const r = Math.round(value);
      return String(Object.is(r, -0) ? 0 : r);
    },
    count(value: number): string {
      return grouped.format(Math.round(value));
    },
    lookup,
  });
}

/**
 * The lookup of translators over `tables`: `(locale) => Translator`, one per locale, made on first
 * use and cached. A key missing from a locale's table falls back to the English one.
 */
export function translators<K extends string>(
  tables: Tables<K>,
): (locale?: Locale) => Translator<K> {
  const cache = new Map<Locale, Translator<K>>();
  return (locale = "en") => {
    let t = cache.get(locale);
    if (!t) {
      t = makeTranslator(locale, tables);
      cache.set(locale, t);
    }
    return t;
  };
}

/** The translator of the figure's and the element's strings for `locale` (cached). */
export const translator: (locale?: Locale) => Translator = translators(LOCALES);

/** Intl writes a hyphen-minus; visible numbers get the real minus sign (U+2212). */
function minus(text: string): string {
  return text.replace(/-/g, "−");
}

/** The `{name}` parameters of a string, sorted (for the unit test that compares tables). */
export function parametersOf(text: string): string[] {
  return [...new Set([...text.matchAll(/\{(\w+)\}/g)].map((m) => m[1]))].sort();
}

/**
 * The locale an element's text follows: its own `lang`, else the nearest ancestor's (through
 * shadow roots to their hosts), as HTML resolves the language of an element.
 */
export function languageOf(el: Element): Locale {
  let node: Element | null = el;
  while (node) {
    const owner: Element | null = node.closest("[lang]");
    if (owner) return resolveLocale(owner.getAttribute("lang"));
    const root = node.getRootNode() as Partial<ShadowRoot>;
    node = root.host ?? null;
  }
  return "en";
}
