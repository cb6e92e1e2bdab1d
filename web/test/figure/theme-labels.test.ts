import { describe, expect, it } from "vitest";
import {
  handleName,
  knotLabel,
  pointLabel,
  pointsNeededHint,
  segmentLabel,
  subscript,
} from "../../src/figure/labels.js";
import { adoptFigureStyles, FIGURE_CSS, FIGURE_STYLES } from "../../src/figure/styles.js";
import { DARK_THEME, LIGHT_THEME, readTheme } from "../../src/figure/theme.js";

const style = (props: Record<string, string>) => ({
  getPropertyValue: (name: string) => props[name] ?? "",
});

describe("labels", () => {
  it("uses the notes' names with Unicode subscripts", () => {
    expect(subscript(0)).toBe("₀");
    expect(subscript(123)).toBe("₁₂₃");
    expect(pointLabel(10)).toBe("P₁₀");
    expect(segmentLabel(0)).toBe("Q₃");
    expect(knotLabel(2)).toBe("t₅");
  });

  it("names handles in ASCII with rounded coordinates", () => {
    expect(handleName(0, { x: 120.4, y: 44.6 })).toBe("Control point P0 at (120, 45)");
    expect(handleName(12, { x: -0.2, y: 3 })).toBe("Control point P12 at (0, 3)");
  });

  it("hints how many points are missing", () => {
    expect(pointsNeededHint(2, false)).toBe("Add 2 more points to see the first segment Q₃");
    expect(pointsNeededHint(3, false)).toBe("Add 1 more point to see the first segment Q₃");
    expect(pointsNeededHint(4, false)).toBe("");
    expect(pointsNeededHint(2, true)).toBe("Add 1 more point to see the closed curve");
    expect(pointsNeededHint(3, true)).toBe("");
  });
});

describe("theme", () => {
  it("falls back to the light or dark defaults", () => {
    expect(readTheme(style({}), false)).toEqual(LIGHT_THEME);
    expect(readTheme(style({}), true)).toEqual(DARK_THEME);
  });

  it("reads the resolved custom properties and a palette list", () => {
    const t = readTheme(
      style({
        "--bspline-fig-curve": " red ",
        "--bspline-fig-font": "16px serif",
        "--bspline-palette": "rgb(1, 2, 3), #abc, hsl(0 50% 50%)",
      }),
      false,
    );
    expect(t.curve).toBe("red");
    expect(t.font).toBe("16px serif");
    expect(t.palette).toEqual(["rgb(1, 2, 3)", "#abc", "hsl(0 50% 50%)"]);
    expect(t.background).toBe(LIGHT_THEME.background);
  });
});

describe("styles", () => {
  it("is CSS text in Node and defines the public hooks with dark defaults", () => {
    expect(FIGURE_STYLES).toBe(FIGURE_CSS);
    for (const prop of [
      "--bspline-curve",
      "--bspline-point",
      "--bspline-hull",
      "--bspline-background",
      "--bspline-polygon",
      "--bspline-text",
      "--bspline-font",
    ]) {
      expect(FIGURE_CSS).toContain(`var(${prop},`);
    }
    expect(FIGURE_CSS).toContain("@media (prefers-color-scheme: dark)");
    expect(FIGURE_CSS).toContain("@media (pointer: coarse)");
    expect(FIGURE_CSS).toContain("touch-action: none");
    // Without constructable sheets, adopting is a no-op rather than an error.
    expect(() => adoptFigureStyles({} as Document)).not.toThrow();
  });
});
