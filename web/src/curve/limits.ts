/**
 * The documented limits, as JavaScript needs to know them before the core is loaded (to size
 * inputs in the page). The core enforces them; a unit test checks that both agree.
 * @module
 */

/** The largest number of control points a curve accepts (`MAX_POINT_COUNT` in the core). */
export const MAX_POINT_COUNT = 1_000_000;

/**
 * The most control points an interactive figure holds: the element (attribute, property, clicks)
 * and the demo (its link, saved session and imports). Figures of this size are drawn with budgets
 * and stay interactive; the library's own limit above is for curves computed, not edited.
 */
export const MAX_FIGURE_POINTS = 10_000;
