/**
 * A figure's options, checked once at construction into the {@link FigureConfig} its parts use:
 * sizes and limits are positive, points are read with their index in any error, the locale is
 * resolved and the label defaults to the figure's name in that language.
 * @module
 */
import { resolveLocale, translator } from "../i18n/index.js";
import { DESIGN_HEIGHT, DESIGN_WIDTH } from "../model/model.js";
import { readPoints } from "./arguments.js";
import { readLimits } from "./edit-limits.js";
import type { FigureConfig } from "./hosts.js";
import { readSpline } from "./spline.js";
import type { FigureOptions } from "./types.js";

/** Checks `options` (see `FigureOptions`). @throws TypeError / RangeError naming the option. */
export function readFigureOptions(options: FigureOptions): FigureConfig {
  const locale = resolveLocale(options.locale);
  return {
    width: positiveOption(options.width, DESIGN_WIDTH, "width"),
    height: positiveOption(options.height, DESIGN_HEIGHT, "height"),
    label: options.label ?? translator(locale)("figure.label"),
    readOnly: options.readOnly === true,
    locale,
    points: options.points ? readPoints(options.points, "options.points") : [],
    closed: options.closed === true,
    layers: options.layers,
    sampleStep: options.sampleStep,
    sampleMethod: options.sampleMethod,
    spline: options.spline === undefined ? undefined : readSpline(options.spline),
    limits: readLimits(options.limits),
  };
}

function positiveOption(v: unknown, fallback: number, name: string): number {
  if (v === undefined) return fallback;
  if (typeof v !== "number" || !Number.isFinite(v) || v <= 0)
    throw new RangeError(`options.${name} must be a positive number, got ${String(v)}`);
  return v;
}
