/**
 * Loading the WebAssembly core once per page (or Node process), shared by every entry point.
 *
 * Each entry point (browser, Node, standalone) supplies how to find the `.wasm` by default;
 * everything else (idempotence, accepted input kinds, retry after a failure) lives here.
 * Loading is transactional: the core is installed only after it compiled, instantiated and
 * proved to be the bspline-lab core, so a failed `init()` leaves nothing behind and a later
 * `init()` starts afresh.
 * @module
 */
import { hasCore, installCore, instantiateCore } from "./core/raw.js";

/** Anything `init()` accepts to locate or provide the compiled core. */
export type WasmInput =
  | URL
  | string
  | Response
  | PromiseLike<Response>
  | BufferSource
  | WebAssembly.Module;

let loading: Promise<void> | undefined;

/** True once the WebAssembly core is instantiated. */
export function isReady(): boolean {
  return hasCore();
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
    const given = input ?? (await defaultInput());
    checkInput(given, true);
    const source = await given;
    checkInput(source, false);
    installCore(await instantiateCore(await compile(source)));
  })();
  loading.catch(() => {
    loading = undefined;
  });
  return loading;
}

async function compile(
  source: Exclude<WasmInput, PromiseLike<Response>>,
): Promise<WebAssembly.Module> {
  if (source instanceof WebAssembly.Module) return source;
  if (source instanceof ArrayBuffer || ArrayBuffer.isView(source)) {
    // Every BufferSource is accepted, but WebAssembly.compile refuses a DataView.
    const bytes = ArrayBuffer.isView(source)
      ? new Uint8Array(source.buffer, source.byteOffset, source.byteLength)
      : source;
    return WebAssembly.compile(bytes as BufferSource);
  }
  const response = source instanceof Response ? source : await fetch(source);
  if (!response.ok) {
    throw new Error(
      `init(): loading the WebAssembly core failed with HTTP status ${response.status}${response.url ? ` (${response.url})` : ""}`,
    );
  }
  const streamable = /^application\/wasm\b/i.test(response.headers.get("Content-Type") ?? "");
  if (streamable && typeof WebAssembly.compileStreaming === "function") {
    return WebAssembly.compileStreaming(response);
  }
  // A Response built from bytes, or served without the application/wasm MIME type, cannot be
  // streamed: compile its bytes.
  return WebAssembly.compile(await response.arrayBuffer());
}

function checkInput(
  source: unknown,
  promiseAllowed: boolean,
): asserts source is Exclude<WasmInput, PromiseLike<Response>> {
  const ok =
    typeof source === "string" ||
    source instanceof URL ||
    (typeof Response !== "undefined" && source instanceof Response) ||
    source instanceof ArrayBuffer ||
    ArrayBuffer.isView(source) ||
    source instanceof WebAssembly.Module ||
    (promiseAllowed &&
      typeof source === "object" &&
      source !== null &&
      typeof (source as PromiseLike<unknown>).then === "function");
  if (!ok) {
    throw new TypeError(
      "init(input): input must be a URL, a string URL, a Response, a BufferSource or a WebAssembly.Module",
    );
  }
}
