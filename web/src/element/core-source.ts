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

/** The package's core by default. The standalone bundle (`__BSPLINE_GENERAL__` false: its core is
 * the uniform cubic one) always sets its own, so the package's loader and glue stay out of it. */
let loader: CoreLoader =
  typeof __BSPLINE_GENERAL__ === "undefined" || __BSPLINE_GENERAL__
    ? () => init()
    : () => Promise.reject(new Error("bspline-lab: no core loader was set"));

/** Replaces how the core is loaded (the standalone bundle inlines the bytes). */
export function setCoreLoader(next: CoreLoader): void {
  loader = next;
}

/** Loads the core once per page; every figure awaits the same instance. */
export function ensureCore(): Promise<void> {
  return loader();
}
