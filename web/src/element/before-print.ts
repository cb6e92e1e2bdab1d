/**
 * Printing a page of `<bspline-demo>` figures: figures are lazy (the core loads near the
 * viewport), so before printing every figure is told to draw, also those below the fold. Two
 * signals, because browsers differ in which they send: `beforeprint` / `afterprint`, and a change
 * of `matchMedia("print")` (also what print emulation in tests sends). One set of listeners
 * serves every figure of the page.
 * @module
 */

const listeners = new Map<Element, (printing: boolean) => void>();
let printing = false;
let installed = false;

function announce(now: boolean): void {
  if (now === printing) return;
  printing = now;
  for (const callback of listeners.values()) callback(now);
}

function install(view: Window): void {
  if (installed) return;
  installed = true;
  view.addEventListener("beforeprint", () => announce(true));
  view.addEventListener("afterprint", () => announce(false));
  const media = view.matchMedia?.("print");
  media?.addEventListener("change", (e) => announce(e.matches));
}

/** Calls `changed(true)` when printing starts and `changed(false)` when it ends. */
export function observePrint(el: Element, changed: (printing: boolean) => void): void {
  listeners.set(el, changed);
  const view = el.ownerDocument.defaultView;
  if (view) install(view);
  if (printing || view?.matchMedia?.("print")?.matches) changed(true);
}

export function unobservePrint(el: Element): void {
  listeners.delete(el);
}

/** Whether the page is being printed. */
export function isPrinting(): boolean {
  return printing;
}
