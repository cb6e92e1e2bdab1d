/**
 * The demo's persistent state (points and settings) and its text form, used both for the shareable
 * link (the URL hash) and for localStorage. Pure functions: no DOM, no curve maths.
 *
 * Hash format (all keys optional, `&`-separated, values URI-encoded):
 * `p=x0,y0;x1,y1;…` points (world coordinates, rounded to 0.1) · `c=1` closed · `l=polygon.curve…`
 * enabled layers · `d=0.05` sample step δ · `m=fd|bf` sampling method · `s=0.5` animation speed
 * (segments per second) · `u=1.25` parameter (only written while paused) · `lesson=3` the open
 * lesson, numbered from 1 as the lesson list shows it (a link may also name it, see
 * deep-link.ts) · `sel=p4` / `sel=s1` the selected point P₄ or segment index 1 (Q₄) · `lang=de`
 * the page's language (not written for English) · advanced mode's `a`,
 * `deg`, `k`, `w`, `ip` (see advanced/state.ts).
 * @module
 */
import { isLocale, type Locale, t } from "../../i18n/demo-translator.js";
import { SEVEN_POINTS } from "../../lessons/catalogue.js";
import {
  DEFAULT_LAYERS,
  DEFAULT_SAMPLE_STEP,
  LAYER_KEYS,
  type Layers,
  type SampleMethod,
  type WorldPoint,
} from "../../model/model.js";
import {
  type AdvancedState,
  encodeAdvanced,
  readAdvancedKey,
  splineLimitProblems,
} from "../advanced/state.js";
import {
  knotSpansOk,
  MAX_COORDINATE,
  MAX_POINTS,
  MIN_KNOT_SPAN,
  SAMPLE_STEP_RANGE,
  SPEED_RANGE,
} from "./state-limits.js";

export interface DemoState extends AdvancedState {
  points: WorldPoint[];
  closed: boolean;
  layers: Layers;
  sampleStep: number;
  sampleMethod: SampleMethod;
  speed: number;
  /** Global parameter u ∈ [0, segmentCount], or undefined (start of the curve). */
  parameter?: number;
  /** Index into the lesson list (0-based; the link writes it from 1), or undefined: no lesson. */
  lesson?: number;
  /** The selected point or segment (so that a reload shows what the lesson text describes). */
  selection?: { kind: "point" | "segment"; index: number } | null;
  /** The page's language, or undefined: English (or, for a link, the reader's saved choice). */
  locale?: Locale;
}

/** Layers shown on a first visit: a figure's defaults, with Q(t) as a weighted sum. */
export const FIRST_VISIT_LAYERS: Readonly<Layers> = Object.freeze({
  ...DEFAULT_LAYERS,
  weights: true,
});

/** Seven points P₀…P₆ (m = 6): four segments Q₃…Q₆ in the default 640 × 360 figure. */
export const DEFAULT_POINTS: WorldPoint[] = SEVEN_POINTS.map(([x, y]) => ({ x, y }));

export const DEFAULT_STATE: DemoState = {
  points: DEFAULT_POINTS,
  closed: false,
  layers: { ...FIRST_VISIT_LAYERS },
  sampleStep: DEFAULT_SAMPLE_STEP,
  sampleMethod: "direct",
  speed: 0.5,
};

export {
  MAX_COORDINATE,
  MAX_POINTS,
  SAMPLE_STEP_RANGE,
  SPEED_RANGE,
} from "./state-limits.js";

/** A fresh deep copy of the defaults. */
export function defaultState(): DemoState {
  return cloneState(DEFAULT_STATE);
}

export function cloneState(s: DemoState): DemoState {
  return {
    ...s,
    points: s.points.map((p) => ({ x: p.x, y: p.y })),
    layers: { ...s.layers },
    spline: s.spline && {
      ...s.spline,
      knots: s.spline.knots && [...s.spline.knots],
      weights: s.spline.weights && [...s.spline.weights],
    },
  };
}

function round(v: number, digits: number): string {
  const f = 10 ** digits;
  const r = Math.round(v * f) / f;
  return String(Object.is(r, -0) ? 0 : r);
}

/**
 * What of `s` is beyond the limits a link or a saved session holds (the same limits
 * {@link decodeState} reads with): too many points, a coordinate beyond ±{@link MAX_COORDINATE},
 * advanced mode's knots or weights out of range. The page writes no state that has any, so that
 * it never writes what it would refuse to read; δ and the speed are clamped alike both ways.
 */
export function limitProblems(s: DemoState): string[] {
  const problems: string[] = [];
  if (s.points.length > MAX_POINTS) {
    problems.push(t("demo.state.tooMany", { count: s.points.length, max: MAX_POINTS }));
  }
  // What the link holds is the rounded coordinate.
  const inRange = (v: number) =>
    Number.isFinite(v) && Math.abs(Number(round(v, 1))) <= MAX_COORDINATE;
  const far = s.points.findIndex((p) => !inRange(p.x) || !inRange(p.y));
  if (far >= 0) problems.push(t("demo.state.far", { index: far, max: MAX_COORDINATE }));
  if (s.points.length === 0) problems.push(t("demo.state.noPoints"));
  problems.push(...splineLimitProblems(s.spline));
  if (s.spline?.knots && !knotSpansOk(s.spline.knots)) problems.push(knotSpansProblem());
  return problems;
}

