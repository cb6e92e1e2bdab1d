// Types of scripts/site-csp.mjs (for vite.config.ts, which imports it).
export const SITE_CSP: string;
export const SITE_CSP_META: string;
export function withSiteCsp(html: string): string;
