/**
 * Sizes of everything the renderer draws, in CSS px unless a comment says world units.
 * @module
 */

/** Sizes in CSS px. */
export const RENDER_SIZES = Object.freeze({
  pointRadius: 5,
  selectedRing: 9,
  knotRadius: 3,
  sampleRadius: 2,
  /** The samples joined by lines (the brute-force polyline). */
  polylineWidth: 1.5,
  curveWidth: 2.5,
  highlightWidth: 4.5,
  polygonDash: [6, 4] as readonly number[],
  bezierDash: [8, 5] as readonly number[],
  bezierPointSize: 6,
  labelOffset: 14,
  /** Gap between a label's box and what it labels (segment labels). */
  labelGap: 5,
  /** Curve samples per segment that labels keep clear of. */
  labelCurveSamples: 12,
  /** Figures narrower than this (CSS px) use a smaller label font (×0.85, at least 10 px). */
  compactWidth: 480,
  overlayWidth: 2,
  /** The weights caption keeps this far (CSS px) from every point: half a point's 24 px handle. */
  captionClearance: 12,
  /** Derivative arrows are drawn at this fraction of Q′, Q″ (world units per unit u). */
  derivativeScale: 1 / 3,
  /** Curvature-comb teeth: the 90th percentile of |κ| gets this length (world units). */
  combTooth: 40,
  /** No tooth longer than this (world units): the whole comb is scaled down to fit, never cut. */
  combMaxTooth: 150,
  combSamplesPerSegment: 16,
  bezierCurveSamples: 200,
  /** Samples per knot span of a general curve (drawn as a polyline), at most (see
   * `RENDER_BUDGET.generalSamples`). */
  generalSamplesPerSpan: 32,
  /** … and at least, however many spans. */
  generalMinSamplesPerSpan: 4,
  /** The de Boor construction: radius of its intermediate points. */
  deBoorPointRadius: 3.5,
  /** Segments the selection does not emphasise: faded, but legible on both backgrounds. */
  dimAlpha: 0.45,
  /** Convex hulls: fill and outline opacity, strong (selected) and faint (all hulls). */
  hullFill: 0.18,
  hullFaintFill: 0.1,
  hullFaintStroke: 0.5,
});

/**
 * The most a layer draws. Beyond it the layer draws a summary instead and says so in the figure
 * (see `Frame.note`), so that a big figure stays interactive instead of freezing the page.
 */
export const RENDER_BUDGET = Object.freeze({
  /** Point, segment and knot labels need about this much canvas area (CSS px²) per point. */
  labelAreaPerPoint: 1500,
  /** The Bézier curve of the whole polygon (degree n − 1, O(n²) work per sample). */
  bezierPolygonPoints: 200,
  /** Sample dots. */
  samples: 50_000,
  /**
   * A general curve's samples in all (#20: 32 a span, 320,000 samples of degree 7 at 10,000
   * points): fewer per span beyond 2,000 spans, down to `RENDER_SIZES.generalMinSamplesPerSpan`.
   */
  generalSamples: 64_000,
  /** Convex hulls (translucent polygons). */
  hulls: 2_000,
  /** Segments whose Bézier control points are drawn. */
  bezierPointSegments: 2_000,
  /** Curvature-comb teeth. */
  combTeeth: 80_000,
  /**
   * Curvature-comb teeth drawn: beyond this, every k-th tooth (the envelope through their tips),
   * so that a comb denser than the pixels costs no raster time for lines no one can tell apart.
   */
  combDrawnTeeth: 2_000,
  /**
   * Polygons longer than this on screen (CSS px) are drawn, with the curve, as solid 1-px lines:
   * wider and dashed lines cost time in proportion to their length (seconds for 10⁶ px).
   */
  wideLineLength: 20_000,
});

/** A count for a note: 10000 → "10,000". */
export function count(n: number): string {
  return n.toLocaleString("en-US");
}
