// Finds or installs every tool the build and the tests need, so that a fresh machine needs only
// cargo (rustup) and node. Plain Node built-ins only: this runs before `npm ci`.
import { execFileSync, spawnSync } from "node:child_process";
import { existsSync, lstatSync, readFileSync, statSync } from "node:fs";
import { delimiter, dirname, join } from "node:path";
import { fileURLToPath } from "node:url";

export const root = join(dirname(fileURLToPath(import.meta.url)), "..");
/** The core's file name in web/src/wasm/ and dist/wasm/ (the package's `./wasm` export). */
export const WASM_FILE_NAME = "bspline_wasm_bg.wasm";
/** The uniform cubic module (no general curves): the standalone element inlines it, and the
 * package ships it as `bspline-lab/wasm-cubic` for hosts that only need the notes' curve. */
export const CUBIC_WASM_FILE_NAME = "bspline_cubic.wasm";
/** The wasm-bindgen glue of each module (`--out-name`): `web/src/wasm/<name>.js` and `.d.ts`. One
 * glue belongs to one module, and keeps the first instance it is given. */
export const PACKAGE_GLUE_NAME = "bspline_wasm";
export const CUBIC_GLUE_NAME = "bspline_cubic";
export const CHROMIUM = process.env.CHROMIUM_PATH || "/usr/bin/chromium";

// npm scripts put node_modules/.bin on PATH; make sure direct `node scripts/x.mjs` runs do too
// (binaryen's wasm-opt is there) and that cargo-installed tools are found.
const home = process.env.HOME || "/root";
process.env.PATH = [
  join(root, "node_modules", ".bin"),
  join(home, ".cargo", "bin"),
  process.env.PATH,
].join(delimiter);

export function step(message) {
  console.log(`\n▶ ${message}`);
}

export function fail(message) {
  console.error(`\n✖ ${message}`);
  process.exit(1);
}

/** Runs a command with inherited stdio; exits the process with a clear message if it fails. */
export function run(command, args, options = {}) {
  const result = spawnSync(command, args, { stdio: "inherit", cwd: root, ...options });
  if (result.error) fail(`could not start ${command}: ${result.error.message}`);
  if (result.status !== 0) fail(`${command} ${args.join(" ")} failed (exit code ${result.status})`);
}

function output(command, args) {
  try {
    return execFileSync(command, args, {
      encoding: "utf8",
      stdio: ["ignore", "pipe", "ignore"],
    }).trim();
  } catch {
    return undefined;
  }
}

function checkNode() {
  const [major, minor] = process.versions.node.split(".").map(Number);
  if (major < 20 || (major === 20 && minor < 19)) {
    fail(`Node.js ${process.versions.node} is too old: bspline-lab needs Node.js 20.19 or newer.`);
  }
}

/**
 * Rust with the wasm32 target: `rust-toolchain.toml` names the target, and rustup installs it
 * with the toolchain. Checked here only to say what is wrong when rustup is missing or too old.
 */
export function ensureRustToolchain() {
  checkNode();
  if (!output("cargo", ["--version"])) {
    fail(
      "cargo was not found. Install Rust with rustup (https://rustup.rs), then run this command again.",
    );
  }
  // With no arguments, `rustup toolchain install` (rustup ≥ 1.28) installs what
  // rust-toolchain.toml names, its targets and components included; instant when all are there.
  output("rustup", ["toolchain", "install"]);
  const targets = output("rustup", ["target", "list", "--installed"]);
  if (targets === undefined) {
    fail(
      "rustup was not found: the wasm32 target is installed through rustup (https://rustup.rs).",
    );
  }
  if (!targets.split("\n").includes("wasm32-unknown-unknown")) {
    fail(
      "rustup did not install the wasm32-unknown-unknown target that rust-toolchain.toml names " +
        "(rustup 1.28 or newer does): run `rustup target add wasm32-unknown-unknown`.",
    );
  }
}

/** The wasm-bindgen version that crates/bspline-wasm pins (`wasm-bindgen = "=X"`). */
export function wasmBindgenVersion() {
  const manifest = readFileSync(join(root, "crates", "bspline-wasm", "Cargo.toml"), "utf8");
  const pinned = /^wasm-bindgen\s*=\s*\{[^}]*version\s*=\s*"=([0-9.]+)"/m.exec(manifest);
  if (!pinned) fail("crates/bspline-wasm/Cargo.toml must pin wasm-bindgen exactly (=X.Y.Z)");
  return pinned[1];
}

/** The wasm-pack version the build uses (installed from crates.io; npm's wasm-pack downloads a
 * binary at install time, which fails on machines that only reach package registries). */
export const WASM_PACK_VERSION = "0.15.1";

/** `cargo install`s `crate` at `version` unless `command --version` already prints it. */
function ensureCargoTool(command, crate, version) {
  const found = output(command, ["--version"]);
  if (found?.split(/\s+/).includes(version)) return;
  step(
    `Installing ${crate} ${version} from crates.io (cargo install; a few minutes, once per machine)` +
      (found ? ` (found ${found})` : ""),
  );
  const started = Date.now();
  run("cargo", ["install", crate, "--version", version]);
  console.log(`${crate} ${version} installed in ${Math.round((Date.now() - started) / 1000)} s`);
}

/** wasm-pack and the wasm-bindgen CLI of the pinned version (wasm-pack would otherwise install
 * the CLI itself on every build that finds none on PATH). */
export function ensureWasmTools() {
  ensureRustToolchain();
  ensureCargoTool("wasm-bindgen", "wasm-bindgen-cli", wasmBindgenVersion());
  ensureCargoTool("wasm-pack", "wasm-pack", WASM_PACK_VERSION);
}

/** `npm ci` when node_modules is missing or older than package-lock.json. */
export function ensureNodeModules() {
  checkNode();
  // A node_modules that is a link (a second worktree sharing one install) is left alone: `npm ci`
  // would empty the folder it points to under the other checkout's feet.
  const link = join(root, "node_modules");
  if (existsSync(link) && lstatSync(link).isSymbolicLink()) return;
  const marker = join(root, "node_modules", ".package-lock.json");
  const lock = join(root, "package-lock.json");
  if (!existsSync(marker) || statSync(marker).mtimeMs < statSync(lock).mtimeMs) {
    step("Installing npm packages (npm ci)");
    run("npm", ["ci", "--no-audit", "--no-fund"]);
  }
}

/** Debian's Chromium for the browser tests (Playwright's own browser download fails here). */
export function ensureChromium() {
  if (existsSync(CHROMIUM)) return;
  const isRoot = typeof process.getuid === "function" && process.getuid() === 0;
  if (!isRoot || !output("apt-get", ["--version"])) {
    fail(
      `Chromium was not found at ${CHROMIUM}. Install it (Debian: sudo apt-get install -y chromium) ` +
        "or set CHROMIUM_PATH to a Chromium or Chrome binary.",
    );
  }
  step("Installing Chromium from Debian (apt-get install chromium)");
  run("apt-get", ["update"]);
  run("apt-get", ["install", "-y", "chromium"], {
    env: { ...process.env, DEBIAN_FRONTEND: "noninteractive" },
  });
}
