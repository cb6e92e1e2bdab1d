// Runs every test: Rust (fmt, clippy for host and wasm32, unit + property + doc tests), the build,
// the TypeScript type check and lint, the Vitest unit tests, and the tests across the boundary
// (packed package, browser). Installs whatever is missing first.
//   npm test                 everything
//   npm test -- --skip-rust  skip the Rust stage (quicker when only web/ changed)
import { releaseCheck } from "./release-check.mjs";
import {
  ensureChromium,
  ensureNodeModules,
  ensureRustToolchain,
  root,
  run,
  step,
} from "./toolchain.mjs";

const skipRust = process.argv.includes("--skip-rust");
const started = Date.now();

ensureNodeModules();
ensureRustToolchain();
ensureChromium();

if (!skipRust) {
  step("Rust: cargo fmt --check");
  run("cargo", ["fmt", "--all", "--", "--check"]);
  step("Rust: cargo clippy (host)");
  run("cargo", ["clippy", "--workspace", "--all-targets", "--", "-D", "warnings"]);
  step("Rust: cargo clippy (wasm32-unknown-unknown)");
  run("cargo", [
    "clippy",
    "--workspace",
    "--target",
    "wasm32-unknown-unknown",
    "--",
    "-D",
    "warnings",
  ]);
  step("Rust: cargo clippy (wasm32, the standalone element's uniform cubic module)");
  run("cargo", [
    "clippy",
    "--package",
    "bspline-wasm",
    "--no-default-features",
    "--target",
    "wasm32-unknown-unknown",
    "--",
    "-D",
    "warnings",
  ]);
  step("Rust: cargo test (unit, property and doc tests)");
  run("cargo", ["test", "--workspace"]);
  step("Rust: cargo doc (broken doc links fail)");
  run("cargo", ["doc", "--no-deps", "--workspace"], {
    env: { ...process.env, RUSTDOCFLAGS: "-D warnings" },
  });
  // `npm test -- --skip-fuzz` skips this step (nightly Rust, about a minute and a half).
  if (!process.argv.includes("--skip-fuzz")) {
    step("Rust: fuzz the core for 60 s (scripts/fuzz.mjs)");
    run("node", ["scripts/fuzz.mjs", "--seconds", "60"]);
  }
}

step("Build (cargo + wasm-opt, tsc, esbuild, vite, API reference)");
run("node", ["scripts/build.mjs"]);

step("TypeScript: type check (tsc --noEmit)");
run("tsc", ["-p", "web/tsconfig.json"]);

step("Format and lint (biome check)");
run("biome", ["check", "."]);

step("Unit tests (vitest)");
run("vitest", ["run"]);

step("Benchmark, quick mode (all methods agree; timings are never checked)");
run("node", ["scripts/bench.mjs", "--quick"]);

step("Package and browser tests (vitest + playwright-core + Chromium)");
run("vitest", ["run", "--config", "tests/browser/vitest.config.ts"]);

step("Release check (npm pack contents, publint, are-the-types-wrong, size budgets)");
await releaseCheck();

console.log(`\n✔ All tests passed in ${Math.round((Date.now() - started) / 1000)} s (${root}).`);
