// The benchmark's outputs: one Markdown table (printed, and written to docs/benchmark.md) and a
// hand-written SVG chart of throughput against curve size (docs/benchmark.svg).

import { BUDGETS } from "./sizes.mjs";
import { CASES } from "./workloads.mjs";

const int = (v) => Math.round(v).toLocaleString("en-US");
const fixed = (v, digits) =>
  v.toLocaleString("en-US", { maximumFractionDigits: digits, minimumFractionDigits: digits });
/** Three significant digits, thousands separated: 1,234 · 123 · 12.3 · 1.23 · 0.0123. */
export function sig(v) {
  if (!Number.isFinite(v)) return String(v);
  if (v > 0 && v < 0.001) return v.toExponential(1);
  if (v >= 100) return int(v);
  const digits = Math.max(0, 2 - Math.floor(Math.log10(Math.abs(v) || 1)));
  return fixed(v, Math.min(digits, 6));
}
const ratio = (v) => `${sig(v)}×`;
const ms = (v) => `${sig(v)} ms`;
const kB = (bytes) => `${fixed(bytes / 1000, 1)} kB`;
const verdict = (ok) => (ok ? "PASS" : "FAIL");

/** The column heading of a workload. */
export function workloadTitle(w) {
  return `${int(w.size.points)} points × ${w.size.per} (${int(w.samples)} samples)`;
}

