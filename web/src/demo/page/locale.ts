/**
 * The demo's language: the language of the demo's one translation function (`t` in
 * `i18n/demo-translator.ts`, which every panel asks), the page's static text (elements marked
 * `data-i18n` in index.html) and the language menu. Changing the language relabels the page and tells the panels to render again.
 *
 * Markup hooks: `data-i18n="key"` sets the text, `data-i18n-html="key"` trusted markup from the
 * table, `data-i18n-label` the `aria-label`, `data-i18n-title` the `title`, `data-i18n-placeholder`
 * the placeholder, `data-i18n-content` a `<meta>`'s content.
 *
 * A language other than English is loaded when it is first chosen (`loadLocale`, a chunk of its
 * own): the menu waits for it, then switches; the start of the page loads the saved or linked
 * language before its first render (main.ts).
 * @module
 */
import {
  isLocale,
  LANGUAGE_NAMES,
  LOCALE_CODES,
  type Locale,
  loadLocale,
  type StringKey,
  switchTranslator,
  t,
} from "../../i18n/demo-translator.js";

/**
 * The language the reader asked for: the link's or the saved session's at the start, then the
 * menu's last choice that loaded. The page saves this one, so that a language whose tables did
 * not load (the page shows English meanwhile) is still asked for after a reload.
 */
let asked: Locale = "en";

/** The language the link and the saved session record (see `asked`). */
export function askedLocale(): Locale {
  return asked;
}

/** How long the start of the page waits for a language's tables before it shows English. */
const START_LOAD_MS = 10_000;

function withinTime<T>(work: Promise<T>, ms: number): Promise<T> {
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`no answer within ${ms / 1000} s`)), ms);
    work.then(
      (value) => {
        clearTimeout(timer);
        resolve(value);
      },
      (error: unknown) => {
        clearTimeout(timer);
        reject(error);
      },
    );
  });
}

const ATTRIBUTE_HOOKS = [
  ["i18nLabel", "aria-label"],
  ["i18nTitle", "title"],
  ["i18nPlaceholder", "placeholder"],
  ["i18nContent", "content"],
] as const;

/** Writes the current language's text into every marked element under `root`. */
export function localizeStatic(root: ParentNode = document): void {
  for (const el of root.querySelectorAll<HTMLElement>("[data-i18n]")) {
    el.textContent = t(el.dataset.i18n as StringKey);
  }
  for (const el of root.querySelectorAll<HTMLElement>("[data-i18n-html]")) {
    el.innerHTML = t(el.dataset.i18nHtml as StringKey); // static markup from the string tables
  }
  for (const [hook, attribute] of ATTRIBUTE_HOOKS) {
    const selector = `[data-${hook.replace(/[A-Z]/g, (c) => `-${c.toLowerCase()}`)}]`;
    for (const el of root.querySelectorAll<HTMLElement>(selector)) {
      el.setAttribute(attribute, t(el.dataset[hook] as StringKey));
    }
  }
}

/** Every key the page's markup names (for the unit test that checks they exist). */
export function markupKeys(html: string): string[] {
  return [...html.matchAll(/data-i18n(?:-[a-z]+)?="([^"]+)"/g)].map((m) => m[1]);
}

/**
 * Switches the demo's language: the page's `lang`, its static text; then `rerender`. A language
 * whose table is not loaded yet ({@link useLocale} loads it) stays English.
 */
export function setLocale(locale: Locale): void {
  document.documentElement.lang = switchTranslator(locale);
  localizeStatic();
}

/**
 * The start of the page: records `locale` as the one asked for, loads its tables if need be
 * (waiting at most START_LOAD_MS) and switches to it ({@link setLocale}). When they do not load,
 * the page stays English and the promise resolves to what the page should say.
 */
export async function useLocale(locale: Locale): Promise<string | undefined> {
  asked = locale;
  try {
    await withinTime(loadLocale(locale), START_LOAD_MS);
  } catch (error) {
    return notLoaded(error);
  }
  setLocale(locale);
  return undefined;
}

/** What the page says when a language's tables did not load (in the current language). */
function notLoaded(error: unknown): string {
  console.error(error);
  const detail = error instanceof Error ? error.message : String(error);
  return t("demo.language.failed", { detail });
}

/**
 * The language menu: lists the locales in their own names. A choice loads the language's tables
 * if need be, switches to it and then calls `changed`; when they do not load, the menu goes back
 * to the current language and `failed` gets what to say.
 */
export function mountLanguageSelect(
  select: HTMLSelectElement,
  changed: (l: Locale) => void,
  failed: (message: string) => void,
): void {
  select.replaceChildren(
    ...LOCALE_CODES.map((code) => {
      const option = document.createElement("option");
      option.value = code;
      option.lang = code;
      option.textContent = LANGUAGE_NAMES[code];
      return option;
    }),
  );
  select.value = t.locale;
  select.addEventListener("change", () => {
    const locale = select.value;
    if (!isLocale(locale)) return;
    void loadLocale(locale).then(
      () => {
        // A later choice wins over one whose table arrived after it.
        if (select.value !== locale || t.locale === locale) return;
        asked = locale;
        setLocale(locale);
        changed(locale);
      },
      (error: unknown) => {
        if (select.value === locale) select.value = t.locale;
        failed(notLoaded(error));
      },
    );
  });
}
