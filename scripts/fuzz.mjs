// Fuzzes the Rust core for a bounded time: the cargo-fuzz targets in crates/bspline-core/fuzz
// (a workspace of their own, built with nightly Rust; the project itself stays on stable).
// Installs nightly Rust (minimal profile) and cargo-fuzz when they are missing.
//   node scripts/fuzz.mjs                   every target, 60 s in all
//   node scripts/fuzz.mjs --seconds 600     every target, 600 s in all
//   node scripts/fuzz.mjs curve --seconds 300
// A crash, a panic, a broken invariant or an input slower than 10 s fails the run and leaves the
// input in crates/bspline-core/fuzz/artifacts/<target>/; make it a named regression test in
// crates/bspline-core/tests/properties/regressions.rs. `npm test` runs this; `--skip-fuzz` skips it.
import { spawnSync } from "node:child_process";
import { join } from "node:path";
import { fail, root, run, step } from "./toolchain.mjs";

const TARGETS = ["curve", "functions", "general"];
/** Pinned, like every other tool the scripts install. */
const CARGO_FUZZ_VERSION = "0.13.2";
const fuzzDir = join(root, "crates", "bspline-core", "fuzz");

const args = process.argv.slice(2);
const secondsAt = args.indexOf("--seconds");
const seconds = secondsAt >= 0 ? Number(args[secondsAt + 1]) : 60;
if (!Number.isInteger(seconds) || seconds < 1) fail("--seconds wants a whole number of seconds");
const named = args.filter((a, i) => !a.startsWith("--") && (secondsAt < 0 || i !== secondsAt + 1));
const unknown = named.filter((t) => !TARGETS.includes(t));
if (unknown.length > 0)
  fail(`unknown fuzz target ${unknown[0]}; the targets are ${TARGETS.join(", ")}`);
const targets = named.length > 0 ? named : TARGETS;

function works(command, commandArgs) {
  const result = spawnSync(command, commandArgs, { stdio: "ignore", cwd: fuzzDir });
  return !result.error && result.status === 0;
}

if (!works("rustup", ["run", "nightly", "rustc", "--version"])) {
  step("Installing nightly Rust (minimal profile) for cargo fuzz");
  run("rustup", ["toolchain", "install", "nightly", "--profile", "minimal"]);
}
if (!works("cargo", ["fuzz", "--version"])) {
  step(`Installing cargo-fuzz ${CARGO_FUZZ_VERSION}`);
  run("cargo", ["install", "--force", "cargo-fuzz", "--version", CARGO_FUZZ_VERSION]);
}

step(`Fuzz: build the targets (${targets.join(", ")})`);
// `cargo fuzz build` takes one target or none (then all).
for (const target of targets.length === TARGETS.length ? [undefined] : targets) {
  run("cargo", ["+nightly", "fuzz", "build", ...(target ? [target] : [])], { cwd: fuzzDir });
}

const each = Math.max(1, Math.floor(seconds / targets.length));
for (const target of targets) {
  step(`Fuzz: ${target} for ${each} s`);
  run(
    "cargo",
    [
      "+nightly",
      "fuzz",
      "run",
      target,
      "--",
      `-max_total_time=${each}`,
      "-timeout=10",
      "-verbosity=0",
      "-print_final_stats=1",
    ],
    { cwd: fuzzDir },
  );
}
