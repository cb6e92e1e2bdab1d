/**
 * The attributes of `<bspline-demo>`, in one table: name, reflecting property, how it reflects,
 * a number's range. The element's `observedAttributes`, its reflected properties and the embed
 * page's query come from here; what each value means, its default and its example figure (the
 * README's attribute table and the reference page) are in `attribute-docs.ts`, which
 * the element does not load.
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
  },
  {
    name: "closed",
    property: "closed",
    reflect: "own",
  },
  {
    name: "lesson",
    property: "lesson",
    reflect: "text",
  },
  {
    name: "layers",
    property: "layers",
    reflect: "text",
  },
  {
    name: "blending",
    property: "blending",
    reflect: "flag",
  },
  {
    name: "controls",
    property: "controls",
    reflect: "flag",
  },
  {
    name: "autoplay",
    property: "autoplay",
    reflect: "flag",
  },
  {
    name: "speed",
    property: "speed",
    reflect: "number",
    range: { min: 0, max: MAX_SPEED, unit: "segments per second" },
  },
  {
    name: "readonly",
    property: "readOnly",
    reflect: "flag",
  },
  {
    name: "width",
    property: "width",
    reflect: "number",
    range: SIZE,
  },
  {
    name: "height",
    property: "height",
    reflect: "number",
    range: SIZE,
  },
  {
    name: "caption",
    property: "caption",
    reflect: "text",
  },
  {
    name: "lang",
    property: "lang",
    reflect: "own",
  },
] as const satisfies readonly AttributeInfo[];

/** The name of an observed attribute. */
export type AttributeName = (typeof ATTRIBUTE_TABLE)[number]["name"];

/** Every attribute name, in table order (the element's `observedAttributes`). */
export const ATTRIBUTES: readonly AttributeName[] = ATTRIBUTE_TABLE.map((a) => a.name);
