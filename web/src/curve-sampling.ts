/**
 * {@link BSplineCurve}'s bulk outputs: samples, Bézier points, coefficients, basis functions and
 * curvature combs, each streamed out of the core window by window (`core/stream.ts`) into one
 * array (the caller's own for `sampleInto`, which allocates nothing), and the sample method's
 * reading.
 * @module
 */
import { checkNumber, checkOptions, describeType } from "./arguments.js";
import type { Core } from "./core/raw.js";
import type { CurveRecord } from "./core/residency.js";
import { isFloat64Array, streamCounted, streamInto, typedLength } from "./core/stream.js";
import { coreOf, uniformCore } from "./curve-record.js";
import type { SampleOptions } from "./curve-types.js";

const METHOD_CODES: Readonly<Record<"direct" | "forward-differences", number>> = {
  direct: 0,
  "forward-differences": 1,
};

function methodCode(options: unknown): number {
  const method =
    checkOptions<{ method?: unknown }>(options, '{ method: "forward-differences" }').method ??
    "direct";
  if (method !== "direct" && method !== "forward-differences") {
    throw new RangeError(
      `options.method must be "direct" or "forward-differences", got ${typeof method === "string" ? JSON.stringify(method.slice(0, 40)) : describeType(method)}`,
    );
  }
  return METHOD_CODES[method];
}

/**
 * Checks the arguments of a sampling and starts it in the core; returns the core, whose
 * `result[0]` is then the number of points the sampling writes.
 */
function beginSampling(
  record: CurveRecord | undefined,
  samplesPerSegment: number,
  options: SampleOptions,
): Core {
  checkNumber(samplesPerSegment, "samplesPerSegment");
  const method = methodCode(options);
  const c = coreOf(record);
  c.check(c.raw.bs_sample_begin(samplesPerSegment, method));
  return c;
}

/** `BSplineCurve.sample`. */
export function sample(
  record: CurveRecord | undefined,
  samplesPerSegment: number,
  options: SampleOptions,
): Float64Array {
  const c = beginSampling(record, samplesPerSegment, options);
  const out = new Float64Array(2 * c.result[0]);
  streamInto(c, out, 2, () => c.raw.bs_sample_next());
  return out;
}

/** `BSplineCurve.sampleInto`: the same work as {@link sample} without the new array. */
export function sampleInto(
  record: CurveRecord | undefined,
  out: Float64Array,
  samplesPerSegment: number,
  options: SampleOptions,
): Float64Array {
  if (!isFloat64Array(out)) {
    throw new TypeError(`out must be a Float64Array, got ${describeType(out)}`);
  }
  const c = beginSampling(record, samplesPerSegment, options);
  const needed = 2 * c.result[0];
  const length = typedLength(out);
  if (length < needed) {
    throw new RangeError(
      `out has ${length} entries; ${needed} are needed (2 × (segmentCount × samplesPerSegment + 1))`,
    );
  }
  streamInto(c, out, 2, () => c.raw.bs_sample_next());
  return out;
}

/** `BSplineCurve.toBezier`: 3 × segmentCount + 1 points. */
export function toBezier(record: CurveRecord | undefined, segmentCount: number): Float64Array {
  const c = uniformCore(record, "toBezier");
  const out = new Float64Array(2 * (3 * segmentCount + 1));
  streamInto(c, out, 2, (first) => c.raw.bs_bezier(first));
  return out;
}

/** `BSplineCurve.allCoefficients`: 8 numbers per segment. */
export function allCoefficients(
  record: CurveRecord | undefined,
  segmentCount: number,
): Float64Array {
  const c = uniformCore(record, "allCoefficients");
  const out = new Float64Array(8 * segmentCount);
  streamInto(c, out, 8, (first) => c.raw.bs_coefficients(first));
  return out;
}

/** `BSplineCurve.basisFunction`. */
export function basisFunction(
  record: CurveRecord | undefined,
  i: number,
  samplesPerSegment: number,
): Float64Array {
  checkNumber(i, "i");
  checkNumber(samplesPerSegment, "samplesPerSegment");
  const c = uniformCore(record, "basisFunction");
  return streamCounted(c, 1, (first) => c.raw.bs_basis(i, samplesPerSegment, first));
}

/** `BSplineCurve.curvatureComb`: `[x, y, tipX, tipY]` per sample. */
export function curvatureComb(
  record: CurveRecord | undefined,
  samplesPerSegment: number,
  scale: number,
): Float64Array {
  checkNumber(samplesPerSegment, "samplesPerSegment");
  checkNumber(scale, "scale");
  const c = uniformCore(record, "curvatureComb");
  return streamCounted(c, 4, (first) => c.raw.bs_comb(samplesPerSegment, scale, first));
}
