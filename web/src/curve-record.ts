/**
 * The record behind a {@link BSplineCurve}: made from the constructor's points and options (the
 * core validates them), checked before every call into the core (freed? the uniform cubic curve
 * that a member needs?) and changed by `setPoint`. Each of these checks exists only here.
 * @module
 */
import { checkNumber } from "./arguments.js";
import type { Core } from "./core/raw.js";
import { bind, type CurveRecord, changedInCore, newCurveId } from "./core/residency.js";
import { readCurveOptions } from "./curve-general.js";
import type { CurveOptions } from "./curve-types.js";
import { type PointsInput, toFlatCoordinates } from "./points.js";

/** A new curve's record, with what the core reported about its points. */
export interface LoadedCurve {
  record: CurveRecord;
  segmentCount: number;
  domain: [number, number];
}

/** The constructor's work: reads the options and the points, and lets the core validate them. */
export function loadCurve(points: PointsInput, options: CurveOptions): LoadedCurve {
  const { closed, general } = readCurveOptions(options);
  const record: CurveRecord = {
    id: newCurveId(),
    version: 0,
    coords: toFlatCoordinates(points),
    closed,
    general,
  };
  const c = bind(record); // the core validates the points, degree, knots and weights here
  c.check(c.raw.bs_info());
  const r = c.result;
  return { record, segmentCount: r[1], domain: [r[2], r[3]] };
}

/** The record of a curve that has not been freed. */
export function live(record: CurveRecord | undefined): CurveRecord {
  if (!record) throw new Error("this BSplineCurve was freed; create a new one");
  return record;
}

/** Binds the curve in the core and returns the core. */
export function coreOf(record: CurveRecord | undefined): Core {
  return bind(live(record));
}

/** Binds the curve, which must be the notes' uniform cubic curve, for `member`. */
export function uniformCore(record: CurveRecord | undefined, member: string): Core {
  const r = live(record);
  if (r.general) {
    throw new RangeError(
      `${member} is defined for the uniform cubic curve (degree 3, default knots, no weights); this curve has degree ${r.general.degree}${r.general.knots ? " and knots" : ""}${r.general.weights ? " and weights" : ""}`,
    );
  }
  return bind(r);
}

/** `BSplineCurve.setPoint`: the core checks the move; the record changes only if it passes. */
export function setPoint(record: CurveRecord | undefined, i: number, x: number, y: number): void {
  checkNumber(i, "i");
  checkNumber(x, "x");
  checkNumber(y, "y");
  const r = live(record);
  const c = bind(r);
  if (r.general) {
    // The core reloads a general curve on its next use; here it only checks the move.
    const raw = c.requireGeneral("setPoint");
    c.check(raw.bs_check_point(i, x, y, r.coords.length / 2));
    r.coords[2 * i] = x;
    r.coords[2 * i + 1] = y;
    r.version++;
    return;
  }
  c.check(c.raw.bs_set_point(i, x, y));
  r.coords[2 * i] = x;
  r.coords[2 * i + 1] = y;
  changedInCore(r);
}
