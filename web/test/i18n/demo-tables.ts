// Every language's whole demo table (the figure's keys and the demo's own), built from the
// sources at once, for the unit tests: the demo itself loads the German one on demand
// (i18n/demo-translator.ts loadLocale), which the tables' test checks gives the same.

import { demoDe } from "../../src/i18n/de/demo.js";
import { de } from "../../src/i18n/de/strings.js";
import type { DemoTable, Locale } from "../../src/i18n/demo-translator.js";
import { demoEn } from "../../src/i18n/en/demo.js";
import { en } from "../../src/i18n/en/strings.js";

export const DEMO_LOCALES: { readonly [L in Locale]: DemoTable } = {
  en: { ...en, ...demoEn },
  de: { ...de, ...demoDe },
};
