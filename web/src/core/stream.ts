/**
 * Bulk outputs stream out of the core through its staging area: the core writes one window, this
 * module copies it into the caller's array with one `set()`, and so on. Nothing proportional to
 * the output ever lives in wasm memory, and the window stays in cache while it is copied.
 * @module
 */
import {
  copyRange,
  copyTypedArray,
  isFloat64Array,
  newFloat64Array,
  setTyped,
  typedArrayName,
  typedLength,
  view,
} from "./intrinsics.js";
import type { Core } from "./raw.js";

export {
  copyRange,
  copyTypedArray,
  isFloat64Array,
  newFloat64Array,
  typedArrayName,
  typedLength,
  view,
};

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
    setTyped.call(out, view(c.staging, 0, count * itemSize), items * itemSize);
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
  const out = newFloat64Array(total * itemSize);
  let first = 0;
  let count = c.result[0];
  for (;;) {
    setTyped.call(out, view(c.staging, 0, count * itemSize), first * itemSize);
    first += count;
    if (count === 0 || first >= total) return out;
    c.check(call(first));
    count = c.result[0];
  }
}
