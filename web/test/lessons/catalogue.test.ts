// The shared lesson presets (web/src/lessons/catalogue.ts): used by <bspline-demo lesson> and the demo's lessons.
import { beforeAll, describe, expect, it } from "vitest";
import { LESSON_PRESETS, type LessonPreset, lessonPreset } from "../../src/lessons/catalogue.js";
import { DEFAULT_LAYERS } from "../../src/model/model.js";
import { init } from "../../src/node.js";
import { expectValidCanvas } from "./lesson-canvas.js";

beforeAll(() => init());

describe("lesson presets", () => {
  it("keep every lesson name of the element", () => {
    for (const name of [
      "local-control",
      "convex-hull",
      "closed-m6",
      "triplicate",
      "smoothness",
      "bezier-vs-bspline",
      "forward-differences",
      "blending",
    ]) {
      expect(lessonPreset(name), name).toBe(LESSON_PRESETS[name as keyof typeof LESSON_PRESETS]);
    }
    for (const name of ["constructor", "__proto__", "toString"]) {
      expect(lessonPreset(name)).toBeUndefined();
    }
  });

  it.each(Object.entries<LessonPreset>(LESSON_PRESETS))(
    "%s makes a curve in the design size",
    (name, p) => {
      expect(Object.keys(p.layers).sort()).toEqual(Object.keys(DEFAULT_LAYERS).sort());
      expect(p.caption.length).toBeGreaterThan(10);
      expectValidCanvas(p, name);
    },
  );
});
