/**
 * Where `<bspline-demo>` gets the WebAssembly core from: an indirection so that one element module
 * serves both the npm package (which fetches `dist/wasm/bspline_wasm_bg.wasm` next to `index.js`)
 * and the standalone bundle (which instantiates bytes inlined into the script, with no request).
 *
 * The loader is read only when a figure first needs the core (when it scrolls near the viewport),
 * so whichever module sets it runs long before, whatever the order of imports.
 * @module
 */
import { init } from "../index.js";

/** Loads the core; must be idempotent (the library's `init()` and `initWith()` are). */
export type CoreLoader = () => Promise<void>;

let loader: CoreLoader = () => init();

/** Replaces how the core is loaded (the standalone bundle inlines the bytes). */
export function setCoreLoader(next: CoreLoader): void {
  loader = next;
}

/** Loads the core once per page; every figure awaits the same instance. */
export function ensureCore(): Promise<void> {
  return loader();
}
