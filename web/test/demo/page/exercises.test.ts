// The exercises' checkers against states that solve them and states that do not; their texts
// exist in every language; progress survives a round trip through storage.
import { beforeAll, describe, expect, it } from "vitest";
import { LESSONS } from "../../../src/demo/page/course.js";
import {
  EXERCISES,
  type ExerciseState,
  movedPoint,
  type Shape,
} from "../../../src/demo/page/exercises.js";
import {
  exerciseKeys,
  loadProgress,
  PROGRESS_KEY,
  saveProgress,
} from "../../../src/demo/panels/exercise-panel.js";
import { LESSON_PRESETS } from "../../../src/lessons/catalogue.js";
import { DEFAULT_LAYERS, type WorldPoint } from "../../../src/model/model.js";
import { BSplineCurve, init } from "../../../src/node.js";
import { DEMO_LOCALES } from "../../i18n/demo-tables.js";

beforeAll(() => init());

const pts = (list: readonly (readonly [number, number])[]): WorldPoint[] =>
  list.map(([x, y]) => ({ x, y }));
const NINE = pts(LESSON_PRESETS["local-control"].points);
const SEVEN = pts(LESSON_PRESETS.segments.points);

/** A state of `points` with everything else at rest; `changes` on top. */
function state(points: WorldPoint[], changes: Partial<ExerciseState> = {}): ExerciseState {
  const closed = changes.closed ?? false;
  const curve =
    points.length >= (closed ? 3 : 4) ? new BSplineCurve(points, { closed }) : undefined;
  return {
    points,
    closed,
    curve,
    layers: { ...DEFAULT_LAYERS },
    selection: null,
    parameter: 0,
    parameterChosen: true,
    sampleStep: 0.05,
    samplesPerSegment: 20,
    sampleMethod: "direct",
    activities: new Set(),
    start: { points, closed },
    answer: "",
    weights: null,
    ...changes,
  };
}

const moved = (points: WorldPoint[], i: number, dx = 15): WorldPoint[] =>
  points.map((p, j) => (j === i ? { x: p.x + dx, y: p.y } : p));
const edit = (before: WorldPoint[], after: WorldPoint[], kind = "move") => ({
  kind,
  before: { points: before, closed: false } as Shape,
  after: { points: after, closed: false } as Shape,
});
const find = (id: string) => {
  const e = Object.values(EXERCISES)
    .flat()
    .find((x) => x.id === id);
  if (!e) throw new Error(`no exercise ${id}`);
  return e;
};

