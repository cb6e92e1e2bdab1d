/**
 * The German strings (complete: every key of `en.ts`).
 * @module
 */
import type { StringKey } from "./en.js";

export const de: Readonly<Record<StringKey, string>> = {
  "language.name": "Deutsch",
};
