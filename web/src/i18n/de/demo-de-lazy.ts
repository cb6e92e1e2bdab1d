/**
 * The German the demo loads when it first shows German (`loadLocale` in `demo.ts`): the demo's
 * German table and the German lesson texts. Only `import()` names this module, so that the build
 * makes it a chunk of its own and an English visitor does not download it. (The figure's and the
 * element's German, `de/strings.ts`, stays in the page's script: the element needs it at once.)
 * @module
 */
export { demoDe } from "./demo.js";
export { LESSONS_DE } from "./lesson-translations.js";
