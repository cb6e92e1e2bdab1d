/**
 * `bspline-lab/standalone`: the whole library in one file with the WebAssembly core inlined,
 * bundled by esbuild into `dist/standalone.js`. A plain HTML page needs only
 *
 * ```html
 * <script type="module" src="standalone.js"></script>
 * <bspline-demo lesson="local-control"></bspline-demo>
 * ```
 *
 * and makes no other request. It defines `<bspline-demo>` (guarded: a second copy is harmless) and
 * exports the library, with an `init()` that uses the inlined bytes.
 * @module
 */
// Explicit calls rather than bare side-effect imports: package.json's `sideEffects` would let a
// bundler drop `import "./element.js"`. The element first: esbuild then bundles the inlined core
// (incompressible base64) after all the code, which keeps dist/standalone.js within its gzip budget.
// biome-ignore-start assist/source/organizeImports: the order above
import { BSplineDemoElement, defineBSplineDemo } from "./element.js";
import { init, useInlinedCore } from "./element/inlined-core.js";
// biome-ignore-end assist/source/organizeImports: the order above

useInlinedCore();
defineBSplineDemo();

export * from "./api.js";
export { BSplineDemoElement, init };
