/**
 * The advanced panel's strings: the demo's string tables (`i18n/demo-translator.ts`, keys `advanced.*`),
 * in the page's language (`<html lang>`, as the figure's words for general curves).
 * @module
 */
import { resolveLocale, type StringKey, translator } from "../../i18n/demo-translator.js";

/** The string `key` in the page's language, with `{name}` parameters filled in. */
export function say(key: StringKey, params?: Readonly<Record<string, string | number>>): string {
  const lang = globalThis.document?.documentElement?.lang ?? "en";
  return translator(resolveLocale(lang))(key, params);
}
