/**
 * The checks that only JavaScript needs: whether an argument is a number at all, and whether an
 * options argument is an object. Every rule about values (domains, ranges, counts) is the core's.
 * @module
 */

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

/**
 * A list of numbers (an array or a typed array) as a `Float64Array`; `name` labels errors, which
 * name the index. Whether the numbers are acceptable (finite, ordered, positive) is the core's
 * judgement.
 */
export function toNumberList(value: unknown, name: string): Float64Array {
  if (ArrayBuffer.isView(value) && !(value instanceof DataView)) {
    return Float64Array.from(value as unknown as ArrayLike<number>);
  }
  if (!Array.isArray(value)) {
    throw new TypeError(`${name} must be an array of numbers, got ${describeType(value)}`);
  }
  const out = new Float64Array(value.length);
  for (let i = 0; i < value.length; i++) {
    out[i] = checkNumber(value[i], `${name}[${i}]`);
  }
  return out;
}
