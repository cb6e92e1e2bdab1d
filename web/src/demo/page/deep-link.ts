/**
 * Links to a lesson, for lecturers: `index.html#lesson=6` opens lesson 6, numbered from 1 as the
 * lesson list shows them, and a stable name works too (`#lesson=closed-curves`), so that a link
 * in a course page survives a lesson added before it. The share link writes the number
 * (`…&lesson=6`). Pure functions: no DOM.
 *
 * A lesson is found by its number, its name (below), its id or its English title made into a
 * name ("Closed curves" → `closed-curves`); case and spaces do not matter.
 * @module
 */
import { LESSONS } from "./course.js";

/** The stable names of the lessons in links, by lesson id. A lesson without one is linked by its id. */
export const LESSON_SLUGS: Readonly<Record<string, string>> = Object.freeze({
  draftsman: "local-control",
  segments: "segments-and-knots",
  matrix: "basis-matrix",
  blending: "blending-functions",
  plotting: "plotting",
  closed: "closed-curves",
  interpolation: "forcing-interpolation",
  properties: "properties",
  bezier: "bezier-vs-b-spline",
});

/** What a link needs to know of a lesson. */
export interface LinkedLesson {
  readonly id: string;
  readonly title: string;
}

/** `"Bézier vs B-spline"` → `"bezier-vs-b-spline"`. */
export function slugify(text: string): string {
  return text
    .normalize("NFD")
    .replace(/[\u0300-\u036f]/g, "")
    .toLowerCase()
    .replace(/[^a-z0-9]+/g, "-")
    .replace(/^-+|-+$/g, "");
}

/** The name a link uses for lesson `lesson`. */
export function lessonSlug(lesson: LinkedLesson): string {
  // Ids are looked up as own keys only: `constructor` is no lesson's name.
  return Object.hasOwn(LESSON_SLUGS, lesson.id) ? LESSON_SLUGS[lesson.id] : lesson.id;
}

/**
 * The index (0-based) of the lesson `value` names: a number from 1, or a name; undefined when it
 * names none.
 */
export function findLesson(
  value: string,
  lessons: readonly LinkedLesson[] = LESSONS,
): number | undefined {
  const text = value.trim();
  if (/^\d+$/.test(text)) {
    const n = Number(text);
    return n >= 1 && n <= lessons.length ? n - 1 : undefined;
  }
  const name = slugify(text);
  if (name === "") return undefined;
  const found = lessons.findIndex(
    (l) => lessonSlug(l) === name || slugify(l.id) === name || slugify(l.title) === name,
  );
  return found >= 0 ? found : undefined;
}

/** What a hash says before it is read whole. */
export interface LinkSummary {
  /** The raw `lesson` value. */
  lesson?: string;
  /** Whether the hash carries points (`p=`), and their text (undefined: unreadable). */
  points: boolean;
  pointsText?: string;
  lang?: string;
}

/** The raw `lesson` value of a hash and whether the hash carries points (`p=`). */
export function readLink(hash: string): LinkSummary {
  const text = hash.startsWith("#") ? hash.slice(1) : hash;
  const out: LinkSummary = { points: false };
  for (const part of text.split("&")) {
    const eq = part.indexOf("=");
    const key = eq < 0 ? part : part.slice(0, eq);
    let value = "";
    try {
      value = decodeURIComponent(eq < 0 ? "" : part.slice(eq + 1).replace(/\+/g, " "));
    } catch {
      value = part.slice(eq + 1);
    }
    if (key === "p") {
      out.points = true;
      out.pointsText = undefined; // `p` without a value, or not URL-encoded text: unreadable
      try {
        if (eq >= 0) out.pointsText = decodeURIComponent(part.slice(eq + 1));
      } catch {}
    } else if (key === "lesson") out.lesson = value;
    else if (key === "lang") out.lang = value;
  }
  return out;
}
