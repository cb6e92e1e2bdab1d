// The API reference (#12), built by scripts/build.mjs into the site:
//   dist/site/api/        the TypeScript package, by TypeDoc from the doc comments of the entry
//                         points ".", "./element" and "./standalone" (searchable)
//   dist/site/api/rust/   the Rust core, by `cargo doc --no-deps -p bspline-core` (searchable)
// The doc comments are the single source; docs/reference/*.md adds the front page and the examples
// page (whose code is included from web/examples/, the files the package tests run).
//   node scripts/api-docs.mjs   rebuild only the reference (after a build)
//
// Fails the build when an export of an entry point is missing from the reference, when a type the
// public API uses is not exported (TypeDoc's notExported validation) or a {@link} is broken. Doc
// gaps that are not errors (a public member without a summary, an example or its errors) are listed.
// typedoc and typescript are imported when used: on a fresh clone, build.mjs installs them first.
import { execFileSync } from "node:child_process";
import { createHash } from "node:crypto";
import {
  cpSync,
  existsSync,
  mkdirSync,
  readdirSync,
  readFileSync,
  rmSync,
  writeFileSync,
} from "node:fs";
import { dirname, join, relative, sep } from "node:path";
import { fileURLToPath } from "node:url";
import { withSiteCsp } from "./site-csp.mjs";
import { fail, step } from "./toolchain.mjs";

const root = join(dirname(fileURLToPath(import.meta.url)), "..");

/** The package's entry points: the export-map key, the source entry and the shipped declarations. */
export const ENTRY_POINTS = [
  { name: "bspline-lab", source: "web/src/index.ts", types: "dist/index.d.ts" },
  { name: "bspline-lab/element", source: "web/src/element.ts", types: "dist/element.d.ts" },
  {
    name: "bspline-lab/standalone",
    source: "web/src/standalone.ts",
    types: "dist/standalone.d.ts",
  },
];

/**
 * Types the public API uses without exporting them, allowed for now, each with the reason. Any
 * other one fails the build: a user cannot name it, and the reference cannot show it.
 */
const INTENTIONALLY_NOT_EXPORTED = [];

/** Custom-element lifecycle members: the browser calls them, a page never does. */
const LIFECYCLE = new Set([
  "observedAttributes",
  "connectedCallback",
  "disconnectedCallback",
  "attributeChangedCallback",
]);

const run = (command, args, options = {}) =>
  execFileSync(command, args, { cwd: root, stdio: "inherit", ...options });

