// The docs/ pages in the site, next to the API reference: every docs/*.md (the pages the README
// links to) rendered by markdown-it into dist/site/docs/<name>.html, with an index.html listing
// them and one style sheet (docs.css), under the site's CSP (scripts/site-csp.mjs): no inline
// script or style, raw HTML in the Markdown escaped, not passed through.
//   node scripts/docs-site.mjs    rebuild only these pages (after a build)
// Called by scripts/build.mjs after the API reference; web/test/site/docs-site.test.ts checks it.
//
// Links: `page.md#part` between the pages becomes `page.html#part` (headings get GitHub's ids, so
// the anchors the pages use on GitHub work here too); the README becomes the index; a page of
// web/examples/ becomes its copy in dist/site/examples/; other files in docs/ (the benchmark's
// chart) are copied beside the pages; a link to any other file of the repository, which the
// site does not hold, is kept as its text without a link.
import { copyFileSync, mkdirSync, readdirSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { withSiteCsp } from "./site-csp.mjs";

const root = join(dirname(fileURLToPath(import.meta.url)), "..");
export const DOCS_DIR = join(root, "docs");

/** The Markdown pages of `dir` (its own files, not docs/reference/, which TypeDoc renders). */
export function docsPages(dir = DOCS_DIR) {
  return readdirSync(dir, { withFileTypes: true })
    .filter((entry) => entry.isFile() && entry.name.endsWith(".md"))
    .map((entry) => entry.name)
    .sort();
}

/**
 * Where a link of a docs page points in the site, or undefined if the site does not hold its
 * target. Absolute URLs, `mailto:` and in-page anchors are unchanged.
 */
export function siteHref(href) {
  if (/^[a-z][a-z0-9+.-]*:/i.test(href) || href.startsWith("#") || href.startsWith("//")) {
    return href;
  }
  const hash = href.indexOf("#");
  const path = hash >= 0 ? href.slice(0, hash) : href;
  const fragment = hash >= 0 ? href.slice(hash) : "";
  const local = path.replace(/^\.\//, "");
  if (local === "../README.md") return `index.html${fragment}`;
  const example = /^\.\.\/web\/examples\/([\w-]+\.html)$/.exec(local);
  if (example) return `../examples/${example[1]}${fragment}`;
  if (local === "" || local.includes("/") || local.startsWith("..")) return undefined;
  return local.endsWith(".md") ? `${local.slice(0, -3)}.html${fragment}` : `${local}${fragment}`;
}

/** GitHub's id of a heading: lower case, punctuation dropped, spaces as hyphens. */
export function slug(text) {
  return text
    .toLowerCase()
    .trim()
    .replace(/[^\p{L}\p{M}\p{N}\s_-]/gu, "")
    .replace(/\s/g, "-");
}

/**
 * A markdown-it instance that escapes raw HTML, rewrites links and gives headings their ids.
 * markdown-it is imported when used: on a fresh clone, build.mjs installs it first.
 */
async function markdown() {
  const { default: MarkdownIt } = await import("markdown-it");
  const md = new MarkdownIt({ html: false, linkify: false, typographer: false });
  md.core.ruler.push("bspline_site", (state) => {
    const seen = new Map();
    for (const [i, token] of state.tokens.entries()) {
      if (token.type === "heading_open") {
        const text = state.tokens[i + 1].children
          .filter((t) => t.type === "text" || t.type === "code_inline")
          .map((t) => t.content)
          .join("");
        const base = slug(text);
        const count = seen.get(base) ?? 0;
        seen.set(base, count + 1);
        token.attrSet("id", count === 0 ? base : `${base}-${count}`);
      }
      // Table alignment as a class: the policy ignores style attributes.
      if (token.type === "th_open" || token.type === "td_open") {
        const align = /^text-align:(\w+)$/.exec(token.attrGet("style") ?? "")?.[1];
        if (align) {
          token.attrs = token.attrs.filter(([name]) => name !== "style");
          token.attrSet("class", `align-${align}`);
        }
      }
      if (token.type !== "inline") continue;
      const open = [];
      for (const child of token.children) {
        if (child.type === "link_open") {
          const href = siteHref(child.attrGet("href") ?? "");
          if (href === undefined) child.meta = { unlinked: true };
          else child.attrSet("href", href);
          open.push(child);
        } else if (child.type === "link_close") {
          child.meta = open.pop()?.meta;
        } else if (child.type === "image") {
          const src = siteHref(child.attrGet("src") ?? "");
          if (src !== undefined) child.attrSet("src", src);
        }
      }
    }
  });
  const render = (tokens, idx, options, _env, self) => self.renderToken(tokens, idx, options);
  md.renderer.rules.link_open = (tokens, idx, options, env, self) =>
    tokens[idx].meta?.unlinked ? "" : render(tokens, idx, options, env, self);
  md.renderer.rules.link_close = (tokens, idx, options, env, self) =>
    tokens[idx].meta?.unlinked ? "" : render(tokens, idx, options, env, self);
  return md;
}

let md;

/**
 * The HTML of one page's Markdown. HTML comments (the generated tables' markers) are dropped;
 * any other raw HTML is shown as text.
 */
export async function renderMarkdown(text) {
  md ??= await markdown();
  return md.render(text.replace(/<!--[\s\S]*?-->\n?/g, ""));
}

const escapeHtml = (text) =>
  text.replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/>/g, "&gt;").replace(/"/g, "&quot;");

/** The page's title: its first heading, as plain text. */
export function pageTitle(text, fallback) {
  const heading = /^#\s+(.+)$/m.exec(text)?.[1] ?? fallback;
  return heading.replace(/`/g, "");
}

/** A whole page: the site's policy, the style sheet, the site's navigation, `body`. */
export function sitePage(title, body) {
  return withSiteCsp(`<!doctype html>
<html lang="en">
  <head>
    <meta charset="utf-8" />
    <meta name="viewport" content="width=device-width, initial-scale=1" />
    <meta name="color-scheme" content="light dark" />
    <title>${escapeHtml(title)} · bspline-lab</title>
    <link rel="stylesheet" href="docs.css" />
  </head>
  <body>
    <header>
      <nav aria-label="Site">
        <a href="../index.html">bspline-lab demo</a>
        <a href="index.html">Documentation</a>
        <a href="../api/index.html">API reference</a>
      </nav>
    </header>
    <main>
${body}
    </main>
  </body>
</html>
`);
}

const STYLES = `:root { color-scheme: light dark; --text: #1f2328; --muted: #59636e; --bg: #ffffff;
  --line: #d1d9e0; --code: #f6f8fa; --link: #0969da; }
@media (prefers-color-scheme: dark) {
  :root { --text: #e6edf3; --muted: #9198a1; --bg: #0d1117; --line: #3d444d; --code: #151b23;
    --link: #4493f8; }
}
* { box-sizing: border-box; }
body { margin: 0; background: var(--bg); color: var(--text);
  font: 16px/1.6 system-ui, -apple-system, "Segoe UI", sans-serif; }
header { border-bottom: 1px solid var(--line); padding: 0.75rem 1.5rem; }
nav { display: flex; flex-wrap: wrap; gap: 1.25rem; max-width: 60rem; margin: 0 auto; }
nav a:first-child { font-weight: 600; }
main { max-width: 60rem; margin: 0 auto; padding: 1rem 1.5rem 4rem; }
a { color: var(--link); }
h1, h2, h3 { line-height: 1.25; margin: 1.75em 0 0.5em; }
h1 { font-size: 2rem; border-bottom: 1px solid var(--line); padding-bottom: 0.3em; }
h2 { font-size: 1.45rem; border-bottom: 1px solid var(--line); padding-bottom: 0.25em; }
h3 { font-size: 1.15rem; }
code, pre { font: 0.875em/1.5 ui-monospace, SFMono-Regular, Menlo, Consolas, monospace; }
code { background: var(--code); border-radius: 4px; padding: 0.1em 0.3em; }
pre { background: var(--code); border: 1px solid var(--line); border-radius: 6px; padding: 0.8rem 1rem;
  overflow-x: auto; }
pre code { background: none; padding: 0; font-size: 1em; }
table { display: block; overflow-x: auto; border-collapse: collapse; margin: 1rem 0; }
th, td { border: 1px solid var(--line); padding: 0.35rem 0.6rem; vertical-align: top; }
th { background: var(--code); text-align: left; }
.align-left { text-align: left; }
.align-center { text-align: center; }
.align-right { text-align: right; }
img { max-width: 100%; }
blockquote { margin: 0; padding: 0 1rem; color: var(--muted); border-left: 4px solid var(--line); }
`;

/**
 * Renders every docs/*.md into `out` (dist/site/docs/), with index.html and docs.css, and copies
 * the other files of docs/ the pages may link to. Returns the names of the pages written.
 */
export async function buildDocsSite(out = join(root, "dist", "site", "docs"), dir = DOCS_DIR) {
  rmSync(out, { recursive: true, force: true });
  mkdirSync(out, { recursive: true });
  const pages = [];
  for (const name of docsPages(dir)) {
    const text = readFileSync(join(dir, name), "utf8");
    const html = `${name.slice(0, -3)}.html`;
    writeFileSync(join(out, html), sitePage(pageTitle(text, name), await renderMarkdown(text)));
    pages.push({ html, title: pageTitle(text, name) });
  }
  for (const entry of readdirSync(dir, { withFileTypes: true })) {
    if (entry.isFile() && !entry.name.endsWith(".md")) {
      copyFileSync(join(dir, entry.name), join(out, entry.name));
    }
  }
  const list = pages
    .map((p) => `        <li><a href="${p.html}">${escapeHtml(p.title)}</a></li>`)
    .join("\n");
  const index = `<h1>bspline-lab documentation</h1>
<p>The pages the README links to. The <a href="../index.html">teaching demo</a> and the
<a href="../api/index.html">API reference</a> are beside them.</p>
<ul>
${list}
</ul>`;
  writeFileSync(join(out, "index.html"), sitePage("Documentation", index));
  writeFileSync(join(out, "docs.css"), STYLES);
  return ["index.html", ...pages.map((p) => p.html)];
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const written = await buildDocsSite();
  console.log(`docs pages: ${written.length} into dist/site/docs/`);
}
