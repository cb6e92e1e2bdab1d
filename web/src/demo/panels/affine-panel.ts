/**
 * Affine invariance: transform the control points, build the curve of the transformed points (wasm)
 * and compare it with the transformed samples of the original curve (a dashed ghost). The maximum
 * deviation is rounding noise. While the map is not the identity the demo previews both on the main
 * figure ({@link affineOverlay}); "Apply" hands the map to the figure (one undoable edit).
 * @module
 */

import type { Figure, OverlayPath } from "../../figure/index.js";
import { t } from "../../i18n/demo-translator.js";
import { BSplineCurve } from "../../index.js";
import { type Affine, minimumPoints, type WorldPoint } from "../../model/model.js";
import {
  type AffineControls,
  applyAffineFlat,
  composeAffine,
  isIdentity,
  maxDeviation,
  NEUTRAL_CONTROLS,
} from "../maths/affine.js";
import { fitAfter } from "../maths/fit.js";
import { byId, fmtSmall, setDisabled } from "./markup.js";

export const AFFINE_SAMPLES_PER_SEGMENT = 16;

export interface AffineComparison {
  matrix: Affine;
  /** Control points after the map, interleaved. */
  transformedPoints: Float64Array;
  /** Samples of the curve of the transformed points. */
  curveOfTransformed: Float64Array;
  /** The original curve's samples, transformed. */
  transformedCurve: Float64Array;
  original: Float64Array;
  deviation: number;
}

export function centroid(points: readonly WorldPoint[]): WorldPoint {
  if (points.length === 0) return { x: 0, y: 0 };
  let x = 0;
  let y = 0;
  for (const p of points) {
    x += p.x;
    y += p.y;
  }
  return { x: x / points.length, y: y / points.length };
}

/** Needs the wasm core. Returns undefined when there are too few points for a curve. */
export function compareAffine(
  points: readonly WorldPoint[],
  closed: boolean,
  controls: AffineControls,
): AffineComparison | undefined {
  if (points.length < minimumPoints(closed)) return undefined;
  const matrix = composeAffine(controls, centroid(points));
  const flat = new Float64Array(points.flatMap((p) => [p.x, p.y]));
  const transformedPoints = applyAffineFlat(matrix, flat);
  const a = new BSplineCurve(flat, { closed });
  const b = new BSplineCurve(transformedPoints, { closed });
  try {
    const original = a.sample(AFFINE_SAMPLES_PER_SEGMENT);
    const transformedCurve = applyAffineFlat(matrix, original);
    const curveOfTransformed = b.sample(AFFINE_SAMPLES_PER_SEGMENT);
    return {
      matrix,
      transformedPoints,
      curveOfTransformed,
      transformedCurve,
      original,
      deviation: maxDeviation(curveOfTransformed, transformedCurve),
    };
  } finally {
    a.free();
    b.free();
  }
}

/**
 * The preview drawn on the main figure while the affine controls are not the identity (with
 * `Figure.setOverlay`): the transformed control polygon (thin), the curve of the transformed points
 * (wide, translucent-looking hull colour) and, dashed on top of it, the original curve's samples
 * transformed. Where the two agree the dashes run along the middle of the wide line.
 */
export function affineOverlay(cmp: AffineComparison, closed: boolean): OverlayPath[] {
  return [
    { points: cmp.transformedPoints, closed, color: "--bspline-polygon", width: 1 },
    { points: cmp.curveOfTransformed, color: "--bspline-hull", width: 6 },
    {
      points: cmp.transformedCurve,
      color: "--bspline-accent",
      width: 2,
      dash: [6, 5],
      label: t("demo.affine.overlay"),
    },
  ];
}

const SLIDERS = {
  rotate: "affine-rotate",
  scaleX: "affine-sx",
  scaleY: "affine-sy",
  shear: "affine-shear",
} as const satisfies Record<keyof AffineControls, string>;

/**
 * The affine panel: sliders for rotation, scale and shear about the centroid; while they are
 * not the identity the figure previews the map; Apply hands it to the figure (one undo step);
 * Reset or Escape cancels the preview.
 */
export function mountAffinePanel(
  figure: Figure,
  overlay: { set(paths: OverlayPath[] | null): void } = { set: (p) => figure.setOverlay(p) },
): { refresh(): void; reset(): void } {
  const keys = Object.keys(SLIDERS) as (keyof AffineControls)[];
  const inputs = keys.map((k) => byId<HTMLInputElement>(SLIDERS[k]));
  const outputs = keys.map((k) => byId(`${SLIDERS[k]}-out`));
  const deviation = byId("affine-deviation");
  const panel = byId("affine-heading").closest("section") as HTMLElement;
  const apply = byId<HTMLButtonElement>("affine-apply");
  const reset = byId<HTMLButtonElement>("affine-reset");
  const controls = (): AffineControls =>
    Object.fromEntries(
      keys.map((k, j) => [k, Number(inputs[j].value)]),
    ) as unknown as AffineControls;

  const refresh = () => {
    const c = controls();
    keys.forEach((k, j) => {
      outputs[j].textContent = t.short(c[k]);
    });
    const identity = isIdentity(c);
    const cmp = compareAffine(figure.points, figure.closed, c);
    // Preview on the figure itself while the map is not the identity.
    overlay.set(cmp && !identity ? affineOverlay(cmp, figure.closed) : null);
    panel.classList.toggle("previewing", Boolean(cmp && !identity));
    deviation.textContent = !cmp
      ? t("demo.affine.noCurve")
      : identity
        ? t("demo.affine.idle")
        : t("demo.affine.preview", { d: fmtSmall(cmp.deviation) });
    setDisabled(apply, !cmp || identity);
    setDisabled(reset, identity);
  };
  const toNeutral = () => {
    keys.forEach((k, j) => {
      inputs[j].value = String(NEUTRAL_CONTROLS[k]);
    });
    refresh();
  };
  for (const input of inputs) input.addEventListener("input", refresh);
  reset.addEventListener("click", () => {
    // Keep the keyboard in the panel: the button disables itself.
    toNeutral();
    inputs[0].focus();
  });
  apply.addEventListener("click", () => {
    const cmp = compareAffine(figure.points, figure.closed, controls());
    if (!cmp) return;
    // Neutral controls first, so that the edit's refresh draws no stale preview.
    toNeutral();
    figure.transformPoints(cmp.matrix); // one edit: one undo step
    const fitted = fitAfter(figure, false);
    if (fitted) deviation.textContent = fitted;
    inputs[0].focus();
  });
  panel.addEventListener("keydown", (e) => {
    if (e.key === "Escape" && !isIdentity(controls())) {
      e.preventDefault();
      toNeutral();
    }
  });
  // Another lesson opened: no preview of a map chosen for the last one.
  return { refresh, reset: toNeutral };
}
