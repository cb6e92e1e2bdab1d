/**
 * Export and import of the control points as JSON, and small download helpers. The JSON written is
 * `{ "format": "bspline-lab/points", "version": 1, "closed": false, "points": [[x, y], …] }`;
 * import also accepts a bare array of `[x, y]` or `{x, y}`. Advanced mode (#9) adds `degree`,
 * `knots`, `weights` and `interpolate` for a curve beyond the notes (see advanced/io.ts).
 * @module
 */
import { type Translator, translator } from "../../i18n/demo-translator.js";
import type { WorldPoint } from "../../model/model.js";
import { MAX_COORDINATE, MAX_POINTS } from "./state-limits.js";

export interface PointsFile {
  points: WorldPoint[];
  closed?: boolean;
}

/** The JSON text for export (coordinates rounded to 0.01; `extra`: advanced mode's fields). */
export function pointsToJSON(
  points: readonly WorldPoint[],
  closed: boolean,
  extra: Record<string, unknown> = {},
): string {
  const r = (v: number) => Math.round(v * 100) / 100;
  return JSON.stringify(
    {
      format: "bspline-lab/points",
      version: 1,
      closed,
      points: points.map((p) => [r(p.x), r(p.y)]),
      ...extra,
    },
    null,
    2,
  );
}

/** Result of parsing: either the points or a message for the reader (naming the bad index). */
export type ParseResult = { ok: true; value: PointsFile } | { ok: false; error: string };

function readPoint(value: unknown, i: number, t: Translator): WorldPoint | string {
  let x: unknown;
  let y: unknown;
  if (Array.isArray(value)) {
    if (value.length !== 2) return t("io.point.count", { i, n: value.length });
    [x, y] = value;
  } else if (typeof value === "object" && value !== null) {
    x = (value as Record<string, unknown>).x;
    y = (value as Record<string, unknown>).y;
  } else {
    return t("io.point.shape", { i });
  }
  if (typeof x !== "number" || typeof y !== "number") return t("io.point.notNumber", { i });
  if (!Number.isFinite(x) || !Number.isFinite(y)) return t("io.point.notFinite", { i });
  if (Math.abs(x) > MAX_COORDINATE || Math.abs(y) > MAX_COORDINATE) {
    return t("io.point.range", { i, max: String(MAX_COORDINATE) });
  }
  return { x, y };
}

/** Parses imported text (messages in `t`'s language, English by default); never throws. */
export function parsePointsJSON(text: string, t: Translator = translator("en")): ParseResult {
  let data: unknown;
  try {
    data = JSON.parse(text);
  } catch (e) {
    return { ok: false, error: t("io.json", { detail: (e as Error).message }) };
  }
  let list: unknown;
  let closed: boolean | undefined;
  if (Array.isArray(data)) {
    list = data;
  } else if (typeof data === "object" && data !== null && "points" in data) {
    const obj = data as Record<string, unknown>;
    list = obj.points;
    if (obj.closed !== undefined) {
      if (typeof obj.closed !== "boolean") return { ok: false, error: t("io.closed") };
      closed = obj.closed;
    }
  } else {
    return { ok: false, error: t("io.shape") };
  }
  if (!Array.isArray(list)) return { ok: false, error: t("io.pointsArray") };
  if (list.length > MAX_POINTS) return { ok: false, error: t("io.tooMany", { max: MAX_POINTS }) };
  const points: WorldPoint[] = [];
  for (let i = 0; i < list.length; i++) {
    const p = readPoint(list[i], i, t);
    if (typeof p === "string") return { ok: false, error: p };
    points.push(p);
  }
  return { ok: true, value: closed === undefined ? { points } : { points, closed } };
}

/** Starts a download of `blob` as `filename` (browser only). */
export function download(blob: Blob, filename: string): void {
  const url = URL.createObjectURL(blob);
  const a = document.createElement("a");
  a.href = url;
  a.download = filename;
  a.hidden = true;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}
