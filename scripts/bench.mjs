// Benchmarks, side by side: the wasm core (direct vs forward differences, Bézier form) against
// d3-shape's curveBasis (the well-known JavaScript peer that emits the same Bézier form) and a
// plain-JavaScript matrix-form sampler. Reports medians over repeated runs and ratios.
//   npm run bench            (builds the wasm core first if it is missing)
import { existsSync } from "node:fs";
import { join } from "node:path";
import { performance } from "node:perf_hooks";
import { root, run } from "./toolchain.mjs";

if (!existsSync(join(root, "dist", "node.js"))) run("node", ["scripts/build.mjs"]);

const { BSplineCurve, init } = await import(join(root, "dist", "node.js"));
const { curveBasis, line } = await import("d3-shape");
await init();

const POINTS = 1000;
const PER_SEGMENT = 20;
const REPEATS = 31;
const points = Array.from({ length: POINTS }, (_, i) => [i * 3, Math.sin(i * 0.37) * 100]);
const flat = Float64Array.from(points.flat());

function median(fn) {
  for (let i = 0; i < 5; i++) fn(); // warm up
  const times = [];
  for (let i = 0; i < REPEATS; i++) {
    const start = performance.now();
    fn();
    times.push(performance.now() - start);
  }
  times.sort((a, b) => a - b);
  return times[Math.floor(times.length / 2)];
}

/** The notes' brute-force algorithm in plain JavaScript (matrix form + Horner), as a baseline. */
function jsSample(pts, per) {
  const out = new Float64Array(((pts.length - 3) * per + 1) * 2);
  let o = 0;
  for (let i = 3; i < pts.length; i++) {
    const [p0, p1, p2, p3] = [pts[i - 3], pts[i - 2], pts[i - 1], pts[i]];
    const co = [0, 1].map((a) => [
      (-p0[a] + 3 * p1[a] - 3 * p2[a] + p3[a]) / 6,
      (3 * p0[a] - 6 * p1[a] + 3 * p2[a]) / 6,
      (-3 * p0[a] + 3 * p2[a]) / 6,
      (p0[a] + 4 * p1[a] + p2[a]) / 6,
    ]);
    const steps = i === pts.length - 1 ? per + 1 : per;
    for (let j = 0; j < steps; j++) {
      const t = j / per;
      for (const [a, b, c, d] of co) out[o++] = ((a * t + b) * t + c) * t + d;
    }
  }
  return out;
}

const curve = new BSplineCurve(flat);
const sink = { moveTo() {}, lineTo() {}, bezierCurveTo() {}, closePath() {} };
const d3Line = line().curve(curveBasis).context(sink);

const rows = [
  ["construct curve (wasm)", median(() => new BSplineCurve(flat).free())],
  ["sample direct (wasm)", median(() => curve.sample(PER_SEGMENT))],
  [
    "sample forward differences (wasm)",
    median(() => curve.sample(PER_SEGMENT, { method: "forward-differences" })),
  ],
  ["sample direct (plain JS)", median(() => jsSample(points, PER_SEGMENT))],
  ["toBezier (wasm)", median(() => curve.toBezier())],
  ["d3-shape curveBasis path", median(() => d3Line(points))],
  [
    "setPoint + toBezier (wasm, one drag frame)",
    median(() => {
      curve.setPoint(500, 1, 2);
      curve.toBezier();
    }),
  ],
];

console.log(
  `\n${POINTS} control points, ${PER_SEGMENT} samples per segment, median of ${REPEATS} runs (Node ${process.versions.node})\n`,
);
const base = rows.find((r) => r[0] === "sample direct (plain JS)")[1];
for (const [name, ms] of rows) {
  console.log(
    `${name.padEnd(44)} ${ms.toFixed(3).padStart(9)} ms   ×${(ms / base).toFixed(2)} of plain-JS sampling`,
  );
}
const bez = rows.find((r) => r[0] === "toBezier (wasm)")[1];
const d3 = rows.find((r) => r[0] === "d3-shape curveBasis path")[1];
console.log(`\ntoBezier (wasm) / d3-shape curveBasis: ×${(bez / d3).toFixed(2)}`);
curve.free();
