/**
 * The demo's strings in its current language: `say("plotting.heading")`,
 * `say("speed.caption", { points: 1e6 })` (numbers are formatted for the locale). One translator
 * serves the whole demo: this is {@link t} from `locale.ts` under the name the panels use.
 * @module
 */
import type { Params, StringKey } from "../../i18n/demo-translator.js";
import { t } from "../page/locale.js";

/** The string `key` in the demo's language, with `{name}` parameters filled in. */
export function say(key: StringKey, params?: Params): string {
  return t(key, params);
}
