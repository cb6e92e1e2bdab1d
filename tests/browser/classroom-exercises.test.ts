/**
 * Issue 19, the exercises: none is done by a lesson's own opening figure or by the animation that
 * plays when it opens (every exercise, with and without reduced motion); hints name controls that
 * exist, and doing what they say solves the exercise; an answer typed before "Show the same
 * loop" still counts. Build first: `node scripts/build.mjs`.
 */
import type { Page } from "playwright-core";
import { describe, expect, it } from "vitest";
import { LESSONS } from "../../web/src/demo/page/course.js";
import { EXERCISES } from "../../web/src/demo/page/exercises.js";
import { openDemo, slide, startClassroomSite, ticked } from "./classroom-site.js";

startClassroomSite();

/** Resolves once the opening animation has run over the whole curve once (u wrapped around). */
async function animationPassed(page: Page): Promise<void> {
  await page.evaluate(() => {
    const demo = (
      globalThis as unknown as {
        bsplineDemo: { figure: EventTarget; player: { speed: number; playing: boolean } };
      }
    ).bsplineDemo;
    const w = globalThis as unknown as { wraps: number };
    w.wraps = 0;
    let last = -1;
    demo.player.speed = 4; // the same pass, faster: u still visits every value on the way
    demo.figure.addEventListener("parameterchange", (e) => {
      const u = (e as CustomEvent<{ u: number }>).detail.u;
      if (u < last - 0.25) w.wraps++;
      last = u;
    });
  });
  await expect(
    page.evaluate(
      () =>
        (globalThis as { bsplineDemo?: { player: { playing: boolean } } }).bsplineDemo?.player
          .playing,
    ),
  ).resolves.toBe(true);
  await page.waitForFunction(() => (globalThis as unknown as { wraps: number }).wraps >= 1);
}

