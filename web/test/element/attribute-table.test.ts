// The attribute table of <bspline-demo> (web/src/element/attribute-table.ts) and its documentation
// (element/attribute-docs.ts).
import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import {
  ATTRIBUTE_DOCS,
  ATTRIBUTE_REFERENCE,
  attributeTableMarkdown,
} from "../../src/element/attribute-docs.js";
import { ATTRIBUTE_TABLE } from "../../src/element/attribute-table.js";

describe("ATTRIBUTE_TABLE", () => {
  it("gives every attribute a property, a value and a default, and documents no other", () => {
    expect(Object.keys(ATTRIBUTE_DOCS)).toEqual(ATTRIBUTE_TABLE.map((a) => a.name));
    for (const a of ATTRIBUTE_REFERENCE) {
      expect(a.property, a.name).toMatch(/^[a-z][A-Za-z]*$/);
      expect(a.value.length, a.name).toBeGreaterThan(0);
      expect(a.default.length, a.name).toBeGreaterThan(0);
    }
  });
  it("renders the attribute table rows, and docs/embedding.md names every attribute", () => {
    const md = attributeTableMarkdown();
    expect(md.split("\n")).toHaveLength(ATTRIBUTE_TABLE.length + 2);
    const readme = readFileSync(new URL("../../../docs/embedding.md", import.meta.url), "utf8");
    for (const a of ATTRIBUTE_TABLE) {
      expect(md).toContain(`| \`${a.name}\` |`);
      expect(readme).toContain(`\`${a.name}\``);
    }
  });
});
