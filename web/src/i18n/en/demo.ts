/**
 * The English strings of the teaching demo's own panels (`demo/`): everything the figure and
 * the element never show, so that `standalone.js` does not carry it. The figure's and the
 * element's strings, which the demo shows too, are in `en.ts`; the demo's translator
 * (`demo.ts`) looks keys up in both. The same rules as in `en.ts`: flat keys, one block per
 * feature, every key translated in German with the same `{parameters}` (a unit test checks
 * each part), and no key in two parts or in `en.ts`.
 *
 * The table is kept in parts by feature, each with its German twin (`demo-de-*.ts`):
 * `en/demo-core.ts` (the page, the stage, the lessons and the panels of the notes' first half,
 * export and import, the glossary, the link's messages), `en/demo-advanced.ts` (#9, "Beyond the
 * notes") and `en/demo-classroom.ts` (#11: plotting, forward differences, speed, derivation,
 * exercises).
 * @module
 */
import { demoEnAdvanced } from "./demo-advanced.js";
import { demoEnClassroom } from "./demo-classroom.js";
import { demoEnCore } from "./demo-core.js";

/** The English parts, by name (for the unit test that compares each with its German twin). */
export const DEMO_EN_PARTS = {
  core: demoEnCore,
  advanced: demoEnAdvanced,
  classroom: demoEnClassroom,
} as const;

/** The demo's whole English table: the union of its parts. */
export const demoEn = { ...demoEnCore, ...demoEnAdvanced, ...demoEnClassroom } as const;

/** The keys of the demo's own string tables. */
export type DemoStringKey = keyof typeof demoEn;
