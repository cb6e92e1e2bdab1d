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
import { coreError } from "./errors.js";

/** The exports of the core module; numbers in, status codes and numbers out. */
export interface RawExports {
  readonly memory: WebAssembly.Memory;
  bs_abi_version(): number;
  bs_result(): number;
  bs_staging(): number;
  bs_staging_len(): number;
  bs_input(len: number): number;
  bs_load(slot: number, len: number, closed: number): number;
  bs_select(slot: number): number;
  bs_release(slot: number): void;
  bs_segment_count(): number;
  bs_point_at(u: number): number;
  bs_derivative_at(u: number, order: number): number;
  bs_join(j: number): number;
  bs_curvature_at(u: number): number;
  bs_segment_coefficients(k: number): number;
  bs_segment_indices(k: number): number;
  bs_segments_affected_by(i: number): number;
  bs_segment_hull(k: number): number;
  bs_weights_at(u: number): number;
  bs_set_point(i: number, x: number, y: number): number;
  bs_sample_begin(perSegment: number, method: number): number;
  bs_sample_next(): number;
  bs_coefficients(first: number): number;
  bs_bezier(first: number): number;
  bs_comb(perSegment: number, scale: number, first: number): number;
  bs_basis(i: number, perSegment: number, first: number): number;
  bs_blending(t: number, order: number): number;
  bs_polygon_bezier(len: number, samples: number, first: number): number;
  bs_basis_matrix(): void;
  bs_info(): number;
}

/** The exports of general curves (any degree, knots, weights): in the package's module, not in
 * the standalone element's. */
export interface RawGeneralExports {
  bs_load_general(
    slot: number,
    coordsLength: number,
    degree: number,
    knotsLength: number,
    weighted: number,
    weightsLength: number,
    closed: number,
  ): number;
  bs_de_boor(u: number): number;
  bs_insert_knot(u: number): number;
  bs_bezier_segments(): number;
  bs_interpolate(length: number, closed: number): number;
  bs_knot_vector(kind: number, n: number, degree: number): number;
  bs_check_point(i: number, x: number, y: number, n: number): number;
}

const GENERAL: readonly (keyof RawGeneralExports)[] = [
  "bs_load_general",
  "bs_de_boor",
  "bs_insert_knot",
  "bs_bezier_segments",
  "bs_interpolate",
  "bs_knot_vector",
  "bs_check_point",
];

/** The interface version this module speaks (`ABI_VERSION` in the crate). */
export const ABI_VERSION = 1;

const REQUIRED: readonly (keyof RawExports)[] = [
  "memory",
  "bs_abi_version",
  "bs_result",
  "bs_staging",
  "bs_staging_len",
  "bs_input",
  "bs_load",
  "bs_select",
  "bs_release",
  "bs_segment_count",
  "bs_point_at",
  "bs_derivative_at",
  "bs_join",
  "bs_curvature_at",
  "bs_segment_coefficients",
  "bs_segment_indices",
  "bs_segments_affected_by",
  "bs_segment_hull",
  "bs_weights_at",
  "bs_set_point",
  "bs_sample_begin",
  "bs_sample_next",
  "bs_coefficients",
  "bs_bezier",
  "bs_comb",
  "bs_basis",
  "bs_blending",
  "bs_polygon_bezier",
  "bs_basis_matrix",
  "bs_info",
];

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
    const all = raw as unknown as Partial<RawGeneralExports>;
    this.general = GENERAL.every((name) => typeof all[name] === "function")
      ? (raw as unknown as RawGeneralExports)
      : undefined;
    this.stagingLength = raw.bs_staging_len();
    this.#refresh(); // allocates the core's staging area before any other call
  }

  #refresh(): void {
    if (this.raw.memory.buffer === this.#buffer) return;
    // Ask for the addresses first: the first call allocates the staging area, which may grow
    // the memory (and detach a buffer read before it).
    const result = this.raw.bs_result();
    const staging = this.raw.bs_staging();
    const buffer = this.raw.memory.buffer;
    this.#buffer = buffer;
    this.#result = new Float64Array(buffer, result, 32);
    this.#staging = new Float64Array(buffer, staging, this.stagingLength);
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
    new Float64Array(this.raw.memory.buffer, address, coords.length).set(coords);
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
    return new Float64Array(this.raw.memory.buffer, address, length).slice();
  }

  /** The size of wasm memory in bytes (for tests and the benchmark). */
  memoryBytes(): number {
    return this.raw.memory.buffer.byteLength;
  }
}

/**
 * Instantiates the core from compiled code and checks that it is the module this package speaks
 * to (its exports and interface version), so that a wrong module is refused before it is used.
 */
export async function instantiateCore(module: WebAssembly.Module): Promise<Core> {
  const instance = await WebAssembly.instantiate(module, {});
  const raw = instance.exports as unknown as RawExports;
  const missing = REQUIRED.filter((name) => !(name in instance.exports));
  if (missing.length > 0) {
    throw new TypeError(
      `init(input): this WebAssembly module is not the bspline-lab core (it lacks ${missing.slice(0, 3).join(", ")})`,
    );
  }
  const version = raw.bs_abi_version();
  if (version !== ABI_VERSION) {
    throw new TypeError(
      `init(input): this bspline-lab core speaks version ${version} of the interface, this package version ${ABI_VERSION}`,
    );
  }
  return new Core(raw);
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
