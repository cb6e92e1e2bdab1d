import { afterEach, beforeAll, describe, expect, it } from "vitest";
import { labelFontSize } from "../../src/figure/layers/frame.js";
import { coincidentGroups } from "../../src/figure/layers/label-groups.js";
import { overlayColor } from "../../src/figure/layers/overlay.js";
import { fontSizeOf, overlapArea, textHeight, textWidth } from "../../src/figure/placement.js";
import { RecordingContext } from "../../src/figure/recording-context.js";
import { type RenderState, renderFigure } from "../../src/figure/render.js";
import { DARK_THEME, LIGHT_THEME } from "../../src/figure/theme.js";
import { Viewport } from "../../src/figure/viewport.js";
import { LESSON_PRESETS, SEVEN_POINTS } from "../../src/lessons.js";
import { DEFAULT_LAYERS, type Layers, type WorldPoint } from "../../src/model.js";
import { BSplineCurve, init } from "../../src/node.js";
import { SIX } from "./fixtures.js";

beforeAll(async () => {
  await init();
});

const six: WorldPoint[] = [...SIX];

const curves: BSplineCurve[] = [];
afterEach(() => {
  for (const c of curves.splice(0)) c.free();
});

function state(
  points: WorldPoint[],
  extra: Omit<Partial<RenderState>, "layers"> & { layers?: Partial<Layers> } = {},
): RenderState {
  const closed = extra.closed ?? false;
  let curve: BSplineCurve | undefined;
  if (points.length >= (closed ? 3 : 4)) {
    curve = new BSplineCurve(points, { closed });
    curves.push(curve);
  }
  return {
    viewport: new Viewport({ worldWidth: 640, worldHeight: 360 }),
    points,
    closed,
    curve,
    selection: null,
    parameter: 0,
    samplesPerSegment: 20,
    sampleMethod: "direct",
    ...extra,
    layers: { ...DEFAULT_LAYERS, ...extra.layers },
  };
}

function curveOf(s: RenderState): BSplineCurve {
  if (!s.curve) throw new Error("no curve");
  return s.curve;
}

function draw(s: RenderState): RecordingContext {
  const ctx = new RecordingContext();
  renderFigure(ctx, s, LIGHT_THEME);
  return ctx;
}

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

// ---------------------------------------------------------------- label layout

// The figures the lessons show (the local-control lesson's nine points, the shared seven).
const NINE: WorldPoint[] = LESSON_PRESETS["local-control"].points.map(([x, y]) => ({ x, y }));
const SEVEN: WorldPoint[] = SEVEN_POINTS.map(([x, y]) => ({ x, y }));

interface TextBox {
  text: string;
  x: number;
  y: number;
  w: number;
  h: number;
}

/** The estimated box of every text drawn, from its alignment and font (as the placer estimates it). */
function textBoxes(ctx: RecordingContext): TextBox[] {
  return ctx.ops("fillText").map((c) => {
    const text = String(c.args[0]);
    const size = fontSizeOf(c.style.font);
    const w = textWidth(text, size);
    const h = textHeight(size);
    const ax = c.args[1] as number;
    const ay = c.args[2] as number;
    const align = c.style.textAlign;
    const x = align === "center" ? ax - w / 2 : align === "right" || align === "end" ? ax - w : ax;
    const base = c.style.textBaseline;
    const y = base === "middle" ? ay - h / 2 : base === "bottom" ? ay - h : ay;
    return { text, x, y, w, h };
  });
}

function overlaps(a: TextBox, b: TextBox): boolean {
  return overlapArea(a, b) > 0.5;
}

function collisions(boxes: TextBox[], a: (t: string) => boolean, b: (t: string) => boolean) {
  const out: string[] = [];
  boxes.forEach((p, i) => {
    boxes.forEach((q, j) => {
      if (i < j && ((a(p.text) && b(q.text)) || (b(p.text) && a(q.text))) && overlaps(p, q))
        out.push(`${p.text} × ${q.text}`);
    });
  });
  return out;
}

const isPoint = (t: string) => /^P[₀-₉]/.test(t);
const isKnotOrSegment = (t: string) => /^[tQ][₀-₉]/.test(t);
const any = () => true;

