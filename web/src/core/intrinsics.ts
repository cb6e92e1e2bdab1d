/**
 * The intrinsics the boundary uses between a call into the core and the copy of its answer,
 * captured once when the package loads: a caller's subclass, a patched prototype method
 * (`subarray`, `slice`, an iterator), a patched `Symbol.species` getter or a patched
 * `WebAssembly.Memory` `buffer` getter must not run in the middle of a call into the core (it
 * could call back into the core and overwrite its staging or result area, mixing two curves'
 * answers). Views are made with the captured constructor over the captured `buffer` and
 * `byteOffset` getters, never with `subarray` or `slice` (which consult the species).
 * @module
 */
const F64 = Float64Array;
const typedArrayPrototype = Object.getPrototypeOf(F64.prototype) as object;
const getter = <T>(name: PropertyKey) =>
  Object.getOwnPropertyDescriptor(typedArrayPrototype, name)?.get as (this: unknown) => T;
const lengthOf = getter<number>("length");
const tagOf = getter<string | undefined>(Symbol.toStringTag);
const bufferOf = getter<ArrayBuffer>("buffer");
const byteOffsetOf = getter<number>("byteOffset");
/** `%TypedArray%.prototype.set`: with a typed array source it runs none of the caller's code. */
export const setTyped = F64.prototype.set;
/** The `buffer` of a `WebAssembly.Memory`, read by the getter captured at load. */
const memoryBufferOf = Object.getOwnPropertyDescriptor(WebAssembly.Memory.prototype, "buffer")
  ?.get as (this: WebAssembly.Memory) => ArrayBuffer;

export function memoryBuffer(memory: WebAssembly.Memory): ArrayBuffer {
  return memoryBufferOf.call(memory);
}

/** A view of `length` numbers of `buffer` at byte `address` (the captured constructor). */
export function viewOf(
  buffer: ArrayBuffer,
  address: number,
  length: number,
): Float64Array<ArrayBuffer> {
  return new F64(buffer, address, length);
}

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
 * A view of `array[start … end)` (no copy), made without running any of the caller's code (in
 * place of `array.subarray(start, end)`).
 */
export function view(array: Float64Array, start: number, end: number): Float64Array<ArrayBuffer> {
  return new F64(bufferOf.call(array), byteOffsetOf.call(array) + start * 8, end - start);
}

/** A copy of `array[start … end)` (in place of `array.slice(start, end)`), as {@link view}. */
export function copyRange(
  array: Float64Array,
  start: number,
  end: number,
): Float64Array<ArrayBuffer> {
  const out = new F64(end - start);
  setTyped.call(out, view(array, start, end));
  return out;
}

/** A new `Float64Array` of `length` zeros, by the constructor captured at load. */
export function newFloat64Array(length: number): Float64Array<ArrayBuffer> {
  return new F64(length);
}

/**
 * A `Float64Array` copy of a real typed array (converted as `new Float64Array(array)` does),
 * read without running any of the caller's code. A view whose buffer is detached (transferred,
 * or shrunk past the view) is a `TypeError` naming `name`, not the engine's words.
 */
export function copyTypedArray(array: ArrayBufferView, name: string): Float64Array<ArrayBuffer> {
  try {
    return new F64(array as unknown as ArrayLike<number>);
  } catch (error) {
    if (!(error instanceof TypeError)) throw error;
    throw new TypeError(
      `${name} is a ${tagOf.call(array)} whose ArrayBuffer is detached (transferred) or too small for it: there are no numbers to read`,
    );
  }
}
