/**
 * The advanced panel's strings: the page's string table (`i18n/`, keys `advanced.*`).
 * @module
 */
import { pageSay } from "../../figure/spline-labels.js";
import type { StringKey } from "../../i18n/index.js";

/** The string `key` in the page's language, with `{name}` parameters filled in. */
export function say(key: StringKey, params?: Readonly<Record<string, string | number>>): string {
  return pageSay()(key, params);
}
