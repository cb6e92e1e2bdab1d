/**
 * The attributes of `<bspline-demo>`, in one table: name, reflecting property, how it reflects,
 * what its value means and its default. The element's `observedAttributes`, its reflected
 * properties, the embed page's query and the README's attribute table all come from here.
 * @module
 */

/** How an attribute is reflected as a property of the element. */
export type Reflection =
  /** The attribute's text ("" when absent); setting "" or null removes it. */
  | "text"
  /** The resolved boolean (with the lesson's default); setting toggles the attribute. */
  | "flag"
  /** The resolved number (the default for a bad value); setting writes the number. */
  | "number"
  /** A property of its own (`points` holds rich data, `closed` follows edits). */
  | "own";

/** One row of {@link ATTRIBUTE_TABLE}. */
export interface AttributeInfo {
  readonly name: string;
  /** The reflecting property. */
  readonly property: string;
  readonly reflect: Reflection;
  /** What the value is (the README's "Value" column). */
  readonly value: string;
  /** The default (the README's "Default" column). */
  readonly default: string;
  /** A figure that shows the attribute (HTML), for the attribute reference page. */
  readonly example: string;
  /** Bounds and unit of a number attribute. */
  readonly range?: {
    readonly min: number;
    readonly max: number;
    /** Named in messages (translated: i18n `attr.unit.*`). */
    readonly unit: "pixels" | "segments per second";
  };
}

/** Default animation speed, in segments per second. */
export const DEFAULT_SPEED = 0.5;
/** Bounds on the design size, in pixels. */
export const MIN_SIZE = 40;
export const MAX_SIZE = 4000;
/** Bounds on the speed, in segments per second. */
export const MAX_SPEED = 20;

const SIZE = { min: MIN_SIZE, max: MAX_SIZE, unit: "pixels" } as const;

/** Every attribute the element observes, in the order they are documented: the one table. */
export const ATTRIBUTE_TABLE = [
  {
    name: "points",
    property: "points",
    reflect: "own",
    value: "JSON array of `[x, y]` pairs: P₀, P₁, …, P_m",
    default: "none (or the lesson's)",
    example:
      '<bspline-demo points="[[60,280],[150,70],[300,60],[330,290],[470,300],[560,120]]"></bspline-demo>',
  },
  {
    name: "closed",
    property: "closed",
    reflect: "own",
    value: "boolean: the indices wrap around, n points give n segments",
    default: "off",
    example:
      '<bspline-demo points="[[190,80],[470,70],[540,280],[130,290]]" closed height="300"></bspline-demo>',
  },
  {
    name: "lesson",
    property: "lesson",
    reflect: "text",
    value: "a preset (points, layers, caption), see below; the other attributes override it",
    default: "none",
    example: '<bspline-demo lesson="local-control"></bspline-demo>',
  },
  {
    name: "layers",
    property: "layers",
    reflect: "text",
    value: "which layers show, see below",
    default: "`polygon curve segment-colors labels knots`",
    example: '<bspline-demo lesson="segments" layers="+hulls +comb -knots"></bspline-demo>',
  },
  {
    name: "blending",
    property: "blending",
    reflect: "flag",
    value: "boolean: a small plot of the four blending functions B(t), with the cursor",
    default: "off",
    example: '<bspline-demo lesson="blending" blending></bspline-demo>',
  },
  {
    name: "controls",
    property: "controls",
    reflect: "flag",
    value: "boolean: a Play/Pause button and a slider for the parameter u",
    default: "off (on with `autoplay` or `blending`)",
    example: '<bspline-demo lesson="segments" controls></bspline-demo>',
  },
  {
    name: "autoplay",
    property: "autoplay",
    reflect: "flag",
    value:
      "boolean: move Q(u) along the curve on its own (never when the reader asked for reduced motion, and only while the figure is on screen)",
    default: "off",
    example: '<bspline-demo lesson="blending" autoplay></bspline-demo>',
  },
  {
    name: "speed",
    property: "speed",
    reflect: "number",
    value: "animation speed, segments per second (0–20)",
    default: "`0.5`",
    range: { min: 0, max: MAX_SPEED, unit: "segments per second" },
    example: '<bspline-demo lesson="closed-m6" autoplay speed="2"></bspline-demo>',
  },
  {
    name: "readonly",
    property: "readOnly",
    reflect: "flag",
    value: "boolean: points cannot be moved, added or deleted (they stay focusable and named)",
    default: "off",
    example: '<bspline-demo lesson="triplicate" readonly></bspline-demo>',
  },
  {
    name: "width",
    property: "width",
    reflect: "number",
    value: "design width in pixels (40–4000): the coordinate range and the aspect ratio",
    default: "`640`",
    range: SIZE,
    example:
      '<bspline-demo points="[[40,160],[120,40],[200,160],[280,40],[360,160]]" width="400" height="200"></bspline-demo>',
  },
  {
    name: "height",
    property: "height",
    reflect: "number",
    value: "design height in pixels (40–4000)",
    default: "`360`",
    range: SIZE,
    example:
      '<bspline-demo points="[[60,60],[200,200],[340,60],[480,200],[580,80]]" height="260"></bspline-demo>',
  },
  {
    name: "caption",
    property: "caption",
    reflect: "text",
    value: "text under the figure (shown as text, never as HTML)",
    default: "none (or the lesson's)",
    example:
      '<bspline-demo lesson="convex-hull" caption="Each segment stays inside the convex hull of its four points."></bspline-demo>',
  },
  {
    name: "lang",
    property: "lang",
    reflect: "own",
    value:
      "language of the figure's text: the names of points and controls, messages, numbers (`en`, `de`); followed when it changes",
    default: "the nearest ancestor's `lang`, as in HTML (`en` if none)",
    example: '<bspline-demo lesson="local-control" lang="de" controls></bspline-demo>',
  },
] as const satisfies readonly AttributeInfo[];

/** The name of an observed attribute. */
export type AttributeName = (typeof ATTRIBUTE_TABLE)[number]["name"];

/** Every attribute name, in table order (the element's `observedAttributes`). */
export const ATTRIBUTES: readonly AttributeName[] = ATTRIBUTE_TABLE.map((a) => a.name);

/** The attribute table as Markdown rows (for the README's "Attribute | Value | Default" table). */
export function attributeTableMarkdown(): string {
  const rows = ATTRIBUTE_TABLE.map((a) => `| \`${a.name}\` | ${a.value} | ${a.default} |`);
  return ["| Attribute | Value | Default |", "|---|---|---|", ...rows].join("\n");
}
