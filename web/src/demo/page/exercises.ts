/**
 * The exercises at the end of each lesson, as data: per lesson (by its id in course.ts) one to
 * three tasks, each a text, a hint and a pure checker of the figure's state. The exercise panel
 * (exercise-panel.ts) runs the checkers of the open lesson after every change and ticks a task
 * when its checker first returns true; progress is kept in localStorage.
 *
 * To add an exercise: append an entry to the lesson's list below with a new `id`, put its texts
 * (task, hint, done and any answer labels) into web/src/i18n/en/strings.ts and de/strings.ts, and write
 * `check(s)` using only `s` (see {@link ExerciseState}) and the library's curve methods; add a
 * case to web/test/demo/exercises.test.ts that solves it and one that does not.
 * @module
 */
import type { BSplineCurve } from "../../curve/bspline-curve.js";
import type { Selection } from "../../figure/index.js";
import type { StringKey } from "../../i18n/demo-translator.js";
import type { Layers, SampleMethod, WorldPoint } from "../../model/model.js";
import { notesLoop } from "../maths/plotting.js";

/** A figure's points and whether it is closed. */
export interface Shape {
  points: readonly WorldPoint[];
  closed: boolean;
}

/** Everything a checker may look at. */
export interface ExerciseState extends Shape {
  /** The live curve (undefined with too few points). */
  curve: BSplineCurve | undefined;
  layers: Readonly<Layers>;
  selection: Selection;
  /** The global parameter u of the cursor. */
  parameter: number;
  /**
   * Whether the reader put the cursor at `parameter` since the lesson opened (the slider, its
   * keys, the step buttons, dragging Q(u)) and no animation has moved it since: false for the
   * lesson's own u and while Play runs, so that watching is never credited.
   */
  parameterChosen: boolean;
  sampleStep: number;
  samplesPerSegment: number;
  sampleMethod: SampleMethod;
  /** The last recorded edit since the lesson opened: its kind and the figure before and after. */
  lastEdit?: { kind: string; before: Shape; after: Shape };
  /** What the reader did in the panels since the lesson opened (`app.activity` names). */
  activities: ReadonlySet<string>;
  /** The lesson's own figure, as it opened. */
  start: Shape;
  /** The reader's answer to this exercise ("" when none is asked or given). */
  answer: string;
  /** The control points' weights of a rational curve (#9's advanced mode), or null. */
  weights: readonly number[] | null;
}

/** An answer the reader gives besides the figure: a number typed, or one of a few choices. */
export type ExerciseAnswer =
  | { kind: "number"; label: StringKey }
  | { kind: "choice"; label: StringKey; options: readonly { value: string; text: StringKey }[] };

export interface Exercise {
  /** Stable and unique: the key of the stored progress. */
  id: string;
  task: StringKey;
  hint: StringKey;
  /** Shown once it is done: why it works. */
  done: StringKey;
  answer?: ExerciseAnswer;
  check(s: ExerciseState): boolean;
}

// ─── helpers for checkers ────────────────────────────────────────────────────

/** The one point an edit moved (same count, same closed, exactly one index differs), or −1. */
export function movedPoint(before: Shape, after: Shape): number {
  if (before.closed !== after.closed || before.points.length !== after.points.length) return -1;
  let moved = -1;
  for (let i = 0; i < after.points.length; i++) {
    const a = before.points[i];
    const b = after.points[i];
    if (a.x === b.x && a.y === b.y) continue;
    if (moved >= 0) return -1;
    moved = i;
  }
  return moved;
}

/** How many segments the last edit changed, when it moved one point; else undefined. */
function segmentsChangedByLastMove(s: ExerciseState): number | undefined {
  const e = s.lastEdit;
  if (!e || !s.curve || (e.kind !== "move" && e.kind !== "drag")) return undefined;
  const i = movedPoint(e.before, e.after);
  return i < 0 ? undefined : s.curve.segmentsAffectedBy(i).length;
}

/** Distance from p to the curve, over its samples (24 per segment: well under a pixel here). */
export function distanceToCurve(curve: BSplineCurve, p: WorldPoint, perSegment = 48): number {
  const samples = curve.sample(perSegment);
  let best = Number.POSITIVE_INFINITY;
  for (let j = 0; j < samples.length; j += 2)
    best = Math.min(best, Math.hypot(samples[j] - p.x, samples[j + 1] - p.y));
  return best;
}

