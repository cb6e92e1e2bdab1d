// The release check (#12): what `npm publish` would ship is exactly what the tests tested.
//   node scripts/release-check.mjs     run it on the current dist/ (after `node scripts/build.mjs`)
// Part of `npm test` (scripts/test.mjs). Every rule lives in the tables below:
// 1. `npm pack --dry-run --json` lists exactly the expected files: the metadata files, and the
//    files reachable from package.json's entry points by following the relative imports of the
//    shipped .js and .d.ts files (plus the .d.ts of each shipped module). A file nobody can reach
//    is dead weight (the exports map forbids deep imports); a reference to a file that is not
//    shipped (an import, a `new URL(…, import.meta.url)` asset, a source map) is a broken package.
//    Tests, the site, sources and generated internals never ship; nor does any bare import other
//    than a `node:` builtin (the package has no runtime dependencies).
// 2. publint reports nothing (not even a suggestion).
// 3. are-the-types-wrong (`attw --pack`) reports nothing under the "esm-only" profile: the package
//    is ESM-only by choice, so CommonJS resolution (node10, node16 from CJS) is not analysed.
// 4. The size budgets of #7, on the packed files, gzipped (level 9; 1 KB = 1000 bytes).
import { execFileSync } from "node:child_process";
import { mkdtempSync, readFileSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { dirname, join, posix } from "node:path";
import { fileURLToPath } from "node:url";
import { gzipSync } from "node:zlib";
import { fail } from "./toolchain.mjs";

const root = join(dirname(fileURLToPath(import.meta.url)), "..");

/** Files the package ships besides the code, whatever the code is. */
export const METADATA_FILES = ["package.json", "README.md", "LICENSE", "CHANGELOG.md"];

/** Never in the package, whatever else changes. */
export const FORBIDDEN = [
  { pattern: /^dist\/site\//, why: "the demo site" },
  { pattern: /^dist\/generated\/wasm-inline\./, why: "generated internals (the inlined core)" },
  { pattern: /^(web|tests|crates|scripts|docs|screenshots|target)\//, why: "sources and tests" },
  { pattern: /\.map$/, why: "a source map (the sources do not ship)" },
  { pattern: /(?<!\.d)\.ts$/, why: "TypeScript source" },
  { pattern: /\.tgz$/, why: "a tarball" },
];

/**
 * The budgets, gzipped: #7's 20 KB for the core of the notes' uniform cubic curve (the module
 * the standalone element inlines, also shipped as `bspline-lab/wasm-cubic`) and 55 KB for the
 * standalone element; the package's default module also carries #9's general curves (any degree,
 * knots, weights, de Boor, knot insertion, interpolation), which #7's budget predates: 40 KB.
 */
export const SIZE_BUDGETS = [
  {
    file: "dist/wasm/bspline_cubic.wasm",
    maxGzipBytes: 20_000,
    what: "the uniform cubic core (#7)",
  },
  {
    file: "dist/wasm/bspline_wasm_bg.wasm",
    maxGzipBytes: 40_000,
    what: "the package's core with general curves (#9)",
  },
  // #7's goal for the standalone element is 55 KB; it is missed since #9's general curves and
  // #11's lecturer features joined the shared figure (the benchmark reports the goal). Measured
  // 65.8 KB once the demo's strings, the attribute documentation and the general-curve drawing
  // left the bundle: of that, the inlined core is ~18 KB and the figure's and the element's
  // strings in both languages ~3 KB; the rest is the figure, the element and the library's API
  // (standalone.js exports it). #8's big-figure drawing (the static pass in slices, labels in
  // O(n)) and the figure's edit limits brought it to 70.4 KB; splitting the big modules along
  // their seams (curve.ts, the figure's document and pointer input, the element's figure) cost
  // 0.4 KB of module boundaries: 70.9 KB. The wasm-bindgen boundary (the cubic module's glue, its
  // externref table and start function, the generated export list and the transactional check)
  // added 1.6 KB: 72.5 KB (the boundary issue allows 2 KB over 70.9). #20's element fixes (the
  // intrinsics captured up front, adoption into another document, XML-safe captions, attribute
  // changes read once per task) added 0.6 KB and #19's print sketch (a curve in the print copy
  // before the core is there) 0.6 KB: 73.7 KB; #20's reduced canvas and its message in both
  // languages 0.4 KB: 74.1 KB. This line guards against growth.
  {
    file: "dist/standalone.js",
    maxGzipBytes: 74_500,
    what: "the standalone element (JS with the inlined core)",
  },
];

/** The analysis profile and ignore rules of are-the-types-wrong, with the reason for each. */
export const ATTW_ARGS = [
  // ESM-only is deliberate (docs/versioning.md): skip the node10 and node16-from-CJS resolutions.
  "--profile",
  "esm-only",
  // `bspline-lab/wasm` and `/wasm-cubic` are raw .wasm files for custom hosting, not modules.
  "--exclude-entrypoints",
  "./wasm",
  "./wasm-cubic",
];

const read = (path) => readFileSync(join(root, path), "utf8");

/** Every file path a package.json field points at: `exports` (all conditions), main, module, types. */
export function entryFiles(pkg) {
  const found = new Set();
  const walk = (value) => {
    if (typeof value === "string") found.add(posix.normalize(value));
    else if (value && typeof value === "object") Object.values(value).forEach(walk);
  };
  walk(pkg.exports);
  for (const field of ["main", "module", "types", "typings", "browser"]) walk(pkg[field]);
  return [...found].filter((f) => !f.includes("*"));
}

/**
 * What a shipped .js or .d.ts file refers to: `modules` (import/export … from, import(), module
 * augmentations, `/// <reference path>`, read by TypeScript's own pre-processor, so comments and
 * strings do not count) and `assets` (`new URL("x", import.meta.url)`, source maps), which are
 * relative to the file whether or not they start with "./".
 */
export function references(text, ts) {
  const info = ts.preProcessFile(text, true, true);
  const modules = [...info.importedFiles, ...info.referencedFiles].map((f) => f.fileName);
  const assets = [];
  for (const pattern of [
    /\bnew\s+URL\(\s*["'`]([^"'`:]+)["'`]\s*,\s*import\.meta\.url\s*\)/g,
    /^\/\/# sourceMappingURL=(?!data:)(\S+)$/gm,
  ]) {
    for (const match of text.matchAll(pattern)) assets.push(match[1]);
  }
  return { modules, assets };
}

/** What a relative specifier in `from` (a package path) names: the file, or its declarations. */
function resolveReference(from, specifier, isDeclaration) {
  const path = posix.normalize(posix.join(posix.dirname(from), specifier));
  if (!isDeclaration) return [path];
  if (path.endsWith(".js")) return [path.replace(/\.js$/, ".d.ts")];
  if (path.endsWith(".mjs")) return [path.replace(/\.mjs$/, ".d.mts")];
  if (/\.[a-z]+$/.test(path) && !path.endsWith(".d.ts")) return [path];
  return [path.endsWith(".d.ts") ? path : `${path}.d.ts`, `${path}/index.d.ts`];
}

/**
 * The files the package must ship: the metadata, the entry points and everything they reach, and
 * the declarations of each reached module. Also the problems found on the way: references to files
 * that would not be in the package, and bare imports (runtime dependencies).
 * @param exists (path) => whether the file is in the package
 * @param readText (path) => its text
 * @param ts the TypeScript compiler API (imported by the caller: on a fresh clone it is installed
 *   by scripts/test.mjs before this module's functions run)
 */
export function expectedFiles(pkg, exists, readText, ts) {
  const expected = new Set(METADATA_FILES);
  const problems = [];
  const queue = entryFiles(pkg);
  while (queue.length > 0) {
    const file = queue.shift();
    if (expected.has(file)) continue;
    expected.add(file);
    if (!exists(file)) {
      problems.push(`${file} is an entry point or referenced, but not built`);
      continue;
    }
    const isDeclaration = /\.d\.m?ts$/.test(file);
    if (!isDeclaration && !/\.m?js$/.test(file)) continue;
    // A module's .js and .d.ts ship together (a types-only module compiles to an empty .js).
    const companion = isDeclaration
      ? file.replace(/\.d\.(m?)ts$/, ".$1js")
      : file.replace(/\.(m?)js$/, ".d.$1ts");
    if (exists(companion)) queue.push(companion);
    const { modules, assets } = references(readText(file), ts);
    for (const specifier of modules) {
      if (specifier.startsWith("node:")) continue;
      if (!specifier.startsWith(".") && !specifier.startsWith("/")) {
        if (isDeclaration) continue; // a type from the environment (a lib, @types)
        problems.push(`${file} imports "${specifier}": the package has no runtime dependencies`);
        continue;
      }
      const candidates = resolveReference(file, specifier, isDeclaration);
      const hit = candidates.find(exists);
      if (hit) queue.push(hit);
      else problems.push(`${file} imports "${specifier}" (${candidates[0]}), which is not packed`);
    }
    for (const asset of assets) {
      const path = posix.normalize(posix.join(posix.dirname(file), asset));
      if (exists(path)) queue.push(path);
      else problems.push(`${file} refers to "${asset}" (${path}), which is not packed`);
    }
  }
  return { expected, problems };
}

function packList() {
  const out = execFileSync("npm", ["pack", "--dry-run", "--json", "--ignore-scripts"], {
    cwd: root,
    encoding: "utf8",
    stdio: ["ignore", "pipe", "pipe"],
  });
  return JSON.parse(out)[0].files.map((f) => f.path);
}

/** 1. The files of `npm pack --dry-run` against the expected list. */
export async function checkPackedFiles() {
  const { default: ts } = await import("typescript");
  const packed = packList();
  const packedSet = new Set(packed);
  const pkg = JSON.parse(read("package.json"));
  const { expected, problems } = expectedFiles(
    pkg,
    (path) => packedSet.has(path),
    (path) => read(path),
    ts,
  );
  for (const file of packed) {
    const forbidden = FORBIDDEN.find((f) => f.pattern.test(file));
    if (forbidden) problems.push(`${file} is packed: ${forbidden.why} must not ship`);
    else if (!expected.has(file)) {
      problems.push(`${file} is packed but no entry point reaches it (dead weight)`);
    }
  }
  for (const file of expected) {
    if (!packedSet.has(file) && !problems.some((p) => p.startsWith(file))) {
      problems.push(`${file} is expected but not packed`);
    }
  }
  return { name: `npm pack --dry-run: ${packed.length} files`, problems };
}

/** 2. publint, at its most thorough level. */
export async function checkPublint() {
  const { publint } = await import("publint");
  const { formatMessage } = await import("publint/utils");
  const pkg = JSON.parse(read("package.json"));
  const { messages } = await publint({ pkgDir: root, level: "suggestion", strict: true });
  return {
    name: "publint",
    problems: messages.map((m) => `${m.type}: ${formatMessage(m, pkg) ?? m.code}`),
  };
}

/** 3. are-the-types-wrong on the packed package. */
export function checkTypes() {
  const attw = join(root, "node_modules", ".bin", "attw");
  try {
    execFileSync(attw, ["--pack", ".", ...ATTW_ARGS, "--format", "ascii", "--no-color"], {
      cwd: root,
      encoding: "utf8",
      stdio: ["ignore", "pipe", "pipe"],
    });
    return { name: `are-the-types-wrong (${ATTW_ARGS.join(" ")})`, problems: [] };
  } catch (error) {
    const output = `${error.stdout ?? ""}${error.stderr ?? ""}`.trim();
    return { name: "are-the-types-wrong", problems: [output || String(error)] };
  }
}

/** 4. The size budgets, measured on the files of a real `npm pack`. */
export function checkSizes() {
  const dir = mkdtempSync(join(tmpdir(), "bspline-lab-release-"));
  try {
    const packed = JSON.parse(
      execFileSync("npm", ["pack", "--json", "--ignore-scripts", "--pack-destination", dir], {
        cwd: root,
        encoding: "utf8",
        stdio: ["ignore", "pipe", "pipe"],
      }),
    )[0];
    execFileSync("tar", ["-xzf", join(dir, packed.filename), "-C", dir]);
    const problems = [];
    const lines = [];
    for (const { file, maxGzipBytes, what } of SIZE_BUDGETS) {
      let bytes;
      try {
        bytes = readFileSync(join(dir, "package", file));
      } catch {
        problems.push(`${file} (${what}) is not in the package`);
        continue;
      }
      const gzipped = gzipSync(bytes, { level: 9 }).length;
      const line = `${file}: ${(gzipped / 1000).toFixed(1)} KB gzipped (budget ${maxGzipBytes / 1000} KB), ${(bytes.length / 1000).toFixed(1)} KB raw`;
      lines.push(line);
      if (gzipped > maxGzipBytes) problems.push(`${what} is over budget: ${line}`);
    }
    return {
      name: `size budgets (package ${(packed.size / 1000).toFixed(1)} KB)`,
      problems,
      lines,
    };
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

/** Runs every check, prints what each found, and exits with an error if any found a problem. */
export async function releaseCheck() {
  const results = [await checkPackedFiles(), await checkPublint(), checkTypes(), checkSizes()];
  let failed = 0;
  for (const { name, problems, lines = [] } of results) {
    console.log(`${problems.length === 0 ? "✔" : "✘"} ${name}`);
    for (const line of lines) console.log(`    ${line}`);
    for (const problem of problems) console.log(`    ✘ ${problem.replace(/\n/g, "\n      ")}`);
    if (problems.length > 0) failed++;
  }
  if (failed > 0) fail(`release check: ${failed} of ${results.length} checks found problems`);
}

if (process.argv[1] === fileURLToPath(import.meta.url)) await releaseCheck();