describe("label layout", () => {
  const desktop = new Viewport({ worldWidth: 640, worldHeight: 360 });
  const phone = Viewport.fit(640, 360, 370);

  it("Q′ and Q″ labels never overlap each other or Q(u), for u across the curve", () => {
    for (const vp of [desktop, phone]) {
      for (let u = 0; u <= 4; u += 0.2) {
        const ctx = draw(
          state(SEVEN, {
            viewport: vp,
            parameter: u,
            layers: { derivatives: true, weights: true },
          }),
        );
        const boxes = textBoxes(ctx).filter(
          (b) => b.text.startsWith("Q′") || b.text.startsWith("Q″") || b.text === "Q(u)",
        );
        expect(boxes).toHaveLength(3);
        expect(collisions(boxes, any, any), `u = ${u.toFixed(1)}`).toEqual([]);
      }
    }
  });

  it("the weights caption covers no point label and no point's handle, also on a phone", () => {
    const isCaption = (t: string) =>
      t.startsWith("Q(u) = ") || t.startsWith("Σ") || t.startsWith("u = ");
    let drawn = 0;
    let runs = 0;
    for (const [points, vp] of [
      [NINE, phone],
      [NINE, desktop],
      [SEVEN, phone],
      [SEVEN, desktop],
      [six, phone],
      [six, desktop],
    ] as const) {
      for (const u of [0, 0.5, 1.4, 3]) {
        runs++;
        const s = state(points, { viewport: vp, parameter: u, layers: { weights: true } });
        const ctx = draw(s);
        const boxes = textBoxes(ctx);
        const rects = ctx.ops("fillRect").filter((c) => c.style.globalAlpha === 0.85);
        const where = `${points.length} points, ${vp.cssWidth} px, u = ${u}`;
        if (!boxes.some((b) => isCaption(b.text))) {
          expect(rects, where).toHaveLength(0);
          continue;
        }
        drawn++;
        expect(rects, where).toHaveLength(1);
        const [x, y, w, h] = rects[0].args as number[];
        // Inside the figure, …
        expect(x).toBeGreaterThanOrEqual(0);
        expect(y).toBeGreaterThanOrEqual(0);
        expect(x + w).toBeLessThanOrEqual(vp.cssWidth + 0.5);
        expect(y + h).toBeLessThanOrEqual(vp.cssHeight + 0.5);
        // … clear of every point's 24 px handle and of Q(u), …
        const q = curveOf(s).pointAt(u);
        for (const p of [...points, { x: q[0], y: q[1] }].map((p) => vp.toScreen(p))) {
          const inside = p.x > x - 12 && p.x < x + w + 12 && p.y > y - 12 && p.y < y + h + 12;
          expect(inside, `${where}: (${p.x.toFixed(0)}, ${p.y.toFixed(0)})`).toBe(false);
        }
        // … and of the point labels.
        expect(collisions(boxes, isCaption, isPoint)).toEqual([]);
      }
    }
    // Most figures have such a place; crowded phone figures leave the caption out.
    expect(drawn).toBeGreaterThan(runs / 2);
    const desktopNine = draw(
      state(NINE, { viewport: desktop, parameter: 0.5, layers: { weights: true } }),
    );
    expect(desktopNine.texts()).toContain("Σ wᵢ = 1.000");
  });

  it("on a narrow figure the caption splits into short lines and the font shrinks", () => {
    const ctx = draw(state(NINE, { viewport: phone, parameter: 0.5, layers: { weights: true } }));
    expect(ctx.texts()).toEqual(expect.arrayContaining(["Q(u) = Σ wᵢ Pᵢ", "Σ wᵢ = 1.000"]));
    expect(ctx.ops("fillText")[0].style.font).toMatch(/^11px/);
    expect(labelFontSize("13px system-ui", 640)).toBe(13);
  });

  it("weight labels sit beside the middle of their own line and overlap no other label", () => {
    const u = 1.25;
    const s = state(six, { parameter: u, layers: { weights: true } });
    const ctx = draw(s);
    const w = curveOf(s).weightsAt(u);
    const q = curveOf(s).pointAt(u);
    const boxes = textBoxes(ctx);
    const isWeight = (t: string) => /^\d\.\d{3}$/.test(t);
    expect(collisions(boxes, isWeight, any)).toEqual([]);
    const weightBoxes = boxes.filter((b) => isWeight(b.text));
    expect(weightBoxes.length).toBeGreaterThan(0);
    for (const b of weightBoxes) {
      // The label belongs to the line of the point with that weight: its centre is closer to
      // that line's middle than to the point itself or to Q(u).
      const j = w.weights.findIndex((x) => x.toFixed(3) === b.text);
      const p = six[w.indices[j]];
      const mid = { x: (p.x + q[0]) / 2, y: (p.y + q[1]) / 2 };
      const c = { x: b.x + b.w / 2, y: b.y + b.h / 2 };
      const len = Math.hypot(p.x - q[0], p.y - q[1]);
      expect(Math.hypot(c.x - mid.x, c.y - mid.y)).toBeLessThan(len / 2);
    }
  });

  it("a weight label with no free place is skipped, not drawn over another", () => {
    // Q(u) at u = 0 sits right next to P₁ (short line): whatever is drawn must not overlap.
    const ctx = draw(state(NINE, { viewport: phone, parameter: 0, layers: { weights: true } }));
    const boxes = textBoxes(ctx);
    const isWeight = (t: string) => /^\d\.\d{3}$/.test(t);
    expect(collisions(boxes, isWeight, any)).toEqual([]);
  });

  it("point labels never collide with knot or segment labels (skipped instead)", () => {
    for (const points of [six, NINE, SEVEN]) {
      for (const vp of [desktop, phone]) {
        for (const closed of [false, true]) {
          const ctx = draw(state(points, { viewport: vp, closed }));
          const boxes = textBoxes(ctx);
          // Every point still has its label.
          expect(boxes.filter((b) => isPoint(b.text))).toHaveLength(points.length);
          expect(collisions(boxes, isPoint, isKnotOrSegment)).toEqual([]);
          expect(collisions(boxes, isKnotOrSegment, isKnotOrSegment)).toEqual([]);
        }
      }
    }
  });

  it("with too few points, point labels keep clear of the hint at the top left", () => {
    const pts = [
      { x: 60, y: 20 },
      { x: 200, y: 24 },
    ];
    const ctx = draw(state(pts, { hint: "Add 2 more points to see the first segment Q₃" }));
    const boxes = textBoxes(ctx);
    expect(collisions(boxes, isPoint, (t) => t.startsWith("Add "))).toEqual([]);
  });

  it("point labels sit on the side away from the curve", () => {
    const s = state(NINE);
    const ctx = draw(s);
    const samples = curveOf(s).sample(24);
    for (const b of textBoxes(ctx).filter((x) => isPoint(x.text))) {
      const i = Number(b.text.slice(1).replace(/[₀-₉]/g, (d) => String(d.charCodeAt(0) - 0x2080)));
      const p = NINE[i];
      let best = { x: 0, y: 0, d: Number.POSITIVE_INFINITY };
      for (let j = 0; j < samples.length; j += 2) {
        const d = Math.hypot(samples[j] - p.x, samples[j + 1] - p.y);
        if (d < best.d) best = { x: samples[j], y: samples[j + 1], d };
      }
      const c = { x: b.x + b.w / 2, y: b.y + b.h / 2 };
      // The label centre is no closer to the nearest curve point than the control point is.
      expect(Math.hypot(c.x - best.x, c.y - best.y), b.text).toBeGreaterThan(best.d);
    }
  });
});

