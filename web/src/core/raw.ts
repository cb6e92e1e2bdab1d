/**
 * The raw WebAssembly core (`crates/bspline-wasm`): its exports, the views of its memory and the
 * error records it returns. No rules live here; the core checks every argument and this module
 * only moves numbers across and turns error records into JavaScript errors (`errors.ts`).
 *
 * Memory: the module owns three areas, `input`, `staging` and `result` (see the crate's docs).
 * A `Float64Array` view of wasm memory is detached when the memory grows, so every view here is
 * re-created whenever `memory.buffer` changed, and no view is ever handed to a caller.
 * @module
 */
import { ABI_VERSION, CORE_EXPORTS, GENERAL_EXPORTS } from "../generated/core-abi.js";
import type { InitOutput as CubicExports } from "../wasm/bspline_cubic.js";
import type { InitOutput as PackageExports } from "../wasm/bspline_wasm.js";
import { coreError } from "./errors.js";
import { memoryBuffer, newFloat64Array, setTyped, viewOf } from "./intrinsics.js";

/**
 * The exports every core module has (numbers in, status codes and numbers out): the uniform
 * cubic module's, as wasm-bindgen declares them in its generated `.d.ts`.
 */
export type RawExports = CubicExports;

/** The exports of general curves (any degree, knots, weights): in the package's module, not in
 * the standalone element's. Generated too: the package module's beyond the cubic one's. */
export type RawGeneralExports = Omit<PackageExports, keyof CubicExports>;

/**
 * A module's wasm-bindgen glue: its default export instantiates a compiled module and returns the
 * instance's exports. The glue keeps the first instance it finishes for good, so it is only ever
 * handed a module that {@link instantiateCore} has proved to be the core.
 */
export type CoreGlue = (options: { module_or_path: WebAssembly.Module }) => Promise<RawExports>;

export { ABI_VERSION };

/** The instantiated core with fresh views of its areas. */
export class Core {
  readonly raw: RawExports;
  /** The general-curve exports, or undefined in a module built without them. */
  readonly general: RawGeneralExports | undefined;
  readonly stagingLength: number;
  #buffer: ArrayBuffer | undefined;
  #result = new Float64Array(0);
  #staging = new Float64Array(0);

  constructor(raw: RawExports) {
    this.raw = raw;
    const all = raw as unknown as Partial<Record<string, unknown>>;
    this.general = GENERAL_EXPORTS.every((name) => typeof all[name] === "function")
      ? (raw as unknown as RawGeneralExports)
      : undefined;
    this.stagingLength = raw.bs_staging_len();
    this.#refresh(); // allocates the core's staging area before any other call
  }

  #refresh(): void {
    if (memoryBuffer(this.raw.memory) === this.#buffer) return;
    // Ask for the addresses first: the first call allocates the staging area, which may grow
    // the memory (and detach a buffer read before it).
    const result = this.raw.bs_result();
    const staging = this.raw.bs_staging();
    const buffer = memoryBuffer(this.raw.memory);
    this.#buffer = buffer;
    // The longest record JavaScript reads is 18 numbers; the area holds RESULT_LEN (64).
    this.#result = viewOf(buffer, result, 32);
    this.#staging = viewOf(buffer, staging, this.stagingLength);
  }

  /** The result area (small records, the error record), valid until the next core call. */
  get result(): Float64Array {
    this.#refresh();
    return this.#result;
  }

  /** The staging area (one window of a bulk output), valid until the next core call. */
  get staging(): Float64Array {
    this.#refresh();
    return this.#staging;
  }

  /** Throws the error a non-zero status stands for. */
  check(status: number): void {
    if (status !== 0) throw coreError(status, this.result);
  }

  /** Copies `coords` into the core's input area (which may grow the memory). */
  writeInput(coords: Float64Array): void {
    const address = this.raw.bs_input(coords.length);
    if (address === 0) throw coreError(this.result[0], this.result);
    setTyped.call(viewOf(memoryBuffer(this.raw.memory), address, coords.length), coords);
  }

  /** The general-curve exports; throws if this module was built without them. */
  requireGeneral(what: string): RawGeneralExports {
    if (!this.general) {
      throw new Error(
        `bspline-lab: ${what} needs the package's full core; this build (the standalone element) carries only the uniform cubic curve`,
      );
    }
    return this.general;
  }

  /** A copy of `length` numbers of wasm memory at `address` (a result of the output area). */
  copyOut(address: number, length: number): Float64Array {
    const copy = newFloat64Array(length);
    setTyped.call(copy, viewOf(memoryBuffer(this.raw.memory), address, length));
    return copy;
  }

  /** The size of wasm memory in bytes (for tests and the benchmark). */
  memoryBytes(): number {
    return memoryBuffer(this.raw.memory).byteLength;
  }
}

/**
 * Instantiates the core from compiled code through its wasm-bindgen glue, after checking that it
 * is the module this package speaks to: its exports (the names come from the built modules, see
 * scripts/core-tables.mjs) and its interface version, read from its `bspline-abi` custom section
 * (four bytes, little-endian). Both checks read the compiled module only, so a wrong module is
 * refused before the glue keeps it, `init()` can be retried, and the core is instantiated once.
 */
export async function instantiateCore(module: WebAssembly.Module, glue: CoreGlue): Promise<Core> {
  const exported = new Set(WebAssembly.Module.exports(module).map((e) => e.name));
  const missing = CORE_EXPORTS.filter((name) => !exported.has(name));
  if (missing.length > 0) {
    throw new TypeError(
      `init(input): this WebAssembly module is not the bspline-lab core (it lacks ${missing.slice(0, 3).join(", ")})`,
    );
  }
  const [section] = WebAssembly.Module.customSections(module, "bspline-abi");
  const version = section?.byteLength === 4 ? new DataView(section).getUint32(0, true) : undefined;
  if (version !== ABI_VERSION) {
    throw new TypeError(
      `init(input): this bspline-lab core speaks ${version === undefined ? "an unknown version" : `version ${version}`} of the interface, this package version ${ABI_VERSION}`,
    );
  }
  return new Core(await glue({ module_or_path: module }));
}

let current: Core | undefined;

/** The loaded core; throws the "call init()" error before it is loaded. */
export function core(): Core {
  if (!current) {
    throw new Error(
      "bspline-lab: the WebAssembly core is not loaded yet; call `await init()` before creating curves",
    );
  }
  return current;
}

/** True once a core is installed. */
export function hasCore(): boolean {
  return current !== undefined;
}

/** Installs the core that every curve uses (once, by the loader, after a complete success). */
export function installCore(next: Core): void {
  current ??= next;
}
