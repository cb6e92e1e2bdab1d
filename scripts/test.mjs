// Runs the tests. Installs whatever is missing first.
//   npm test                  everything a change needs: Rust (fmt, clippy for host and wasm32,
//                             unit + property + doc tests, docs), the build, the TypeScript type
//                             check and lint, the Vitest unit tests, the quick benchmark, the
//                             packed package and browser tests, the release check
//   npm test -- --skip-rust   without the Rust stages (quicker when only web/ changed)
//   npm run test:soak         the soak tests (= node scripts/test.mjs --soak): the long-session
//                             and big-figure browser tests, the full benchmark, 60 s of fuzzing;
//                             builds first only if dist/ is missing. `--skip-fuzz` skips the fuzzing.
//
// Independent stages run at the same time (at most JOBS at once; `--jobs N` changes it): the Rust
// checks (their own target directory, target/checks, so that cargo's lock does not make them wait
// for the build's cargo or the other way round) beside the build, then the web stages that need
// the build. One running stage prints as it goes; the others' output is held and printed, in one
// block, when each ends. At the end: each stage's wall time and result. A failed stage skips the
// stages that need it; the others still run, and the exit code is non-zero.
import { spawn } from "node:child_process";
import { existsSync, lstatSync } from "node:fs";
import { join } from "node:path";
import {
  ensureChromium,
  ensureNodeModules,
  ensureRustToolchain,
  root,
  step,
} from "./toolchain.mjs";

const args = process.argv.slice(2);
const soak = args.includes("--soak");
const skipRust = args.includes("--skip-rust");
const skipFuzz = args.includes("--skip-fuzz");
const jobsAt = args.indexOf("--jobs");
/** Stages at once: on 2 cores, 3 keeps both busy while one stage waits (npm, a browser). */
const JOBS = jobsAt >= 0 ? Number(args[jobsAt + 1]) : soak ? 1 : 3;
const started = Date.now();

// A shared node_modules (a symlink, as in a git worktree that borrows the main checkout's) is
// left alone: `npm ci` would empty the directory it points to, for every checkout using it.
if (
  existsSync(join(root, "node_modules")) &&
  lstatSync(join(root, "node_modules")).isSymbolicLink()
) {
  console.log("node_modules is a symlink (a shared install): not checking it with npm ci.");
} else {
  ensureNodeModules();
}
if (!skipRust) ensureRustToolchain();
ensureChromium();

const color = process.stdout.isTTY ? { FORCE_COLOR: "1", CARGO_TERM_COLOR: "always" } : {};
/** The Rust checks' own target directory (see the header). */
const checks = { CARGO_TARGET_DIR: join(root, "target", "checks") };
/** Broken doc links fail: the checks' `cargo doc` and the build's API reference (api-docs.mjs). */
const docs = { RUSTDOCFLAGS: "-D warnings" };
const deny = ["--", "-D", "warnings"];

/**
 * The stages: `run` is a command line (or a function, run in this process); `needs` names the
 * stages it waits for. Listed in the order they start when several are ready.
 */
const stages = soak
  ? [
      !existsSync(join(root, "dist", "site", "index.html")) && {
        name: "Build (dist/ is missing)",
        run: ["node", "scripts/build.mjs"],
      },
      {
        name: "Soak browser tests (long session, big figures)",
        run: ["vitest", "run", "--config", "tests/browser/vitest.config.ts"],
        env: { BSPLINE_SOAK: "1" },
        needs: ["Build (dist/ is missing)"],
      },
      {
        name: "Benchmark, full (writes docs/benchmark.md and the README's table)",
        run: ["node", "scripts/bench.mjs"],
        needs: ["Build (dist/ is missing)"],
      },
      !skipRust &&
        !skipFuzz && {
          name: "Rust: fuzz the core for 60 s (scripts/fuzz.mjs)",
          run: ["node", "scripts/fuzz.mjs", "--seconds", "60"],
        },
    ]
  : [
      ...(skipRust
        ? []
        : [
            { name: "Rust: cargo fmt --check", run: ["cargo", "fmt", "--all", "--", "--check"] },
            {
              name: "Rust: cargo clippy (host, all targets)",
              run: ["cargo", "clippy", "--workspace", "--all-targets", ...deny],
              env: checks,
              needs: ["Rust: cargo fmt --check"],
            },
            {
              name: "Rust: cargo clippy (wasm32)",
              run: [
                "cargo",
                "clippy",
                "--workspace",
                "--target",
                "wasm32-unknown-unknown",
                ...deny,
              ],
              env: checks,
              needs: ["Rust: cargo clippy (host, all targets)"],
            },
            {
              name: "Rust: cargo clippy (wasm32, the element's uniform cubic module)",
              run: [
                "cargo",
                "clippy",
                "--package",
                "bspline-wasm",
                "--no-default-features",
                "--target",
                "wasm32-unknown-unknown",
                ...deny,
              ],
              env: checks,
              needs: ["Rust: cargo clippy (wasm32)"],
            },
            {
              name: "Rust: cargo test (unit, property and doc tests)",
              run: ["cargo", "test", "--workspace"],
              env: checks,
              needs: ["Rust: cargo clippy (wasm32, the element's uniform cubic module)"],
            },
            {
              // bspline-core's docs are built (with the same flags) by the build, for the site.
              name: "Rust: cargo doc of bspline-wasm (broken doc links fail)",
              run: ["cargo", "doc", "--no-deps", "--package", "bspline-wasm"],
              env: { ...checks, ...docs },
              needs: ["Rust: cargo test (unit, property and doc tests)"],
            },
          ]),
      { name: "Format and lint (biome check)", run: ["biome", "check", "."] },
      {
        name: "Build (cargo + wasm-opt, tsc, esbuild, vite, API reference incl. cargo doc)",
        run: ["node", "scripts/build.mjs"],
        env: docs,
      },
      {
        name: "Package and browser tests (vitest + playwright-core + Chromium)",
        run: ["vitest", "run", "--config", "tests/browser/vitest.config.ts"],
        needs: ["Build"],
      },
      {
        name: "TypeScript: type check (tsc --noEmit)",
        run: ["tsc", "-p", "web/tsconfig.json"],
        needs: ["Build"],
      },
      { name: "Unit tests (vitest)", run: ["vitest", "run"], needs: ["Build"] },
      {
        name: "Benchmark, quick mode (all methods agree; timings are never checked)",
        run: ["node", "scripts/bench.mjs", "--quick"],
        needs: ["Build"],
      },
      {
        name: "Release check (npm pack contents, publint, are-the-types-wrong, size budgets)",
        run: ["node", "scripts/release-check.mjs"],
        needs: ["Build"],
      },
    ];

