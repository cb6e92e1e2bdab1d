/**
 * The checks that only JavaScript needs: whether an argument is a number at all, and whether an
 * options argument is an object. Every rule about values (domains, ranges, counts) is the core's.
 * @module
 */
import { copyTypedArray, typedArrayName, typedLength } from "../core/stream.js";
import { MAX_POINT_COUNT } from "./limits.js";

/** Describes a value for an error message without running any of its code. */
export function describeType(value: unknown): string {
  return value === null ? "null" : typeof value;
}

/** Returns `value` if it is a number (NaN and ±Infinity included: the core judges those). */
export function checkNumber(value: unknown, name: string): number {
  if (typeof value !== "number") {
    throw new TypeError(`${name} must be a number, got ${describeType(value)}`);
  }
  return value;
}

/** Returns `options` if it is a non-null object; `example` shows the expected shape. */
export function checkOptions<T extends object>(options: unknown, example: string): T {
  if (typeof options !== "object" || options === null) {
    throw new TypeError(
      `options must be an object such as ${example}, got ${describeType(options)}`,
    );
  }
  return options as T;
}

/** The longest list of numbers (knots, weights) read from a caller: more than any curve has. */
const MAX_LIST_LENGTH = 2 * MAX_POINT_COUNT;

/**
 * A list of numbers (an array or a typed array) as a `Float64Array`; `name` labels errors, which
 * name the index. Whether the numbers are acceptable (finite, ordered, positive) is the core's
 * judgement. The length is read once and bounded before anything is copied; a typed array is
 * copied without running the caller's code (a subclass's own iterator or `length`).
 */
export function toNumberList(value: unknown, name: string): Float64Array {
  const kind = typedArrayName(value);
  if (kind !== undefined) {
    if (kind.startsWith("Big")) {
      throw new TypeError(`${name} must hold numbers, got a typed array of BigInts (${kind})`);
    }
    checkListLength(typedLength(value as ArrayBufferView), name);
    return copyTypedArray(value as ArrayBufferView, name);
  }
  if (!Array.isArray(value)) {
    throw new TypeError(`${name} must be an array of numbers, got ${describeType(value)}`);
  }
  const length: unknown = value.length;
  if (typeof length !== "number" || !Number.isSafeInteger(length) || length < 0) {
    throw new TypeError(
      `${name}.length must be a non-negative integer, got ${describeType(length)}`,
    );
  }
  checkListLength(length, name);
  const out = new Float64Array(length);
  for (let i = 0; i < length; i++) {
    out[i] = checkNumber(value[i], `${name}[${i}]`);
  }
  return out;
}

function checkListLength(length: number, name: string): void {
  if (length > MAX_LIST_LENGTH) {
    throw new RangeError(
      `${name} has ${length} entries; no curve has more than ${MAX_LIST_LENGTH}`,
    );
  }
}
