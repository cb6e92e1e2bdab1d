// The curvature comb in the CAD convention: teeth on the side away from the centre of
// curvature, one scale for the whole comb, no two neighbouring teeth crossing, and an envelope
// without jumps at the C² joins.
import { afterEach, beforeAll, describe, expect, it } from "vitest";
import { mulberry32 } from "../../../tests/reference.js";
import { combScale, neighbouringTeethCross, segmentsCross } from "../../src/figure/layers/comb.js";
import { RENDER_SIZES } from "../../src/figure/layers/sizes.js";
import { RecordingContext } from "../../src/figure/recording-context.js";
import { renderFigure } from "../../src/figure/render.js";
import { LIGHT_THEME } from "../../src/figure/theme.js";
import { Viewport } from "../../src/figure/viewport.js";
import { LESSON_PRESETS } from "../../src/lessons/catalogue.js";
import { DEFAULT_LAYERS, type WorldPoint } from "../../src/model/model.js";
import { BSplineCurve, init } from "../../src/node.js";

beforeAll(() => init());
const curves: BSplineCurve[] = [];
afterEach(() => {
  for (const c of curves.splice(0)) c.free();
});

const curveOf = (points: [number, number][], closed = false) => {
  const c = new BSplineCurve(points, { closed });
  curves.push(c);
  return c;
};

/** The comb's teeth as drawn: the [x0, y0, x1, y1] of each moveTo/lineTo pair of the tooth stroke. */
function drawnTeeth(points: [number, number][], closed = false): number[][] {
  const curve = curveOf(points, closed);
  const ctx = new RecordingContext();
  renderFigure(
    ctx,
    {
      viewport: new Viewport({ worldWidth: 640, worldHeight: 360 }),
      points: points.map(([x, y]) => ({ x, y }) as WorldPoint),
      closed,
      curve,
      layers: { ...DEFAULT_LAYERS, comb: true, labels: false },
      selection: null,
      parameter: 0,
      samplesPerSegment: 20,
      sampleMethod: "direct",
    },
    LIGHT_THEME,
  );
  let path: number[][] = [];
  let teeth: number[][] = [];
  for (const c of ctx.calls) {
    if (c.op === "beginPath") path = [];
    else if (c.op === "moveTo") path.push([...(c.args as number[])]);
    else if (c.op === "lineTo") path[path.length - 1]?.push(...(c.args as number[]));
    else if (
      c.op === "stroke" &&
      c.style.strokeStyle === LIGHT_THEME.comb &&
      c.style.lineWidth === 1
    )
      teeth = path;
  }
  return teeth;
}

const SQUARE: [number, number][] = [
  [200, 80],
  [440, 80],
  [440, 300],
  [200, 300],
];

describe("curvature comb", () => {
  it("puts the teeth on the outside of every bend (away from the centre of curvature)", () => {
    const teeth = drawnTeeth(SQUARE, true);
    expect(teeth.length).toBe(4 * RENDER_SIZES.combSamplesPerSegment + 1);
    const centre = { x: 320, y: 190 };
    for (const [x0, y0, x1, y1] of teeth) {
      if (Math.hypot(x1 - x0, y1 - y0) < 1e-9) continue;
      expect(Math.hypot(x1 - centre.x, y1 - centre.y)).toBeGreaterThan(
        Math.hypot(x0 - centre.x, y0 - centre.y),
      );
    }
  });

  it("never lets two neighbouring teeth cross, on random and on sharp curves", () => {
    const random = mulberry32(11);
    for (let trial = 0; trial < 40; trial++) {
      const n = 4 + Math.floor(random() * 6);
      const pts = Array.from(
        { length: n },
        () => [20 + random() * 600, 20 + random() * 320] as [number, number],
      );
      const curve = curveOf(pts, trial % 2 === 0);
      const unit = curve.curvatureComb(RENDER_SIZES.combSamplesPerSegment, -1);
      const scale = combScale(unit, RENDER_SIZES.combTooth, RENDER_SIZES.combMaxTooth);
      expect(neighbouringTeethCross(unit, scale), JSON.stringify(pts)).toBe(false);
      // Proportional: no tooth longer than the cap.
      for (let j = 0; j < unit.length; j += 4) {
        const length = scale * Math.hypot(unit[j + 2] - unit[j], unit[j + 3] - unit[j + 1]);
        expect(length).toBeLessThanOrEqual(RENDER_SIZES.combMaxTooth + 1e-9);
      }
    }
  });

  it("has an envelope without jumps at the knots (C²: κ is continuous)", () => {
    const pts = LESSON_PRESETS["convex-hull"].points.map(([x, y]) => [x, y] as [number, number]);
    const teeth = drawnTeeth(pts);
    const per = RENDER_SIZES.combSamplesPerSegment;
    const tipStep = (j: number) =>
      Math.hypot(teeth[j + 1][2] - teeth[j][2], teeth[j + 1][3] - teeth[j][3]);
    const lengths = teeth.map(([x0, y0, x1, y1]) => Math.hypot(x1 - x0, y1 - y0));
    for (let knot = per; knot < teeth.length - 1; knot += per) {
      // The tooth at the knot is the mean of its neighbours, to first order.
      const mid = (lengths[knot - 1] + lengths[knot + 1]) / 2;
      expect(Math.abs(lengths[knot] - mid)).toBeLessThan(0.2 * Math.max(mid, 1) + 1);
      // The envelope's steps on both sides of the knot are alike.
      const before = tipStep(knot - 1);
      const after = tipStep(knot);
      expect(Math.max(before, after) / Math.max(Math.min(before, after), 1e-9)).toBeLessThan(2);
    }
  });

  it("draws no teeth for a straight curve", () => {
    const line: [number, number][] = [
      [0, 0],
      [100, 100],
      [200, 200],
      [300, 300],
    ];
    expect(combScale(curveOf(line).curvatureComb(8, -1), 40, 150)).toBe(0);
    expect(drawnTeeth(line)).toEqual([]);
  });

  it("segmentsCross: crossing, touching and apart", () => {
    expect(segmentsCross([0, 0], [2, 2], [0, 2], [2, 0])).toBe(true);
    expect(segmentsCross([0, 0], [1, 1], [1, 1], [2, 0])).toBe(true);
    expect(segmentsCross([0, 0], [1, 0], [0, 1], [1, 1])).toBe(false);
    expect(segmentsCross([0, 0], [1, 0], [2, 0], [3, 0])).toBe(false);
  });
});