describe("overlay paths", () => {
  const ghost = { points: new Float64Array([100, 100, 300, 200, 500, 100]) };

  it("are drawn after the curve, dashed, in a theme colour or a given colour, with a label", () => {
    const ctx = draw(
      state(six, {
        overlay: [
          { ...ghost, dash: [6, 4], color: "--bspline-curve", label: "transformed original" },
          {
            points: new Float64Array([10, 10, 20, 20, 30, 10]),
            closed: true,
            color: "#123456",
            width: 5,
          },
        ],
      }),
    );
    const lastCurve = ctx.calls.map((c) => c.op).lastIndexOf("bezierCurveTo");
    const strokes = ctx.calls
      .map((c, i) => ({ c, i }))
      .filter(
        ({ c }) =>
          c.op === "stroke" &&
          (c.style.strokeStyle === LIGHT_THEME.curve || c.style.strokeStyle === "#123456"),
      )
      .filter(({ i }) => i > lastCurve);
    expect(strokes).toHaveLength(2);
    expect(strokes[0].c.style.dash).toEqual([6, 4]);
    expect(strokes[1].c.style.dash).toEqual([]);
    expect(strokes[0].c.style.lineWidth).toBe(2); // the default
    expect(strokes[1].c.style.lineWidth).toBe(5);
    const ghostStart = ctx.calls.findIndex(
      (c) => c.op === "moveTo" && c.args[0] === 100 && c.args[1] === 100,
    );
    expect(ghostStart).toBeGreaterThan(lastCurve);
    expect(ctx.ops("closePath").length).toBeGreaterThan(0);
    const label = ctx.ops("fillText").find((c) => c.args[0] === "transformed original");
    expect(label?.style.fillStyle).toBe(LIGHT_THEME.curve);
    expect(ctx.ops("save").length).toBe(ctx.ops("restore").length);
  });

  it("map through the viewport and resolve unknown custom properties to the accent", () => {
    const s = state(six, { overlay: [{ ...ghost, color: "--no-such-thing" }] });
    s.viewport = Viewport.fit(640, 360, 320);
    const ctx = draw(s);
    expect(ctx.calls.some((c) => c.op === "moveTo" && c.args[0] === 50 && c.args[1] === 50)).toBe(
      true,
    );
    expect(overlayColor("--no-such-thing", LIGHT_THEME)).toBe(LIGHT_THEME.accent);
    expect(overlayColor("--bspline-fig-hull", LIGHT_THEME)).toBe(LIGHT_THEME.hull);
    expect(overlayColor("--bspline-font", LIGHT_THEME)).toBe(LIGHT_THEME.accent);
    expect(overlayColor(undefined, LIGHT_THEME)).toBe(LIGHT_THEME.accent);
    expect(overlayColor(" rgb(1, 2, 3) ", LIGHT_THEME)).toBe("rgb(1, 2, 3)");
  });
});
