/**
 * The documentation of `<bspline-demo>`'s attributes: what each value means, its default and a
 * figure that shows it, by attribute name (every name of `ATTRIBUTE_TABLE`, checked by the
 * types). The README's attribute table and the site's reference page
 * (`scripts/attribute-reference.mjs`) are generated from here; the element itself never loads
 * this module, so that `standalone.js` does not carry the text.
 * @module
 */
import { LESSON_ALIASES, LESSON_PRESETS } from "../lessons/catalogue.js";
import { LAYERS } from "../model/model.js";
import { ATTRIBUTE_TABLE, type AttributeInfo, type AttributeName } from "./attribute-table.js";

const code = (names: readonly string[]) => names.map((n) => `\`${n}\``).join(", ");
/** The lessons by name (an alias said with its name), listed where the value is described. */
const LESSON_NAMES = code(Object.keys(LESSON_PRESETS));
const ALIASES = Object.entries(LESSON_ALIASES)
  .map(([alias, name]) => `\`${alias}\` for \`${name}\``)
  .join(", ");
/** The layers by attribute name. */
const LAYER_NAMES = code(LAYERS.map((l) => l.attribute));

/** The documentation of one attribute. */
export interface AttributeDoc {
  /** What the value is (the README's "Value" column). */
  readonly value: string;
  /** The default (the README's "Default" column). */
  readonly default: string;
  /** A figure that shows the attribute (HTML), for the attribute reference page. */
  readonly example: string;
}

/** One row of the reference: the attribute's row of `ATTRIBUTE_TABLE` with its documentation. */
export type AttributeReference = AttributeInfo & AttributeDoc & { readonly name: AttributeName };

/** The documentation of every attribute, by name. */
export const ATTRIBUTE_DOCS: { readonly [N in AttributeName]: AttributeDoc } = {
  points: {
    value: "JSON array of `[x, y]` pairs: P₀, P₁, …, P_m",
    default: "none (or the lesson's)",
    example:
      '<bspline-demo points="[[60,280],[150,70],[300,60],[330,290],[470,300],[560,120]]"></bspline-demo>',
  },
  closed: {
    value: "boolean: the indices wrap around, n points give n segments",
    default: "off",
    example:
      '<bspline-demo points="[[190,80],[470,70],[540,280],[130,290]]" closed height="300"></bspline-demo>',
  },
  lesson: {
    value: `a preset (points, layers, caption): ${LESSON_NAMES} (also ${ALIASES}); the other attributes override it`,
    default: "none",
    example: '<bspline-demo lesson="local-control"></bspline-demo>',
  },
  layers: {
    value: `which layers show, by name: ${LAYER_NAMES}; plain names are the whole list (\`polygon curve comb\`), names with + or - change the defaults or the lesson's (\`+comb -labels\`); \`none\` shows only the points`,
    default: "`polygon curve segment-colors labels knots`",
    example: '<bspline-demo lesson="segments" layers="+hulls +comb -knots"></bspline-demo>',
  },
  blending: {
    value: "boolean: a small plot of the four blending functions B(t), with the cursor",
    default: "off",
    example: '<bspline-demo lesson="blending" blending></bspline-demo>',
  },
  controls: {
    value: "boolean: a Play/Pause button and a slider for the parameter u",
    default: "off (on with `autoplay` or `blending`)",
    example: '<bspline-demo lesson="segments" controls></bspline-demo>',
  },
  autoplay: {
    value:
      "boolean: move Q(u) along the curve on its own (never when the reader asked for reduced motion, and only while the figure is on screen)",
    default: "off",
    example: '<bspline-demo lesson="blending" autoplay></bspline-demo>',
  },
  speed: {
    value: "animation speed, segments per second (0–20)",
    default: "`0.5`",
    example: '<bspline-demo lesson="closed-m6" autoplay speed="2"></bspline-demo>',
  },
  readonly: {
    value: "boolean: points cannot be moved, added or deleted (they stay focusable and named)",
    default: "off",
    example: '<bspline-demo lesson="triplicate" readonly></bspline-demo>',
  },
  width: {
    value: "design width in pixels (40–4000): the coordinate range and the aspect ratio",
    default: "`640`",
    example:
      '<bspline-demo points="[[40,160],[120,40],[200,160],[280,40],[360,160]]" width="400" height="200"></bspline-demo>',
  },
  height: {
    value: "design height in pixels (40–4000)",
    default: "`360`",
    example:
      '<bspline-demo points="[[60,60],[200,200],[340,60],[480,200],[580,80]]" height="260"></bspline-demo>',
  },
  caption: {
    value: "text under the figure (shown as text, never as HTML)",
    default: "none (or the lesson's)",
    example:
      '<bspline-demo lesson="convex-hull" caption="Each segment stays inside the convex hull of its four points."></bspline-demo>',
  },
  lang: {
    value:
      "language of the figure's text: the names of points and controls, messages, numbers (`en`, `de`); followed when it changes",
    default: "the nearest ancestor's `lang`, as in HTML (`en` if none)",
    example: '<bspline-demo lesson="local-control" lang="de" controls></bspline-demo>',
  },
};

/** Every attribute with its documentation, in table order. */
export const ATTRIBUTE_REFERENCE: readonly AttributeReference[] = ATTRIBUTE_TABLE.map((a) => ({
  ...a,
  ...ATTRIBUTE_DOCS[a.name],
}));

/** The attribute table as Markdown rows (for the README's "Attribute | Value | Default" table). */
export function attributeTableMarkdown(): string {
  const rows = ATTRIBUTE_REFERENCE.map((a) => `| \`${a.name}\` | ${a.value} | ${a.default} |`);
  return ["| Attribute | Value | Default |", "|---|---|---|", ...rows].join("\n");
}
