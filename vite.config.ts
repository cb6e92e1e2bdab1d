// Builds the static site (demo, iframe embed page) from web/ into dist/site/.
// `base: "./"` keeps every URL relative, so dist/site/ works from any static server and subpath.
import { resolve } from "node:path";
import { defineConfig, type Plugin } from "vite";
import { withSiteCsp } from "./scripts/site-csp.mjs";

/**
 * Adds the site's policy (scripts/site-csp.mjs) as a `<meta>` to every built page that has none.
 * Only in the build: Vite's dev server injects each imported CSS file as an inline `<style>`,
 * which `style-src 'self'` forbids.
 */
function sitePolicy(): Plugin {
  return {
    name: "bspline-lab:site-csp",
    apply: "build",
    transformIndexHtml: (html) => withSiteCsp(html),
  };
}

export default defineConfig({
  root: resolve(import.meta.dirname, "web"),
  base: "./",
  publicDir: false,
  plugins: [sitePolicy()],
  build: {
    outDir: resolve(import.meta.dirname, "dist/site"),
    emptyOutDir: true,
    target: "es2022",
    rollupOptions: {
      input: {
        index: resolve(import.meta.dirname, "web/index.html"),
        embed: resolve(import.meta.dirname, "web/embed.html"),
      },
    },
  },
  server: { port: 5173, strictPort: false },
});
