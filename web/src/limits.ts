/**
 * The documented limits, as JavaScript needs to know them before the core is loaded (to size
 * inputs in the page). The core enforces them; a unit test checks that both agree.
 * @module
 */

/** The largest number of control points a curve accepts (`MAX_POINT_COUNT` in the core). */
export const MAX_POINT_COUNT = 1_000_000;
