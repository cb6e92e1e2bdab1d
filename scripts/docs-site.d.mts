// Types of scripts/docs-site.mjs (for the unit test that imports it).
export const DOCS_DIR: string;
export function docsPages(dir?: string): string[];
export function siteHref(href: string): string | undefined;
export function slug(text: string): string;
export function renderMarkdown(text: string): Promise<string>;
export function pageTitle(text: string, fallback: string): string;
export function sitePage(title: string, body: string): string;
export function buildDocsSite(out?: string, dir?: string): Promise<string[]>;
