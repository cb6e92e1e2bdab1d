/**
 * Lesson links on the page: a link that names a lesson opens it (`#lesson=6`, `#lesson=closed-curves`,
 * see deep-link.ts), at start and when the hash changes within the page; a link that names no
 * lesson says so and keeps the work.
 * @module
 */

import { t } from "../../i18n/demo-translator.js";
import type { DemoApp } from "../app.js";
import type { LessonPanel } from "../panels/lesson-panel.js";
import { byId } from "../panels/markup.js";
import { LESSONS } from "./course.js";
import { findLesson, readLink } from "./deep-link.js";
import type { Start } from "./persistence.js";
import { cut } from "./state.js";

/** Opens the lesson a link names, or says that it names none and keeps the work. */
export function followLessonLink(lessons: LessonPanel, start: Start): boolean {
  const link = start.lessonLink;
  if (!link) return false;
  if ("index" in link) {
    // Over a saved session, one undo step brings the session back; on a first visit, nothing to undo.
    lessons.apply(link.index, false, !start.fresh);
    return true;
  }
  byId("message").textContent = t("demo.link.badLesson", {
    value: cut(link.bad),
    count: LESSONS.length,
  });
  return false;
}

/** A link followed within the page (the hash edited, an in-page link): lessons open in place. */
export function listenToLinks(app: DemoApp, lessons: LessonPanel): void {
  addEventListener("hashchange", () => {
    const link = readLink(location.hash);
    if (link.points) {
      location.reload(); // a whole state: start from it
      return;
    }
    if (link.lesson === undefined) return;
    const index = findLesson(link.lesson);
    if (index === undefined) {
      byId("message").textContent = t("demo.link.badLesson", {
        value: cut(link.lesson),
        count: LESSONS.length,
      });
      app.save(); // the hash shows the current work again
    } else {
      lessons.apply(index);
    }
  });
}
