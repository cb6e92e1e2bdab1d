// The shared lesson presets (web/src/lessons/catalogue.ts): used by <bspline-demo lesson> and the demo's lessons.
import { beforeAll, describe, expect, it } from "vitest";
import { ATTRIBUTE_DOCS } from "../../src/element/attribute-docs.js";
import { LESSON_PRESETS, type LessonPreset, lessonPreset } from "../../src/lessons/catalogue.js";
import { DEFAULT_LAYERS, LAYERS } from "../../src/model/model.js";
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

  it("answers to the demo's link name of Bézier vs B-spline too; the reference lists every name", () => {
    expect(lessonPreset("bezier-vs-b-spline")).toBe(LESSON_PRESETS["bezier-vs-bspline"]);
    // attributes.html and the README said "see below" and never listed them (issue 19).
    const { lesson, layers } = ATTRIBUTE_DOCS;
    for (const name of Object.keys(LESSON_PRESETS)) expect(lesson.value).toContain(`\`${name}\``);
    expect(lesson.value).toContain("`bezier-vs-b-spline`");
    for (const l of LAYERS) expect(layers.value).toContain(`\`${l.attribute}\``);
    expect(`${lesson.value} ${layers.value}`).not.toMatch(/see below/);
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
