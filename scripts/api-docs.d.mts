// Types of scripts/api-docs.mjs (for the unit test that imports it).
export function buildApiDocs(): Promise<void>;
export function svgOfDataUrl(data: string): string;
export function refusedByPolicy(html: string): string | undefined;
