/**
 * Reading the attributes of `<bspline-demo>` (and the query of `embed.html`, which takes the same
 * options) into a configuration. Pure functions with no DOM and no WebAssembly, so that every rule
 * here is unit-tested in Node (web/test/element/).
 *
 * A bad value never throws: it yields an {@link AttributeError} that names the attribute, and the
 * option falls back to its default (or, for `points`, to no points), so one typo in a course page
 * costs one figure one option, not the page. Messages are in the language of the translator given
 * (the element's; English by default), with the attribute names and values as written.
 * @module
 */

import { MAX_FIGURE_POINTS } from "../curve/limits.js";
import { MAX_ABS_COORDINATE } from "../curve/point-input.js";
import { type Translator, translator } from "../i18n/index.js";
import { LESSON_PRESETS, type LessonPreset, lessonPreset } from "../lessons/catalogue.js";
import {
  DEFAULT_LAYERS,
  DEFAULT_SAMPLE_STEP,
  DESIGN_HEIGHT,
  DESIGN_WIDTH,
  LAYERS,
  type LayerKey,
  type Layers,
  minimumPoints,
  NO_LAYERS,
  type SampleMethod,
  type Vec2,
} from "../model/model.js";
import {
  ATTRIBUTE_TABLE,
  ATTRIBUTES,
  type AttributeInfo,
  type AttributeName,
  DEFAULT_SPEED,
} from "./attribute-table.js";

/** A problem with one attribute value, phrased for the page author. */
export interface AttributeError {
  attribute: AttributeName;
  /** Short, starts with the attribute name: `points: expected a JSON array of [x, y] pairs (…)`. */
  message: string;
  /** Set on the too-few-points message (the points themselves are fine and are used). */
  tooFew?: true;
}

/** What the attributes ask for, with every default filled in. */
export interface ElementConfig {
  points: Vec2[];
  closed: boolean;
  /** Layers to show (always complete: defaults, then the lesson, then the `layers` attribute). */
  layers: Layers;
  blending: boolean;
  controls: boolean;
  autoplay: boolean;
  /** Animation speed in segments per second. */
  speed: number;
  readOnly: boolean;
  /** Design size: the world coordinate range, and the aspect ratio of the drawing area. */
  width: number;
  height: number;
  caption: string;
  /** From the lesson, if any. */
  sampleMethod: SampleMethod;
  sampleStep: number;
  /** The lesson name if it was valid, else "". */
  lesson: string;
}

/**
 * The layers as a lecturer writes them in `layers="…"`, and the figure's names for them: a
 * null-prototype object, so that `layers="constructor"` is an unknown name (#20), not
 * `Object.prototype.constructor`.
 */
export const LAYER_NAMES: Readonly<Record<string, LayerKey>> = Object.freeze(
  Object.assign(
    Object.create(null) as Record<string, LayerKey>,
    Object.fromEntries(LAYERS.map((l) => [l.attribute, l.key])),
  ),
);

/** English, for messages to programmers (thrown errors) and by default. */
const EN = translator("en");

/** The message shown for too few points, or "" when there are enough. */
export function tooFewPointsMessage(count: number, closed: boolean, t: Translator = EN): string {
  const need = minimumPoints(closed);
  if (count >= need) return "";
  return t.plural(closed ? "attr.tooFew.closed" : "attr.tooFew.open", count, { need });
}

function quote(text: string, max = 24): string {
  const short = text.length > max ? `${text.slice(0, max)}…` : text;
  return JSON.stringify(short);
}

function describe(value: unknown, t: Translator): string {
  if (value === null) return "null";
  if (Array.isArray(value)) return t("attr.value.array");
  if (typeof value === "string") return t("attr.value.text", { text: quote(value, 12) });
  if (typeof value === "number") return String(value);
  if (value === undefined) return "undefined";
  return typeof value === "object"
    ? t("attr.value.object")
    : t("attr.value.type", { type: typeof value });
}

function coordinate(value: unknown, where: string, t: Translator): number {
  if (typeof value !== "number")
    throw new TypeError(t("attr.coordinate.notNumber", { where, value: describe(value, t) }));
  if (!Number.isFinite(value) || Math.abs(value) > MAX_ABS_COORDINATE) {
    throw new TypeError(t("attr.coordinate.notFinite", { where, value: String(value) }));
  }
  return value;
}

/**
 * Checks a points value given from script (`el.points = …`): an array of `[x, y]` pairs or of
 * `{x, y}` objects. Returns a fresh array of pairs.
 * @throws TypeError naming the point, e.g. `P2 y is the text "a", expected a number`.
 */
