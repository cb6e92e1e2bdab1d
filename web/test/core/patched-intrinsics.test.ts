// A patched builtin cannot mix two curves' results (issue #20, item 11): the stream and the
// boundary's copies use intrinsics captured when the package loaded, so a caller's patched
// `subarray`, `slice` or `Symbol.species` getter never runs between a call into the core and the
// copy of its answer (were it to run, it could sample another curve into the same staging area).
import { afterEach, beforeAll, describe, expect, it } from "vitest";
import { BSplineCurve, init } from "../../src/node.js";

beforeAll(async () => {
  await init();
});

const proto = Float64Array.prototype;
const typedProto = Object.getPrototypeOf(proto) as Record<PropertyKey, unknown>;
const saved = {
  subarray: Object.getOwnPropertyDescriptor(typedProto, "subarray"),
  slice: Object.getOwnPropertyDescriptor(typedProto, "slice"),
  species: Object.getOwnPropertyDescriptor(Object.getPrototypeOf(Float64Array), Symbol.species),
};
afterEach(() => {
  Object.defineProperty(typedProto, "subarray", saved.subarray as PropertyDescriptor);
  Object.defineProperty(typedProto, "slice", saved.slice as PropertyDescriptor);
  Object.defineProperty(
    Object.getPrototypeOf(Float64Array),
    Symbol.species,
    saved.species as PropertyDescriptor,
  );
});

function curves() {
  const n = 3000;
  const a = new BSplineCurve(
    Array.from({ length: n }, (_, i): [number, number] => [i, Math.sin(i)]),
  );
  const b = new BSplineCurve(
    Array.from({ length: n }, (_, i): [number, number] => [-i, 1000 + Math.cos(i)]),
  );
  return { a, b };
}

describe("a patched builtin inside a call into the core", () => {
  it("Float64Array.prototype.subarray and slice that sample another curve change nothing", () => {
    const { a, b } = curves();
    const want = {
      sample: a.sample(4),
      comb: a.curvatureComb(2, 1),
      basis: a.basisFunction(5, 4),
      coefficients: a.segmentCoefficients(3),
      hull: a.segmentHull(3),
      affected: a.segmentsAffectedBy(5),
    };
    let calls = 0;
    const original = { subarray: proto.subarray, slice: proto.slice };
    for (const name of ["subarray", "slice"] as const) {
      Object.defineProperty(typedProto, name, {
        configurable: true,
        writable: true,
        value(this: Float64Array, ...args: number[]) {
          calls++;
          Object.defineProperty(typedProto, name, saved[name] as PropertyDescriptor);
          b.sample(4); // the other curve, in the middle of a's call
          b.segmentCoefficients(7);
          const out = (original[name] as (...a: number[]) => Float64Array).apply(this, args);
          Object.defineProperty(typedProto, name, {
            configurable: true,
            writable: true,
            value: this === undefined ? undefined : (typedProto[name] as unknown),
          });
          return out;
        },
      });
    }
    expect(a.sample(4)).toEqual(want.sample);
    expect(a.curvatureComb(2, 1)).toEqual(want.comb);
    expect(a.basisFunction(5, 4)).toEqual(want.basis);
    expect(a.segmentCoefficients(3)).toEqual(want.coefficients);
    expect(a.segmentHull(3)).toEqual(want.hull);
    expect(a.segmentsAffectedBy(5)).toEqual(want.affected);
    const out = new Float64Array(want.sample.length);
    a.sampleInto(out, 4);
    expect(out).toEqual(want.sample);
    expect(calls).toBe(0); // the library never called them
  });

  it("a Symbol.species getter that samples another curve changes nothing", () => {
    const { a, b } = curves();
    const want = {
      sample: a.sample(4),
      hull: a.segmentHull(2),
      coefficients: a.segmentCoefficients(2),
    };
    let calls = 0;
    Object.defineProperty(Float64Array, Symbol.species, {
      configurable: true,
      get() {
        calls++;
        b.sample(4); // the other curve, between a's call and the copy of its answer
        b.segmentHull(9);
        return Float64Array;
      },
    });
    try {
      expect(a.sample(4)).toEqual(want.sample);
      expect(a.segmentHull(2)).toEqual(want.hull);
      expect(a.segmentCoefficients(2)).toEqual(want.coefficients);
    } finally {
      Reflect.deleteProperty(Float64Array, Symbol.species);
    }
    expect(calls).toBe(0);
  });
});
