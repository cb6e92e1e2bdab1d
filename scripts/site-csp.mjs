// The Content-Security-Policy of the built site, in one place for the build: Vite's pages
// (vite.config.ts), the attribute reference, the benchmark's figure pages and the API reference
// (scripts/api-docs.mjs) get it as a <meta> from here. It is what the README tells course pages
// and servers to use. The example pages a lecturer copies (web/embed.html, web/examples/*.html)
// spell it out themselves, so that a copied page works alone; tests/browser/site-csp.test.ts
// checks that every built page carries exactly this policy.

/**
 * The policy: the demo, the element and the references need nothing beyond it (their favicon,
 * scripts, styles and the .wasm are same-origin files; exports are downloads of blob: URLs, which
 * no directive governs; imports are read with File.text()).
 */
export const SITE_CSP =
  "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'";

/** The policy as a `<meta>` element. */
export const SITE_CSP_META = `<meta http-equiv="Content-Security-Policy" content="${SITE_CSP}" />`;

/**
 * `html` with the policy's `<meta>` right after its `<meta charset>` (the policy must come before
 * any script or style it governs), unchanged if it already has a policy. Throws if there is no
 * `<meta charset>` to put it after.
 */
export function withSiteCsp(html) {
  if (/http-equiv=["']?Content-Security-Policy/i.test(html)) return html;
  const charset = /<meta charset=["']?utf-8["']?\s*\/?>/i;
  if (!charset.test(html)) throw new Error("a page without <meta charset=utf-8>");
  return html.replace(charset, (m) => `${m}${SITE_CSP_META}`);
}