export function normalizePoints(value: unknown, t: Translator = EN): Vec2[] {
  if (!Array.isArray(value)) {
    throw new TypeError(t("attr.points.notArray", { value: describe(value, t) }));
  }
  // Before any element is read: a sparse array of a billion holes is refused at once.
  if (value.length > MAX_FIGURE_POINTS) {
    throw new RangeError(
      t("attr.points.tooMany", { count: t.count(value.length), max: t.count(MAX_FIGURE_POINTS) }),
    );
  }
  return Array.from(value, (p: unknown, i): Vec2 => {
    const index = String(i);
    if (Array.isArray(p)) {
      if (p.length !== 2) throw new TypeError(t.plural("attr.points.length", p.length, { index }));
      return [coordinate(p[0], `P${i} x`, t), coordinate(p[1], `P${i} y`, t)];
    }
    if (typeof p === "object" && p !== null && "x" in p && "y" in p) {
      const o = p as { x: unknown; y: unknown };
      return [coordinate(o.x, `P${i} x`, t), coordinate(o.y, `P${i} y`, t)];
    }
    throw new TypeError(t("attr.points.notPair", { index, value: describe(p, t) }));
  });
}

/** Short form of a JSON.parse message: engines quote the whole input, which may be long. */
function shortJsonError(error: unknown): string {
  const text = error instanceof Error ? error.message : String(error);
  return text.length > 80 ? `${text.slice(0, 79)}…` : text;
}

/**
 * Parses the `points` attribute: JSON, an array of `[x, y]` pairs.
 * @returns the points, or an error message that starts with `points:`.
 */
export function parsePoints(
  text: string,
  t: Translator = EN,
): { points: Vec2[] } | { error: string } {
  let data: unknown;
  try {
    data = JSON.parse(text);
  } catch (error) {
    return { error: t("attr.points.json", { detail: shortJsonError(error) }) };
  }
  try {
    return { points: normalizePoints(data, t) };
  } catch (error) {
    return { error: `points: ${(error as Error).message}` };
  }
}

/**
 * A boolean attribute: absent → `fallback`; present → true, except the values "false", "0", "no"
 * and "off" (a lecturer who writes `closed="false"` means false).
 */
export function parseBoolean(text: string | null, fallback = false): boolean {
  if (text === null) return fallback;
  return !/^\s*(false|0|no|off)\s*$/i.test(text);
}

/** The bounds and unit of a number attribute. */
export type NumberRange = NonNullable<AttributeInfo["range"]>;

/** The units of the number attributes, in the reader's language. */
const UNITS: Readonly<Record<NumberRange["unit"], "attr.unit.pixels" | "attr.unit.speed">> = {
  pixels: "attr.unit.pixels",
  "segments per second": "attr.unit.speed",
};

/** A number attribute within [min, max]; null text → the fallback without an error. */
export function parseNumber(
  name: AttributeName,
  text: string | null,
  fallback: number,
  { min, max, unit }: NumberRange,
  t: Translator = EN,
): { value: number; error?: string } {
  if (text === null) return { value: fallback };
  const trimmed = text.trim().replace(/px$/i, "");
  const value = trimmed === "" ? Number.NaN : Number(trimmed);
  const units = t(UNITS[unit]);
  if (!Number.isFinite(value)) {
    return {
      value: fallback,
      error: t("attr.number.nan", { name, unit: units, text: quote(text) }),
    };
  }
  if (value < min || value > max) {
    return {
      value: fallback,
      error: t("attr.number.range", { name, value, min, max, unit: units }),
    };
  }
  return { value };
}

/**
 * Parses the `layers` attribute onto `base`. Names are separated by spaces or commas. Either every
 * name is plain (the complete list of layers to show: `layers="polygon curve comb"`), or every name
 * has a sign (changes to the default or lesson layers: `layers="+comb -labels"`); `none` shows
 * nothing but the points.
 */
export function parseLayers(
  text: string,
  base: Readonly<Layers>,
  t: Translator = EN,
): { layers: Layers; error?: string } {
  const tokens = text.split(/[\s,]+/).filter(Boolean);
  if (tokens.length === 1 && tokens[0] === "none") return { layers: { ...NO_LAYERS } };
  const signed = tokens.filter((t) => t.startsWith("+") || t.startsWith("-"));
  if (signed.length !== 0 && signed.length !== tokens.length) {
    return {
      layers: { ...base },
      error: t("attr.layers.mixed", { text: quote(text) }),
    };
  }
  const layers: Layers = signed.length ? { ...base } : { ...NO_LAYERS };
  const unknown: string[] = [];
  for (const token of tokens) {
    const on = token[0] !== "-";
    const name = token.replace(/^[+-]/, "").toLowerCase();
    const key = Object.hasOwn(LAYER_NAMES, name) ? LAYER_NAMES[name] : undefined;
    if (key === undefined) unknown.push(token);
    else layers[key] = on;
  }
  if (unknown.length) {
    return {
      layers,
      error: t.plural("attr.layers.unknown", unknown.length, {
        names: unknown.map((u) => quote(u, 20)).join(", "),
        known: Object.keys(LAYER_NAMES).join(" "),
      }),
    };
  }
  return { layers };
}

