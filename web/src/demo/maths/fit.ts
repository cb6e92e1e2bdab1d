/**
 * Points never get lost out of view: "Fit to view" (the toolbar), and fitting by itself after an
 * import or an affine map that leaves the view, with a warning when imported coordinates are far
 * outside the figure. The window is the figure's (`Figure.fitToView`); this module words it.
 * @module
 */
import type { Figure } from "../../figure/index.js";
import { t } from "../../i18n/demo-translator.js";
import type { WorldPoint } from "../../model/model.js";
import { fmt } from "../panels/markup.js";

/** Coordinates more than this many design sizes outside the figure are "far outside". */
export const FAR_OUTSIDE = 2;

/** The point farthest outside the design area, if it is far outside (see {@link FAR_OUTSIDE}). */
export function farOutside(
  points: readonly WorldPoint[],
  width: number,
  height: number,
): WorldPoint | undefined {
  let worst: WorldPoint | undefined;
  let worstBy = 0;
  for (const p of points) {
    const by = Math.max(
      -p.x / width,
      (p.x - width) / width,
      -p.y / height,
      (p.y - height) / height,
    );
    if (by > FAR_OUTSIDE && by > worstBy) {
      worst = p;
      worstBy = by;
    }
  }
  return worst;
}

/** "Fit to view" by the reader: what the view shows now. */
export function fitByHand(figure: Figure): string {
  figure.fitToView();
  const w = figure.viewWindow;
  return w.x === 0 && w.y === 0 && w.width === figure.width
    ? t("view.design")
    : t("view.all", { count: figure.points.length });
}

/**
 * After an import, an affine map or the interpolation's control points taken as the figure's
 * ("control-points"): fits the view if points left it and says so ("" when nothing was out of
 * view); `imported` (true, or "import") adds the far-outside warning.
 */
export function fitAfter(figure: Figure, imported: boolean | "control-points"): string {
  if (figure.pointsOutOfView === 0) return "";
  figure.fitToView();
  const far =
    imported === true ? farOutside(figure.points, figure.width, figure.height) : undefined;
  if (far)
    return t("view.far", {
      where: `(${fmt(far.x, 0)}, ${fmt(far.y, 0)})`,
      size: `${figure.width} × ${figure.height}`,
    });
  if (imported === "control-points") return t("view.controlPointsFitted");
  return t(imported ? "view.importFitted" : "view.affineFitted");
}
