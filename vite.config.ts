// Builds the static site (demo, iframe embed page) from web/ into dist/site/.
// `base: "./"` keeps every URL relative, so dist/site/ works from any static server and subpath.
import { resolve } from "node:path";
import { defineConfig } from "vite";

export default defineConfig({
  root: resolve(import.meta.dirname, "web"),
  base: "./",
  publicDir: false,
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
