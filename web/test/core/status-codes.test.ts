// Every status code the core can return has its JavaScript wording, and the wording table has no
// code the core does not return: STATUS_CODES is generated from the built core (bs_error_codes).
import { describe, expect, it } from "vitest";
import { coreError, hasWording } from "../../src/core/errors.js";
import { CORE_LIMITS, STATUS_CODES } from "../../src/generated/core-abi.js";

describe("the core's status codes and their wording", () => {
  it("words every code the core returns", () => {
    const unworded = STATUS_CODES.filter((code) => !hasWording(code));
    expect(unworded).toEqual([]);
    for (const code of STATUS_CODES) {
      const error = coreError(code, new Float64Array(32));
      expect(error.message, `code ${code}`).not.toMatch(/unknown status/);
    }
  });

  it("words no code the core does not return", () => {
    const known = new Set<number>(STATUS_CODES);
    const stale = Array.from({ length: 256 }, (_, code) => code).filter(
      (code) => hasWording(code) && !known.has(code),
    );
    expect(stale).toEqual([]);
  });

  it("reads the core's limits from the core", () => {
    expect(CORE_LIMITS.maxPointCount).toBe(1_000_000);
    expect(CORE_LIMITS.maxAbsCoordinate).toBe(1e300);
    expect(CORE_LIMITS.minWeight).toBeLessThan(CORE_LIMITS.maxWeight);
  });
});
