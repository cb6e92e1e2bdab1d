// The attribute reference (scripts/attribute-reference.mjs): docs/embedding.md's table is generated from
// the one attribute table and up to date; the site's page has a live example per attribute.
import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import {
  attributesPage,
  readmeTable,
  replaceReadmeTable,
} from "../../../scripts/attribute-reference.mjs";
import { ATTRIBUTE_REFERENCE, attributeTableMarkdown } from "../../src/element/attribute-docs.js";

const readme = readFileSync(new URL("../../../docs/embedding.md", import.meta.url), "utf8");

describe("the attribute reference", () => {
  it("docs/embedding.md's table is the generated one (run node scripts/attribute-reference.mjs --readme)", () => {
    expect(readmeTable(readme)).toBe(attributeTableMarkdown());
  });

  it("replaces only what is between the markers", () => {
    const text = readme.replace(readmeTable(readme) ?? "", "stale");
    const fixed = replaceReadmeTable(text, attributeTableMarkdown());
    expect(fixed).toBe(readme);
  });

  it("gives every attribute a section with its value, default and a live figure using it", () => {
    const page = attributesPage(ATTRIBUTE_REFERENCE);
    for (const a of ATTRIBUTE_REFERENCE) {
      expect(a.example, a.name).toMatch(/^<bspline-demo [^>]*><\/bspline-demo>$/);
      // The example uses its attribute (as a name, not in another's value).
      expect(a.example.replace(/="[^"]*"/g, ""), a.name).toMatch(new RegExp(`\\s${a.name}\\b`));
      expect(page).toContain(`<section id="${a.name}"`);
      expect(page).toContain(a.example); // live
    }
    expect(page.match(/<bspline-demo /g)).toHaveLength(ATTRIBUTE_REFERENCE.length);
    expect(page).toContain('<html lang="en">');
    expect(page).toMatch(/<main>[\s\S]*<\/main>/);
    expect(page).toMatch(/<h1>/);
  });
});