/** The hash text (without `#`) for a state (see {@link limitProblems} for what it cannot hold). */
export function encodeState(s: DemoState): string {
  const parts: string[] = [];
  parts.push(`p=${s.points.map((p) => `${round(p.x, 1)},${round(p.y, 1)}`).join(";")}`);
  if (s.closed) parts.push("c=1");
  parts.push(`l=${LAYER_KEYS.filter((k) => s.layers[k]).join(".")}`);
  // Clamped as decodeState clamps them, so that what is written is what is read.
  parts.push(`d=${round(clamp(s.sampleStep, SAMPLE_STEP_RANGE.min, SAMPLE_STEP_RANGE.max), 3)}`);
  parts.push(`m=${s.sampleMethod === "forward-differences" ? "fd" : "bf"}`);
  parts.push(`s=${round(clamp(s.speed, SPEED_RANGE.min, SPEED_RANGE.max), 2)}`);
  if (s.parameter !== undefined) parts.push(`u=${round(s.parameter, 3)}`);
  parts.push(...encodeAdvanced(s));
  if (s.lesson !== undefined) parts.push(`lesson=${s.lesson + 1}`);
  if (s.selection)
    parts.push(`sel=${s.selection.kind === "point" ? "p" : "s"}${s.selection.index}`);
  if (s.locale !== undefined && s.locale !== "en") parts.push(`lang=${s.locale}`);
  return parts.join("&");
}

function clamp(v: number, lo: number, hi: number): number {
  return Math.min(hi, Math.max(lo, v));
}

/**
 * A plain decimal number as the link writes it (`-12.5`, `0`, `.5`), or NaN: no hex, binary or
 * octal (`0x10`, `0b11`, `0o7`), no exponent (`1e2`), no spaces, no `Infinity`.
 */
export function decimal(text: string): number {
  return /^[-+]?(\d+(\.\d*)?|\.\d+)$/.test(text) ? Number(text) : Number.NaN;
}

/**
 * The points of a link's `p=` value, or undefined when any is malformed or beyond a limit, and
 * for an empty value (a link or a saved session holds at least one point: an empty one would
 * replace the saved figure with nothing).
 */
export function parsePoints(text: string): WorldPoint[] | undefined {
  if (text === "") return undefined;
  const pairs = text.split(";");
  if (pairs.length > MAX_POINTS) return undefined;
  const out: WorldPoint[] = [];
  for (const pair of pairs) {
    const xy = pair.split(",");
    if (xy.length !== 2) return undefined;
    const x = decimal(xy[0]);
    const y = decimal(xy[1]);
    if (!Number.isFinite(x) || !Number.isFinite(y)) return undefined;
    if (Math.abs(x) > MAX_COORDINATE || Math.abs(y) > MAX_COORDINATE) return undefined;
    out.push({ x, y });
  }
  return out;
}

const pointsProblem = () => t("demo.state.points", { max: MAX_COORDINATE, count: MAX_POINTS });
const knotSpansProblem = () => t("demo.state.knotSpans", { min: String(MIN_KNOT_SPAN) });

/** A lesson number from 1 → its index; anything else → undefined (the default way to read `lesson`). */
export function lessonNumber(value: string): number | undefined {
  const n = Number(value);
  return /^\s*\d+\s*$/.test(value) && Number.isInteger(n) && n >= 1 ? n - 1 : undefined;
}

/** What {@link readState} makes of a hash. */
export interface ReadState {
  state: DemoState;
  /** Each field that was not read, named for the page to show. */
  problems: string[];
  /**
   * The one verdict on the points: `absent` (no `p=`), `read`, or `refused`: the hash is damaged
   * (points malformed, empty, beyond a limit, not URL-encoded or given twice; knots with a span
   * too short for the core), and none of it may replace the saved work.
   */
  points: "absent" | "read" | "refused";
  /** The keys the hash gave (each once), for a caller that uses only some of them. */
  keys: string[];
}

/** Options of {@link readState}. */
export interface ReadOptions {
  base?: DemoState;
  /** How `lesson` is read (by default a number from 1, with no upper bound: pass findLesson). */
  findLesson?: (value: string) => number | undefined;
  /** Whether a `lesson` value that names no lesson is one of the problems (a saved session). */
  reportLesson?: boolean;
}

/**
 * Reads a hash (with or without `#`) over `base`, once, and says what it made of it: keys that
 * are missing or malformed keep the base's value, so a damaged setting still opens (with
 * defaults where it is broken); each malformed field is named in `problems`. A key given twice
 * is an error (neither value is used; for `p`, the hash is refused). This is the only reader of
 * the link and of the saved session: what reports and what applies are one verdict.
 */