/**
 * Reads every attribute (a `getAttribute`-like function) into a configuration and its errors,
 * phrased in `t`'s language (a lesson's caption too).
 */
export function resolveConfig(
  get: (name: AttributeName) => string | null,
  t: Translator = EN,
): {
  config: ElementConfig;
  errors: AttributeError[];
} {
  const errors: AttributeError[] = [];
  const fail = (attribute: AttributeName, message: string, tooFew?: true) =>
    errors.push(tooFew ? { attribute, message, tooFew } : { attribute, message });

  let lesson: LessonPreset | undefined;
  const lessonName = get("lesson")?.trim() ?? "";
  if (lessonName) {
    lesson = lessonPreset(lessonName);
    if (!lesson) {
      fail(
        "lesson",
        t("attr.lesson.unknown", {
          name: quote(lessonName),
          known: Object.keys(LESSON_PRESETS).join(", "),
        }),
      );
    }
  }

  let points: Vec2[] = lesson ? lesson.points.map(([x, y]): Vec2 => [x, y]) : [];
  const pointsText = get("points");
  if (pointsText !== null) {
    const parsed = parsePoints(pointsText, t);
    if ("error" in parsed) {
      fail("points", parsed.error);
      points = [];
    } else {
      points = parsed.points;
    }
  }
  const closed = parseBoolean(get("closed"), lesson?.closed ?? false);
  const pointsOk = !errors.some((e) => e.attribute === "points");
  if (pointsOk && (pointsText !== null || lesson)) {
    const few = tooFewPointsMessage(points.length, closed, t);
    if (few) fail("points", few, true);
  }

  let layers: Layers = { ...(lesson?.layers ?? DEFAULT_LAYERS) };
  const layersText = get("layers");
  if (layersText !== null && layersText.trim() !== "") {
    const parsed = parseLayers(layersText, layers, t);
    layers = parsed.layers;
    if (parsed.error) fail("layers", parsed.error);
  }

  const number = (name: "width" | "height" | "speed", fallback: number) => {
    const { range } = ATTRIBUTE_TABLE.find((a) => a.name === name) as { range: NumberRange };
    const parsed = parseNumber(name, get(name), fallback, range, t);
    if (parsed.error) fail(name, parsed.error);
    return parsed.value;
  };
  const width = number("width", DESIGN_WIDTH);
  const height = number("height", DESIGN_HEIGHT);
  const speed = number("speed", DEFAULT_SPEED);

  return {
    config: {
      points,
      closed,
      layers,
      blending: parseBoolean(get("blending"), lesson?.blending ?? false),
      controls: parseBoolean(get("controls")),
      autoplay: parseBoolean(get("autoplay")),
      speed,
      readOnly: parseBoolean(get("readonly")),
      width,
      height,
      caption: get("caption") ?? (lesson ? presetCaption(lessonName, lesson, t) : ""),
      sampleMethod: lesson?.sampleMethod ?? "direct",
      sampleStep: lesson?.sampleStep ?? DEFAULT_SAMPLE_STEP,
      lesson: lesson ? lessonName : "",
    },
    errors,
  };
}

/** A lesson preset's caption in `t`'s language (the preset's own English one without a translation). */
export function presetCaption(name: string, lesson: LessonPreset, t: Translator = EN): string {
  return t.lookup(`preset.${name}.caption`) ?? lesson.caption;
}

/**
 * The query of `embed.html` as attributes: `?points=[[40,200],…]&closed&layers=polygon,curve`.
 * Only known attribute names are kept (others are reported); a name without a value (`&closed`)
 * is an empty string, i.e. a boolean that is on. Note that in a query `+` means a space: write
 * `%2Bcomb` for the layer change `+comb`.
 */
export function attributesFromQuery(search: string): {
  attributes: Partial<Record<AttributeName, string>>;
  ignored: string[];
} {
  const params = new URLSearchParams(search);
  const attributes: Partial<Record<AttributeName, string>> = {};
  const ignored: string[] = [];
  for (const [key, value] of params) {
    const name = key.toLowerCase();
    if ((ATTRIBUTES as readonly string[]).includes(name)) attributes[name as AttributeName] = value;
    else ignored.push(key);
  }
  return { attributes, ignored };
}
