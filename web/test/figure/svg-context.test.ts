import { beforeAll, describe, expect, it } from "vitest";
import { renderFigure } from "../../src/figure/render.js";
import { escapeXml, SvgContext } from "../../src/figure/svg-context.js";
import { LIGHT_THEME } from "../../src/figure/theme.js";
import { Viewport } from "../../src/figure/viewport.js";
import { DEFAULT_LAYERS } from "../../src/model/model.js";
import { BSplineCurve, init } from "../../src/node.js";
import { SIX } from "./fixtures.js";

beforeAll(async () => {
  await init();
});

describe("SvgContext", () => {
  it("turns paths into <path> elements with stroke attributes", () => {
    const svg = new SvgContext(100, 50);
    svg.beginPath();
    svg.moveTo(0, 0);
    svg.lineTo(10.123, 20);
    svg.bezierCurveTo(1, 2, 3, 4, 5, 6);
    svg.strokeStyle = "#123456";
    svg.lineWidth = 2;
    svg.setLineDash([4, 2]);
    svg.stroke();
    const out = svg.toString("A title");
    expect(out).toContain('viewBox="0 0 100 50"');
    expect(out).toContain("<title>A title</title>");
    expect(out).toContain(
      '<path d="M0 0L10.12 20C1 2 3 4 5 6" fill="none" stroke="#123456" stroke-width="2" stroke-dasharray="4 2"/>',
    );
  });

  it("draws full circles as two arcs and restores state", () => {
    const svg = new SvgContext(10, 10);
    svg.save();
    svg.fillStyle = "red";
    svg.globalAlpha = 0.5;
    svg.beginPath();
    svg.arc(5, 5, 2, 0, 2 * Math.PI);
    svg.fill();
    svg.restore();
    expect(svg.fillStyle).toBe("#000");
    expect(svg.toString()).toContain(
      '<path d="M7 5A2 2 0 1 1 3 5A2 2 0 1 1 7 5" fill="red" opacity="0.5"/>',
    );
  });

  it("escapes text and maps canvas text alignment", () => {
    const svg = new SvgContext(10, 10);
    svg.font = "600 13px system-ui, sans-serif";
    svg.textAlign = "center";
    svg.textBaseline = "middle";
    svg.fillText("a < b & Q₃", 1, 2);
    const out = svg.toString();
    expect(out).toContain(">a &lt; b &amp; Q₃</text>");
    expect(out).toContain('text-anchor="middle"');
    expect(out).toContain('font-size="13"');
    expect(out).toContain('font-weight="600"');
    expect(escapeXml(`"'`)).toBe("&quot;&apos;");
  });

  it("drops or replaces the characters XML forbids, in text and attributes (#20)", () => {
    const svg = new SvgContext(10, 10);
    const caption = "a\u000Bb\u0000c\uFFFEd\uD800e\uDFFFf \uD83D\uDE00 \t\n";
    svg.fillText(caption, 1, 2);
    const out = svg.toString();
    // XML 1.0's Char production, whole document.
    const xmlChar = /^[\t\n\r\u0020-\uD7FF\uE000-\uFFFD\u{10000}-\u{10FFFF}]*$/u;
    expect(xmlChar.test(out)).toBe(true);
    expect(out).toContain(">a bc\uFFFDd\uFFFDe\uFFFDf \uD83D\uDE00 \t\n</text>");
    expect(escapeXml("x\u001Fy")).toBe("x y");
  });

  it("renders a whole figure as SVG: three cubic Béziers and the labels", () => {
    const points = [...SIX];
    const curve = new BSplineCurve(points);
    const svg = new SvgContext(640, 360);
    renderFigure(
      svg,
      {
        viewport: new Viewport({ worldWidth: 640, worldHeight: 360 }),
        points,
        closed: false,
        curve,
        layers: { ...DEFAULT_LAYERS },
        selection: null,
        parameter: 0,
        samplesPerSegment: 20,
        sampleMethod: "direct",
      },
      LIGHT_THEME,
    );
    const out = svg.toString();
    expect(out.match(/C[\d.-]+ /g)).toHaveLength(3);
    for (const label of ["Q₃", "Q₄", "Q₅", "P₀", "P₅"]) expect(out).toContain(`>${label}</text>`);
    curve.free();
  });
});
