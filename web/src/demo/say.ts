/**
 * The demo's strings in the page's language (the `lang` of `<html>`, English by default), from
 * the tables in web/src/i18n/. `say("plotting.heading")`, `say("speed.caption", { points: 1e6 })`
 * (numbers are formatted for the locale).
 * @module
 */
import { pageSay } from "../figure/spline-labels.js";
import type { Params, StringKey } from "../i18n/index.js";

/** The string `key` in the page's language, with `{name}` parameters filled in. */
export function say(key: StringKey, params?: Params): string {
  return pageSay()(key, params);
}
