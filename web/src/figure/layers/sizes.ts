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
  /** No tooth longer than this (world units). */
  combMaxTooth: 150,
  combSamplesPerSegment: 16,
  bezierCurveSamples: 200,
  /** Samples per knot span of a general curve (drawn as a polyline). */
  generalSamplesPerSpan: 32,
  /** The de Boor construction: radius of its intermediate points. */
  deBoorPointRadius: 3.5,
  dimAlpha: 0.25,
});
