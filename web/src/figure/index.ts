/**
 * The shared drawing + interaction layer of bspline-lab: the {@link Figure} (used by the demo page
 * and by `<bspline-demo>`) and its pure, unit-testable pieces (viewport, renderer, drawing
 * contexts, history, hit testing, theme, labels, styles).
 *
 * All curve maths comes from `../curve.js` (BSplineCurve, sampleBezierOfPolygon); nothing here
 * evaluates a spline itself.
 * @module
 */
export type { DrawingContext } from "./context.js";
export { Figure } from "./figure.js";
export { History, type Snapshot, sameSnapshot } from "./history.js";
export {
  distanceToLineSegment,
  HIT_RADIUS,
  type Hit,
  type HitScene,
  hitRadiusFor,
  hitTest,
  nearestCurveSegment,
  nearestEdge,
  nearestPoint,
} from "./hit-test.js";
export {
  handleName,
  knotLabel,
  pointLabel,
  pointsNeededHint,
  segmentLabel,
  subscript,
} from "./labels.js";
export {
  boxAt,
  type Candidate,
  candidatesAround,
  fontSizeOf,
  LABEL_WEIGHT,
  LabelPlacer,
  overlapArea,
  type PlacedLabel,
  type Rect,
  textHeight,
  textWidth,
} from "./placement.js";
export { type RecordedCall, RecordingContext } from "./recording-context.js";
export { type Hover, type RenderState, renderFigure } from "./render.js";
export { adoptFigureStyles, FIGURE_CSS, FIGURE_STYLES } from "./styles.js";
export { escapeXml, SvgContext } from "./svg-context.js";
export {
  DARK_THEME,
  LIGHT_THEME,
  OKABE_ITO,
  readTheme,
  THEME_PROPERTIES,
  type Theme,
} from "./theme.js";
export type {
  EditDetail,
  FigureOptions,
  MessageOptions,
  OverlayPath,
  Selection,
} from "./types.js";
export { Viewport, type ViewportInit } from "./viewport.js";
