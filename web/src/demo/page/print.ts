/**
 * Printing the demo: the print stylesheet (demo-modes.css, `@media print`) keeps the figure, the lesson
 * and the panels that explain it; here the page switches to the light theme while it prints and
 * draws the figure and the plots at once (a printout is paper: light, and drawn before the
 * browser lays out the pages). Two signals, because browsers differ: `beforeprint`/`afterprint`
 * and the `print` media query (what print emulation in tests changes). On paper the figure is
 * its vector copy (`Figure.setPrinting`), sharp at any resolution.
 * @module
 */
import type { DemoApp } from "../app.js";
import { storage } from "./persistence.js";
import { applyTheme, readThemeChoice } from "./theme-choice.js";

export function mountPrint(app: DemoApp, redrawPanels: () => void): void {
  const root = document.documentElement;
  let printing = false;
  const redraw = () => {
    app.figure.refreshTheme();
    app.figure.setPrinting(printing);
    app.showParameter();
    redrawPanels();
  };
  const begin = () => {
    if (printing) return;
    printing = true;
    root.dataset.printing = "";
    applyTheme("light");
    redraw();
  };
  const end = () => {
    if (!printing) return;
    printing = false;
    delete root.dataset.printing;
    applyTheme(readThemeChoice(storage()));
    redraw();
  };
  addEventListener("beforeprint", begin);
  addEventListener("afterprint", end);
  const media = matchMedia("print");
  media.addEventListener("change", (e) => (e.matches ? begin() : end()));
  if (media.matches) begin();
}
