// The core's messages and the JavaScript ones say the same thing. error-wording.json is written by
// the Rust test `the_wording_file_is_current` (crates/bspline-wasm/src/session.rs): for one error
// of every `CurveError` variant, and one more for each other branch of its wording, the record the
// bindings write (`[code, …numbers, kind]`) and the error's `Display` text. Regenerate it with
// `UPDATE_WORDING=1 cargo test -p bspline-wasm` after changing a message (on both sides).
import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { coreError } from "../../src/core/errors.js";
import { STATUS_CODES } from "../../src/generated/core-abi.js";

interface Row {
  code: number;
  /** Non-finite numbers as "NaN", "Infinity", "-Infinity" (JSON has none). */
  record: (number | string)[];
  rust: string;
}

const rows: Row[] = JSON.parse(
  readFileSync(new URL("./error-wording.json", import.meta.url), "utf8"),
) as Row[];

/** The bindings' own statuses: no `CurveError`, so no `Display` to compare with. */
const BINDING_CODES = new Set([16, 254, 255]);

describe("the core's error messages and coreError's", () => {
  it("cover every error code of the core", () => {
    const covered = new Set(rows.map((row) => row.code));
    expect(STATUS_CODES.filter((code) => !BINDING_CODES.has(code) && !covered.has(code))).toEqual(
      [],
    );
  });

  it.each(rows.map((row) => [row.code, row.rust, row] as const))(
    "code %i: %s",
    (_code, rust, row) => {
      const error = coreError(row.code, Float64Array.from(row.record, Number));
      expect(error.message).toBe(rust);
      // Kind 0 is a type problem, anything else a range problem (ErrorKind in the core).
      expect(error).toBeInstanceOf(row.record[5] === 0 ? TypeError : RangeError);
    },
  );
});