describe("exercises", () => {
  it("every lesson has one to three, with unique ids", () => {
    for (const lesson of LESSONS) {
      const list = EXERCISES[lesson.id] ?? [];
      expect(list.length, lesson.id).toBeGreaterThanOrEqual(1);
      expect(list.length, lesson.id).toBeLessThanOrEqual(3);
    }
    const ids = Object.values(EXERCISES).flatMap((l) => l.map((e) => e.id));
    expect(new Set(ids).size).toBe(ids.length);
  });

  it("have their texts in English and German", () => {
    const { en, de } = DEMO_LOCALES;
    for (const key of exerciseKeys()) {
      expect(en[key], key).toBeTruthy();
      expect(de[key], key).toBeTruthy();
    }
  });

  it("movedPoint finds the one point an edit moved", () => {
    const a = { points: SEVEN, closed: false };
    expect(movedPoint(a, { points: moved(SEVEN, 3), closed: false })).toBe(3);
    expect(movedPoint(a, a)).toBe(-1);
    expect(movedPoint(a, { points: moved(moved(SEVEN, 1), 2), closed: false })).toBe(-1);
    expect(movedPoint(a, { points: SEVEN.slice(1), closed: false })).toBe(-1);
  });

  it("local control: four segments for an inner point, one for an end", () => {
    const four = find("draftsman.four-segments");
    const one = find("draftsman.one-segment");
    const after = moved(NINE, 4);
    expect(four.check(state(after, { lastEdit: edit(NINE, after) }))).toBe(true);
    const end = moved(NINE, 0);
    expect(four.check(state(end, { lastEdit: edit(NINE, end) }))).toBe(false);
    expect(one.check(state(end, { lastEdit: edit(NINE, end) }))).toBe(true);
    expect(one.check(state(after, { lastEdit: edit(NINE, after) }))).toBe(false);
    // An insertion is not a move of one point.
    const inserted = [...NINE, { x: 10, y: 10 }];
    expect(four.check(state(inserted, { lastEdit: edit(NINE, inserted, "append") }))).toBe(false);
  });

  it("segments: six segments take nine points; Q₅ is P₂…P₅", () => {
    const six = find("segments.six");
    expect(six.check(state(NINE))).toBe(true);
    expect(six.check(state(SEVEN))).toBe(false);
    const which = find("segments.which");
    expect(which.check(state(SEVEN, { selection: { kind: "segment", index: 2 } }))).toBe(true);
    expect(which.check(state(SEVEN, { selection: { kind: "segment", index: 1 } }))).toBe(false);
    expect(which.check(state(SEVEN, { selection: { kind: "point", index: 2 } }))).toBe(false);
  });

  it("matrix: d shifted then pinned; P_{i−2} pulled 4/6", () => {
    const d = find("matrix.free-d");
    expect(d.check(state(SEVEN, { activities: new Set(["d-shifted", "d-pinned"]) }))).toBe(true);
    expect(d.check(state(SEVEN, { activities: new Set(["d-shifted"]) }))).toBe(false);
    const pull = find("matrix.four-times");
    expect(pull.check(state(SEVEN, { activities: new Set(["pulled-4-6"]) }))).toBe(true);
    expect(pull.check(state(SEVEN))).toBe(false);
  });

  it("blending: B_{i−2} = B_{i−1} only at t = ½; the weights at a knot are 1/6, 4/6, 1/6, 0", () => {
    const equal = find("blending.equal");
    expect(equal.check(state(SEVEN, { parameter: 1.5 }))).toBe(true);
    expect(equal.check(state(SEVEN, { parameter: 2.5 }))).toBe(true);
    expect(equal.check(state(SEVEN, { parameter: 1.3 }))).toBe(false);
    expect(equal.check(state(SEVEN, { parameter: 1 }))).toBe(false);
    // Where the lesson or the animation put the cursor is not the reader's answer (issue 19).
    expect(equal.check(state(SEVEN, { parameter: 1.5, parameterChosen: false }))).toBe(false);
    const knot = find("blending.knot");
    expect(knot.check(state(SEVEN, { parameter: 2, answer: "141" }))).toBe(true);
    expect(knot.check(state(SEVEN, { parameter: 2.4, answer: "141" }))).toBe(false);
    expect(knot.check(state(SEVEN, { parameter: 2, answer: "quarters" }))).toBe(false);
    expect(knot.check(state(SEVEN, { parameter: 0, answer: "141", parameterChosen: false }))).toBe(
      false,
    );
  });

  it("plotting: two lines per segment; the notes' loop runs 20 times; forward differences", () => {
    const facets = find("plotting.facets");
    const polyline = { ...DEFAULT_LAYERS, polyline: true };
    expect(facets.check(state(SEVEN, { layers: polyline, samplesPerSegment: 2 }))).toBe(true);
    expect(facets.check(state(SEVEN, { layers: polyline, samplesPerSegment: 4 }))).toBe(false);
    expect(facets.check(state(SEVEN, { samplesPerSegment: 2 }))).toBe(false);
    const count = find("plotting.loop-count");
    expect(count.check(state(SEVEN, { answer: " 20 " }))).toBe(true);
    expect(count.check(state(SEVEN, { answer: "21" }))).toBe(false);
    const fd = find("plotting.forward");
    const samples = { ...DEFAULT_LAYERS, samples: true };
    expect(fd.check(state(SEVEN, { layers: samples, sampleMethod: "forward-differences" }))).toBe(
      true,
    );
    expect(fd.check(state(SEVEN, { layers: samples }))).toBe(false);
  });

  it("closed: n points give n segments; three points suffice", () => {
    const count = find("closed.count");
    expect(count.check(state(SEVEN, { closed: true, answer: "7" }))).toBe(true);
    expect(count.check(state(SEVEN, { closed: true, answer: "4" }))).toBe(false);
    expect(count.check(state(SEVEN, { answer: "4" }))).toBe(false);
    const three = find("closed.three");
    expect(three.check(state(SEVEN.slice(0, 3), { closed: true }))).toBe(true);
    expect(three.check(state(SEVEN.slice(0, 4), { closed: true }))).toBe(false);
  });

  it("interpolation: through P₁ by triplicating it, not by moving it; clamped ends", () => {
    const start = pts(LESSON_PRESETS.triplicate.points);
    const through = find("interpolation.through");
    const tripled = [start[0], start[1], start[1], start[1], ...start.slice(2)];
    expect(through.check(state(tripled, { start: { points: start, closed: false } }))).toBe(true);
    expect(through.check(state(start, { start: { points: start, closed: false } }))).toBe(false);
    // Moving P₁ onto the curve does not count: P₁ must stay where it was.
    const onCurve = new BSplineCurve(start).pointAt(0);
    const movedOnto = start.map((p, i) => (i === 1 ? { x: onCurve[0], y: onCurve[1] } : p));
    expect(through.check(state(movedOnto, { start: { points: start, closed: false } }))).toBe(
      false,
    );
    const ends = find("interpolation.ends");
    const first = start[0];
    const last = start[start.length - 1];
    const clamped = [first, first, ...start, last, last];
    expect(ends.check(state(clamped))).toBe(true);
    expect(ends.check(state(start))).toBe(false);
  });

  it("properties: the hull answer after a drag; an affine map applied", () => {
    const hull = find("properties.hull");
    const after = moved(SEVEN, 2, 200);
    const lastEdit = edit(SEVEN, after);
    expect(hull.check(state(after, { lastEdit, answer: "weights" }))).toBe(true);
    expect(hull.check(state(after, { lastEdit, answer: "straight" }))).toBe(false);
    expect(hull.check(state(SEVEN, { answer: "weights" }))).toBe(false);
    const affine = find("properties.affine");
    expect(affine.check(state(after, { lastEdit: edit(SEVEN, after, "transform") }))).toBe(true);
    expect(affine.check(state(after, { lastEdit }))).toBe(false);
  });

  it("bezier: degree 9 with ten points and the Bézier layer; the Bézier curve is global", () => {
    const degree = find("bezier.degree");
    const ten = [...NINE, { x: 630, y: 20 }];
    const bezier = { ...DEFAULT_LAYERS, bezierCurve: true };
    expect(degree.check(state(ten, { layers: bezier }))).toBe(true);
    expect(degree.check(state(NINE, { layers: bezier }))).toBe(false);
    const global = find("bezier.global");
    const after = moved(SEVEN, 3);
    expect(global.check(state(after, { lastEdit: edit(SEVEN, after), answer: "bezier" }))).toBe(
      true,
    );
    expect(global.check(state(after, { lastEdit: edit(SEVEN, after), answer: "both" }))).toBe(
      false,
    );
  });

  it("the exact circle: the same distance everywhere; a corner of weight 1 or more", () => {
    const radius = find("circle.radius");
    expect(radius.check(state(SEVEN, { answer: "same" }))).toBe(true);
    expect(radius.check(state(SEVEN, { answer: "nearly" }))).toBe(false);
    const weight = find("circle.weight");
    const h = Math.SQRT1_2;
    const circle = [1, h, 1, h, 1, h, 1, h, 1];
    expect(weight.check(state(SEVEN, { weights: circle }))).toBe(false);
    expect(weight.check(state(SEVEN, { weights: circle.map((w, i) => (i === 3 ? 1.5 : w)) }))).toBe(
      true,
    );
    expect(weight.check(state(SEVEN, { weights: circle.map((w, i) => (i === 2 ? 3 : w)) }))).toBe(
      false,
    );
    expect(weight.check(state(SEVEN))).toBe(false);
  });

  it("no exercise is done by its lesson's own opening figure, before the reader does anything", () => {
    for (const lesson of LESSONS) {
      const c = lesson.config;
      const curve = c.spline ? undefined : new BSplineCurve(c.points, { closed: c.closed });
      for (const e of EXERCISES[lesson.id] ?? []) {
        const opening = state(c.points, {
          closed: c.closed,
          curve,
          layers: c.layers,
          selection: c.selection,
          parameter: c.parameter ?? 0,
          parameterChosen: false,
          sampleStep: c.sampleStep ?? 0.05,
          samplesPerSegment: Math.round(1 / (c.sampleStep ?? 0.05)),
          sampleMethod: c.sampleMethod ?? "direct",
          weights: c.spline?.weights ? [...c.spline.weights] : null,
        });
        expect(e.check(opening), `${lesson.id}: ${e.id}`).toBe(false);
      }
    }
  });

  it("progress survives storage, and damaged storage counts as none", () => {
    const store = new Map<string, string>();
    const fake = {
      getItem: (k: string) => store.get(k) ?? null,
      setItem: (k: string, v: string) => void store.set(k, v),
    };
    saveProgress(fake, new Set(["b", "a"]));
    expect(JSON.parse(store.get(PROGRESS_KEY) ?? "")).toEqual({ done: ["a", "b"] });
    expect([...loadProgress(fake)]).toEqual(["a", "b"]);
    store.set(PROGRESS_KEY, "{not json");
    expect(loadProgress(fake).size).toBe(0);
    store.set(PROGRESS_KEY, JSON.stringify({ done: [1, "x"] }));
    expect([...loadProgress(fake)]).toEqual(["x"]);
    expect(loadProgress(undefined).size).toBe(0);
  });
});