describe("classroom: exercises", () => {
  for (const motion of ["reduce", "no-preference"] as const) {
    it(`no exercise is done by a lesson's opening figure or its opening animation (${motion} motion)`, async () => {
      for (const [i, lesson] of LESSONS.entries()) {
        const { page, errors, close } = await openDemo(`#lesson=${i + 1}`, {
          reducedMotion: motion,
        });
        await expect(page.locator("#lesson-select").inputValue()).resolves.toBe(String(i));
        await expect(page.locator("li.exercise").count()).resolves.toBe(
          (EXERCISES[lesson.id] ?? []).length,
        );
        if (motion === "no-preference") await animationPassed(page);
        expect(await ticked(page), lesson.id).toEqual([]);
        expect(errors).toEqual([]);
        await close();
      }
    }, 180_000);
  }

  it("switching lessons while the animation plays ticks nothing either", async () => {
    const { page, errors, close } = await openDemo("#lesson=1", { reducedMotion: "no-preference" });
    for (let i = 1; i < LESSONS.length; i++) {
      await page.getByRole("button", { name: "Next →" }).click();
      await expect(page.locator("#lesson-select").inputValue()).resolves.toBe(String(i));
      await animationPassed(page);
      expect(await ticked(page), LESSONS[i].id).toEqual([]);
    }
    expect(errors).toEqual([]);
    await close();
  }, 120_000);

  it("every hint names controls that exist (the quoted names, English and German)", async () => {
    for (const locale of ["en", "de"] as const) {
      for (const [i, lesson] of LESSONS.entries()) {
        const { page, close } = await openDemo(`#lesson=${i + 1}&lang=${locale}`);
        await expect(page.locator("html").getAttribute("lang")).resolves.toBe(locale);
        const hints = await page.locator("li.exercise .hint-text").allTextContents();
        expect(hints).toHaveLength((EXERCISES[lesson.id] ?? []).length);
        // What the page offers to press, tick, choose or read: controls, labels, options, headings.
        const controls = await page.evaluate(() =>
          [
            ...document.querySelectorAll(
              "button, label, option, summary, legend, h2, h3, h4, [aria-label]",
            ),
          ].flatMap((e) => [e.textContent ?? "", e.getAttribute("aria-label") ?? ""]),
        );
        const norm = (s: string) => s.replace(/\s+/g, " ").trim().toLowerCase();
        const known = controls.map(norm);
        for (const hint of hints) {
          for (const [, name] of hint.matchAll(/[“„]([^”“]+)[”“]/g)) {
            const n = norm(name);
            expect(
              known.some((k) => k === n || k.startsWith(`${n} `) || k.includes(n)),
              `${locale} ${lesson.id}: “${name}” in: ${hint}`,
            ).toBe(true);
          }
        }
        await close();
      }
    }
  }, 300_000);

  it("lesson 4, exercise 2: doing what the hint says puts u on a knot and ticks it", async () => {
    const { page, errors, close } = await openDemo("#lesson=4");
    const item = page.locator("li[data-exercise='blending.knot']");
    await item.getByRole("button", { name: "Hint" }).click();
    const hint = (await item.locator(".hint-text").textContent()) ?? "";
    expect(hint).toContain("“Step size Δu”");
    expect(hint).toContain("“1 (a segment)”");
    expect(hint).toContain("“Forward ▶”");
    // The controls it names, by the names it gives them.
    await page.getByLabel("Step size Δu").selectOption({ label: "1 (a segment)" });
    const forward = page.locator("#step-forward-button");
    await expect(forward.textContent()).resolves.toContain("Forward ▶");
    await forward.click();
    const u = await page.evaluate(
      () =>
        (globalThis as unknown as { bsplineDemo: { player: { u: number } } }).bsplineDemo.player.u,
    );
    expect(u).toBe(Math.round(u)); // a knot
    await expect(page.locator("#parameter-readout").textContent()).resolves.toMatch(
      /local t = 0\.000/,
    );
    await item.getByRole("radio", { name: "1/6, 4/6, 1/6, 0" }).check();
    await expect.poll(() => ticked(page)).toEqual(["blending.knot"]);
    expect(errors).toEqual([]);
    await close();
  });

  it("lesson 10, exercise 1: the readout the hint names gives the same distance at every u", async () => {
    const { page, errors, close } = await openDemo("#lesson=10");
    const item = page.locator("li[data-exercise='circle.radius']");
    await item.getByRole("button", { name: "Hint" }).click();
    const hint = (await item.locator(".hint-text").textContent()) ?? "";
    expect(hint).toMatch(/parameter slider/);
    expect(hint).toMatch(/readout/);
    expect(hint).toContain("(320, 180)");
    const distances: number[] = [];
    for (const u of [0.3, 1.1, 1.7, 2.45, 3.9]) {
      await slide(page, "#parameter-input", u);
      const text = (await page.locator("#parameter-readout").textContent()) ?? "";
      const m = /Q = \((-?[\d.]+), (-?[\d.]+)\)/.exec(text);
      expect(m, text).not.toBeNull();
      distances.push(Math.hypot(Number(m?.[1]) - 320, Number(m?.[2]) - 180));
    }
    for (const d of distances) expect(Math.abs(d - 140)).toBeLessThan(0.1);
    await item.getByRole("radio", { name: /exactly the same distance/ }).check();
    await expect.poll(() => ticked(page)).toEqual(["circle.radius"]);
    expect(errors).toEqual([]);
    await close();
  });

  it("lesson 6: the count typed before “Show the same loop” ticks the exercise", async () => {
    const { page, errors, close } = await openDemo("#lesson=6");
    await page.locator("li[data-exercise='closed.count'] input.answer").fill("4");
    await page.getByRole("button", { name: /4 points with Closed curve/ }).click();
    await expect.poll(() => ticked(page)).toEqual(["closed.count"]);
    expect(errors).toEqual([]);
    await close();
  });
});
