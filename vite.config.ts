// Builds the static site (demo, iframe embed page) from web/ into dist/site/.
// `base: "./"` keeps every URL relative, so dist/site/ works from any static server and subpath.
import { resolve } from "node:path";
import { defineConfig, type Plugin } from "vite";

/**
 * The policy every page of the built site carries, as course pages do (README, "The
 * Content-Security-Policy"): the demo needs nothing beyond it (its favicon, scripts, styles and
 * the .wasm are same-origin files; exports are downloads of blob: URLs, which no directive
 * governs; imports are read with File.text()).
 */
export const SITE_CSP =
  "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'";

/**
 * Adds the policy as a `<meta>` to every built page that has none. Only in the build: Vite's dev
 * server injects each imported CSS file as an inline `<style>`, which `style-src 'self'` forbids.
 */
function sitePolicy(): Plugin {
  return {
    name: "bspline-lab:site-csp",
    apply: "build",
    transformIndexHtml(html) {
      if (/http-equiv=["']?Content-Security-Policy/i.test(html)) return html;
      const meta = `<meta http-equiv="Content-Security-Policy" content="${SITE_CSP}" />`;
      const charset = /<meta charset="utf-8" \/>/i;
      if (!charset.test(html)) throw new Error('a site page without <meta charset="utf-8" />');
      return html.replace(charset, (m) => `${m}\n    ${meta}`);
    },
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
