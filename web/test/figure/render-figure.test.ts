// renderFigure: what each layer draws, in which colours, through the viewport. With
// render-labels.test.ts and render-overlay.test.ts, the tests of the figure's renderer.
import { afterEach, beforeAll, describe, expect, it } from "vitest";
import { coincidentGroups } from "../../src/figure/layers/label-groups.js";
import { DARK_THEME, LIGHT_THEME } from "../../src/figure/theme.js";
import { Viewport } from "../../src/figure/viewport.js";
import { init } from "../../src/node.js";
import { curveOf, draw, freeCurves, six, state } from "./render-helpers.js";

beforeAll(async () => {
  await init();
});

afterEach(freeCurves);

describe("renderFigure", () => {
  it("with 6 points draws 3 bezierCurveTo for the curve and labels Q₃ Q₄ Q₅", () => {
    const s = state(six);
    const ctx = draw(s);
    const curves = ctx.ops("bezierCurveTo");
    expect(curves).toHaveLength(3);
    // The curve's Bézier points come from the library.
    const b = curveOf(s).toBezier();
    expect(curves[0].args).toEqual([b[2], b[3], b[4], b[5], b[6], b[7]]);
    expect(curves[2].args.slice(4)).toEqual([b[18], b[19]]);
    const texts = ctx.texts();
    for (const q of ["Q₃", "Q₄", "Q₅"]) expect(texts).toContain(q);
    expect(texts).not.toContain("Q₆");
    for (const p of ["P₀", "P₁", "P₂", "P₃", "P₄", "P₅"]) expect(texts).toContain(p);
    // Knots t₃…t₆ (4 knots for 3 segments).
    expect(texts.filter((t) => t.startsWith("t"))).toEqual(["t₃", "t₄", "t₅", "t₆"]);
  });

  it("colours each segment from the palette, or one colour with segmentColors off", () => {
    const ctx = draw(state(six));
    const strokes = ctx.ops("stroke").map((c) => c.style.strokeStyle);
    for (let k = 0; k < 3; k++) expect(strokes).toContain(LIGHT_THEME.palette[k]);
    const mono = draw(state(six, { layers: { segmentColors: false } }));
    expect(mono.ops("bezierCurveTo")).toHaveLength(3);
    expect(mono.ops("stroke").some((c) => c.style.strokeStyle === LIGHT_THEME.palette[1])).toBe(
      false,
    );
  });

  it("draws the control polygon dashed in the polygon colour", () => {
    const ctx = draw(state(six));
    const polygon = ctx.ops("stroke").find((c) => c.style.strokeStyle === LIGHT_THEME.polygon);
    expect(polygon?.style.dash.length).toBeGreaterThan(0);
    const withoutPolygon = draw(state(six, { layers: { polygon: false } }));
    expect(
      withoutPolygon.ops("stroke").some((c) => c.style.strokeStyle === LIGHT_THEME.polygon),
    ).toBe(false);
  });

  it("with fewer than 4 points draws points and polygon but no curve", () => {
    const three = six.slice(0, 3);
    const ctx = draw(state(three, { hint: "Add 1 more point to see the first segment Q₃" }));
    expect(ctx.ops("bezierCurveTo")).toHaveLength(0);
    expect(ctx.ops("lineTo").length).toBeGreaterThanOrEqual(2);
    expect(ctx.texts()).toContain("Add 1 more point to see the first segment Q₃");
    expect(ctx.texts().filter((t) => t.startsWith("P"))).toEqual(["P₀", "P₁", "P₂"]);
    // And with no points at all it still draws (the background).
    expect(draw(state([])).ops("fillRect")).toHaveLength(1);
  });

  it("a closed curve of n points draws n segments", () => {
    const ctx = draw(state(six.slice(0, 5), { closed: true }));
    expect(ctx.ops("bezierCurveTo")).toHaveLength(5);
    expect(ctx.texts()).toContain("Q₇");
    expect(ctx.ops("closePath").length).toBeGreaterThan(0);
  });

  it("selecting a point emphasises the segments it affects and dims the others", () => {
    const pts = [...six, { x: 620, y: 300 }, { x: 500, y: 340 }]; // 8 points, 5 segments
    const s = state(pts, { selection: { kind: "point", index: 0 } });
    const ctx = draw(s);
    const affected = curveOf(s).segmentsAffectedBy(0); // [0]
    const segmentStrokes = ctx.calls.filter(
      (c, i) => c.op === "stroke" && ctx.calls[i - 1]?.op === "bezierCurveTo",
    );
    expect(segmentStrokes).toHaveLength(5);
    segmentStrokes.forEach((c, k) => {
      if (affected.includes(k)) expect(c.style.globalAlpha).toBe(1);
      else expect(c.style.globalAlpha).toBeLessThan(1);
    });
    expect(segmentStrokes[0].style.lineWidth).toBeGreaterThan(segmentStrokes[1].style.lineWidth);
  });

  it("selecting a segment draws its convex hull from curve.segmentHull", () => {
    const mono = { segmentColors: false };
    const s = state(six, { selection: { kind: "segment", index: 1 }, layers: mono });
    const ctx = draw(s);
    const hull = curveOf(s).segmentHull(1);
    const fills = ctx.ops("fill").filter((c) => c.style.fillStyle === LIGHT_THEME.hull);
    expect(fills).toHaveLength(1);
    const first = ctx.calls.findIndex(
      (c) => c.op === "moveTo" && c.args[0] === hull[0] && c.args[1] === hull[1],
    );
    expect(first).toBeGreaterThanOrEqual(0);
    // No hulls without a selection unless the layer is on; then all of them, faintly.
    expect(
      draw(state(six, { layers: mono }))
        .ops("fill")
        .filter((c) => c.style.fillStyle === LIGHT_THEME.hull),
    ).toHaveLength(0);
    const all = draw(state(six, { layers: { hulls: true, ...mono } }))
      .ops("fill")
      .filter((c) => c.style.fillStyle === LIGHT_THEME.hull);
    expect(all).toHaveLength(3);
    expect(all[0].style.globalAlpha).toBeLessThan(0.18);
  });

  it("with segment colours each hull takes its segment's colour", () => {
    const fills = draw(state(six, { layers: { hulls: true } })).ops("fill");
    for (const k of [0, 1, 2])
      expect(
        fills.some((c) => c.style.fillStyle === LIGHT_THEME.palette[k]),
        `hull ${k}`,
      ).toBe(true);
  });

  it("layers that are not segments never share a segment's colour", () => {
    for (const theme of [LIGHT_THEME, DARK_THEME]) {
      const palette = theme.palette.map((c) => c.toLowerCase());
      for (const key of ["bezier", "derivative1", "derivative2", "comb"] as const)
        expect(palette, key).not.toContain(theme[key].toLowerCase());
    }
  });

  it("samples layer: one dot per sample at step δ, by the selected method", () => {
    const s = state(six, {
      samplesPerSegment: 20,
      sampleMethod: "forward-differences",
      layers: { samples: true, knots: false },
    });
    const base = draw(state(six, { layers: { knots: false } })).ops("arc").length;
    const ctx = draw(s);
    expect(ctx.ops("arc").length - base).toBe(3 * 20 + 1);
  });

  it("weights layer: four lines with thickness ∝ weight, the weights and Σ wᵢ = 1.000", () => {
    const s = state(six, { parameter: 1.25, layers: { weights: true } });
    const ctx = draw(s);
    const w = curveOf(s).weightsAt(1.25);
    const texts = ctx.texts();
    expect(texts).toContain("Σ wᵢ = 1.000");
    for (const weight of w.weights) expect(texts).toContain(weight.toFixed(3));
    const accentStrokes = ctx
      .ops("stroke")
      .filter((c) => c.style.strokeStyle === LIGHT_THEME.point);
    expect(accentStrokes).toHaveLength(4);
    const widths = accentStrokes.map((c) => c.style.lineWidth);
    const order = (xs: number[]) => xs.map((_, i) => i).sort((a, b) => xs[a] - xs[b]);
    expect(order(widths)).toEqual(order([...w.weights]));
    expect(texts).toContain("Q(u)");
  });

  it("derivatives layer: arrows for Q′ and Q″ at u, scaled by ⅓", () => {
    const u = 1.5;
    const s = state(six, { parameter: u, layers: { derivatives: true } });
    const ctx = draw(s);
    expect(ctx.texts()).toEqual(expect.arrayContaining(["Q′(u) × ⅓", "Q″(u) × ⅓"]));
    const q = curveOf(s).pointAt(u);
    const d1 = curveOf(s).derivativeAt(u, 1);
    const tip = ctx.calls.find(
      (c) =>
        c.op === "lineTo" &&
        Math.abs((c.args[0] as number) - (q[0] + d1[0] / 3)) < 1e-9 &&
        Math.abs((c.args[1] as number) - (q[1] + d1[1] / 3)) < 1e-9,
    );
    expect(tip).toBeDefined();
  });

  it("comb layer: one tooth per comb sample plus the envelope", () => {
    const ctx = draw(state(six, { layers: { comb: true } }));
    const combStrokes = ctx.ops("stroke").filter((c) => c.style.strokeStyle === LIGHT_THEME.comb);
    expect(combStrokes).toHaveLength(2);
    // 3 segments × 16 + 1 teeth (moveTo + lineTo each), envelope through 49 tips.
    const withoutComb = draw(state(six));
    expect(ctx.ops("lineTo").length - withoutComb.ops("lineTo").length).toBe(49 + 48);
  });

  it("Bézier points layer: 3 × segments + 1 squares", () => {
    const ctx = draw(state(six, { layers: { bezierPoints: true } }));
    expect(ctx.ops("rect")).toHaveLength(10);
  });

  it("Bézier curve layer: a dashed polyline of sampleBezierOfPolygon", () => {
    const ctx = draw(state(six, { layers: { bezierCurve: true } }));
    const stroke = ctx.ops("stroke").find((c) => c.style.strokeStyle === LIGHT_THEME.bezier);
    expect(stroke?.style.dash.length).toBeGreaterThan(0);
  });

  it("maps world to screen through the viewport (half size)", () => {
    const s = state(six);
    s.viewport = Viewport.fit(640, 360, 320);
    const ctx = draw(s);
    const full = draw(state(six));
    const a = ctx.ops("bezierCurveTo")[0].args as number[];
    const b = full.ops("bezierCurveTo")[0].args as number[];
    a.forEach((v, i) => {
      expect(v).toBeCloseTo(b[i] / 2, 10);
    });
    expect(ctx.ops("fillRect")[0].args).toEqual([0, 0, 320, 180]);
  });

  it("an insertion ghost is drawn at the hovered polygon point", () => {
    const ctx = draw(state(six, { hover: { kind: "insert", at: { x: 80, y: 180 }, index: 1 } }));
    expect(
      ctx.ops("arc").some((c) => c.args[0] === 80 && c.args[1] === 180 && c.args[2] === 7),
    ).toBe(true);
  });

  it("coincident (triplicated) points share one label", () => {
    const pts = [six[0], six[1], six[1], six[1], six[2]];
    expect(coincidentGroups(pts)).toEqual([[0], [1, 2, 3], [4]]);
    expect(draw(state(pts)).texts()).toContain("P₁ = P₂ = P₃");
  });

  it("balances save/restore", () => {
    const ctx = draw(
      state(six, { layers: { weights: true, derivatives: true, comb: true, hulls: true } }),
    );
    expect(ctx.ops("save").length).toBe(ctx.ops("restore").length);
  });
});
