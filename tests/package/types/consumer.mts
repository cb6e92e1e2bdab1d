// The type test: a consumer of the PACKED package (installed into a temp project by
// tests/package/types.test.ts) that uses every export of ".", "./element" and "./standalone",
// type-checked with `tsc --noEmit --strict` under moduleResolution "bundler" and "node16".
// Each `@ts-expect-error` is a mistake the types must reject: if one compiles, tsc fails with
// "Unused '@ts-expect-error' directive". The test also checks that every export (and every public
// member of BSplineCurve and BSplineDemoElement) is named in this file.
import {
  BASIS_MATRIX,
  type BezierSegments,
  BSplineCurve,
  blendingDerivatives,
  blendingFunctions,
  type CurveOptions,
  clampedKnots,
  init,
  isReady,
  type JoinDerivatives,
  type JoinSide,
  MAX_ABS_COORDINATE,
  MAX_POINT_COUNT,
  type PointObject,
  type PointsInput,
  type PointTuple,
  periodicKnots,
  type SampleMethod,
  type SampleOptions,
  sampleBezierOfPolygon,
  uniformKnots,
  type Vec2,
  type WasmInput,
  type WeightsAtParameter,
} from "bspline-lab";
import {
  type BSplineDemoAttributeName,
  type BSplineDemoChangeDetail,
  BSplineDemoElement,
  type BSplineDemoEventMap,
  defineBSplineDemo,
  TAG_NAME,
} from "bspline-lab/element";
import * as standalone from "bspline-lab/standalone";

/** True only when A and B are the same type. */
type Equal<A, B> =
  (<T>() => T extends A ? 1 : 2) extends <T>() => T extends B ? 1 : 2 ? true : false;
function expectType<T>(_value: T): void {}

// ─── loading ────────────────────────────────────────────────────────────────
const inputs: WasmInput[] = [
  new URL("https://example.org/bspline.wasm"),
  "/bspline.wasm",
  new Uint8Array(8),
  new ArrayBuffer(8),
];
expectType<Promise<void>>(init());
expectType<Promise<void>>(init(inputs[0]));
expectType<boolean>(isReady());
// @ts-expect-error init takes one input
init(inputs[0], inputs[1]);

// ─── points ─────────────────────────────────────────────────────────────────
const tuples: PointTuple[] = [
  [0, 0],
  [1, 2],
  [3, 2],
  [4, 0],
];
const objects: PointObject[] = tuples.map(([x, y]) => ({ x, y }));
const shapes: PointsInput[] = [tuples, objects, [0, 0, 1, 2, 3, 2, 4, 0], new Float64Array(8)];
expectType<number>(MAX_ABS_COORDINATE);
expectType<number>(MAX_POINT_COUNT);
// @ts-expect-error a string is not a point
new BSplineCurve(["0, 0", "1, 2", "3, 2", "4, 0"]);
const triples = tuples.map(([x, y]): [number, number, number] => [x, y, 0]);
// @ts-expect-error a point has two coordinates
new BSplineCurve(triples);
// @ts-expect-error {x, y} objects need both coordinates
new BSplineCurve([{ x: 0 }, { x: 1 }, { x: 3 }, { x: 4 }]);
// @ts-expect-error the points are required
new BSplineCurve();

// ─── the curve ──────────────────────────────────────────────────────────────
const options: CurveOptions = { closed: false };
const curve = new BSplineCurve(shapes[0] ?? tuples, options);
const closedCurve = new BSplineCurve(objects, { closed: true });
// @ts-expect-error closed is a boolean
new BSplineCurve(tuples, { closed: "yes" });

expectType<number>(curve.pointCount);
expectType<number>(curve.segmentCount);
expectType<boolean>(curve.closed);
expectType<[number, number]>(curve.domain);
// @ts-expect-error read-only: segmentCount follows from the points
curve.segmentCount = 3;

