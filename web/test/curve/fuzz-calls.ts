// The calls of the fuzz loop in fuzz.test.ts (#8), each with the words its errors must name, and
// the invariants checked after each call (no leaks, an unchanged curve after an error).
import { expect } from "vitest";
import {
  BSplineCurve,
  blendingDerivatives,
  blendingFunctions,
  clampedKnots,
  periodicKnots,
  sampleBezierOfPolygon,
  uniformKnots,
} from "../../src/node.js";
import {
  chance,
  coordinate,
  curveOptions,
  freed,
  hostile,
  numberish,
  outArray,
  pick,
  pointsInput,
  pool,
  random,
  sampleOptions,
  thrown,
} from "./fuzz-inputs.js";

/** What must never reach a caller. */
export const LEAK =
  /unreachable|RuntimeError|recursive use|already borrowed|panick|wasm|internal error|Invalid typed array length|Array buffer allocation|is not a typed array|Cannot convert|is not iterable|Maximum call stack/i;

/** A call of the API: what it does, and the words one of which its error messages must contain. */
export interface Call {
  name: string;
  names: RegExp;
  curve?: BSplineCurve;
  run: () => unknown;
}

export const SAMPLE_NAMES = /samplesPerSegment|options|method/;

export function curveCall(curve: BSplineCurve): Call {
  const u = numberish();
  const calls: [string, RegExp, () => unknown][] = [
    ["pointAt", /\bu\b/, () => curve.pointAt(u as number)],
    ["derivativeAt", /\bu\b|order/, () => curve.derivativeAt(u as number, numberish() as number)],
    ["curvatureAt", /\bu\b/, () => curve.curvatureAt(u as number)],
    ["weightsAt", /\bu\b/, () => curve.weightsAt(u as number)],
    ["deBoorPoints", /\bu\b/, () => curve.deBoorPoints(u as number)],
    ["withKnotInserted", /\bu\b|insert/, () => curve.withKnotInserted(u as number).free()],
    ["joinDerivatives", /\bj\b/, () => curve.joinDerivatives(u as number)],
    ["segmentCoefficients", /\bk\b/, () => curve.segmentCoefficients(u as number)],
    ["segmentPointIndices", /\bk\b/, () => curve.segmentPointIndices(u as number)],
    ["segmentHull", /\bk\b/, () => curve.segmentHull(u as number)],
    ["segmentsAffectedBy", /\bi\b/, () => curve.segmentsAffectedBy(u as number)],
    [
      "basisFunction",
      /\bi\b|samplesPerSegment/,
      () => curve.basisFunction(u as number, numberish() as number),
    ],
    [
      "curvatureComb",
      /samplesPerSegment|scale/,
      () => curve.curvatureComb(numberish() as number, numberish() as number),
    ],
    [
      "sample",
      SAMPLE_NAMES,
      () => curve.sample(numberish() as number, sampleOptions(curve) as object),
    ],
    ["sampleInto", /\bout\b|samplesPerSegment|options|method/, () => sampleInto(curve)],
    [
      "setPoint",
      /\bi\b|\bx\b|\by\b|points\[/,
      () => curve.setPoint(u as number, coordinate() as number, coordinate() as number),
    ],
    ["toBezier", /toBezier/, () => curve.toBezier()],
    ["toBezierSegments", /toBezierSegments/, () => curve.toBezierSegments()],
    ["allCoefficients", /allCoefficients/, () => curve.allCoefficients()],
    ["getPoints", /^$/, () => curve.getPoints()],
    [
      "properties",
      /^$/,
      () => [
        curve.pointCount,
        curve.segmentCount,
        curve.domain,
        curve.degree,
        curve.knots,
        curve.weights,
        curve.closed,
      ],
    ],
  ];
  const [name, names, run] = pick(calls);
  return { name, names: new RegExp(`${names.source}|${name}`), curve, run };
}

export function sampleInto(curve: BSplineCurve): unknown {
  const per = chance(0.8) ? 1 + Math.floor(random() * 8) : numberish();
  const needed =
    typeof per === "number" && Number.isInteger(per) && per > 0 && per < 100
      ? 2 * (curve.segmentCount * per + 1)
      : 16;
  return curve.sampleInto(
    outArray(needed) as Float64Array,
    per as number,
    sampleOptions(curve) as object,
  );
}

export function freeCall(): Call {
  const calls: [string, RegExp, () => unknown][] = [
    [
      "new BSplineCurve",
      /points|options|closed|degree|knots|weights|control point/,
      () => {
        const count = 4 + Math.floor(random() * 9);
        pool.push(new BSplineCurve(pointsInput(count) as number[], curveOptions(count) as object));
      },
    ],
    [
      "BSplineCurve.interpolate",
      /data|options|closed|points/,
      () => {
        pool.push(
          BSplineCurve.interpolate(
            pointsInput() as number[],
            pick([{}, { closed: true }, hostile()]) as object,
          ),
        );
      },
    ],
    ["blendingFunctions", /\bt\b/, () => blendingFunctions(numberish() as number)],
    [
      "blendingDerivatives",
      /\bt\b|order/,
      () => blendingDerivatives(numberish() as number, numberish() as number),
    ],
    [
      "sampleBezierOfPolygon",
      /points|samples/,
      () => sampleBezierOfPolygon(pointsInput() as number[], numberish() as number),
    ],
    [
      "uniformKnots",
      /\bn\b|degree|control points/,
      () => uniformKnots(numberish() as number, numberish() as number),
    ],
    [
      "clampedKnots",
      /\bn\b|degree|control points/,
      () => clampedKnots(numberish() as number, numberish() as number),
    ],
    [
      "periodicKnots",
      /\bn\b|degree|control points/,
      () => periodicKnots(numberish() as number, numberish() as number),
    ],
  ];
  const [name, names, run] = pick(calls);
  return { name, names, run };
}

/** Every number of a result, however nested. */
export function numbersOf(value: unknown, out: number[] = []): number[] {
  if (typeof value === "number") out.push(value);
  else if (ArrayBuffer.isView(value) && !(value instanceof DataView))
    out.push(...(value as Float64Array));
  else if (Array.isArray(value)) for (const v of value) numbersOf(v, out);
  else if (value && typeof value === "object")
    for (const v of Object.values(value)) numbersOf(v, out);
  return out;
}

/** Everything observable about a live curve. */
export function snapshot(curve: BSplineCurve): string {
  return JSON.stringify([
    curve.pointCount,
    curve.domain,
    Array.from(curve.getPoints()),
    Array.from(curve.sample(2)),
  ]);
}

export function checkError(
  error: unknown,
  call: Call,
  before: string | undefined,
  reentered: boolean,
): void {
  if (thrown.has(error)) return;
  const where = `${call.name}: ${String(error)}`;
  if (error instanceof Error && error.constructor === Error && /freed/.test(error.message)) {
    expect(call.curve && freed.has(call.curve), where).toBe(true);
    return;
  }
  expect(error instanceof TypeError || error instanceof RangeError, where).toBe(true);
  const message = (error as Error).message;
  expect(message, where).not.toMatch(LEAK);
  expect(message, where).toMatch(call.names);
  if (call.curve && before !== undefined && !freed.has(call.curve) && !reentered) {
    expect(snapshot(call.curve), `${where}: the curve changed`).toBe(before);
  }
}
