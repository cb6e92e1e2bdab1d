// Types of scripts/site-csp.mjs (for vite.config.ts and the tests that import it).
export const SITE_CSP: string;
export const SITE_CSP_META: string;
export function withSiteCsp(html: string): string;