const q: Vec2 = curve.pointAt(0.5);
const [qx, qy] = q;
expectType<number>(qx + qy);
// @ts-expect-error a point has no third coordinate
q[2];
// @ts-expect-error a missing argument
curve.pointAt();
// @ts-expect-error the parameter is a number
curve.pointAt("0.5");
// @ts-expect-error a wrong method name (it is pointAt)
curve.pointat(0.5);
// @ts-expect-error a wrong method name (it is sample)
curve.samples(8);

expectType<Vec2>(curve.derivativeAt(1.5));
expectType<Vec2>(curve.derivativeAt(1.5, 2));
const join: JoinDerivatives = curve.joinDerivatives(1);
const left: JoinSide = join.left;
expectType<Vec2>(left.d3);
expectType<Vec2>(join.thirdDerivativeJump);
expectType<number>(curve.curvatureAt(0.25));
expectType<Float64Array>(curve.segmentCoefficients(0));
expectType<Float64Array>(curve.allCoefficients());
expectType<[number, number, number, number]>(curve.segmentPointIndices(0));
expectType<Float64Array>(curve.getPoints());

const method: SampleMethod = "forward-differences";
const sampleOptions: SampleOptions = { method };
expectType<Float64Array>(curve.sample(16));
expectType<Float64Array>(curve.sample(16, sampleOptions));
// @ts-expect-error the method is "forward-differences" (plural)
curve.sample(16, { method: "forward-difference" });
// @ts-expect-error the options are an object, not the method name
curve.sample(16, "forward-differences");
// @ts-expect-error samplesPerSegment is required
curve.sample();

// sampleInto: the caller's Float64Array, reused every frame.
const out = new Float64Array(2 * (curve.segmentCount * 16 + 1));
expectType<Float64Array>(curve.sampleInto(out, 16));
expectType<Float64Array>(curve.sampleInto(out, 16, sampleOptions));
// @ts-expect-error out is a Float64Array, not a number[]
curve.sampleInto(Array.from(out), 16);
// @ts-expect-error samplesPerSegment is required
curve.sampleInto(out);
// @ts-expect-error the output array comes first
curve.sampleInto(16, out);

expectType<Float64Array>(curve.toBezier());
expectType<number[]>(curve.segmentsAffectedBy(2));
curve.setPoint(2, 3, 5);
// @ts-expect-error setPoint takes the index, x and y
curve.setPoint(2, [3, 5]);
expectType<Float64Array>(curve.segmentHull(0));
expectType<Float64Array>(curve.basisFunction(2, 16));
const weights: WeightsAtParameter = curve.weightsAt(0.5);
expectType<[number, number, number, number]>(weights.weights);
expectType<Float64Array>(curve.curvatureComb(16, 40));
curve.free();
closedCurve.free();
{
  // Symbol.dispose: the curve is freed at the end of the block.
  using scoped = new BSplineCurve(tuples);
  expectType<number>(scoped.segmentCount);
}
closedCurve[Symbol.dispose]();

// ─── any degree, knot vectors, weights (NURBS) ──────────────────────────────
const quadratic = new BSplineCurve(tuples, { degree: 2, knots: clampedKnots(4, 2) });
const rational = new BSplineCurve(tuples, {
  degree: 3,
  knots: uniformKnots(4, 3),
  weights: [1, 2, 2, 1],
});
const periodic = new BSplineCurve(tuples, { degree: 2, knots: periodicKnots(4, 2) });
expectType<number>(quadratic.degree);
expectType<Float64Array | null>(quadratic.knots);
expectType<Float64Array | null>(rational.weights);
expectType<Vec2[][]>(rational.deBoorPoints(0.5));
expectType<BSplineCurve>(periodic.withKnotInserted(0.5));
const bezier: BezierSegments = quadratic.toBezierSegments();
expectType<Float64Array>(bezier.points);
expectType<BSplineCurve>(BSplineCurve.interpolate(tuples));
expectType<BSplineCurve>(BSplineCurve.interpolate(objects, { closed: true }));
// @ts-expect-error the degree is a number
new BSplineCurve(tuples, { degree: "3" });
// @ts-expect-error knots are numbers
new BSplineCurve(tuples, { degree: 2, knots: ["0", "0", "0", "1", "1", "1", "1"] });
// @ts-expect-error the data points are required
BSplineCurve.interpolate();
// @ts-expect-error the parameter u is required
rational.deBoorPoints();
// @ts-expect-error read-only: the degree is fixed at construction
quadratic.degree = 3;

