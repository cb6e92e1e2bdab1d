// The attribute table of <bspline-demo> (web/src/element-attribute-table.ts).
import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { ATTRIBUTE_TABLE, attributeTableMarkdown } from "../../src/element-attribute-table.js";

describe("ATTRIBUTE_TABLE", () => {
  it("gives every attribute a property, a value and a default", () => {
    for (const a of ATTRIBUTE_TABLE) {
      expect(a.property, a.name).toMatch(/^[a-z][A-Za-z]*$/);
      expect(a.value.length, a.name).toBeGreaterThan(0);
      expect(a.default.length, a.name).toBeGreaterThan(0);
    }
  });
  it("renders the README's attribute table rows, and the README names every attribute", () => {
    const md = attributeTableMarkdown();
    expect(md.split("\n")).toHaveLength(ATTRIBUTE_TABLE.length + 2);
    const readme = readFileSync(new URL("../../../README.md", import.meta.url), "utf8");
    for (const a of ATTRIBUTE_TABLE) {
      expect(md).toContain(`| \`${a.name}\` |`);
      expect(readme).toContain(`\`${a.name}\``);
    }
  });
});
