import { beforeAll, describe, expect, it } from "vitest";
import { fromPreset, LESSONS } from "../../../src/demo/page/course.js";
import { GLOSSARY_TERMS } from "../../../src/demo/panels/glossary.js";
import { LESSON_PRESETS } from "../../../src/lessons/catalogue.js";
import { LAYER_KEYS, segmentCountFor } from "../../../src/model/model.js";
import { BSplineCurve, init } from "../../../src/node.js";
import { DEMO_LOCALES } from "../../i18n/demo-tables.js";
import { expectValidCanvas } from "../../lessons/lesson-canvas.js";

beforeAll(() => init());

describe("lessons", () => {
  it("walk the notes' sections in order", () => {
    expect(LESSONS.map((l) => l.id)).toEqual([
      "draftsman",
      "segments",
      "matrix",
      "blending",
      "plotting",
      "closed",
      "interpolation",
      "properties",
      "bezier",
      "exact-circle",
    ]);
  });

  it.each(LESSONS.map((l) => [l.id, l] as const))("%s has a valid configuration", (_id, lesson) => {
    const c = lesson.config;
    expect(lesson.title.length).toBeGreaterThan(5);
    expect(lesson.html).toMatch(/<p>|<ol/);
    expect(lesson.html).not.toMatch(/<script|on\w+=/i);
    expect(Object.keys(c.layers).sort()).toEqual([...LAYER_KEYS].sort());
    expect(c.layers.weights).toBe(true);
    expect([...Object.keys(LESSON_PRESETS), "exact-circle"]).toContain(c.preset);
    const points = c.points.map((p): [number, number] => [p.x, p.y]);
    const segments = expectValidCanvas({ ...c, points }, lesson.id);
    // The uniform cubic rule, or the spans of a lesson beyond the notes (#9).
    if (c.spline) expect(segments).toBe(new Set(c.spline.knots).size - 1);
    else expect(segments).toBe(segmentCountFor(c.points.length, c.closed));
  });

  it("take their figures from the shared presets, with the lesson's own changes", () => {
    const byId = (id: string) => LESSONS.find((l) => l.id === id)?.config;
    const local = LESSON_PRESETS["local-control"];
    const draftsman = byId("draftsman");
    expect(draftsman?.points).toEqual(local.points.map(([x, y]) => ({ x, y })));
    expect(draftsman?.selection).toEqual(local.selection);
    expect(draftsman?.layers).toEqual({ ...local.layers, hulls: false, weights: true });
    // A lesson's figure is a copy: editing it leaves the preset alone.
    const copy = fromPreset("local-control");
    copy.points[0].x = -1;
    copy.points.splice(1, 1);
    expect(LESSON_PRESETS["local-control"].points[0]).toEqual([40, 250]);
    expect(LESSON_PRESETS["local-control"].points).toHaveLength(9);
    // The plotting lesson keeps the reader's sampling method, with its own δ.
    expect(byId("plotting")).toMatchObject({ sampleStep: 0.25, sampleMethod: undefined });
    expect(byId("matrix")).toMatchObject({
      selection: { kind: "segment", index: 1 },
      parameter: 1,
    });
  });

  it("the closed-curve lesson is the notes' m = 6 example: P4..P6 repeat P0..P2 and the loop closes", () => {
    const lesson = LESSONS.find((l) => l.id === "closed");
    const pts = lesson?.config.points ?? [];
    expect(pts.length).toBe(7);
    for (let j = 0; j < 3; j++) expect(pts[4 + j]).toEqual(pts[j]);
    const curve = new BSplineCurve(pts.map((p) => [p.x, p.y] as [number, number]));
    const a = curve.pointAt(0);
    const b = curve.pointAt(curve.segmentCount);
    expect(a[0]).toBeCloseTo(b[0], 9);
    expect(a[1]).toBeCloseTo(b[1], 9);
    // The variant (4 points, closed) is the same loop.
    const v = lesson?.variant?.config;
    expect(v?.closed).toBe(true);
    const loop = new BSplineCurve(
      (v?.points ?? []).map((p) => [p.x, p.y] as [number, number]),
      { closed: true },
    );
    expect(loop.segmentCount).toBe(curve.segmentCount);
    for (const u of [0, 0.5, 1.25, 2, 3.75]) {
      const p = curve.pointAt(u);
      const q = loop.pointAt(u);
      expect(p[0]).toBeCloseTo(q[0], 9);
      expect(p[1]).toBeCloseTo(q[1], 9);
    }
    loop.free();
    curve.free();
  });

  it("the interpolation lesson's curve passes through the triplicated point", () => {
    const lesson = LESSONS.find((l) => l.id === "interpolation");
    const pts = lesson?.config.points ?? [];
    const curve = new BSplineCurve(pts.map((p) => [p.x, p.y] as [number, number]));
    // P3 = P4 = P5: the knot at the start of the segment P3..P6 (k = 3) is that point.
    const q = curve.pointAt(3);
    expect(q[0]).toBeCloseTo(pts[3].x, 9);
    expect(q[1]).toBeCloseTo(pts[3].y, 9);
    curve.free();
  });

  it("point out the notes' typos where they show the formulas", () => {
    const matrix = LESSONS.find((l) => l.id === "matrix")?.html ?? "";
    expect(matrix).toMatch(/\[1 4 1 0\]/);
    expect(matrix).toMatch(/−1 4 1 0/);
    const blending = LESSONS.find((l) => l.id === "blending")?.html ?? "";
    // The formulas themselves are MathML (formulas.ts, tested in formulas.test.ts).
    expect(blending).toMatch(/data-formula="blending"/);
    expect(blending).toMatch(/data-formula="blending-printed"/);
    expect(blending).toMatch(/data-formula="blending-correct"/);
    expect(blending).toMatch(/Typo/);
  });

  it("the glossary covers the terms that differ between sources", () => {
    const terms = GLOSSARY_TERMS.map((g) => DEMO_LOCALES.en[`glossary.${g}.term`]).join(" | ");
    for (const t of ["Open", "clamped", "closed", "Knot", "Segment", "de Boor", "Uniform"]) {
      expect(terms).toContain(t);
    }
  });
});
