// The benchmark of issue #7, in one Node process: the wasm core's sampling (sampleInto, sample,
// toBezier) against a tuned plain-JavaScript sampler, the `b-spline` package, d3-shape's
// curveBasis and the two fill rooflines, at 100, 10,000 and 1,000,000 control points; the goals
// as PASS/FAIL lines; sizes against their budgets; and the frame rate of a drag in headless
// Chromium. Prints one table and writes it to docs/benchmark.md and docs/performance.md's
// section, with a chart in docs/benchmark.svg. No goal or timing ever makes it fail: only a
// disagreement between methods (or a drag that moved nothing, which would measure nothing).
//   npm run bench                      full run (about two minutes; builds first if dist/ is missing)
//   node scripts/bench.mjs --quick     tiny sizes, few rounds: checks that all methods agree (CI)
//   … --no-browser                     skip the Chromium frame-rate measurement
//   … --browser-only                   only the Chromium measurement, printed (no docs written)
import { existsSync, mkdirSync, readFileSync, writeFileSync } from "node:fs";
import { cpus, loadavg } from "node:os";
import { join } from "node:path";
import { pathToFileURL } from "node:url";
import { measureFrames } from "./bench/browser.mjs";
import { measureMemory, measureSetPoint } from "./bench/library.mjs";
import { renderChart, renderFrames, renderTable, workloadTitle } from "./bench/report.mjs";
import { measureSizes } from "./bench/sizes.mjs";
import { median, pairedMedian, percentile } from "./bench/timing.mjs";
import { CASES, runWorkload } from "./bench/workloads.mjs";
import { root, run, step } from "./toolchain.mjs";

const quick = process.argv.includes("--quick");
const loadBefore = loadavg()[0];
const browser = !process.argv.includes("--no-browser");
const browserOnly = process.argv.includes("--browser-only");

if (!existsSync(join(root, "dist", "node.js"))) run("node", ["scripts/build.mjs"]);
const load = (path) => import(pathToFileURL(join(root, "dist", path)).href);
/** The drag measurement's settings: tiny in quick mode (CI), #8's sizes otherwise. */
const FRAMES = quick
  ? { root, counts: [100], ms: 300, minFrames: 2 }
  : { root, counts: [1000, 10_000], ms: 2000 };
if (browserOnly) {
  step("Benchmark: dragging in headless Chromium");
  const frames = await measureFrames(FRAMES);
  console.log(`\n${renderFrames(frames).join("\n")}\n`);
  process.exit(frames.cases.some((m) => m.moved !== 1) ? 1 : 0);
}
const { BSplineCurve, init } = await load("node.js");
const { core } = await load("core/raw.js");
await init();
const lib = { BSplineCurve, core };

// At 1,000,000 points, 4 samples per segment keeps the output (3,999,989 points) under the
// library's limit of 4,000,000 points per sampling.
const SIZES = quick
  ? [
      { points: 8, per: 8, warmup: 1, rounds: 3, minMs: 0.2 },
      { points: 60, per: 16, warmup: 1, rounds: 3, minMs: 0.2 },
    ]
  : [
      { points: 100, per: 64, warmup: 3, rounds: 31, minMs: 2 },
      { points: 10_000, per: 64, warmup: 3, rounds: 31, minMs: 2, bsplineSubset: 32 },
      { points: 1_000_000, per: 4, warmup: 2, rounds: 11, minMs: 2, bsplineSubset: 2 },
    ];
const GOAL_POINTS = quick ? 60 : 10_000;

step(`Benchmark${quick ? " (quick: agreement only, timings meaningless)" : ""}`);
const workloads = SIZES.map((size) => {
  console.log(`  ${size.points.toLocaleString("en-US")} points × ${size.per} …`);
  const w = runWorkload(size, lib);
  const t = (id) => w.times.get(id);
  const points = (id) => w.outPoints[id];
  const rate = (id) => (x) => points(id) / x;
  // Ratios to the tuned JS sampler: round by round within its group of rounds (the cases that
  // reuse their array), as a ratio of medians for the cases timed in the other group.
  const vsJs = (id, allocates) =>
    allocates
      ? rate(id)(median(t(id))) / rate("js")(median(t("js")))
      : pairedMedian(t(id), t("js"), (a, b) => rate(id)(a) / rate("js")(b));
  w.stats = Object.fromEntries(
    CASES.map(({ id, allocates }) => [
      id,
      {
        median: median(t(id)),
        mpps: points(id) / median(t(id)) / 1000,
        vsJs: vsJs(id, allocates),
      },
    ]),
  );
  /** Median over rounds of time(b) / time(a): how many times faster a is than b. */
  w.faster = (a, b) => pairedMedian(t(b), t(a), (tb, ta) => tb / ta);
  /** The same from the fastest quarter of each case's rounds (noise here only ever adds time). */
  w.fasterQ1 = (a, b) => percentile(t(b), 25) / percentile(t(a), 25);
  return w;
});
const goalAt = workloads.find((w) => w.size.points === GOAL_POINTS);
const goals = [
  ["`sampleInto` direct ≥ 1.5× tuned JS, reused array", "js", "sampleInto", 1.5],
  ["`sampleInto` forward differences ≥ 1.5× tuned JS, reused array", "js", "sampleIntoFd", 1.5],
  ["`sampleInto` direct ≥ 0.8 of `fill()` on a reused array", "fill", "sampleInto", 0.8],
  ["`sample()` ≥ 1.0× tuned JS, new array", "jsAlloc", "sample", 1.0],
  ["`sample()` ≥ 0.7 of allocate-and-fill", "allocFill", "sample", 0.7],
].map(([label, peer, id, bound]) => ({
  label,
  op: "≥",
  bound,
  value: (w) => w.faster(id, peer),
  q1: (w) => w.fasterQ1(id, peer),
  ok: (v) => v >= bound,
}));

