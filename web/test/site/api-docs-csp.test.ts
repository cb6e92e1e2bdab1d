// The API reference's pages under the site's CSP (scripts/api-docs.mjs): what the build checks
// after moving the generators' inline scripts and icons into files. The browser test
// (tests/browser/site-csp.test.ts) loads the real pages; this one checks the guard itself.
import { describe, expect, it } from "vitest";
import { refusedByPolicy, svgOfDataUrl } from "../../../scripts/api-docs.mjs";

describe("the API reference's CSP guard", () => {
  it("lets through what the policy allows: scripts with src, data blocks, plain markup", () => {
    const page = `<head><meta charset="utf-8"><script src="csp/ab.js"></script>
      <script defer src="../main.js"></script><link rel="stylesheet" href="a.css"></head>
      <body><script type="text/json" id="notable-traits-data">{"a":1}</script>
      <a href="#" data-history-back>Back</a><p>onclick= and style= in text: &lt;style&gt;</p></body>`;
    expect(refusedByPolicy(page)).toBeUndefined();
  });

  it.each([
    ["an inline script", "<script>alert(1)</script>"],
    ["an inline script with attributes", '<script id="x" defer>go()</script>'],
    ["an inline module", '<script type="module">go()</script>'],
    ["an inline handler", '<a href="#" onclick="go()">x</a>'],
    ["an inline handler with spaces", '<img src="a.png" onload = "go()">'],
    ["a javascript: URL", '<a href="javascript:void(0)">x</a>'],
    ["a style attribute", '<div style="display:none">x</div>'],
    ["a style element", "<style>p { color: red }</style>"],
    ["a data: URL", '<img src="data:image/png;base64,AAAA">'],
  ])("refuses %s", (_, html) => {
    expect(refusedByPolicy(`<body>${html}</body>`)).toBeDefined();
  });

  it("reads the SVG of a CSS data: URL, percent-encoded, with CSS line continuations, or base64", () => {
    const svg = "<svg xmlns='http://www.w3.org/2000/svg'><path fill='#000' d='M0 0'/></svg>";
    expect(svgOfDataUrl(`;utf8,${encodeURIComponent(svg)}`)).toBe(svg);
    expect(svgOfDataUrl(`,${svg.replace("#", "%23").replace("<path", "\\\n<path")}`)).toBe(svg);
    expect(svgOfDataUrl(`;base64,${Buffer.from(svg).toString("base64")}`)).toBe(svg);
    expect(() => svgOfDataUrl(",<p>not an svg</p>")).toThrow(/not one SVG document/);
  });
});
