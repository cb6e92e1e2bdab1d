import { describe, expect, it } from "vitest";
import { axeViolations } from "./harness.js";
import { handle, onFigure, open, shot, startSite, unfold } from "./student-helpers.js";

startSite();

describe("the student half of #11", () => {
  it("the derivation: shifting d slides the segment with its end tangents, pinning joins it; P_{i−2} pulls 4/6", async () => {
    const { page, errors, close } = await open();
    await page.getByRole("combobox", { name: "Segment" }).selectOption({ label: "Q₄" });
    await unfold(page, "derivation-panel");
    await page.locator("#derivation-shift-x").fill("50");
    await page.locator("#derivation-shift-y").fill("-30");
    const shifted = await onFigure(page, (f) => {
      const c = f.curve;
      const paths = f.overlay ?? [];
      const dashed = paths.find((p) => p.dash && p.dash.length > 0);
      return {
        first: dashed ? [dashed.points[0], dashed.points[1]] : [Number.NaN, Number.NaN],
        q: c?.pointAt(1) ?? [Number.NaN, Number.NaN],
        d1: c?.derivativeAt(1, 1) ?? [],
        e1: c?.derivativeAt(2, 1) ?? [],
        arrows: paths.filter((p) => p.points.length === 4).length,
      };
    });
    expect(shifted.first[0]).toBeCloseTo(shifted.q[0] + 50, 6);
    expect(shifted.first[1]).toBeCloseTo(shifted.q[1] - 30, 6);
    expect(shifted.arrows).toBe(4); // the tangents at both ends, on the real and the shifted segment
    const text = (await page.locator("#derivation-shift").textContent()) ?? "";
    const pair = (v: number[]) => `(${v.map((x) => x.toFixed(1).replace("-", "−")).join(", ")})`;
    expect(text).toContain(`still ${pair(shifted.d1)}`);
    expect(text).toContain(`still ${pair(shifted.e1)}`);
    expect(text).toContain("58.3 px apart");
    await shot(page, "derivation-shifted", ".figure-host");
    await page.getByRole("button", { name: "Pin d (the notes' condition)" }).click();
    await expect(onFigure(page, (f) => f.overlay)).resolves.toBeNull();
    await expect(page.locator("#derivation-shift").textContent()).resolves.toContain("pinned");

    // The knot's weights: three lines 1 : 4 : 1, and the measured pull of each point.
    await page.getByLabel(/Show the knot's weights/).check();
    const widths = await onFigure(page, (f) => (f.overlay ?? []).map((p) => p.width));
    expect(widths).toEqual([1.6, 6.4, 1.6].map((w) => expect.closeTo(w, 6)));
    for (const [i, ratio] of [
      [2, "4/6"],
      [1, "1/6"],
      [3, "1/6"],
      [4, "0 of it"],
    ] as const) {
      await handle(page, i).focus();
      await page.keyboard.press("Shift+ArrowRight");
      await expect(page.locator("#derivation-pull").textContent()).resolves.toContain(
        `moved P${"₀₁₂₃₄"[i]} by 10 px`,
      );
      await expect(page.locator("#derivation-pull").textContent()).resolves.toContain(ratio);
    }
    await shot(page, "derivation-weights", ".figure-host");
    expect(errors).toEqual([]);
    await close();
  });

  it("exercises check themselves, tick, give hints and are kept across a reload", async () => {
    const { page, errors, close } = await open({}, "");
    const four = page.locator('[data-exercise="draftsman.four-segments"]');
    await expect(page.getByRole("heading", { name: "Exercises" }).count()).resolves.toBe(1);
    await expect(four.getAttribute("data-done")).resolves.toBe("false");
    // Moving P₀ changes one segment: that solves the second task, not the first.
    await handle(page, 0).focus();
    await page.keyboard.press("ArrowUp");
    await expect(four.getAttribute("data-done")).resolves.toBe("false");
    await expect(
      page.locator('[data-exercise="draftsman.one-segment"]').getAttribute("data-done"),
    ).resolves.toBe("true");
    await handle(page, 4).focus();
    await page.keyboard.press("ArrowUp");
    await expect(four.getAttribute("data-done")).resolves.toBe("true");
    await expect(four.locator(".status").textContent()).resolves.toBe("Done");
    await expect(page.locator("#exercises-status").textContent()).resolves.toContain(
      "Exercise done",
    );
    await expect(page.locator("#exercises-progress").textContent()).resolves.toMatch(/^2 of 2/);
    const hint = page.locator('[data-exercise="draftsman.one-segment"] .hint-button');
    await hint.click();
    await expect(hint.getAttribute("aria-expanded")).resolves.toBe("true");
    await expect(
      page.locator('[data-exercise="draftsman.one-segment"] .hint-text').isVisible(),
    ).resolves.toBe(true);
    await shot(page, "exercises-done", ".panel.lesson");
    await page.waitForTimeout(300); // the debounced save
    await page.reload();
    await page.waitForSelector("html[data-ready='true']");
    await expect(four.getAttribute("data-done")).resolves.toBe("true");

    // A typed answer: the notes' loop for δ = 0.05. The lesson opens the panels it links to.
    await page.locator("#lesson-select").selectOption("4");
    for (const id of ["brute-force-panel", "differences-panel", "speed-panel"])
      await expect(
        page.locator(`#${id} > h2 > button`).getAttribute("aria-expanded"),
      ).resolves.toBe("true");
    const count = page.locator('[data-exercise="plotting.loop-count"]');
    await count.getByLabel("Number of runs").fill("21");
    await expect(count.getAttribute("data-done")).resolves.toBe("false");
    await count.getByLabel("Number of runs").fill("20");
    await expect(count.getAttribute("data-done")).resolves.toBe("true");
    // The blending lesson: B_{i−2} = B_{i−1} at t = ½, found with the slider.
    await page.locator("#lesson-select").selectOption("3");
    await page.getByRole("slider", { name: "Global parameter u" }).fill("0.5");
    await expect(
      page.locator('[data-exercise="blending.equal"]').getAttribute("data-done"),
    ).resolves.toBe("true");
    expect(errors).toEqual([]);
    await close();
  });

  it("formulas are MathML (no bracket boxes of divs), readable by axe in both themes", async () => {
    for (const colorScheme of ["light", "dark"] as const) {
      const { page, errors, close } = await open({ colorScheme });
      await page.locator("#lesson-select").selectOption("2");
      await page.getByRole("combobox", { name: "Segment" }).selectOption({ label: "Q₄" });
      await expect(page.locator(".mat, .grid4").count()).resolves.toBe(0);
      const counts = await page.evaluate(() => {
        const ns = "http://www.w3.org/1998/Math/MathML";
        const all = [...document.querySelectorAll("math")];
        return {
          lesson: document.querySelectorAll("#lesson-body math").length,
          selection: document.querySelectorAll("#selection-body math").length,
          blending: document.querySelectorAll('[aria-labelledby="blending-heading"] math').length,
          namespaced: all.every((m) => m.namespaceURI === ns),
          // Every formula that is shown (folded panels hide theirs) is laid out.
          laidOut: all
            .filter((m) => !m.closest("[hidden]"))
            .every((m) => m.getBoundingClientRect().width > 0),
        };
      });
      expect(counts.lesson).toBeGreaterThanOrEqual(4);
      expect(counts.selection).toBeGreaterThanOrEqual(3);
      expect(counts.blending).toBeGreaterThanOrEqual(3);
      expect(counts.namespaced && counts.laidOut).toBe(true);
      await expect(page.getByRole("math", { name: "Matrix equation for y" }).count()).resolves.toBe(
        1,
      );
      expect(await axeViolations(page), colorScheme).toEqual([]);
      if (colorScheme === "light") {
        await shot(page, "mathml-lesson", ".panel.lesson");
        await shot(page, "mathml-matrix", ".panel.selection");
      }
      expect(errors).toEqual([]);
      await close();
    }
  });
});
