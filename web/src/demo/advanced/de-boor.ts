/**
 * The de Boor section: step through the construction at the current parameter level by level
 * (or play it), with a readout of the level shown. The check box "de Boor construction" is the
 * layer's, in the Layers panel; a level button turns it on.
 * @module
 */

import { t } from "../../i18n/demo-translator.js";
import type { DemoApp } from "../app.js";
import { fmt, h, setDisabled } from "../panels/markup.js";
import { titledSection } from "./parts.js";

/** Time per level while the construction plays (ms). */
const LEVEL_MS = 900;

export function mountDeBoor(app: DemoApp): { element: HTMLElement; show(): void; stop(): void } {
  const { figure } = app;
  const previous = h("button", { type: "button", text: t("advanced.deBoor.previous") });
  const next = h("button", { type: "button", text: t("advanced.deBoor.next") });
  const all = h("button", { type: "button", text: t("advanced.deBoor.all") });
  const play = h("button", { type: "button", text: t("advanced.deBoor.play") });
  const readout = h("p", { class: "readout de-boor-readout", "aria-live": "polite" });
  let timer: ReturnType<typeof setInterval> | undefined;

  const degree = () => figure.curve?.degree ?? figure.spline.degree;
  const level = () => Math.min(figure.deBoorLevels, degree());
  const ensureLayer = () => {
    if (!figure.layers.deBoor) {
      figure.setLayers({ deBoor: true });
      app.syncControls();
      app.save();
    }
  };
  const setLevel = (r: number) => {
    ensureLayer();
    const clamped = Math.max(0, Math.min(degree(), r));
    // All levels is "Infinity", so that a higher degree later still shows them all.
    figure.deBoorLevels = clamped >= degree() ? Number.POSITIVE_INFINITY : clamped;
    show();
  };
  const stop = () => {
    if (timer === undefined) return;
    clearInterval(timer);
    timer = undefined;
    play.textContent = t("advanced.deBoor.play");
  };

  function show(): void {
    const curve = figure.curve;
    const p = degree();
    const r = level();
    setDisabled(previous, !curve || r === 0);
    setDisabled(next, !curve || r >= p);
    setDisabled(all, !curve || r >= p);
    setDisabled(play, !curve);
    if (!curve || curve.segmentCount === 0) {
      readout.textContent = t("advanced.noCurve");
      return;
    }
    const levels = curve.deBoorPoints(figure.curveParameter);
    const pts = levels[r].map(([x, y]) => t.pair(x, y, 1)).join(t("number.listSeparator"));
    const where = figure.layers.deBoor ? "" : ` ${t("advanced.deBoor.layerOff")}`;
    readout.textContent =
      r === p
        ? t("advanced.deBoor.done", {
            degree: String(p),
            u: fmt(figure.curveParameter, 3),
            point: pts,
          }) + where
        : t("advanced.deBoor.level", {
            level: String(r),
            degree: String(p),
            count: String(levels[r].length),
            points: pts,
          }) + where;
  }

  previous.addEventListener("click", () => {
    stop();
    setLevel(level() - 1);
  });
  next.addEventListener("click", () => {
    stop();
    setLevel(level() + 1);
  });
  all.addEventListener("click", () => {
    stop();
    setLevel(degree());
  });
  play.addEventListener("click", () => {
    if (timer !== undefined) {
      stop();
      return;
    }
    app.player.pause();
    setLevel(0);
    play.textContent = t("advanced.deBoor.stop");
    timer = setInterval(() => {
      setLevel(level() + 1);
      if (level() >= degree()) stop();
    }, LEVEL_MS);
  });

  const element = titledSection(
    "advanced.deBoor.heading",
    h("p", { class: "caption", text: t("advanced.deBoor.caption") }),
    h("div", { class: "row" }, previous, next, all, play),
    readout,
  );
  return { element, show, stop };
}
