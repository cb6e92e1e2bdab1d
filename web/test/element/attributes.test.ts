// Attribute parsing of <bspline-demo> (web/src/element/attributes.ts): pure, no DOM, no wasm.
import { describe, expect, it } from "vitest";
import { ATTRIBUTES, type AttributeName } from "../../src/element/attribute-table.js";
import {
  attributesFromQuery,
  LAYER_NAMES,
  normalizePoints,
  parseBoolean,
  parseLayers,
  parseNumber,
  parsePoints,
  resolveConfig,
  tooFewPointsMessage,
} from "../../src/element/attributes.js";
import { LESSON_PRESETS as LESSONS } from "../../src/lessons/catalogue.js";
import { DEFAULT_LAYERS } from "../../src/model/model.js";

const attrs =
  (values: Partial<Record<AttributeName, string>>) =>
  (name: AttributeName): string | null =>
    values[name] ?? null;

describe("parsePoints", () => {
  it("reads a JSON array of [x, y] pairs", () => {
    expect(parsePoints("[[40, 200], [120.5, -3], [0, 0]]")).toEqual({
      points: [
        [40, 200],
        [120.5, -3],
        [0, 0],
      ],
    });
    expect(parsePoints("[]")).toEqual({ points: [] });
  });

  it("names the attribute and quotes the JSON error for malformed JSON", () => {
    const result = parsePoints("<img src=x onerror=alert(1)>");
    expect("error" in result && result.error).toMatch(
      /^points: expected a JSON array of \[x, y\] pairs \(.+\)$/,
    );
  });

  it("keeps the message short for long input", () => {
    const result = parsePoints(`[[1,2],${"x".repeat(5000)}]`);
    expect("error" in result && result.error.length).toBeLessThan(160);
  });

  it("names the point for text where a number belongs", () => {
    expect(parsePoints('[[1, 2], [3, "a"]]')).toEqual({
      error: 'points: P1 y is the text "a", expected a number',
    });
    expect(parsePoints("[[1, 2], [3]]")).toEqual({
      error: "points: P1 has 1 value, expected an [x, y] pair",
    });
    expect(parsePoints('{"x": 1}')).toEqual({
      error: "points: expected an array of [x, y] pairs, got an object",
    });
    expect(parsePoints("[[1, 2], 5]")).toEqual({
      error: "points: P1 is 5, expected an [x, y] pair",
    });
    expect(parsePoints("[[1e999, 2]]")).toEqual({
      error: "points: P0 x is Infinity, expected a finite number",
    });
  });
});

describe("normalizePoints", () => {
  it("holds up to 10,000 points (what a figure holds); more is a RangeError read before any point", () => {
    const many = Array.from({ length: 10_000 }, (_, i): [number, number] => [i, i % 7]);
    expect(normalizePoints(many)).toHaveLength(10_000);
    expect(() => normalizePoints([...many, [0, 0]])).toThrow(
      new RangeError("10,001 points, more than the 10,000 a figure holds"),
    );
    // A sparse array of a billion holes: refused by its length, without visiting it.
    expect(() => normalizePoints(new Array(1e9))).toThrow(RangeError);
    expect(parsePoints(JSON.stringify([...many, [1, 1]]))).toEqual({
      error: "points: 10,001 points, more than the 10,000 a figure holds",
    });
  });
  it("names a hole of a sparse array as the point it is", () => {
    // biome-ignore lint/suspicious/noSparseArray: the hostile input under test
    expect(() => normalizePoints([[0, 0], , [2, 2]])).toThrow(/P1 is undefined/);
  });
  it("accepts pairs and {x, y} objects and copies them", () => {
    const input: [number, number][] = [[1, 2]];
    const out = normalizePoints([...input, { x: 3, y: 4 }]);
    expect(out).toEqual([
      [1, 2],
      [3, 4],
    ]);
    expect(out[0]).not.toBe(input[0]);
  });
  it("throws a TypeError naming the point", () => {
    expect(() => normalizePoints([[1, Number.NaN]])).toThrow(/P0 y is NaN/);
    expect(() => normalizePoints("[[1,2]]")).toThrow(TypeError);
  });
});

describe("parseBoolean", () => {
  it("follows HTML (present = on) but reads false, 0, no, off as off", () => {
    expect(parseBoolean(null)).toBe(false);
    expect(parseBoolean(null, true)).toBe(true);
    expect(parseBoolean("")).toBe(true);
    expect(parseBoolean("closed")).toBe(true);
    for (const off of ["false", "FALSE", " 0 ", "no", "off"]) expect(parseBoolean(off)).toBe(false);
  });
});

