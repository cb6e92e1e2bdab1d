/**
 * The panels of #11 explain the notes' uniform cubic curve; with #9's advanced mode the figure
 * may show another (whose uniform-only members throw). They read the curve through here.
 * @module
 */
import type { BSplineCurve } from "../../curve/bspline-curve.js";
import { isGeneralCurve } from "../../figure/spline.js";

/** The figure's curve if it is the notes' uniform cubic one, else undefined. */
export function uniformCurve(figure: {
  readonly curve: BSplineCurve | undefined;
}): BSplineCurve | undefined {
  const curve = figure.curve;
  return curve && !isGeneralCurve(curve) ? curve : undefined;
}
