/**
 * Colours and font of the figure, read from CSS custom properties (see styles.ts for the defaults).
 * @module
 */

/** Everything the renderer needs to know about looks. */
export interface Theme {
  background: string;
  curve: string;
  point: string;
  hull: string;
  polygon: string;
  text: string;
  /** CSS font shorthand for labels, e.g. "13px system-ui, sans-serif". */
  font: string;
  /** Segment colours, cycled (Okabe–Ito by default). */
  palette: string[];
  /** Selection and highlight colour. */
  accent: string;
  /** The Bézier-of-the-polygon curve. */
  bezier: string;
  /** Q′ arrow, Q″ arrow, curvature comb: colours that no segment of the palette has. */
  derivative1: string;
  derivative2: string;
  comb: string;
}

/** Okabe & Ito's colour-blind-safe palette, without black and yellow (too little contrast on one of the two backgrounds). */
export const OKABE_ITO = Object.freeze({
  orange: "#E69F00",
  skyBlue: "#56B4E9",
  bluishGreen: "#009E73",
  yellow: "#F0E442",
  blue: "#0072B2",
  vermillion: "#D55E00",
  reddishPurple: "#CC79A7",
  black: "#000000",
});

/** Light defaults (also used where no DOM is available, e.g. in unit tests). */
export const LIGHT_THEME: Readonly<Theme> = Object.freeze({
  background: "#ffffff",
  curve: "#0072B2",
  point: "#1f2328",
  hull: "#56B4E9",
  polygon: "#8c959f",
  text: "#1f2328",
  font: "13px system-ui, sans-serif",
  palette: [
    OKABE_ITO.blue,
    OKABE_ITO.vermillion,
    OKABE_ITO.bluishGreen,
    OKABE_ITO.reddishPurple,
    OKABE_ITO.orange,
    OKABE_ITO.skyBlue,
  ],
  accent: "#D55E00",
  // Layers of their own colours, none of them a segment colour of the palette: violet, maroon,
  // dark teal, brown (darker than every palette colour on the light page).
  bezier: "#6A3D9A",
  derivative1: "#8B1A1A",
  derivative2: "#00606B",
  comb: "#7A4A1E",
});

/** Dark defaults. */
export const DARK_THEME: Readonly<Theme> = Object.freeze({
  background: "#16181d",
  curve: "#56B4E9",
  point: "#e6edf3",
  hull: "#56B4E9",
  polygon: "#7d8590",
  text: "#e6edf3",
  font: "13px system-ui, sans-serif",
  palette: [
    OKABE_ITO.skyBlue,
    OKABE_ITO.orange,
    OKABE_ITO.bluishGreen,
    OKABE_ITO.reddishPurple,
    OKABE_ITO.yellow,
    OKABE_ITO.vermillion,
  ],
  accent: "#E69F00",
  // Lighter than every palette colour on the dark page: lavender, light red, pale green, tan.
  bezier: "#B9A3E3",
  derivative1: "#FF9E9E",
  derivative2: "#C5E1A5",
  comb: "#D2A679",
});

/** The resolved custom properties on the figure wrapper (see styles.ts) → theme keys. */
export const THEME_PROPERTIES = {
  background: "--bspline-fig-background",
  curve: "--bspline-fig-curve",
  point: "--bspline-fig-point",
  hull: "--bspline-fig-hull",
  polygon: "--bspline-fig-polygon",
  text: "--bspline-fig-text",
  font: "--bspline-fig-font",
  accent: "--bspline-fig-accent",
} as const;

/**
 * Reads the theme from the computed style of the figure wrapper. Host pages set the public
 * properties (`--bspline-curve`, …, `--bspline-palette: #a, #b, …`); the sheet resolves them with
 * light/dark fallbacks into `--bspline-fig-*`, which is what is read here.
 */
export function readTheme(
  style: Pick<CSSStyleDeclaration, "getPropertyValue">,
  dark: boolean,
): Theme {
  const base = dark ? DARK_THEME : LIGHT_THEME;
  const theme: Theme = { ...base, palette: [...base.palette] };
  for (const [key, prop] of Object.entries(THEME_PROPERTIES) as [
    keyof typeof THEME_PROPERTIES,
    string,
  ][]) {
    const value = style.getPropertyValue(prop).trim();
    if (value) theme[key] = value;
  }
  const palette = style.getPropertyValue("--bspline-palette").trim();
  if (palette) {
    const colours = palette
      .split(/,(?![^(]*\))/)
      .map((c) => c.trim())
      .filter(Boolean);
    if (colours.length) theme.palette = colours;
  }
  return theme;
}
