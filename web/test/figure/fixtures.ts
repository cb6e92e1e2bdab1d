/** Small figures shared by the figure tests. */
import type { WorldPoint } from "../../src/model/model.js";

/** Six points in a zigzag: three segments Q₃…Q₅ of an open curve. */
export const SIX: readonly WorldPoint[] = Object.freeze([
  { x: 40, y: 300 },
  { x: 120, y: 60 },
  { x: 240, y: 300 },
  { x: 360, y: 60 },
  { x: 480, y: 300 },
  { x: 600, y: 60 },
]);
