/**
 * The documented limits, as JavaScript needs to know them before the core is loaded (to size
 * inputs in the page). The core's own are generated from the built core (scripts/core-tables.mjs),
 * so they are written once, in Rust; the core enforces them.
 * @module
 */
import { CORE_LIMITS } from "../generated/core-abi.js";

/** The largest number of control points a curve accepts (`MAX_POINT_COUNT` in the core). */
export const MAX_POINT_COUNT = CORE_LIMITS.maxPointCount;

/**
 * The most control points an interactive figure holds: the element (attribute, property, clicks)
 * and the demo (its link, saved session and imports). Figures of this size are drawn with budgets
 * and stay interactive; the library's own limit above is for curves computed, not edited.
 */
export const MAX_FIGURE_POINTS = 10_000;
