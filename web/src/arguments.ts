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
