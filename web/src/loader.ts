/**
 * Loading the WebAssembly core once per page (or Node process), shared by every entry point.
 *
 * Each entry point (browser, Node, standalone) supplies how to find the `.wasm` by default;
 * everything else (idempotence, accepted input kinds, retry after a failure) lives here.
 * @module
 */
import initGlue, { type InitInput } from "./wasm/bspline_wasm.js";

/** Anything `init()` accepts to locate or provide the compiled core. */
export type WasmInput =
  | URL
  | string
  | Response
  | PromiseLike<Response>
  | BufferSource
  | WebAssembly.Module;

let loading: Promise<void> | undefined;
let ready = false;

/** True once the WebAssembly core is instantiated. */
export function isReady(): boolean {
  return ready;
}

/** Throws a clear error when a curve is used before `init()` resolved. */
export function assertReady(): void {
  if (!ready) {
    throw new Error(
      "bspline-lab: the WebAssembly core is not loaded yet; call `await init()` before creating curves",
    );
  }
}

/**
 * Instantiates the core from `input`, or from `defaultInput()` when `input` is undefined.
 * Idempotent: later calls return the first call's promise; after a failure the next call retries.
 */
export function initWith(
  input: WasmInput | undefined,
  defaultInput: () => WasmInput | Promise<WasmInput>,
): Promise<void> {
  if (loading) return loading;
  loading = (async () => {
    const source = input ?? (await defaultInput());
    checkInput(source);
    await initGlue({ module_or_path: source as InitInput | Promise<InitInput> });
    ready = true;
  })();
  loading.catch(() => {
    loading = undefined;
  });
  return loading;
}

function checkInput(source: unknown): void {
  const ok =
    typeof source === "string" ||
    source instanceof URL ||
    (typeof Response !== "undefined" && source instanceof Response) ||
    source instanceof ArrayBuffer ||
    ArrayBuffer.isView(source) ||
    source instanceof WebAssembly.Module ||
    (typeof source === "object" &&
      source !== null &&
      typeof (source as PromiseLike<unknown>).then === "function");
  if (!ok) {
    throw new TypeError(
      "init(input): input must be a URL, a string URL, a Response, a BufferSource or a WebAssembly.Module",
    );
  }
}