export function readState(hash: string, options: ReadOptions = {}): ReadState {
  const { base = DEFAULT_STATE, findLesson = lessonNumber, reportLesson = false } = options;
  const s = cloneState(base);
  s.parameter = undefined;
  s.lesson = undefined;
  s.selection = null;
  const problems: string[] = [];
  const out: ReadState = { state: s, problems, points: "absent", keys: [] };
  const text = hash.startsWith("#") ? hash.slice(1) : hash;
  if (text === "") return out;
  const bad = (key: string, value: string) =>
    problems.push(t("demo.state.field", { key: cut(key), value: JSON.stringify(cut(value)) }));
  const refuse = (problem: string) => {
    if (out.points !== "refused") problems.push(problem);
    out.points = "refused";
  };
  const parts = text.split("&");
  // Keys are user text: counted in a Map, never looked up on an ordinary object.
  const counts = new Map<string, number>();
  for (const part of parts) {
    const eq = part.indexOf("=");
    const key = eq < 0 ? part : part.slice(0, eq);
    counts.set(key, (counts.get(key) ?? 0) + 1);
  }
  for (const [key, count] of counts) {
    if (count < 2) continue;
    if (key === "p") refuse(pointsProblem());
    problems.push(t("demo.state.repeated", { key: JSON.stringify(cut(key)), count }));
  }
  out.keys = [...counts.keys()].filter((k) => k !== "");
  for (const part of parts) {
    const eq = part.indexOf("=");
    const key = eq < 0 ? part : part.slice(0, eq);
    if ((counts.get(key) ?? 0) > 1) continue;
    if (eq < 0) {
      if (part === "p") refuse(pointsProblem());
      else if (part !== "") bad(key, "");
      continue;
    }
    let value: string;
    try {
      value = decodeURIComponent(part.slice(eq + 1));
    } catch {
      if (key === "p") refuse(pointsProblem());
      else problems.push(t("demo.state.encoding", { key: cut(key) }));
      continue;
    }
    switch (key) {
      case "p": {
        const pts = parsePoints(value);
        if (pts) {
          s.points = pts;
          if (out.points === "absent") out.points = "read";
        } else refuse(pointsProblem());
        break;
      }
      case "c":
        s.closed = value === "1" || value === "true";
        break;
      case "l": {
        const on = new Set(value.split(".").filter(Boolean));
        for (const k of LAYER_KEYS) s.layers[k] = on.has(k);
        break;
      }
      case "d": {
        const d = decimal(value);
        if (Number.isFinite(d)) {
          s.sampleStep = clamp(d, SAMPLE_STEP_RANGE.min, SAMPLE_STEP_RANGE.max);
        } else bad(key, value);
        break;
      }
      case "m":
        if (value === "fd") s.sampleMethod = "forward-differences";
        else if (value === "bf") s.sampleMethod = "direct";
        else bad(key, value);
        break;
      case "s": {
        const v = decimal(value);
        if (Number.isFinite(v)) s.speed = clamp(v, SPEED_RANGE.min, SPEED_RANGE.max);
        else bad(key, value);
        break;
      }
      case "u": {
        const u = decimal(value);
        if (Number.isFinite(u) && u >= 0) s.parameter = u;
        else bad(key, value);
        break;
      }
      case "sel": {
        const m = /^([ps])(\d{1,6})$/.exec(value);
        if (m) s.selection = { kind: m[1] === "p" ? "point" : "segment", index: Number(m[2]) };
        else bad(key, value);
        break;
      }
      case "lesson":
        s.lesson = findLesson(value);
        if (s.lesson === undefined && reportLesson) bad(key, value);
        break;
      case "lang":
        if (isLocale(value)) s.locale = value;
        else bad(key, value);
        break;
      default:
        if (!readAdvancedKey(key, value, s, problems)) bad(key, value);
    }
  }
  // A selection the figure does not have is named, not kept (the figure would drop it silently).
  const sel = s.selection;
  if (sel && sel.index >= s.points.length) {
    bad("sel", `${sel.kind === "point" ? "p" : "s"}${sel.index}`);
    s.selection = null;
  }
  if (s.spline?.knots && !knotSpansOk(s.spline.knots)) refuse(knotSpansProblem());
  return out;
}

/**
 * Reads a hash over `base` (see {@link readState}); each malformed field is also named in
 * `problems`. `lesson` is read by `findLesson` (by default a number from 1).
 */
export function decodeState(
  hash: string,
  base: DemoState = DEFAULT_STATE,
  problems: string[] = [],
  findLesson: (value: string) => number | undefined = lessonNumber,
): DemoState {
  const read = readState(hash, { base, findLesson });
  problems.push(...read.problems);
  return read.state;
}

/** User text echoed in a message: at most 40 characters (a link may hold a million). */
export function cut(text: string, max = 40): string {
  return text.length > max ? `${text.slice(0, max)}…` : text;
}
