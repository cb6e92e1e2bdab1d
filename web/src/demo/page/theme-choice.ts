/** Light / dark / auto theme of the demo page: `html[data-theme]`, remembered in localStorage. @module */

export type ThemeChoice = "auto" | "light" | "dark";
export const THEME_KEY = "bspline-lab:theme";

export function readThemeChoice(storage: Pick<Storage, "getItem"> | undefined): ThemeChoice {
  try {
    const v = storage?.getItem(THEME_KEY);
    return v === "light" || v === "dark" ? v : "auto";
  } catch {
    return "auto";
  }
}

export function applyTheme(
  choice: ThemeChoice,
  root: HTMLElement = document.documentElement,
): void {
  if (choice === "auto") delete root.dataset.theme;
  else root.dataset.theme = choice;
}

/** Whether the page is dark right now (the choice, or the system's preference for "auto"). */
export function isDark(root: HTMLElement = document.documentElement): boolean {
  const t = root.dataset.theme;
  if (t === "dark") return true;
  if (t === "light") return false;
  return globalThis.matchMedia?.("(prefers-color-scheme: dark)").matches ?? false;
}

/** The theme chooser: applies and remembers the choice; `redraw` repaints what reads colours. */
export function mountThemeSelect(
  select: HTMLSelectElement,
  storage: Storage | undefined,
  redraw: () => void,
): void {
  const choice = readThemeChoice(storage);
  applyTheme(choice);
  select.value = choice;
  select.addEventListener("change", () => {
    const next = select.value as ThemeChoice;
    applyTheme(next);
    try {
      storage?.setItem(THEME_KEY, next);
    } catch {
      /* ignore */
    }
    redraw();
  });
  globalThis.matchMedia?.("(prefers-color-scheme: dark)").addEventListener("change", redraw);
}
