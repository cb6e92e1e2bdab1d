// What the demo writes it reads back, as a link and as a saved session, for random states within
// the documented limits (10,000 points, every layer, advanced mode, lesson, selection, language);
// beyond a limit, the writer and the reader agree (never written, then refused); a damaged link
// leaves the saved session as it was and says why.
import { afterEach, beforeEach, describe, expect, it, vi } from "vitest";
import {
  DEGREE_RANGE,
  MAX_ABS_KNOT,
  type SplineState,
  WEIGHT_RANGE,
} from "../../../src/demo/advanced/state.js";
import { LESSONS } from "../../../src/demo/page/course.js";
import { initialState, Persistence } from "../../../src/demo/page/persistence.js";
import {
  type DemoState,
  defaultState,
  encodeState,
  MAX_COORDINATE,
  MAX_POINTS,
  SAMPLE_STEP_RANGE,
  SPEED_RANGE,
} from "../../../src/demo/page/state.js";
import { LAYER_KEYS } from "../../../src/model/model.js";

const KEY = "bspline-lab:demo:2";
let store: Map<string, string>;
let hash: string;

beforeEach(() => {
  store = new Map();
  hash = "";
  vi.stubGlobal("localStorage", {
    getItem: (k: string) => store.get(k) ?? null,
    setItem: (k: string, v: string) => void store.set(k, v),
    removeItem: (k: string) => void store.delete(k),
  });
  vi.stubGlobal("history", {
    replaceState: (_s: unknown, _t: string, url: string) => (hash = url),
  });
  vi.stubGlobal("location", {
    get hash() {
      return hash;
    },
    get href() {
      return `http://demo.test/index.html${hash}`;
    },
  });
});
afterEach(() => vi.unstubAllGlobals());

