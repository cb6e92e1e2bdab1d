/**
 * The German strings of the teaching demo's own panels (complete: every key of `en/demo.ts`,
 * the same `{parameters}`); the figure's and the element's are in `de/strings.ts`. The terms of `de/strings.ts`.
 * In the same parts as the English (`de/demo-core.ts`, `de/demo-advanced.ts`,
 * `de/demo-classroom.ts`), each with exactly its English twin's keys.
 * @module
 */

import type { DEMO_EN_PARTS, DemoStringKey } from "../en/demo.js";
import { demoDeAdvanced } from "./demo-advanced.js";
import { demoDeClassroom } from "./demo-classroom.js";
import { demoDeCore } from "./demo-core.js";

/** The German parts, by the names of the English ones. */
export const DEMO_DE_PARTS: {
  readonly [P in keyof typeof DEMO_EN_PARTS]: Readonly<
    Record<keyof (typeof DEMO_EN_PARTS)[P], string>
  >;
} = {
  core: demoDeCore,
  advanced: demoDeAdvanced,
  classroom: demoDeClassroom,
};

/** The demo's whole German table: the union of its parts. */
export const demoDe: Readonly<Record<DemoStringKey, string>> = {
  ...demoDeCore,
  ...demoDeAdvanced,
  ...demoDeClassroom,
};
