// Types of scripts/attribute-reference.mjs (for the unit test that imports it).
import type { AttributeReference } from "../web/src/element-attribute-docs.js";

export const README_START: string;
export const README_END: string;
export function replaceReadmeTable(text: string, table: string): string;
export function readmeTable(text: string): string | undefined;
export function attributesPage(table: readonly AttributeReference[]): string;
export function loadTable(root: string): Promise<{ table: AttributeReference[]; markdown: string }>;
