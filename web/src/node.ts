/**
 * `bspline-lab` under Node.js: the same API as the browser entry, but `init()` reads the `.wasm`
 * file from disk (Node's `fetch` cannot read `file://` URLs).
 * @module
 */
import { readFile } from "node:fs/promises";
import { initWith, type WasmInput } from "./core/loader.js";
import glue from "./wasm/bspline_wasm.js";

export * from "./api.js";

const bundledWasm = () => new URL("./wasm/bspline_wasm_bg.wasm", import.meta.url);

/**
 * Loads the WebAssembly core. Idempotent.
 * @param input by default the `.wasm` file next to this module is read from disk. A `file:` URL or
 *   a path string is read from disk too; an `http(s):` URL, a `Response`, bytes or a
 *   `WebAssembly.Module` are used as given.
 */
export function init(input?: WasmInput): Promise<void> {
  // null means "no argument" here as in the browser entry (whose default is then fetched); Node's
  // fetch cannot read the default file: URL, so read it from disk.
  if (input === undefined || input === null) {
    return initWith(undefined, () => readFile(bundledWasm()), glue);
  }
  if (input instanceof URL && input.protocol === "file:") {
    return initWith(undefined, () => readFile(input), glue);
  }
  if (typeof input === "string" && !/^(https?|data|blob):/i.test(input)) {
    const location = input.startsWith("file:") ? new URL(input) : input;
    return initWith(undefined, () => readFile(location), glue);
  }
  return initWith(input, bundledWasm, glue);
}
