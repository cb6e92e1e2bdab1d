/**
 * Build-time flags, set by esbuild's `--define` in scripts/build.mjs and undefined in every other
 * build (tsc's dist/, Vite, Vitest). Code tests a flag as `typeof FLAG === "undefined" || FLAG`
 * right where it branches (not through a constant of another module), so that the bundler drops
 * the dead branch and the modules only it imports.
 */

/**
 * Whether the figure draws and names curves beyond the notes' uniform cubic one (#9: other
 * degrees, knots, weights, interpolation, de Boor's construction). `false` in `standalone.js`:
 * its element has no attribute that makes such a curve and its core has none (a `de-boor` layer
 * there draws nothing either way).
 */
declare const __BSPLINE_GENERAL__: boolean | undefined;
