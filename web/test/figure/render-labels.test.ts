// The label layout of renderFigure: labels that never overlap, captions that fit. With
// render-figure.test.ts and render-overlay.test.ts, the tests of the figure's renderer.
import { afterEach, beforeAll, describe, expect, it } from "vitest";
import { labelFontSize } from "../../src/figure/layers/frame.js";
import { fontSizeOf, overlapArea, textHeight, textWidth } from "../../src/figure/placement.js";
import type { RecordingContext } from "../../src/figure/recording-context.js";
import { Viewport } from "../../src/figure/viewport.js";
import { LESSON_PRESETS, SEVEN_POINTS } from "../../src/lessons/catalogue.js";
import type { WorldPoint } from "../../src/model/model.js";
import { init } from "../../src/node.js";
import { curveOf, draw, freeCurves, six, state } from "./render-helpers.js";

beforeAll(async () => {
  await init();
});

afterEach(freeCurves);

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
