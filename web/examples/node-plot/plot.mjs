// Sampling a curve for a plot, from Node.js: `node plot.mjs > curve.svg` (or `npm start`).
//
// Writes an SVG with the control polygon, the curve as a polyline through `sample()`'s points and,
// on top, the same curve drawn exactly with cubic Bézier commands from `toBezier()`. Optional
// arguments: the samples per segment (default 16) and `closed`.
import { BSplineCurve, init } from "bspline-lab";

const samplesPerSegment = Number(process.argv[2] ?? 16);
const closed = process.argv.includes("closed");

// Control points P0…P6 in SVG coordinates (y down).
const points = [
  [40, 300],
  [120, 60],
  [300, 40],
  [380, 300],
  [560, 320],
  [600, 80],
  [440, 120],
];

await init(); // Node: reads the .wasm file from the installed package, no fetch

const curve = new BSplineCurve(points, { closed });
try {
  // segmentCount × samplesPerSegment + 1 points, interleaved [x0, y0, x1, y1, …]
  const samples = curve.sample(samplesPerSegment, { method: "forward-differences" });
  // 3 × segmentCount + 1 Bézier control points: B0 B1 B2 B3, then B4 B5 B6 for the next segment…
  const bezier = curve.toBezier();

  const num = (v) => Number(v.toFixed(3));
  const polyline = [];
  for (let i = 0; i < samples.length; i += 2) {
    polyline.push(`${i === 0 ? "M" : "L"}${num(samples[i])},${num(samples[i + 1])}`);
  }
  const cubics = [`M${num(bezier[0])},${num(bezier[1])}`];
  for (let i = 2; i < bezier.length; i += 6) {
    const c = Array.from(bezier.subarray(i, i + 6), num);
    cubics.push(`C${c[0]},${c[1]} ${c[2]},${c[3]} ${c[4]},${c[5]}`);
  }
  const polygon = points.map(([x, y]) => `${x},${y}`).join(" ");

  process.stdout.write(`<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 640 360" width="640" height="360">
  <${closed ? "polygon" : "polyline"} id="control-polygon" points="${polygon}" fill="none" stroke="#8c959f"/>
  <path id="bezier" d="${cubics.join(" ")}" fill="none" stroke="#0072b2" stroke-width="6" stroke-opacity="0.3"/>
  <path id="samples" d="${polyline.join(" ")}" fill="none" stroke="#d55e00" stroke-width="1.5"/>
</svg>
`);
  console.error(
    `${curve.segmentCount} segments, ${samples.length / 2} samples, ${(bezier.length - 2) / 6} Bézier cubics`,
  );
} finally {
  curve.free(); // optional: releases the core's cached copy of the curve now
}