/** mulberry32: the same states on every run (FUZZ_SEED explores others). */
function random(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** A value on the grid the link writes (`digits` after the point), without −0. */
const onGrid = (v: number, digits: number) => Math.round(v * 10 ** digits) / 10 ** digits || 0;

function randomState(r: () => number, n: number): DemoState {
  const pick = <T>(list: readonly T[]): T => list[Math.floor(r() * list.length)];
  const coordinate = () =>
    r() < 0.05
      ? pick([MAX_COORDINATE, -MAX_COORDINATE])
      : onGrid((r() * 2 - 1) * MAX_COORDINATE, 1);
  const closed = r() < 0.5;
  const segments = closed ? n : Math.max(0, n - 3);
  const s = defaultState();
  s.points = Array.from({ length: n }, () => ({ x: coordinate(), y: coordinate() }));
  s.closed = closed;
  s.layers = Object.fromEntries(
    LAYER_KEYS.map((k) => [k, r() < 0.5]),
  ) as unknown as DemoState["layers"];
  if (r() < 0.1) for (const k of LAYER_KEYS) s.layers[k] = true; // every layer
  const step = SAMPLE_STEP_RANGE.min + r() * (SAMPLE_STEP_RANGE.max - SAMPLE_STEP_RANGE.min);
  s.sampleStep = onGrid(step, 3);
  s.sampleMethod = r() < 0.5 ? "direct" : "forward-differences";
  s.speed = onGrid(SPEED_RANGE.min + r() * (SPEED_RANGE.max - SPEED_RANGE.min), 2);
  s.parameter = r() < 0.3 ? undefined : onGrid(r() * segments, 3);
  s.lesson = r() < 0.3 ? undefined : Math.floor(r() * LESSONS.length);
  s.selection =
    r() < 0.3 || n === 0
      ? null
      : r() < 0.5
        ? { kind: "point", index: Math.floor(r() * n) }
        : { kind: "segment", index: Math.floor(r() * Math.max(1, segments)) };
  s.locale = pick(["en", "de", undefined] as const);
  s.advanced = r() < 0.5;
  if (r() < 0.6) s.spline = randomSpline(r, n);
  return s;
}

function randomSpline(r: () => number, n: number): SplineState {
  const degree = DEGREE_RANGE.min + Math.floor(r() * (DEGREE_RANGE.max - DEGREE_RANGE.min + 1));
  let knots: number[] | null = null;
  if (r() < 0.5) {
    knots = Array.from({ length: n + degree + 1 }, () => (r() * 2 - 1) * MAX_ABS_KNOT);
    knots.sort((a, b) => a - b);
  }
  const weight = () => 10 ** (Math.log10(WEIGHT_RANGE.min) + r() * 200);
  const weights = r() < 0.5 ? Array.from({ length: n }, weight) : null;
  return { degree, knots, weights, interpolate: r() < 0.3 };
}

/** What a state reads back as: English and "off" are the link's absence of a key. */
function expected(s: DemoState): DemoState {
  const sp = s.spline;
  const uniform = !sp || (sp.degree === 3 && !sp.knots && !sp.weights && !sp.interpolate);
  return {
    ...s,
    selection: s.selection ?? null,
    locale: s.locale === "en" ? undefined : s.locale,
    advanced: s.advanced ? true : undefined,
    spline: uniform ? undefined : sp,
  };
}

/** Writes `s` as the page does (the saved session and the link), and returns the link's hash. */
function write(s: DemoState, refused: (p: string[] | undefined) => void = () => {}): string {
  const persistence = new Persistence(() => s, refused);
  persistence.save();
  persistence.flush();
  return hash;
}

describe("the demo's link and saved session", () => {
  it("leaves a link the reader put in the hash while a save was pending to the hashchange handler", () => {
    const s: DemoState = {
      ...defaultState(),
      points: [
        { x: 10, y: 20 },
        { x: 30, y: 40 },
        { x: 50, y: 60 },
        { x: 70, y: 80 },
      ],
    };
    const persistence = new Persistence(() => s);
    persistence.save();
    persistence.flush();
    const written = hash;
    expect(written).toMatch(/^#p=/);
    persistence.save();
    hash = "#lesson=closed-curves"; // the reader's link, its hashchange not handled yet
    persistence.flush();
    expect(hash).toBe("#lesson=closed-curves");
    expect(store.get(KEY)).toBe(written.slice(1)); // the session is saved all the same
    persistence.save(); // what the handler does after opening the lesson
    persistence.flush();
    expect(hash).toBe(written);
  });
  const seed = Number(process.env.FUZZ_SEED ?? 20261215);
  const sizes = [1, 2, 3, 4, 7, 12, 50, 500, 501, 1200, MAX_POINTS];

  it("read back every state they write, within the documented limits", () => {
    const r = random(seed);
    for (let round = 0; round < 40; round++) {
      const n = round < sizes.length ? sizes[round] : 1 + Math.floor(r() * 80);
      const s = randomState(r, n);
      const refused = vi.fn();
      const link = write(s, refused);
      expect(refused, `round ${round}`).not.toHaveBeenCalled();
      const want = expected(s);
      const fromLink = initialState(link);
      expect(fromLink.problems, `round ${round}: link`).toEqual([]);
      expect(fromLink.state, `round ${round}: link`).toEqual(want);
      const fromStorage = initialState("");
      expect(fromStorage.problems, `round ${round}: storage`).toEqual([]);
      expect(fromStorage.state, `round ${round}: storage`).toEqual(want);
    }
  });

  it("a state beyond a limit is not written (the last one that fits stays), and a link with it is refused alike", () => {
    const r = random(seed + 1);
    const good = randomState(r, 9);
    write(good);
    const saved = store.get(KEY);
    const savedLink = hash;
    const beyond: [string, (s: DemoState) => void][] = [
      ["points", (s) => (s.points = [...s.points, ...Array(MAX_POINTS).fill({ x: 1, y: 2 })])],
      ["no points", (s) => (s.points = [])],
      [
        "a subnormal knot span",
        (s) =>
          (s.spline = {
            degree: 3,
            knots: [0, 0, 0, 0, 5e-324, 5e-324, 5e-324, 5e-324, 1, 2, 3, 4, 5, 6, 7, 8],
            weights: null,
            interpolate: false,
          }),
      ],
      ["x", (s) => (s.points[3] = { x: MAX_COORDINATE + 0.1, y: 0 })],
      ["rounded y", (s) => (s.points[2] = { x: 0, y: -MAX_COORDINATE - 0.06 })],
      [
        "knots",
        (s) =>
          (s.spline = {
            degree: 2,
            knots: [0, 0, 0, 1, 2, 3e6],
            weights: null,
            interpolate: false,
          }),
      ],
      [
        "weights",
        (s) => (s.spline = { degree: 3, knots: null, weights: [1, 1e101, 1], interpolate: false }),
      ],
      [
        "weight 0",
        (s) => (s.spline = { degree: 3, knots: null, weights: [1, 0, 1], interpolate: false }),
      ],
      ["degree", (s) => (s.spline = { degree: 9, knots: null, weights: null, interpolate: false })],
    ];
    for (const [name, change] of beyond) {
      const s = structuredClone(good);
      change(s);
      const refused = vi.fn();
      write(s, refused);
      expect(refused, name).toHaveBeenCalledWith([expect.any(String)]);
      expect(store.get(KEY), name).toBe(saved);
      expect(hash, name).toBe(savedLink);
      // The reader refuses the same state written by hand, names it, and keeps the saved work
      // (the points) or the rest of the link (a setting).
      const read = initialState(`#${encodeState(s)}`);
      expect(read.problems.length, name).toBeGreaterThan(0);
      if (["points", "no points", "x", "rounded y", "a subnormal knot span"].includes(name)) {
        expect(read.state.points, name).toEqual(good.points);
      } else {
        expect(read.state.points, name).toEqual(s.points);
        expect(read.state.spline?.degree ?? 3, name).not.toBe(9);
      }
    }
    // Once it fits again, it is written, and the refusal is taken back.
    const refused = vi.fn();
    const back = { ...good, closed: !good.closed };
    write(back, refused);
    expect(refused).not.toHaveBeenCalled();
    expect(initialState("").state).toEqual(expected(back));
  });

  it("the refusal is taken back when the figure fits again", () => {
    const s = randomState(random(seed + 2), 8);
    const calls: (string[] | undefined)[] = [];
    const persistence = new Persistence(
      () => s,
      (p) => calls.push(p),
    );
    s.points.push(...Array(MAX_POINTS).fill({ x: 0, y: 0 }));
    persistence.save();
    persistence.flush();
    s.points.length = 8;
    persistence.save();
    persistence.flush();
    expect(calls).toEqual([[expect.stringMatching(/points, more than the 10000 /)], undefined]);
  });

  it("δ and the speed beyond their ranges are clamped alike by the writer and the reader", () => {
    const s = randomState(random(seed + 3), 6);
    for (const [d, speed] of [
      [0.001, 100],
      [7, 0.0001],
    ]) {
      s.sampleStep = d;
      s.speed = speed;
      const link = write(s);
      const clampedD = Math.min(SAMPLE_STEP_RANGE.max, Math.max(SAMPLE_STEP_RANGE.min, d));
      const clampedS = Math.min(SPEED_RANGE.max, Math.max(SPEED_RANGE.min, speed));
      expect(link).toContain(`&d=${clampedD}&`);
      expect(link).toContain(`&s=${clampedS}`);
      const back = initialState(`#${encodeState(s)}`).state;
      expect([back.sampleStep, back.speed]).toEqual([clampedD, clampedS]);
      expect(initialState("").state.sampleStep).toBe(clampedD);
    }
  });

  it("a damaged link leaves the saved session as it was, and says why", () => {
    const saved = randomState(random(seed + 4), 11);
    write(saved);
    const text = store.get(KEY);
    for (const link of [
      "#p=1,2;3,x&c=1",
      "#p=1,2;3&l=curve",
      "#p=%E0%A4%A&c=1",
      "#p&c=1",
      `#p=${"1,1;".repeat(MAX_POINTS)}1,1`,
      "#p=1e9,1;2,2;3,3;4,4",
    ]) {
      const start = initialState(link);
      expect(start.state.points, link.slice(0, 30)).toEqual(saved.points);
      expect(start.state.closed, link.slice(0, 30)).toBe(saved.closed);
      expect(start.problems.join(" "), link.slice(0, 30)).toMatch(
        /the points \(.*your figure is as it was\)/,
      );
      expect(store.get(KEY)).toBe(text);
    }
  });

  it("a bad field of a good link is named, and the rest of the link is read", () => {
    const start = initialState("#p=1,2;3,4;5,6;7,8&d=abc&m=zz&s=&u=-1&sel=q1&lang=xx&deg=9");
    expect(start.state.points).toHaveLength(4);
    const said = start.problems.join(" ");
    for (const part of [
      'd="abc"',
      'm="zz"',
      's=""',
      'u="-1"',
      'sel="q1"',
      'lang="xx"',
      "the degree",
    ]) {
      expect(said).toContain(part);
    }
  });
});
