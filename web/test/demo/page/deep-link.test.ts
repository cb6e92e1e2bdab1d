// Lesson links: #lesson=6 (numbered from 1 as the list shows), #lesson=closed-curves (stable
// names), and the share link writing the same number.
import { describe, expect, it } from "vitest";
import { LESSONS } from "../../../src/demo/page/course.js";
import {
  findLesson,
  LESSON_SLUGS,
  lessonSlug,
  readLink,
  slugify,
} from "../../../src/demo/page/deep-link.js";
import { decodeState, defaultState, encodeState } from "../../../src/demo/page/state.js";

describe("lesson links", () => {
  it("find a lesson by its number from 1, as the list shows it", () => {
    expect(findLesson("1")).toBe(0);
    expect(findLesson("6")).toBe(5);
    expect(findLesson(String(LESSONS.length))).toBe(LESSONS.length - 1);
    expect(LESSONS[findLesson("6") as number].id).toBe("closed");
  });

  it("find a lesson by its stable name, its id or its title, in any case", () => {
    expect(findLesson("closed-curves")).toBe(5);
    expect(findLesson("Closed-Curves")).toBe(5);
    expect(findLesson("closed")).toBe(5);
    expect(findLesson("bezier-vs-b-spline")).toBe(LESSONS.findIndex((l) => l.id === "bezier"));
    expect(findLesson("Bézier vs B-spline")).toBe(LESSONS.findIndex((l) => l.id === "bezier"));
  });

  it("find nothing for a bad value", () => {
    for (const bad of ["0", "-1", "99", "1.5", "", "  ", "nonsense", "6abc"]) {
      expect(findLesson(bad), bad).toBeUndefined();
    }
  });

  it("give every lesson a unique name", () => {
    const names = LESSONS.map(lessonSlug);
    expect(new Set(names).size).toBe(LESSONS.length);
    for (const name of names) expect(slugify(name)).toBe(name);
    for (const id of Object.keys(LESSON_SLUGS)) expect(LESSONS.map((l) => l.id)).toContain(id);
  });

  it("read the lesson, the points flag and the language from a hash", () => {
    expect(readLink("#lesson=6")).toEqual({ lesson: "6", points: false });
    expect(readLink("#lesson=closed%20curves&lang=de")).toEqual({
      lesson: "closed curves",
      points: false,
      lang: "de",
    });
    expect(readLink("#p=1,2;3,4&lesson=2").points).toBe(true);
  });

  it("the share link numbers the lesson from 1 and keeps a non-English language", () => {
    const s = defaultState();
    s.lesson = 5;
    s.locale = "de";
    const text = encodeState(s);
    expect(text).toContain("lesson=6");
    expect(text).toContain("lang=de");
    const back = decodeState(text, undefined, [], (v) => findLesson(v));
    expect(back.lesson).toBe(5);
    expect(back.locale).toBe("de");
    s.locale = "en";
    expect(encodeState(s)).not.toContain("lang=");
    expect(decodeState("#lesson=closed-curves", undefined, [], (v) => findLesson(v)).lesson).toBe(
      5,
    );
    expect(decodeState("#lesson=0").lesson).toBeUndefined();
    expect(decodeState("#lang=xx").locale).toBeUndefined();
  });
});
