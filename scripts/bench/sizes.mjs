// Download sizes: the .wasm, the one-file standalone element, and the demo's first load (its
// HTML and every JS, CSS and wasm file reachable from it), gzipped at level 9 as a server would.
import { existsSync, readdirSync, readFileSync } from "node:fs";
import { basename, dirname, extname, join, relative } from "node:path";
import { gzipSync } from "node:zlib";

/** Budgets of issue #7, in bytes (1 KB = 1000 bytes, as npm and Vite count). */
export const BUDGETS = { cubicGzip: 20_000, wasmGzip: 40_000, standaloneGzip: 55_000 };

const gz = (bytes) => gzipSync(bytes, { level: 9 }).length;

function filesUnder(dir) {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) =>
    e.isDirectory() ? filesUnder(join(dir, e.name)) : [join(dir, e.name)],
  );
}

/** The URLs an HTML page loads: script src, and stylesheet, modulepreload and preload links. */
function loadedBy(html) {
  const urls = [];
  for (const [tag] of html.matchAll(/<(script|link)\b[^>]*>/g)) {
    const src = /\bsrc="([^"]+)"/.exec(tag)?.[1];
    const rel = /\brel="([^"]+)"/.exec(tag)?.[1] ?? "";
    const href = /\bhref="([^"]+)"/.exec(tag)?.[1];
    if (src) urls.push(src);
    if (href && /\b(stylesheet|modulepreload|preload)\b/.test(rel)) urls.push(href);
  }
  return urls;
}

/**
 * The files of the demo's first load: `index.html`, then every file of `dist/site/` that a file
 * already counted loads (see {@link loadedBy} for HTML; any mention in JS and CSS: chunk imports,
 * the wasm URL), restricted to HTML, JS, CSS and wasm. A chunk that JS names only in a dynamic
 * `import("…")` is loaded on demand, not at first (the German demo table), and is not counted.
 */
function firstLoad(site) {
  const kinds = new Set([".html", ".js", ".css", ".wasm"]);
  const candidates = filesUnder(site).filter(
    (f) => kinds.has(extname(f)) && !f.includes(`${join(site, "examples")}`),
  );
  const counted = [join(site, "index.html")];
  for (let i = 0; i < counted.length; i++) {
    if (extname(counted[i]) === ".wasm") continue;
    const text = readFileSync(counted[i], "utf8");
    // An HTML page loads what its script and link tags name (its <a href> links are not loaded);
    // JS and CSS load what they name (chunk imports, the wasm URL, url(…)).
    const names = extname(counted[i]) === ".html" ? loadedBy(text) : [withoutDynamicImports(text)];
    for (const f of candidates) {
      const named = names.some((n) => n.includes(basename(f)));
      if (!counted.includes(f) && named && basename(f) !== "index.html") counted.push(f);
    }
  }
  return counted.map((f) => {
    const bytes = readFileSync(f);
    return { file: relative(site, f), raw: bytes.length, gzip: gz(bytes) };
  });
}

/**
 * `js` without the specifiers of its dynamic imports (`import("./x.js")`, with any quotes), so
 * that the chunks it loads on demand are not taken for what it loads at once. (A dynamic chunk
 * with imports of its own would also be named in Vite's preload list, `__vite__mapDeps`; the
 * German table has none.)
 */
function withoutDynamicImports(js) {
  return js.replace(/\bimport\(\s*(["'`])[^"'`]*\1\s*\)/g, "import()");
}

/** Measures the built files under `dist`. */
export function measureSizes(dist) {
  const wasmFile = join(dist, "wasm", "bspline_wasm_bg.wasm");
  const cubicFile = join(dist, "wasm", "bspline_cubic.wasm");
  const standaloneFile = join(dist, "standalone.js");
  const site = join(dist, "site");
  for (const f of [wasmFile, cubicFile, standaloneFile, join(site, "index.html")]) {
    if (!existsSync(f)) throw new Error(`${f} is missing: run node scripts/build.mjs`);
  }
  const wasm = readFileSync(wasmFile);
  const cubic = readFileSync(cubicFile);
  const standalone = readFileSync(standaloneFile);
  const demo = firstLoad(site);
  return {
    wasm: { raw: wasm.length, gzip: gz(wasm) },
    cubic: { raw: cubic.length, gzip: gz(cubic) },
    standalone: { raw: standalone.length, gzip: gz(standalone) },
    demo: {
      files: demo,
      raw: demo.reduce((s, f) => s + f.raw, 0),
      gzip: demo.reduce((s, f) => s + f.gzip, 0),
    },
    site: relative(dirname(dist), site),
  };
}