console.log("  setPoint, wasm memory, sizes …");
const setPoint = measureSetPoint(
  lib,
  quick ? { rounds: 3, warmup: 1, large: 2000, batch: 200 } : { rounds: 21, warmup: 3 },
);
const memory = measureMemory(lib, quick ? { points: 10_000, per: 4 } : {});
const sizes = measureSizes(join(root, "dist"));
let frames;
if (browser) {
  console.log("  dragging in headless Chromium …");
  frames = await measureFrames(FRAMES);
}

const when = new Date().toISOString().slice(0, 10);
const caption = `Node ${process.versions.node}, ${cpus().length} × ${cpus()[0]?.model ?? "CPU"}, ${when}${quick ? " (quick mode)" : ""}`;
const loadNote = `load average ${loadBefore.toFixed(1)} at the start, ${loadavg()[0].toFixed(1)} at the end (shared machine)`;
const result = { workloads, goalAt, goals, setPoint, memory, sizes, frames, caption };
const table = renderTable(result);
const rounds = SIZES.map((s) => `${s.rounds} (+${s.warmup} warm-up)`).join(", ");
const header = [
  `Benchmark of ${caption}; ${loadNote}. Random control points in [0, 1000)², open curves.`,
  `Medians of ${rounds} rounds at the ${SIZES.length} sizes; each case timed once per round, the`,
  `cases in rotated order (a case faster than ${SIZES[0].minMs} ms repeated within its timing).`,
  "The cases that allocate their output run in their own rounds, after those that reuse an array:",
  "freeing and mapping arrays of megabytes slows whatever runs next. Ratios between cases of one",
  "group are medians of per-round ratios; the × tuned-JS column of an allocating case is a ratio of",
  `medians. Goals are evaluated on ${workloadTitle(goalAt)}, the workload of issue #7; each goal`,
  "line also gives the ratio of the two cases' 25th-percentile times, since the neighbours' load",
  "only ever adds time and can move a median when it hits more than half of the rounds.",
].join(" ");
console.log(`\n${header}\n\n${table.join("\n")}\n`);

const disagreements = workloads.filter((w) => !w.agreement.ok);
for (const w of disagreements) {
  console.error(`✘ methods disagree at ${workloadTitle(w)}: ${JSON.stringify(w.agreement.checks)}`);
}
const brokenDrags = frames ? frames.cases.filter((m) => m.moved !== 1) : [];
for (const m of brokenDrags) {
  console.error(
    `✘ the ${m.what} drag (${m.points} points, ${m.layers}) moved ${m.moved} points instead of 1: the frame rate measured nothing`,
  );
}
if (disagreements.length > 0 || brokenDrags.length > 0) process.exit(1);

// A full run writes the committed docs; a quick run writes the same files to tests/.tmp/ (ignored).
const docs = quick ? join(root, "tests", ".tmp") : join(root, "docs");
const base = quick ? "benchmark-quick" : "benchmark";
mkdirSync(docs, { recursive: true });
const md = [
  "# Benchmark",
  "",
  `Written by \`npm run bench\` (\`scripts/bench.mjs\`); the chart is [${base}.svg](${base}.svg).`,
  "",
  header,
  "",
  ...table,
  "",
];
writeFileSync(join(docs, `${base}.md`), md.join("\n"));
writeFileSync(join(docs, `${base}.svg`), renderChart(result));
console.log(`Wrote ${join(docs, base)}.md and .svg.`);
if (!quick) {
  // docs/performance.md shows the same table, between its two markers.
  const readme = join(root, "docs", "performance.md");
  const text = readFileSync(readme, "utf8");
  const start = "<!-- benchmark:start -->";
  const end = "<!-- benchmark:end -->";
  const a = text.indexOf(start);
  const b = text.indexOf(end);
  if (a >= 0 && b > a) {
    const block = [start, "", header, "", ...table, "", end].join("\n");
    writeFileSync(readme, text.slice(0, a) + block + text.slice(b + end.length));
    console.log("Updated the table in docs/performance.md.");
  }
}
if (quick) console.log("✔ All methods agree (quick mode checks agreement, never timings).");
