/**
 * The German strings (complete: every key of `en.ts`).
 * @module
 */
import type { StringKey } from "./en.js";

export const de: Readonly<Record<StringKey, string>> = {
  "language.name": "Deutsch",
  // ── #9 advanced mode: the figure's words for general curves ──────────────────
  "advanced.figure.dataHandle": "Datenpunkt D{index} bei ({x}, {y})",
  "advanced.figure.describe":
    "Offener B-Spline vom Grad {degree}: {points} Kontrollpunkte, {spans} Intervalle",
  "advanced.figure.describeClosed":
    "Geschlossener B-Spline vom Grad {degree}: {points} Kontrollpunkte, {spans} Intervalle",
  "advanced.figure.describeRational":
    "Offener rationaler B-Spline (NURBS) vom Grad {degree}: {points} Kontrollpunkte, {spans} Intervalle",
  "advanced.figure.describeRationalClosed":
    "Geschlossener rationaler B-Spline (NURBS) vom Grad {degree}: {points} Kontrollpunkte, {spans} Intervalle",
  "advanced.figure.describeInterpolation":
    "Uniformer kubischer B-Spline durch {points} Datenpunkte: {spans} Segmente",
  "advanced.figure.describeInterpolationClosed":
    "Geschlossener uniformer kubischer B-Spline durch {points} Datenpunkte: {spans} Segmente",
  "advanced.figure.dataSelected":
    "{point} ausgewählt: Die Kurve geht durch ihn; wer ihn verschiebt, verschiebt jeden Kontrollpunkt.",
  "advanced.figure.pointShapes": "{point} ausgewählt: Er formt {spans}.",
  "advanced.figure.pointSelected": "{point} ausgewählt.",
  "advanced.figure.spanSelected":
    "{span} ausgewählt: bestimmt durch {points}, innerhalb ihrer konvexen Hülle.",
};
