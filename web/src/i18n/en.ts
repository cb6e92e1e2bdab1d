/**
 * The English strings of the demo and the element: the default and the reference table. Every
 * user-visible string (accessible names included) has a key here; `{name}` marks a parameter.
 * Add a key here and its translation to every other table (`de.ts`); a unit test checks that
 * the tables have the same keys and parameters.
 * @module
 */
export const en = {
  "language.name": "English",
} as const;

/** The keys of the string tables. */
export type StringKey = keyof typeof en;
