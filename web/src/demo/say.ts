/**
 * The demo's strings in the page's language (the `lang` of `<html>`, English by default), from
 * the tables in web/src/i18n/. `say("plotting.heading")`, `say("plotting.runs", { runs: 20 })`.
 * @module
 */
import { type Params, resolveLocale, type StringKey, translator } from "../i18n/index.js";

let cached: { lang: string; t: (key: StringKey, params?: Params) => string } | undefined;

/** The string `key` in the page's language, with `{name}` parameters filled in. */
export function say(key: StringKey, params?: Params): string {
  const lang = globalThis.document?.documentElement.lang ?? "en";
  if (cached?.lang !== lang) cached = { lang, t: translator(resolveLocale(lang)) };
  return cached.t(key, params);
}
