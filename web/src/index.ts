/**
 * `bspline-lab` in browsers and bundlers: uniform cubic B-spline curves computed in WebAssembly.
 *
 * ```ts
 * import { init, BSplineCurve } from "bspline-lab";
 * await init();
 * const curve = new BSplineCurve([[0, 0], [1, 2], [3, 2], [4, 0]]);
 * ```
 * @module
 */
import { initWith, type WasmInput } from "./core/loader.js";
import glue from "./wasm/bspline_wasm.js";

export * from "./api.js";

/**
 * Loads the WebAssembly core. Idempotent: every call returns the same promise.
 *
 * @param input where to get the core; by default the `.wasm` file next to this module is fetched.
 *   Pass a URL, a `Response`, the bytes (`BufferSource`) or a compiled `WebAssembly.Module` to host
 *   it yourself.
 */
export function init(input?: WasmInput): Promise<void> {
  return initWith(input, () => new URL("./wasm/bspline_wasm_bg.wasm", import.meta.url), glue);
}