/** Builds the one table, as a list of Markdown lines. */
export function renderTable(r) {
  const { workloads, goalAt, goals, setPoint, memory, sizes, frames } = r;
  const cols = workloads.length;
  const row = (label, cells, result = "") =>
    `| ${label} | ${[...cells, ...Array(cols - cells.length).fill("")].join(" | ")} | ${result} |`;
  const section = (title) => row(`**${title}**`, []);
  const lines = [
    `| measure | ${workloads.map(workloadTitle).join(" | ")} | result |`,
    `|---|${workloads.map(() => "--:|").join("")}---|`,
    section("Throughput, million output points per second (× tuned plain JS, reused array)"),
  ];
  let group;
  for (const c of CASES) {
    if (group !== Boolean(c.allocates)) {
      group = Boolean(c.allocates);
      lines.push(row(group ? "*new output array per call:*" : "*output into a reused array:*", []));
    }
    const cells = workloads.map((w) => {
      const s = w.stats[c.id];
      const mark = c.id === "bspline" && w.subset < w.samples ? "*" : "";
      return `${sig(s.mpps)}${mark} (${ratio(s.vsJs)})`;
    });
    let note = "";
    if (c.kind === "bezier") note = "Bézier points";
    if (c.kind === "roofline") note = "output-sized array, entries / 2";
    if (c.id === "bspline") {
      const extrapolated = workloads.filter((w) => w.subset < w.samples);
      note = extrapolated.length
        ? `*measured on ${extrapolated.map((w) => `${int(w.subset)} of ${int(w.samples)}`).join(", ")} points (evenly spread), time per point extrapolated to the whole output`
        : "";
    }
    if (c.id === "compute") note = "`bs_sample_begin` + `bs_sample_next` until done";
    if (c.id === "copy") note = "the same `out.set(staging window)` copies, no compute";
    lines.push(row(c.label, cells, note));
  }
  lines.push(section(`Goals of #7 (the verdict is on ${workloadTitle(goalAt)})`));
  for (const g of goals) {
    const cells = workloads.map((w) => ratio(g.value(w)));
    const v = g.value(goalAt);
    const q1 = g.q1(goalAt);
    lines.push(
      row(
        g.label,
        cells,
        `${ratio(v)} ${g.op} ${g.bound}: ${verdict(g.ok(v))} (from the fastest quarter of rounds: ${ratio(q1)}, ${verdict(g.ok(q1))})`,
      ),
    );
  }
  lines.push(
    row(
      `\`setPoint\` O(1): ${int(setPoint.large)} points within 3× of ${int(setPoint.small)}`,
      [],
      `${sig(setPoint.largeUs)} µs vs ${sig(setPoint.smallUs)} µs per call: ${ratio(setPoint.ratio)} ≤ 3: ${verdict(setPoint.ratio <= 3)}`,
    ),
    row(
      `wasm memory does not grow with the output (\`core().memoryBytes()\`, ${int(memory.points)}-point curve loaded)`,
      [],
      `${int(memory.before)} B before, ${int(memory.after)} B after sampling ${int(memory.samples)} points (sampleInto both methods, sample()): +${int(memory.grew)} B: ${verdict(memory.grew === 0)}`,
    ),
    row(
      "all methods agree (largest difference ÷ largest coordinate magnitude)",
      workloads.map((w) => (w.agreement.worst === 0 ? "0" : w.agreement.worst.toExponential(1))),
      `≤ 1e-9: ${verdict(workloads.every((w) => w.agreement.ok))}`,
    ),
    section("Sizes, gzip level 9 (1 kB = 1000 B)"),
    row(
      "uniform cubic `.wasm` (`bspline-lab/wasm-cubic`, inlined by the standalone element)",
      [],
      `${kB(sizes.cubic.raw)} raw, ${kB(sizes.cubic.gzip)} gzipped ≤ 20 kB (#7): ${verdict(sizes.cubic.gzip <= BUDGETS.cubicGzip)}`,
    ),
    row(
      "the package's `.wasm` (with #9's general curves)",
      [],
      `${kB(sizes.wasm.raw)} raw, ${kB(sizes.wasm.gzip)} gzipped: ${verdict(sizes.wasm.gzip <= BUDGETS.cubicGzip)} against #7's 20 kB (which predates #9), ${verdict(sizes.wasm.gzip <= BUDGETS.wasmGzip)} against 40 kB`,
    ),
    row(
      "`dist/standalone.js` (element + inlined core)",
      [],
      `${kB(sizes.standalone.raw)} raw, ${kB(sizes.standalone.gzip)} gzipped ≤ 55 kB: ${verdict(sizes.standalone.gzip <= BUDGETS.standaloneGzip)}`,
    ),
    row(
      "demo first load (`dist/site/index.html` + the JS, CSS, wasm it loads)",
      [],
      `${kB(sizes.demo.gzip)} gzipped (reported): ${sizes.demo.files.map((f) => `${f.file.replace(/^assets\//, "")} ${kB(f.gzip)}`).join(", ")}`,
    ),
  );
  if (frames) lines.push(...renderFrames(frames, cols));
  return lines;
}

/**
 * The rows of the drag measurement: per case (the element or the demo, a point count, the
 * default layers or every layer) the frame intervals and rate while dragging, the longest task
 * during the drag and after the first draw, and the time to the first draw.
 */
export function renderFrames(frames, cols = 3) {
  const row = (label, cells, result = "") =>
    `| ${label} | ${[...cells, ...Array(cols - cells.length).fill("")].join(" | ")} | ${result} |`;
  const section = (title) => row(`**${title}**`, []);
  const lines = [
    section(
      `Dragging one point in headless Chromium ${frames.version}: requestAnimationFrame intervals (idle frames between long ones included), long tasks (PerformanceObserver), time to first draw (reported, not asserted; #8's goals: no task over 100 ms after the first draw, 1,000 points at display rate, 10,000 at ≥ 20 frames/s)`,
    ),
  ];
  for (const m of frames.cases) {
    const who =
      m.what === "element"
        ? `\`<bspline-demo>\`, ${int(m.points)} points, ${m.layers} (\`${m.page}\`)`
        : `the demo (\`${m.page}\`), ${int(m.points)} points, ${m.layers}${m.points < m.asked ? ` (its limit; ${int(m.asked)} asked)` : ""}`;
    const drag =
      m.median === undefined
        ? `${m.frames} frame(s) only`
        : `median ${ms(m.median)} (${sig(1000 / m.median)} frames/s), p95 ${ms(m.p95)}, max ${ms(m.max)}, ${sig(m.fps)} frames/s overall`;
    const tasks = `longest task ${ms(m.longestDragTask)} during the drag, ${ms(m.longestTask)} after the first draw`;
    const extra = `${m.frames} frames, ${m.moves} moves, ${m.moved} point moved${m.errors.length ? `; page errors: ${m.errors.join("; ")}` : ""}`;
    lines.push(
      row(
        who,
        [],
        `${drag}; ${tasks}; first draw ${ms(m.firstDraw)} after navigation start (${extra})`,
      ),
    );
  }
  return lines;
}

/** Colour and dash of each case's line: wasm blue, JS peers green, d3 purple, rooflines grey. */
const STYLE = {
  sampleInto: ["#0072b2", ""],
  sampleIntoFd: ["#56b4e9", ""],
  sample: ["#003f6b", ""],
  toBezier: ["#6f9fd8", "8 3"],
  js: ["#009e73", ""],
  jsAlloc: ["#7fc97f", ""],
  bspline: ["#d55e00", ""],
  d3Open: ["#cc79a7", "8 3"],
  d3Basis: ["#8e3b76", "8 3"],
  fill: ["#444444", "5 4"],
  allocFill: ["#999999", "5 4"],
  compute: ["#e69f00", "2 3"],
  copy: ["#b8860b", "2 3"],
};

/** A tick label for 10^e: 10,000 · 1 · 0.01 · 1e-5. */
const tick = (e) => (e >= 0 ? int(10 ** e) : e >= -3 ? String(10 ** e) : `1e${e}`);

const xmlText = (s) => s.replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/`/g, "");

/** The chart: million points per second against the number of control points, both log scales. */
export function renderChart(r) {
  const { workloads, caption } = r;
  const W = 1000;
  const H = 700;
  const plot = { x: 80, y: 44, w: 440, h: 580 };
  const xs = workloads.map((w) => Math.log10(w.size.points));
  const values = workloads
    .flatMap((w) => CASES.map((c) => w.stats[c.id].mpps))
    .filter((v) => v > 0);
  const lo = Math.floor(Math.log10(Math.min(...values)));
  const hi = Math.ceil(Math.log10(Math.max(...values)));
  const [x0, x1] = [Math.min(...xs), Math.max(...xs)];
  const px = (lx) => plot.x + ((lx - x0) / (x1 - x0 || 1)) * plot.w;
  const py = (v) => plot.y + plot.h - ((Math.log10(v) - lo) / (hi - lo || 1)) * plot.h;
  const out = [
    `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 ${W} ${H}" width="${W}" height="${H}" font-family="system-ui, sans-serif" font-size="12">`,
    `<title>bspline-lab benchmark: million points per second against curve size</title>`,
    `<rect width="${W}" height="${H}" fill="#ffffff"/>`,
    `<text x="${plot.x}" y="24" font-size="15" font-weight="600">Throughput: million output points per second (log scale) against curve size (log scale)</text>`,
  ];
  for (let e = lo; e <= hi; e++) {
    const y = py(10 ** e);
    out.push(
      `<line x1="${plot.x}" x2="${plot.x + plot.w}" y1="${y}" y2="${y}" stroke="#e1e4e8"/>`,
      `<text x="${plot.x - 8}" y="${y + 4}" text-anchor="end">${tick(e)}</text>`,
    );
  }
  workloads.forEach((w, i) => {
    const x = px(xs[i]);
    out.push(
      `<line x1="${x}" x2="${x}" y1="${plot.y}" y2="${plot.y + plot.h}" stroke="#e1e4e8"/>`,
      `<text x="${x}" y="${plot.y + plot.h + 18}" text-anchor="middle">${int(w.size.points)}</text>`,
      `<text x="${x}" y="${plot.y + plot.h + 32}" text-anchor="middle" fill="#57606a">× ${w.size.per} per segment</text>`,
    );
  });
  out.push(
    `<rect x="${plot.x}" y="${plot.y}" width="${plot.w}" height="${plot.h}" fill="none" stroke="#8c959f"/>`,
  );
  out.push(
    `<text x="${plot.x + plot.w / 2}" y="${plot.y + plot.h + 52}" text-anchor="middle">control points (samples per segment below)</text>`,
  );
  CASES.forEach((c, k) => {
    const [color, pattern] = STYLE[c.id] ?? ["#000000", ""];
    const dash = pattern ? ` stroke-dasharray="${pattern}"` : "";
    const pts = workloads.map(
      (w, i) => `${px(xs[i]).toFixed(1)},${py(w.stats[c.id].mpps).toFixed(1)}`,
    );
    out.push(
      `<polyline points="${pts.join(" ")}" fill="none" stroke="${color}" stroke-width="2"${dash}/>`,
      ...pts.map((p, i) => {
        const [x, y] = p.split(",");
        // Hollow: extrapolated from a subset of the points (b-spline at the large sizes).
        const w = workloads[i];
        const hollow = c.id === "bspline" && w.subset < w.samples;
        return `<circle cx="${x}" cy="${y}" r="3.5" fill="${hollow ? "#ffffff" : color}" stroke="${color}" stroke-width="1.5"/>`;
      }),
    );
    const ly = plot.y + 8 + k * 22;
    const lx = plot.x + plot.w + 30;
    out.push(
      `<line x1="${lx}" x2="${lx + 24}" y1="${ly}" y2="${ly}" stroke="${color}" stroke-width="2"${dash}/>`,
      `<text x="${lx + 32}" y="${ly + 4}">${xmlText(c.label)}${c.id === "bspline" ? " (hollow: extrapolated)" : ""}</text>`,
    );
  });
  out.push(
    `<text x="${plot.x + plot.w + 30}" y="${plot.y + 8 + CASES.length * 22 + 10}" fill="#57606a">${xmlText(caption)}</text>`,
    "</svg>",
    "",
  );
  return out.join("\n");
}