const near = (a: readonly number[], b: WorldPoint, tolerance = 0.5) =>
  Math.hypot(a[0] - b.x, a[1] - b.y) <= tolerance;

/** The weights at the cursor, or undefined without a curve. */
function weights(s: ExerciseState): number[] | undefined {
  if (!s.parameterChosen || !s.curve || s.curve.segmentCount === 0) return undefined;
  return s.curve.weightsAt(Math.min(s.parameter, s.curve.segmentCount)).weights;
}

const onKnot = (u: number) => Math.abs(u - Math.round(u)) < 1e-9;

// ─── the exercises, by lesson ────────────────────────────────────────────────

export const EXERCISES: Readonly<Record<string, readonly Exercise[]>> = Object.freeze({
  draftsman: [
    {
      id: "draftsman.four-segments",
      task: "exercise.draftsman.four.task",
      hint: "exercise.draftsman.four.hint",
      done: "exercise.draftsman.four.done",
      check: (s) => segmentsChangedByLastMove(s) === 4,
    },
    {
      id: "draftsman.one-segment",
      task: "exercise.draftsman.one.task",
      hint: "exercise.draftsman.one.hint",
      done: "exercise.draftsman.one.done",
      check: (s) => !s.closed && segmentsChangedByLastMove(s) === 1,
    },
  ],
  segments: [
    {
      id: "segments.six",
      task: "exercise.segments.six.task",
      hint: "exercise.segments.six.hint",
      done: "exercise.segments.six.done",
      check: (s) => !s.closed && s.curve?.segmentCount === 6,
    },
    {
      id: "segments.which",
      task: "exercise.segments.which.task",
      hint: "exercise.segments.which.hint",
      done: "exercise.segments.which.done",
      check: (s) => {
        if (s.selection?.kind !== "segment" || !s.curve) return false;
        if (s.selection.index >= s.curve.segmentCount) return false;
        return s.curve.segmentPointIndices(s.selection.index).join() === "2,3,4,5";
      },
    },
  ],
  matrix: [
    {
      id: "matrix.free-d",
      task: "exercise.matrix.d.task",
      hint: "exercise.matrix.d.hint",
      done: "exercise.matrix.d.done",
      check: (s) => s.activities.has("d-shifted") && s.activities.has("d-pinned"),
    },
    {
      id: "matrix.four-times",
      task: "exercise.matrix.pull.task",
      hint: "exercise.matrix.pull.hint",
      done: "exercise.matrix.pull.done",
      check: (s) => s.activities.has("pulled-4-6"),
    },
  ],
  blending: [
    {
      id: "blending.equal",
      task: "exercise.blending.equal.task",
      hint: "exercise.blending.equal.hint",
      done: "exercise.blending.equal.done",
      check: (s) => {
        const w = weights(s);
        return w !== undefined && Math.abs(w[1] - w[2]) < 0.005;
      },
    },
    {
      id: "blending.knot",
      task: "exercise.blending.knot.task",
      hint: "exercise.blending.knot.hint",
      done: "exercise.blending.knot.done",
      answer: {
        kind: "choice",
        label: "exercise.blending.knot.label",
        options: [
          { value: "quarters", text: "exercise.blending.knot.quarters" },
          { value: "141", text: "exercise.blending.knot.141" },
          { value: "halves", text: "exercise.blending.knot.halves" },
        ],
      },
      check: (s) => s.answer === "141" && s.parameterChosen && onKnot(s.parameter),
    },
  ],
  plotting: [
    {
      id: "plotting.facets",
      task: "exercise.plotting.facets.task",
      hint: "exercise.plotting.facets.hint",
      done: "exercise.plotting.facets.done",
      check: (s) => s.layers.polyline && s.samplesPerSegment === 2,
    },
    {
      id: "plotting.loop-count",
      task: "exercise.plotting.count.task",
      hint: "exercise.plotting.count.hint",
      done: "exercise.plotting.count.done",
      answer: { kind: "number", label: "exercise.plotting.count.label" },
      check: (s) => Number(s.answer.trim()) === notesLoop(0.05).runs,
    },
    {
      id: "plotting.forward",
      task: "exercise.plotting.forward.task",
      hint: "exercise.plotting.forward.hint",
      done: "exercise.plotting.forward.done",
      check: (s) =>
        s.sampleMethod === "forward-differences" && (s.layers.samples || s.layers.polyline),
    },
  ],
  closed: [
    {
      id: "closed.count",
      task: "exercise.closed.count.task",
      hint: "exercise.closed.count.hint",
      done: "exercise.closed.count.done",
      answer: { kind: "number", label: "exercise.closed.count.label" },
      check: (s) =>
        s.closed && s.curve !== undefined && Number(s.answer.trim()) === s.curve.segmentCount,
    },
    {
      id: "closed.three",
      task: "exercise.closed.three.task",
      hint: "exercise.closed.three.hint",
      done: "exercise.closed.three.done",
      check: (s) => s.closed && s.points.length === 3 && s.curve !== undefined,
    },
  ],
  interpolation: [
    {
      id: "interpolation.through",
      task: "exercise.interpolation.through.task",
      hint: "exercise.interpolation.through.hint",
      done: "exercise.interpolation.through.done",
      check: (s) => {
        const p = s.start.points[1];
        if (!p || !s.curve) return false;
        const stays = s.points.some((q) => q.x === p.x && q.y === p.y);
        return stays && distanceToCurve(s.curve, p) <= 0.5;
      },
    },
    {
      id: "interpolation.ends",
      task: "exercise.interpolation.ends.task",
      hint: "exercise.interpolation.ends.hint",
      done: "exercise.interpolation.ends.done",
      check: (s) => {
        const c = s.curve;
        if (!c || s.closed) return false;
        return (
          near(c.pointAt(0), s.points[0]) &&
          near(c.pointAt(c.segmentCount), s.points[s.points.length - 1])
        );
      },
    },
  ],
  properties: [
    {
      id: "properties.hull",
      task: "exercise.properties.hull.task",
      hint: "exercise.properties.hull.hint",
      done: "exercise.properties.hull.done",
      answer: {
        kind: "choice",
        label: "exercise.properties.hull.label",
        options: [
          { value: "straight", text: "exercise.properties.hull.straight" },
          { value: "weights", text: "exercise.properties.hull.weights" },
          { value: "figure", text: "exercise.properties.hull.figure" },
        ],
      },
      check: (s) => s.answer === "weights" && s.lastEdit?.kind === "move",
    },
    {
      id: "properties.affine",
      task: "exercise.properties.affine.task",
      hint: "exercise.properties.affine.hint",
      done: "exercise.properties.affine.done",
      check: (s) => s.lastEdit?.kind === "transform",
    },
  ],
  bezier: [
    {
      id: "bezier.degree",
      task: "exercise.bezier.degree.task",
      hint: "exercise.bezier.degree.hint",
      done: "exercise.bezier.degree.done",
      check: (s) => s.points.length === 10 && s.layers.bezierCurve,
    },
    {
      id: "bezier.global",
      task: "exercise.bezier.global.task",
      hint: "exercise.bezier.global.hint",
      done: "exercise.bezier.global.done",
      answer: {
        kind: "choice",
        label: "exercise.bezier.global.label",
        options: [
          { value: "bspline", text: "exercise.bezier.global.bspline" },
          { value: "bezier", text: "exercise.bezier.global.bezier" },
          { value: "both", text: "exercise.bezier.global.both" },
        ],
      },
      check: (s) => s.answer === "bezier" && s.lastEdit?.kind === "move",
    },
  ],
  "exact-circle": [
    {
      id: "circle.radius",
      task: "exercise.circle.radius.task",
      hint: "exercise.circle.radius.hint",
      done: "exercise.circle.radius.done",
      answer: {
        kind: "choice",
        label: "exercise.circle.radius.label",
        options: [
          { value: "nearly", text: "exercise.circle.radius.nearly" },
          { value: "same", text: "exercise.circle.radius.same" },
          { value: "depends", text: "exercise.circle.radius.depends" },
        ],
      },
      check: (s) => s.answer === "same",
    },
    {
      id: "circle.weight",
      task: "exercise.circle.weight.task",
      hint: "exercise.circle.weight.hint",
      done: "exercise.circle.weight.done",
      // The corners are the odd control points (weight √½ on the circle).
      check: (s) => s.weights?.some((w, i) => i % 2 === 1 && w >= 1 - 1e-9) ?? false,
    },
  ],
});

/** The exercises of a lesson (none for an unknown id). */
export function exercisesFor(lessonId: string | undefined): readonly Exercise[] {
  return (lessonId && EXERCISES[lessonId]) || [];
}