/** Runs TypeDoc into `out`; returns the converted project. Throws on errors. */
async function typedoc(out) {
  const { Application, Converter } = await import("typedoc");
  const moduleNames = new Map(
    ENTRY_POINTS.map((e) => [e.source.replace(/^web\/src\//, "").replace(/\.ts$/, ""), e.name]),
  );
  const app = await Application.bootstrapWithPlugins({
    name: "bspline-lab",
    entryPoints: ENTRY_POINTS.map((e) => join(root, e.source)),
    tsconfig: join(root, "web", "tsconfig.build.json"),
    out,
    readme: join(root, "docs", "reference", "index.md"),
    projectDocuments: [join(root, "docs", "reference", "examples.md"), join(root, "CHANGELOG.md")],
    includeVersion: true,
    favicon: join(root, "web", "favicon.svg"),
    excludePrivate: true,
    excludeExternals: true, // not the hundreds of members an element inherits from lib.dom
    excludeInternal: true,
    searchInComments: true,
    searchInDocuments: true,
    highlightLanguages: ["typescript", "javascript", "html", "css", "bash", "json", "rust"],
    validation: { notExported: true, invalidLink: true, rewrittenLink: true, notDocumented: false },
    intentionallyNotExported: INTENTIONALLY_NOT_EXPORTED,
    logLevel: "Warn",
  });
  // Warnings are printed; only "referenced but not included" (a type the API uses but does not
  // export) fails, like an error. A broken {@link} in a comment is printed, not fatal.
  const notExported = [];
  const warn = app.logger.warn.bind(app.logger);
  app.logger.warn = (message, ...rest) => {
    // Links from the reference to the rest of the site (the demo, the Rust docs) are not files
    // TypeDoc could copy: they are written relative to the page that shows them.
    if (/The relative path (\.\.\/|rust\/)\S* is not a file/.test(String(message))) return;
    if (/is referenced by .* but not included in the documentation/.test(String(message))) {
      notExported.push(String(message));
    }
    return warn(message, ...rest);
  };
  // Modules named as users import them ("bspline-lab/element"), not after their files.
  app.converter.on(Converter.EVENT_RESOLVE_BEGIN, (context) => {
    for (const module of context.project.children ?? []) {
      module.name = moduleNames.get(module.name) ?? module.name;
    }
  });
  const project = await app.convert();
  if (!project) throw new Error("TypeDoc could not convert the entry points (see above)");
  app.validate(project);
  if (app.logger.hasErrors()) throw new Error("TypeDoc reported errors (see above)");
  if (notExported.length > 0) {
    throw new Error(
      `types used by the public API but not exported (export them, or list them with a reason in INTENTIONALLY_NOT_EXPORTED of scripts/api-docs.mjs):\n  ${notExported.join("\n  ")}`,
    );
  }
  await app.generateDocs(project, out);
  if (app.logger.hasErrors()) throw new Error("TypeDoc reported errors (see above)");
  return project;
}

/** The export names of each shipped entry point, as a TypeScript consumer sees them. */
async function shippedExports() {
  const { default: ts } = await import("typescript");
  const files = ENTRY_POINTS.map((e) => join(root, e.types));
  const program = ts.createProgram(files, { strict: true, noEmit: true, skipLibCheck: true });
  const checker = program.getTypeChecker();
  return ENTRY_POINTS.map((entry, i) => {
    const source = program.getSourceFile(files[i]);
    const symbol = source && checker.getSymbolAtLocation(source);
    if (!symbol) throw new Error(`${entry.types} is missing: build the package first`);
    return { ...entry, exports: checker.getExportsOfModule(symbol).map((s) => s.name) };
  });
}

/** Checks that the reference has every export; returns the documentation gaps worth listing. */
async function checkCoverage(project) {
  const { ReflectionKind } = await import("typedoc");
  const missing = [];
  const gaps = { summary: [], example: [], throws: [] };
  for (const entry of await shippedExports()) {
    const module = project.getChildByName(entry.name);
    if (!module) {
      missing.push(`${entry.name} (the whole module)`);
      continue;
    }
    for (const name of entry.exports) {
      if (!module.getChildByName(name)) missing.push(`${entry.name}: ${name}`);
    }
  }
  const documented = (reflection) =>
    reflection.hasComment() ||
    reflection.signatures?.some((s) => s.hasComment()) ||
    reflection.getSignature?.hasComment() ||
    reflection.setSignature?.hasComment();
  const comments = (reflection) =>
    [
      reflection.comment,
      ...(reflection.signatures ?? []).map((s) => s.comment),
      reflection.getSignature?.comment,
    ].filter(Boolean);
  const hasTag = (reflection, tag) =>
    comments(reflection).some((c) => c.blockTags.some((t) => t.tag === tag));
  const callable = ReflectionKind.Function | ReflectionKind.Method | ReflectionKind.Constructor;
  for (const reflection of Object.values(project.reflections)) {
    if (reflection.kindOf(ReflectionKind.Reference) || reflection.kindOf(ReflectionKind.Module)) {
      continue;
    }
    if (!reflection.kindOf(ReflectionKind.SomeExport | ReflectionKind.SomeMember)) continue;
    if (reflection.flags.isPrivate || reflection.flags.isProtected) continue;
    if (reflection.kindOf(ReflectionKind.SomeMember) && reflection.inheritedFrom) continue;
    const name = reflection.getFriendlyFullName();
    if (name.includes("__")) continue; // the members of an inline type literal
    if (LIFECYCLE.has(reflection.name)) continue;
    if (!documented(reflection)) gaps.summary.push(name);
    if (reflection.kindOf(callable | ReflectionKind.Class)) {
      if (!hasTag(reflection, "@example")) gaps.example.push(name);
    }
    if (reflection.kindOf(callable) && !hasTag(reflection, "@throws")) gaps.throws.push(name);
  }
  return { missing, gaps };
}

/** Rust core docs into `out` (a target directory of their own, so only this crate is in it). */
function cargoDoc(out) {
  const targetDir = join(root, "target", "api-docs");
  run("cargo", ["doc", "--no-deps", "-p", "bspline-core", "--target-dir", targetDir]);
  rmSync(out, { recursive: true, force: true });
  cpSync(join(targetDir, "doc"), out, { recursive: true });
  writeFileSync(
    join(out, "index.html"),
    '<!doctype html><meta charset="utf-8"><title>bspline-core</title>' +
      '<meta http-equiv="refresh" content="0; url=bspline_core/index.html">' +
      '<a href="bspline_core/index.html">bspline-core</a>\n',
  );
}

/** Every file under `dir` whose name ends in `extension`. */
function filesEndingIn(dir, extension) {
  return readdirSync(dir, { withFileTypes: true }).flatMap((entry) => {
    const path = join(dir, entry.name);
    if (entry.isDirectory()) return filesEndingIn(path, extension);
    return entry.name.endsWith(extension) ? [path] : [];
  });
}

/**
 * The SVG document of a CSS `url("data:image/svg+xml…")`, from what follows `svg+xml`: CSS line
 * continuations and escapes undone, then the percent-encoding (or base64) of the data URL.
 */
export function svgOfDataUrl(data) {
  const comma = data.indexOf(",");
  const payload = data
    .slice(comma + 1)
    .replace(/\\\r?\n/g, "")
    .replace(/\\(.)/g, "$1");
  const svg = data.slice(0, comma).includes("base64")
    ? Buffer.from(payload, "base64").toString("utf8")
    : decodeURIComponent(payload);
  if (!/^\s*<svg[\s>][\s\S]*<\/svg>\s*$/.test(svg)) {
    throw new Error(`a CSS data: URL that is not one SVG document: ${svg.slice(0, 80)}`);
  }
  return svg;
}

/**
 * TypeDoc's filters (the settings that hide inherited or external members) add their rules to a
 * `<style>` element of their own, which `style-src 'self'` refuses. This stands in for that
 * element: what the filters write to its `innerHTML` goes into a constructed style sheet, which
 * the policy allows (the element does the same, web/src/figure/csp-dom.ts).
 */
const TYPEDOC_FILTER_STYLE = 'document.head.appendChild(document.createElement("style"))';
const FILTER_SHEET = `((sheet, text = "") => {
  document.adoptedStyleSheets = [...document.adoptedStyleSheets, sheet];
  return {
    dataset: {},
    get innerHTML() { return text; },
    set innerHTML(rules) { text = rules; sheet.replaceSync(rules); },
  };
})(new CSSStyleSheet())`;

/**
 * The first thing in `html` that the site's policy would refuse, or undefined: a script without
 * `src` that would run (a data block such as rustdoc's `type="text/json"` does not), an inline
 * handler, a `javascript:` URL, a `style` attribute or element, a `data:` URL in `src`/`href`.
 * (Text in a page cannot match: its `<` is escaped.)
 */
export function refusedByPolicy(html) {
  for (const script of html.matchAll(/<script\b([^>]*)>/gi)) {
    const attributes = script[1];
    if (/\ssrc\s*=/i.test(attributes)) continue;
    const type = /\stype\s*=\s*["']?([^"'\s>]+)/i.exec(attributes)?.[1].toLowerCase();
    if (type === undefined || /^(module|text\/javascript|application\/javascript)$/.test(type)) {
      return script[0];
    }
  }
  const tag =
    /<[^>]*(?:\son[a-z]+\s*=|javascript:|\sstyle\s*=|\s(?:src|href)\s*=\s*["']?\s*data:)[^>]*>|<style\b/i;
  return tag.exec(html)?.[0];
}

/** rustdoc's "Back" link, as a listener instead of its inline `onclick`. */
const HISTORY_BACK = `document.addEventListener("click", (event) => {
  if (!(event.target instanceof Element) || !event.target.closest("[data-history-back]")) return;
  event.preventDefault();
  history.back();
});
`;

/**
 * Gives every page of the reference the site's policy (scripts/site-csp.mjs), as the rest of the
 * site has. TypeDoc and rustdoc write a few inline scripts (TypeDoc's theme before the first
 * paint, rustdoc's font preloads and redirect pages) and one inline handler (rustdoc's "Back"
 * link), which `script-src 'self'` forbids; TypeDoc's filters write a `<style>` (see
 * FILTER_SHEET); their style sheets draw icons from `data:` URLs, which `default-src 'self'` forbids. Each inline script and icon becomes a file in `csp/`, named
 * after a hash of its content (so pages that share one load one file); a script runs where it stood, as
 * a classic script, before the parser goes on. The handler becomes a listener. Fails on any
 * other inline handler or `javascript:` URL, so a generator update cannot break a page quietly.
 */
function applySiteCsp(dir) {
  const scripts = join(dir, "csp");
  mkdirSync(scripts, { recursive: true });
  const fileFor = (code, extension = ".js") => {
    const name = `${createHash("sha256").update(code).digest("hex").slice(0, 16)}${extension}`;
    const path = join(scripts, name);
    if (!existsSync(path)) writeFileSync(path, code);
    return name;
  };
  const typedocMain = join(dir, "assets", "main.js");
  const main = readFileSync(typedocMain, "utf8");
  if (main.split(TYPEDOC_FILTER_STYLE).length !== 2) {
    throw new Error(`${relative(root, typedocMain)}: TypeDoc's filter <style> is not where it was`);
  }
  writeFileSync(typedocMain, main.replace(TYPEDOC_FILTER_STYLE, FILTER_SHEET));
  for (const file of filesEndingIn(dir, ".css")) {
    const base = relative(dirname(file), scripts).split(sep).join("/");
    const css = readFileSync(file, "utf8").replace(
      /url\((['"])data:image\/svg\+xml([;,][\s\S]*?)\1\)/g,
      (_, _quote, data) => `url("${base}/${fileFor(svgOfDataUrl(data), ".svg")}")`,
    );
    if (/url\(\s*['"]?data:/i.test(css)) {
      throw new Error(`${relative(root, file)} has a data: URL the site's CSP forbids`);
    }
    writeFileSync(file, css);
  }
  for (const file of filesEndingIn(dir, ".html")) {
    const base = relative(dirname(file), scripts).split(sep).join("/");
    let html = readFileSync(file, "utf8").replace(
      /<script>([\s\S]*?)<\/script>/g,
      (_, code) => `<script src="${base}/${fileFor(code)}"></script>`,
    );
    const back = / href="javascript:void\(0\)" onclick="history\.back\(\);"/g;
    if (back.test(html)) {
      html = html
        .replace(back, ' href="#" data-history-back')
        .replace(
          "</head>",
          `<script defer src="${base}/${fileFor(HISTORY_BACK)}"></script></head>`,
        );
    }
    const refused = refusedByPolicy(html);
    if (refused) {
      throw new Error(
        `${relative(root, file)} has what the site's CSP refuses: ${refused.slice(0, 100)}`,
      );
    }
    // rustdoc's redirect pages declare no charset (they are ASCII): say it, and the policy follows.
    if (!/<meta charset/i.test(html))
      html = html.replace(/<head>/i, '<head><meta charset="utf-8">');
    writeFileSync(file, withSiteCsp(html));
  }
}

/**
 * Builds dist/site/api/ (TypeDoc) and dist/site/api/rust/ (cargo doc). Also leaves out of
 * dist/site/examples/ the examples that are projects (a package.json: the Node script, the Vite
 * app), which need an install to run and are shown with their code in the reference instead.
 */
export async function buildApiDocs() {
  step("API reference into dist/site/api/ (TypeDoc, cargo doc)");
  try {
    await build();
  } catch (error) {
    fail(`API reference: ${error.message}`);
  }
}

async function build() {
  const site = join(root, "dist", "site");
  const out = join(site, "api");
  const project = await typedoc(out);
  const { missing, gaps } = await checkCoverage(project);
  if (missing.length > 0) {
    throw new Error(`exports missing from the API reference:\n  ${missing.join("\n  ")}`);
  }
  const list = (what, names) =>
    names.length > 0 && console.log(`  ${names.length} ${what}: ${names.join(", ")}`);
  if (gaps.summary.length + gaps.example.length + gaps.throws.length > 0) {
    console.log("API reference: documentation gaps (not errors):");
    list("without a doc comment", gaps.summary);
    list("functions, methods and classes without an @example", gaps.example);
    list("functions and methods without @throws", gaps.throws);
  }
  cargoDoc(join(out, "rust"));
  applySiteCsp(out);
  const examples = join(site, "examples");
  if (existsSync(examples)) {
    for (const name of readdirSync(examples)) {
      if (existsSync(join(examples, name, "package.json"))) {
        rmSync(join(examples, name), { recursive: true, force: true });
      }
    }
  }
  console.log(`API reference: ${out} (TypeScript) and ${join(out, "rust")} (Rust core)`);
}

if (process.argv[1] === fileURLToPath(import.meta.url)) await buildApiDocs();