describe("parseNumber", () => {
  const range = { min: 40, max: 4000, unit: "pixels" } as const;
  it("reads numbers, with an optional px", () => {
    expect(parseNumber("height", "300", 360, range)).toEqual({ value: 300 });
    expect(parseNumber("height", " 250px ", 360, range)).toEqual({ value: 250 });
    expect(parseNumber("height", null, 360, range)).toEqual({ value: 360 });
  });
  it("falls back with a message for text or out-of-range values", () => {
    expect(parseNumber("height", "tall", 360, range)).toEqual({
      value: 360,
      error: 'height: expected a number of pixels, got "tall"',
    });
    expect(parseNumber("height", "", 360, range).error).toMatch(/^height:/);
    expect(parseNumber("width", "10", 640, range)).toEqual({
      value: 640,
      error: "width: 10 is outside 40…4000 pixels",
    });
  });
});

describe("parseLayers", () => {
  it("names every layer of the figure", () => {
    expect(new Set(Object.values(LAYER_NAMES))).toEqual(new Set(Object.keys(DEFAULT_LAYERS)));
  });
  it("reads a complete list (spaces or commas)", () => {
    const { layers, error } = parseLayers("polygon, curve comb bezier-curve", DEFAULT_LAYERS);
    expect(error).toBeUndefined();
    expect(
      Object.entries(layers)
        .filter(([, on]) => on)
        .map(([k]) => k),
    ).toEqual(["polygon", "curve", "comb", "bezierCurve"]);
  });
  it("reads +name/-name as changes to the base", () => {
    const { layers } = parseLayers("+comb -labels", DEFAULT_LAYERS);
    expect(layers).toEqual({ ...DEFAULT_LAYERS, comb: true, labels: false });
  });
  it("reads none", () => {
    expect(Object.values(parseLayers("none", DEFAULT_LAYERS).layers).some(Boolean)).toBe(false);
  });
  it("reports unknown names and mixed forms", () => {
    const unknown = parseLayers("polygon kurve", DEFAULT_LAYERS);
    expect(unknown.error).toMatch(/^layers: unknown name "kurve" \(known: polygon curve/);
    expect(unknown.layers.polygon).toBe(true);
    expect(parseLayers("polygon +comb", DEFAULT_LAYERS).error).toMatch(/^layers: use either/);
  });
  it("reports names of Object.prototype as unknown (#20)", () => {
    for (const text of ["constructor", "polygon constructor", "+toString", "__proto__ curve"]) {
      const { layers, error } = parseLayers(text, DEFAULT_LAYERS);
      expect(error, text).toMatch(/^layers: unknown name/);
      expect(Object.keys(layers).sort(), text).toEqual(Object.keys(DEFAULT_LAYERS).sort());
    }
    expect(parseLayers("polygon constructor", DEFAULT_LAYERS).layers.polygon).toBe(true);
  });
});

describe("tooFewPointsMessage", () => {
  it("phrases the hint with the attribute name", () => {
    expect(tooFewPointsMessage(2, false)).toBe(
      "points: 2 points make no segment; an open curve needs at least 4",
    );
    expect(tooFewPointsMessage(1, true)).toBe(
      "points: 1 point makes no segment; a closed curve needs at least 3",
    );
    expect(tooFewPointsMessage(4, false)).toBe("");
  });
});

describe("resolveConfig", () => {
  it("has defaults for an element without attributes", () => {
    const { config, errors } = resolveConfig(attrs({}));
    expect(errors).toEqual([]);
    expect(config).toMatchObject({
      points: [],
      closed: false,
      layers: DEFAULT_LAYERS,
      width: 640,
      height: 360,
      blending: false,
      autoplay: false,
      readOnly: false,
      caption: "",
    });
  });

  it("reads every attribute", () => {
    const { config, errors } = resolveConfig(
      attrs({
        points: "[[0,0],[10,0],[10,10]]",
        closed: "",
        layers: "curve",
        blending: "",
        controls: "",
        autoplay: "",
        speed: "2",
        readonly: "",
        width: "320",
        height: "200",
        caption: "A <b>caption</b>",
      }),
    );
    expect(errors).toEqual([]);
    expect(config).toMatchObject({
      closed: true,
      blending: true,
      controls: true,
      autoplay: true,
      speed: 2,
      readOnly: true,
      width: 320,
      height: 200,
      caption: "A <b>caption</b>",
    });
    expect(config.layers.curve && !config.layers.polygon).toBe(true);
  });

  it("reports too few points but keeps them", () => {
    const { config, errors } = resolveConfig(attrs({ points: "[[0,0],[1,1]]" }));
    expect(config.points).toHaveLength(2);
    expect(errors).toEqual([
      { attribute: "points", message: tooFewPointsMessage(2, false), tooFew: true },
    ]);
    expect(resolveConfig(attrs({ points: "[[0,0],[1,1],[2,0]]", closed: "" })).errors).toEqual([]);
  });

  it("reports malformed points once, with no points", () => {
    const { config, errors } = resolveConfig(attrs({ points: "[[1,2],[3,4" }));
    expect(config.points).toEqual([]);
    expect(errors).toHaveLength(1);
    expect(errors[0].attribute).toBe("points");
  });

  it("starts from a lesson; attributes override it", () => {
    const lesson = LESSONS["closed-m6"];
    const plain = resolveConfig(attrs({ lesson: "closed-m6" })).config;
    expect(plain.points).toEqual(lesson.points);
    expect(plain.caption).toBe(lesson.caption);
    expect(plain.lesson).toBe("closed-m6");
    const changed = resolveConfig(
      attrs({
        lesson: "closed-m6",
        caption: "Mine",
        layers: "+comb",
        points: "[[0,0],[1,0],[1,1],[0,1]]",
      }),
    ).config;
    expect(changed.caption).toBe("Mine");
    expect(changed.points).toHaveLength(4);
    expect(changed.layers.comb).toBe(true);
    expect(changed.layers.polygon).toBe(true);
  });

  it("reports an unknown lesson and does not take lesson names from the prototype", () => {
    for (const name of ["locl-control", "constructor", "__proto__"]) {
      const { config, errors } = resolveConfig(attrs({ lesson: name }));
      expect(errors[0].message).toMatch(/^lesson: unknown lesson/);
      expect(config.points).toEqual([]);
    }
  });

  it("has lessons whose points make curves and whose layers parse", () => {
    for (const [name, lesson] of Object.entries(LESSONS)) {
      const { errors } = resolveConfig(attrs({ lesson: name }));
      expect(errors, name).toEqual([]);
      expect(
        lesson.points.every(([x, y]) => x >= 0 && x <= 640 && y >= 0 && y <= 360),
        name,
      ).toBe(true);
    }
  });

  it("keeps each lesson's layers (as they were written in the layers syntax)", () => {
    const written: Record<string, string> = {
      "local-control": "polygon curve segment-colors labels knots hulls",
      "convex-hull": "polygon curve segment-colors labels hulls",
      "closed-m6": "polygon curve segment-colors labels knots",
      triplicate: "polygon curve segment-colors labels knots",
      "bezier-vs-bspline": "polygon curve bezier-curve labels",
      "forward-differences": "polygon curve samples knots labels",
      smoothness: "polygon curve segment-colors knots comb",
      blending: "polygon curve segment-colors labels weights",
    };
    for (const [name, text] of Object.entries(written)) {
      const { config } = resolveConfig(attrs({ lesson: name }));
      expect(config.layers, name).toEqual(parseLayers(text, DEFAULT_LAYERS).layers);
    }
    const triplicate = resolveConfig(attrs({ lesson: "triplicate", layers: "+comb -labels" }));
    expect(triplicate.config.layers).toMatchObject({ comb: true, labels: false, knots: true });
  });

  it("the closed-m6 lesson is the notes' construction: P4 = P0, P5 = P1, P6 = P2", () => {
    const p = LESSONS["closed-m6"].points;
    expect(p).toHaveLength(7);
    expect([p[4], p[5], p[6]]).toEqual([p[0], p[1], p[2]]);
  });
});

describe("attributesFromQuery", () => {
  it("maps the embed query onto attributes", () => {
    const points = JSON.stringify([
      [40, 200],
      [100, 50],
    ]);
    const { attributes, ignored } = attributesFromQuery(
      `?points=${encodeURIComponent(points)}&closed&layers=polygon+curve&caption=Hi%20there&foo=1`,
    );
    expect(attributes).toEqual({
      points,
      closed: "",
      layers: "polygon curve",
      caption: "Hi there",
    });
    expect(ignored).toEqual(["foo"]);
    expect(ATTRIBUTES).toContain("lesson");
  });
});