const plan = stages
  .filter(Boolean)
  .map((s) => ({ ...s, status: "waiting", seconds: 0, lines: [] }));
/** A stage's `needs` entry matches a stage whose name is, or starts with, it. */
const need = (name) => plan.find((s) => s.name === name || s.name.startsWith(`${name} `));

let live = null;
const write = (text) => process.stdout.write(text);

function finish(stage, ok) {
  stage.status = ok ? "passed" : "failed";
  stage.seconds = (Date.now() - stage.started) / 1000;
  const result = `${ok ? "✔" : "✖"} ${stage.name}: ${ok ? "passed" : "FAILED"} in ${stage.seconds.toFixed(1)} s`;
  if (live === stage) {
    write(`${result}\n`);
    live = null;
    // The next running stage (the one started first) prints from now on, its output so far first.
    const next = plan.find((s) => s.status === "running");
    if (next) {
      live = next;
      write(
        `\n▶ ${next.name} (running since ${Math.round((Date.now() - next.started) / 1000)} s)\n`,
      );
      write(next.lines.join(""));
      next.lines = [];
    }
  } else {
    write(`\n┌─ ${stage.name} (ran alongside; its output):\n`);
    write(stage.lines.join(""));
    write(`└─ ${result}\n`);
    stage.lines = [];
  }
}

/** Starts a stage: its output goes to the screen if it is the live one, else into its buffer. */
function start(stage) {
  stage.status = "running";
  stage.started = Date.now();
  if (!live) {
    live = stage;
    step(stage.name);
  } else {
    console.log(`  (started alongside: ${stage.name})`);
  }
  const [command, ...rest] = stage.run;
  return new Promise((done) => {
    const child = spawn(command, rest, {
      cwd: root,
      env: { ...process.env, ...color, ...stage.env },
      stdio: ["ignore", "pipe", "pipe"],
    });
    // Whole lines only, so that a block printed in between never splits one.
    let partial = "";
    const take = (chunk) => {
      const text = partial + chunk.toString();
      const end = text.lastIndexOf("\n") + 1;
      partial = text.slice(end);
      if (end === 0) return;
      if (live === stage) write(text.slice(0, end));
      else stage.lines.push(text.slice(0, end));
    };
    child.stdout.on("data", take);
    child.stderr.on("data", take);
    child.on("error", (error) => {
      stage.lines.push(`could not start ${command}: ${error.message}\n`);
      if (live === stage) write(stage.lines.pop());
    });
    child.on("close", (code) => {
      if (partial) take("\n");
      finish(stage, code === 0);
      done();
    });
  });
}

const running = new Set();
await new Promise((allDone) => {
  const schedule = () => {
    for (const stage of plan) {
      if (stage.status !== "waiting") continue;
      const needs = (stage.needs ?? []).map(need).filter(Boolean);
      if (needs.some((n) => n.status === "failed" || n.status === "skipped")) {
        stage.status = "skipped";
        continue;
      }
      if (running.size >= JOBS || needs.some((n) => n.status !== "passed")) continue;
      const run = start(stage).then(() => {
        running.delete(run);
        schedule();
      });
      running.add(run);
    }
    if (running.size === 0) allDone();
  };
  schedule();
});

const total = Math.round((Date.now() - started) / 1000);
const failed = plan.filter((s) => s.status === "failed");
const mark = { passed: "✔", failed: "✖", skipped: "–", waiting: "–" };
console.log(`\nSummary (${soak ? "npm run test:soak" : "npm test"}, ${root}):`);
for (const s of plan) {
  const time = s.status === "skipped" ? "skipped" : `${s.seconds.toFixed(1).padStart(6)} s`;
  console.log(`  ${mark[s.status]} ${time.padStart(8)}  ${s.name}`);
}
console.log(
  failed.length === 0
    ? `✔ All ${plan.length} stages passed in ${total} s (wall time).`
    : `✖ ${failed.length} of ${plan.length} stages failed (${failed.map((s) => s.name).join("; ")}); ${total} s in all.`,
);
process.exit(failed.length === 0 ? 0 : 1);