// ─── functions and constants ────────────────────────────────────────────────
expectType<[number, number, number, number]>(blendingFunctions(0.5));
expectType<[number, number, number, number]>(blendingDerivatives(0.5, 1));
expectType<Float64Array>(sampleBezierOfPolygon(tuples, 32));
// @ts-expect-error t is a number
blendingFunctions("0.5");
// @ts-expect-error the order is required
blendingDerivatives(0.5);
expectType<number>(BASIS_MATRIX[3][1]);
// @ts-expect-error the basis matrix is read-only
BASIS_MATRIX[3][0] = 1;

// ─── <bspline-demo> ─────────────────────────────────────────────────────────
defineBSplineDemo();
expectType<"bspline-demo">(TAG_NAME);
const found = document.querySelector("bspline-demo");
const isTyped: Equal<typeof found, BSplineDemoElement | null> = true;
const created = document.createElement("bspline-demo");
expectType<BSplineDemoElement>(created);
expectType<boolean>(isTyped);

const figure = found ?? created;
expectType<[number, number][]>(figure.points);
figure.points = [
  [40, 300],
  [120, 60],
  [320, 60],
  [400, 300],
];
figure.points = [{ x: 40, y: 300 }];
figure.closed = true;
expectType<number>(figure.segmentCount);
expectType<Promise<void>>(figure.ready);
figure.lesson = "local-control";
figure.layers = "+comb -labels";
figure.caption = "Local control";
figure.blending = true;
figure.controls = true;
figure.autoplay = false;
figure.readOnly = true;
figure.speed = 0.5;
figure.width = 640;
figure.height = 360;
figure.lang = "en";
// @ts-expect-error points are [x, y] pairs, not a JSON string (that is the attribute)
figure.points = "[[40, 300], [120, 60]]";
// @ts-expect-error speed is a number
figure.speed = "fast";
// @ts-expect-error read-only: segmentCount follows from the points
figure.segmentCount = 2;

figure.addEventListener("change", (event) => {
  const detail: BSplineDemoChangeDetail = event.detail;
  expectType<[number, number][]>(detail.points);
  expectType<boolean>(event.detail.closed);
  // @ts-expect-error a wrong event detail: it has points and closed
  event.detail.point;
  // @ts-expect-error closed is a boolean
  const closedText: string = event.detail.closed;
  expectType<string>(closedText);
});
figure.addEventListener("pointerdown", (event) => expectType<PointerEvent>(event));
const onChange = (event: BSplineDemoEventMap["change"]) => expectType<CustomEvent>(event);
figure.addEventListener("change", onChange);
figure.removeEventListener("change", onChange);
// @ts-expect-error a change listener gets a CustomEvent, not a plain string
figure.addEventListener("change", (event: string) => event);

const attribute: BSplineDemoAttributeName = "readonly";
figure.setAttribute(attribute, "");
// @ts-expect-error not an attribute of <bspline-demo>
const notAttribute: BSplineDemoAttributeName = "colour";
expectType<string>(notAttribute);
expectType<typeof HTMLElement>(BSplineDemoElement);

// ─── bspline-lab/standalone: the same library, with the element ────────────
expectType<Promise<void>>(standalone.init());
expectType<typeof BSplineCurve>(standalone.BSplineCurve);
expectType<typeof BSplineDemoElement>(standalone.BSplineDemoElement);
expectType<typeof blendingFunctions>(standalone.blendingFunctions);
expectType<typeof blendingDerivatives>(standalone.blendingDerivatives);
expectType<typeof sampleBezierOfPolygon>(standalone.sampleBezierOfPolygon);
expectType<typeof isReady>(standalone.isReady);
expectType<number>(standalone.MAX_ABS_COORDINATE);
expectType<number>(standalone.MAX_POINT_COUNT);
expectType<typeof BASIS_MATRIX>(standalone.BASIS_MATRIX);
