// Compares two builds of the package (two dist/ folders) in one Node process, for changes of the
// boundary that must not change speed: each build is loaded twice as separate module graphs (each
// copy has its own glue and its own wasm instance), so the two copies of the first build are an
// A/A pair whose ratio shows this machine's noise next to the A/B ratio being judged.
//   node scripts/bench/compare-builds.mjs <dist A> <dist B> [--rounds 41]
// Cases, in rotated order every round: `pointAt` over 100,000 parameters of a 10,000-point curve;
// `sampleInto` of 10,000 points × 64 per segment (uniform cubic), and of a degree-5 non-uniform
// curve of 10,000 points × 16 (general). Prints medians and the ratios of per-round times.
import { resolve } from "node:path";
import { pathToFileURL } from "node:url";
import { median, pairedMedian, runRounds, seededRandom } from "./timing.mjs";

const [distA, distB] = process.argv.slice(2).filter((a) => !a.startsWith("--"));
if (!distA || !distB) {
  console.error("usage: node scripts/bench/compare-builds.mjs <dist A> <dist B> [--rounds N]");
  process.exit(2);
}
const roundsAt = process.argv.indexOf("--rounds");
const rounds = roundsAt > 0 ? Number(process.argv[roundsAt + 1]) : 41;

const POINTS = 10_000;
const random = seededRandom(17);
const coords = Float64Array.from({ length: 2 * POINTS }, () => random() * 1000);
const params = Float64Array.from({ length: 100_000 }, () => random() * (POINTS - 3));

async function loadCopy(dist, copy) {
  const url = `${pathToFileURL(resolve(dist, "node.js")).href}?copy=${copy}`;
  const lib = await import(url);
  await lib.init();
  const cubic = new lib.BSplineCurve(coords);
  const general = new lib.BSplineCurve(coords, { degree: 5 });
  const cubicOut = new Float64Array(2 * (cubic.segmentCount * 64 + 1));
  const generalOut = new Float64Array(2 * (general.segmentCount * 16 + 1));
  return {
    pointAt: () => {
      let s = 0;
      for (let i = 0; i < params.length; i++) s += cubic.pointAt(params[i])[0];
      return s;
    },
    sampleInto: () => cubic.sampleInto(cubicOut, 64),
    generalSampleInto: () => general.sampleInto(generalOut, 16),
  };
}

const builds = {
  A: await loadCopy(distA, "a1"),
  "A′": await loadCopy(distA, "a2"),
  B: await loadCopy(distB, "b"),
};
const operations = ["pointAt", "sampleInto", "generalSampleInto"];
const cases = operations.flatMap((op) =>
  Object.entries(builds).map(([build, fns]) => ({ id: `${op} ${build}`, run: fns[op] })),
);
const times = runRounds(cases, { rounds, warmup: 3 });
console.log(
  `A = ${distA}\nB = ${distB}\n${rounds} rounds, rotated; ratios are medians of per-round time ratios (> 1: faster than A)\n`,
);
console.log("operation            A ms    A′ ms    B ms   A/A′ (noise)   A/B");
for (const op of operations) {
  const t = (build) => times.get(`${op} ${build}`);
  const ratio = (x) => pairedMedian(t("A"), t(x), (a, b) => a / b);
  console.log(
    `${op.padEnd(18)} ${median(t("A")).toFixed(2).padStart(7)} ${median(t("A′")).toFixed(2).padStart(8)} ${median(t("B")).toFixed(2).padStart(7)}   ${ratio("A′").toFixed(3).padStart(12)} ${ratio("B").toFixed(3).padStart(7)}`,
  );
}
