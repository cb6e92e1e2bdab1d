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
    let source = input ?? (await defaultInput());
    checkInput(source);
    source = await source; // a PromiseLike<Response> settles here
    checkInput(source);
    if (ArrayBuffer.isView(source) && !(source instanceof Uint8Array)) {
      // Every BufferSource is accepted, but WebAssembly.instantiate refuses a DataView.
      source = new Uint8Array(source.buffer, source.byteOffset, source.byteLength);
    }
    if (isNonWasmResponse(source)) {
      // A Response built from bytes (or served without the application/wasm MIME type) cannot be
      // streamed; reading it here spares the user the glue's failed attempt and console warning.
      source = await source.arrayBuffer();
    }
    await initGlue({ module_or_path: source as InitInput | Promise<InitInput> });
    ready = true;
  })();
  loading.catch(() => {
    loading = undefined;
  });
  return loading;
}

function isNonWasmResponse(source: unknown): source is Response {
  return (
    typeof Response !== "undefined" &&
    source instanceof Response &&
    source.ok &&
    !/^application\/wasm\b/i.test(source.headers.get("Content-Type") ?? "")
  );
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
