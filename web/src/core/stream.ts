/**
 * Bulk outputs stream out of the core through its staging area: the core writes one window, this
 * module copies it into the caller's array with one `set()`, and so on. Nothing proportional to
 * the output ever lives in wasm memory, and the window stays in cache while it is copied.
 * @module
 */
import type { Core } from "./raw.js";

// Captured once: a caller's subclass or a patched instance method must not run in the middle of
// a stream (it could call back into the core).
const typedArrayPrototype = Object.getPrototypeOf(Float64Array.prototype) as object;
const lengthOf = Object.getOwnPropertyDescriptor(typedArrayPrototype, "length")?.get as (
  this: ArrayBufferView,
) => number;
const tagOf = Object.getOwnPropertyDescriptor(typedArrayPrototype, Symbol.toStringTag)?.get as (
  this: unknown,
) => string | undefined;
const setTyped = Float64Array.prototype.set;

/** The kind of a real typed array (`"Float64Array"`, `"Int32Array"`, …), read without running
 * any of the caller's code; `undefined` for anything else (a Proxy, a look-alike, a DataView). */
export function typedArrayName(value: unknown): string | undefined {
  return tagOf.call(value);
}

/** True for a real `Float64Array` (not a look-alike, a Proxy or another typed array). */
export function isFloat64Array(value: unknown): value is Float64Array {
  return typedArrayName(value) === "Float64Array";
}

/** The length of a real typed array, read without running any of the caller's code. */
export function typedLength(array: ArrayBufferView): number {
  return lengthOf.call(array);
}

/**
 * Fills `out[offset…]` with windows of `itemSize` numbers: `next(first)` makes the core write
 * items `first, first + 1, …` into staging and returns how many it wrote (0 when done).
 * Returns the number of items copied.
 */
export function streamInto(
  c: Core,
  out: Float64Array,
  itemSize: number,
  next: (first: number) => number,
): number {
  let items = 0;
  for (;;) {
    const count = next(items);
    if (count === 0) return items;
    setTyped.call(out, c.staging.subarray(0, count * itemSize), items * itemSize);
    items += count;
  }
}

/**
 * A bulk output whose size the core reports with the first window (`result[1]` = total items):
 * `call(first)` returns a status and leaves `result[0]` = items written.
 */
export function streamCounted(
  c: Core,
  itemSize: number,
  call: (first: number) => number,
): Float64Array {
  c.check(call(0));
  const total = c.result[1];
  const out = new Float64Array(total * itemSize);
  let first = 0;
  let count = c.result[0];
  for (;;) {
    setTyped.call(out, c.staging.subarray(0, count * itemSize), first * itemSize);
    first += count;
    if (count === 0 || first >= total) return out;
    c.check(call(first));
    count = c.result[0];
  }
}
