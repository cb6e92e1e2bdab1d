import { describe, expect, it } from "vitest";
import {
  DEFAULT_STATE,
  decodeState,
  defaultState,
  encodeState,
} from "../../../src/demo/page/state.js";
import { LAYER_KEYS } from "../../../src/model/model.js";

describe("URL state", () => {
  it("round-trips points and every setting", () => {
    const s = defaultState();
    s.points = [
      { x: 1.25, y: -3 },
      { x: 600.5, y: 359.9 },
      { x: 0, y: 0 },
    ];
    s.closed = true;
    s.layers = { ...s.layers, samples: true, comb: true, polygon: false };
    s.sampleStep = 0.1;
    s.sampleMethod = "forward-differences";
    s.speed = 1.5;
    s.parameter = 2.125;
    s.lesson = 4;
    const back = decodeState(`#${encodeState(s)}`);
    expect(back.points).toEqual([
      { x: 1.3, y: -3 },
      { x: 600.5, y: 359.9 },
      { x: 0, y: 0 },
    ]);
    expect(back.closed).toBe(true);
    expect(back.layers).toEqual(s.layers);
    expect(back.sampleStep).toBe(0.1);
    expect(back.sampleMethod).toBe("forward-differences");
    expect(back.speed).toBe(1.5);
    expect(back.parameter).toBe(2.125);
    expect(back.lesson).toBe(4);
  });

  it("round-trips the defaults", () => {
    const back = decodeState(encodeState(DEFAULT_STATE));
    expect(back).toEqual({
      ...DEFAULT_STATE,
      parameter: undefined,
      lesson: undefined,
      selection: null,
    });
  });

  it("keeps the selection, so that a reload shows what the lesson describes", () => {
    for (const selection of [
      { kind: "point", index: 4 },
      { kind: "segment", index: 1 },
    ] as const) {
      const back = decodeState(encodeState({ ...DEFAULT_STATE, selection }));
      expect(back.selection).toEqual(selection);
    }
    expect(decodeState("#sel=x9").selection).toBeNull();
    expect(decodeState("#sel=p-1").selection).toBeNull();
  });

  it("keeps the base value for broken keys instead of failing", () => {
    const base = defaultState();
    const s = decodeState("#p=1,2;3&d=abc&m=zz&s=&u=-1&lesson=x&c=0&junk", base);
    expect(s.points).toEqual(base.points);
    expect(s.sampleStep).toBe(base.sampleStep);
    expect(s.sampleMethod).toBe(base.sampleMethod);
    expect(s.speed).toBe(base.speed);
    expect(s.parameter).toBeUndefined();
    expect(s.lesson).toBeUndefined();
    expect(s.closed).toBe(false);
  });

  it("rejects non-finite and huge coordinates, clamps δ and speed", () => {
    expect(decodeState("p=1,Infinity").points).toEqual(DEFAULT_STATE.points);
    expect(decodeState("p=1,1e9").points).toEqual(DEFAULT_STATE.points);
    expect(decodeState("p=").points).toEqual(DEFAULT_STATE.points); // a link holds a point at least
    expect(decodeState("d=5").sampleStep).toBe(0.5);
    expect(decodeState("s=0").speed).toBe(0.05);
  });

  it("decodes an empty layer list as all layers off", () => {
    const s = decodeState("l=");
    for (const k of LAYER_KEYS) expect(s.layers[k]).toBe(false);
  });

  it("does not share arrays with the defaults", () => {
    const s = defaultState();
    s.points[0].x = 999;
    s.layers.curve = false;
    expect(DEFAULT_STATE.points[0].x).not.toBe(999);
    expect(DEFAULT_STATE.layers.curve).toBe(true);
  });
});

import { fmt, fmtSmall } from "../../../src/demo/panels/markup.js";

describe("number formatting", () => {
  it("uses a real minus sign, no −0, and powers of ten for rounding noise", () => {
    expect(fmt(-1.5, 1)).toBe("−1.5");
    expect(fmt(-0.0001, 2)).toBe("0.00");
    expect(fmtSmall(0)).toBe("0");
    expect(fmtSmall(2.84e-13)).toBe("2.8 × 10⁻¹³");
    expect(fmtSmall(0.5)).toBe("0.5000");
  });
});
