/**
 * Terms whose meaning differs between sources. Static markup written for this demo, in the string
 * tables (i18n/en/strings.ts, de/strings.ts) as `glossary.<term>.term` / `.html`.
 * @module
 */
import type { StringKey } from "../../i18n/demo-translator.js";
import { t } from "../../i18n/demo-translator.js";
import { h } from "./markup.js";

/** The glossary's terms, in order: each has `glossary.<id>.term` and `glossary.<id>.html` in the string tables. */
export const GLOSSARY_TERMS = [
  "open",
  "knot",
  "segment",
  "controlPoint",
  "uniform",
  "order",
] as const;

/** Fills `host` with one `<details>` per term. */
export function mountGlossary(host: HTMLElement): void {
  // Open entries stay open when the language changes.
  const open = new Set(
    [...host.querySelectorAll<HTMLDetailsElement>("details[open]")].map((d) => d.dataset.term),
  );
  host.replaceChildren(
    ...GLOSSARY_TERMS.map((id) => {
      const body = h("div", { class: "glossary-text" });
      body.innerHTML = t(`glossary.${id}.html` as StringKey); // static markup from the tables
      const entry = h(
        "details",
        { "data-term": id },
        h("summary", { text: t(`glossary.${id}.term` as StringKey) }),
        body,
      );
      entry.open = open.has(id);
      return entry;
    }),
  );
}
