// renderFigure's overlay paths. With render-figure.test.ts and render-labels.test.ts, the
// tests of the figure's renderer.
import { afterEach, beforeAll, describe, expect, it } from "vitest";
import { overlayColor } from "../../src/figure/layers/overlay.js";
import { LIGHT_THEME } from "../../src/figure/theme.js";
import { Viewport } from "../../src/figure/viewport.js";
import { init } from "../../src/node.js";
import { draw, freeCurves, six, state } from "./render-helpers.js";

beforeAll(async () => {
  await init();
});

afterEach(freeCurves);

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
