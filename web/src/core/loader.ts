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
import { type CoreGlue, hasCore, installCore, instantiateCore } from "./raw.js";

/** Anything `init()` accepts to locate or provide the compiled core. */
export type WasmInput =
  | URL
  | string
  | Response
  | PromiseLike<Response>
  | BufferSource
  | WebAssembly.Module;

/** The attempt a later call with the same input (or none) shares, while it is pending. */
let loading: { input: WasmInput | undefined; promise: Promise<void> } | undefined;
/** The attempt that installed the core: every later call returns it. */
let loaded: Promise<void> | undefined;

/** True once the WebAssembly core is instantiated. */
export function isReady(): boolean {
  return hasCore();
}

/**
 * Instantiates the core from `input`, or from `defaultInput()` when `input` is undefined, through
 * the entry point's wasm-bindgen `glue` (the package's or the uniform cubic module's).
 * Idempotent: once loaded, later calls return the promise that loaded it; while one is pending,
 * calls with the same input (or none, like it) share it and a call with another input starts its own (the
 * first to finish installs the core); after a failure the next call retries.
 */
export function initWith(
  input: WasmInput | undefined,
  defaultInput: () => WasmInput | Promise<WasmInput>,
  glue: CoreGlue,
): Promise<void> {
  if (loaded) return loaded;
  // A pending attempt is shared by calls with the same input (or, like it, none); a call with
  // another input does not wait on it: an earlier input may never settle (a thenable that never
  // calls back) and must not keep a later, real one waiting. The first to finish installs.
  if (loading && input === loading.input) return loading.promise;
  const attempt = (async () => {
    const given = input ?? (await defaultInput());
    checkInput(given, true);
    const source = await given;
    checkInput(source, false);
    const core = await instantiateCore(await compile(source), glue);
    if (!hasCore()) installCore(core);
  })();
  const mine = { input, promise: attempt };
  loading = mine;
  attempt.then(
    () => {
      loaded ??= attempt;
      if (loading === mine) loading = undefined;
    },
    () => {
      if (loading === mine) loading = undefined;
    },
  );
  return attempt;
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
  const response = source instanceof Response ? source : await fetchCore(source);
  const url = response.url || (source instanceof Response ? "" : String(source));
  if (!response.ok) {
    throw withUrl(
      new Error(
        `init(): loading the WebAssembly core failed with HTTP status ${response.status}${url ? ` (${url})` : ""}`,
      ),
      url,
      response.status,
    );
  }
  try {
    const streamable = /^application\/wasm\b/i.test(response.headers.get("Content-Type") ?? "");
    if (streamable && typeof WebAssembly.compileStreaming === "function") {
      return await WebAssembly.compileStreaming(response);
    }
    // A Response built from bytes, or served without the application/wasm MIME type, cannot be
    // streamed: compile its bytes.
    return await WebAssembly.compile(await response.arrayBuffer());
  } catch (error) {
    // Same kind of error, with the address in its message (a page that shows it says which
    // file failed); a Content-Security-Policy refusal keeps the engine's words inside.
    if (!url || !(error instanceof WebAssembly.CompileError)) throw error;
    const wrapped = new WebAssembly.CompileError(
      `init(): the WebAssembly core from ${url} did not compile: ${error.message}`,
    );
    Object.defineProperty(wrapped, "cause", { value: error, configurable: true, writable: true });
    throw withUrl(wrapped, url);
  }
}

/** `fetch`, whose own error (offline, blocked, a bad address) says which address failed. */
async function fetchCore(source: string | URL): Promise<Response> {
  try {
    return await fetch(source);
  } catch (error) {
    const url = String(source);
    const detail = error instanceof Error ? error.message : String(error);
    throw withUrl(
      new TypeError(`init(): fetching the WebAssembly core from ${url} failed (${detail})`, {
        cause: error,
      }),
      url,
    );
  }
}

/**
 * The address (and HTTP status) of a failed load, as properties a page can read to say what to
 * allow (`url`, `status`; see core/load-failure.ts).
 */
function withUrl<E extends Error>(error: E, url: string, status?: number): E {
  Object.defineProperty(error, "url", { value: url, configurable: true, writable: true });
  if (status !== undefined) {
    Object.defineProperty(error, "status", { value: status, configurable: true, writable: true });
  }
  return error;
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
