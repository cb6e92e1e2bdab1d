// The docs/ pages in the site (scripts/docs-site.mjs): links between pages become .html, raw HTML
// is escaped, every page is rendered under the site's policy, and no link points nowhere.
import { existsSync, mkdtempSync, readFileSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join, resolve } from "node:path";
import { afterAll, describe, expect, it } from "vitest";
import { refusedByPolicy } from "../../../scripts/api-docs.mjs";
import { buildDocsSite, docsPages, renderMarkdown, siteHref } from "../../../scripts/docs-site.mjs";
import { SITE_CSP_META } from "../../../scripts/site-csp.mjs";

describe("the docs pages' renderer", () => {
  it("turns links between the pages into .html and keeps their anchors", async () => {
    const html = await renderMarkdown(
      "[a](embedding.md) [b](./maths.md#the-typos) [c](#here) [d](https://semver.org/) [e](../README.md)",
    );
    expect(html).toContain('<a href="embedding.html">a</a>');
    expect(html).toContain('<a href="maths.html#the-typos">b</a>');
    expect(html).toContain('<a href="#here">c</a>');
    expect(html).toContain('<a href="https://semver.org/">d</a>');
    expect(html).toContain('<a href="index.html">e</a>');
  });

  it("maps the examples' pages to their copies and keeps other repository files as text", () => {
    expect(siteHref("../web/examples/course.html")).toBe("../examples/course.html");
    expect(siteHref("benchmark.svg")).toBe("benchmark.svg");
    expect(siteHref("../web/examples/node-plot/plot.mjs")).toBeUndefined();
    expect(siteHref("../CHANGELOG.md")).toBeUndefined();
  });

  it("renders a link to a file the site does not hold as its text", async () => {
    const html = await renderMarkdown("see [`plot.mjs`](../web/examples/node-plot/plot.mjs) here");
    expect(html).toBe("<p>see <code>plot.mjs</code> here</p>\n");
  });

  it("escapes raw HTML and drops comments", async () => {
    const html = await renderMarkdown(
      '<script>alert(1)</script>\n\nA <b onclick="x()">tag</b> <style>p{}</style>\n\n<!-- benchmark:start -->\ntext',
    );
    expect(html).not.toMatch(/<script|<b |<style/);
    expect(html).toContain("&lt;script&gt;alert(1)&lt;/script&gt;");
    expect(html).toContain("&lt;b onclick=&quot;x()&quot;&gt;");
    expect(html).not.toContain("benchmark:start");
    expect(refusedByPolicy(html)).toBeUndefined();
  });

  it("gives headings GitHub's ids, so the pages' anchors work", async () => {
    const html = await renderMarkdown(
      "## 6. The Content-Security-Policy\n\n## Memory\n\n## Memory",
    );
    expect(html).toContain('<h2 id="6-the-content-security-policy">');
    expect(html).toContain('<h2 id="memory">');
    expect(html).toContain('<h2 id="memory-1">');
  });
});

describe("the docs pages in the site", () => {
  const out = mkdtempSync(join(tmpdir(), "bspline-docs-"));
  afterAll(() => rmSync(out, { recursive: true, force: true }));

  it("renders every docs/*.md page, under the site's policy, with no link to a missing file", async () => {
    const written = await buildDocsSite(out);
    const pages = docsPages();
    expect(pages).toEqual(
      expect.arrayContaining(["ARCHITECTURE.md", "embedding.md", "performance.md"]),
    );
    expect(written).toEqual(["index.html", ...pages.map((p) => p.replace(/\.md$/, ".html"))]);
    expect(existsSync(join(out, "docs.css"))).toBe(true);
    const index = readFileSync(join(out, "index.html"), "utf8");
    for (const name of written) {
      const html = readFileSync(join(out, name), "utf8");
      expect(html, name).toContain(SITE_CSP_META);
      expect(refusedByPolicy(html), name).toBeUndefined();
      expect(html, name).toContain('<link rel="stylesheet" href="docs.css" />');
      if (name !== "index.html") expect(index).toContain(`href="${name}"`);
      for (const [, target] of html.matchAll(/(?:href|src)="([^"#]+)/g)) {
        if (/^[a-z]+:/.test(target)) continue;
        // The demo, the API reference and the examples are built by other steps.
        if (target.startsWith("../")) continue;
        expect(existsSync(resolve(out, target)), `${name} → ${target}`).toBe(true);
      }
    }
    // Each page's anchors exist on the page they name.
    for (const name of written) {
      const html = readFileSync(join(out, name), "utf8");
      for (const [, page, id] of html.matchAll(/href="([\w.-]*\.html)?#([^"]+)"/g)) {
        const target = readFileSync(join(out, page ?? name), "utf8");
        expect(target, `${name} → ${page ?? ""}#${id}`).toContain(`id="${id}"`);
      }
    }
  });
});
