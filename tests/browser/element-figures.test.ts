import { describe, expect, it } from "vitest";
import { open, startSite, violations } from "./element-helpers.js";

startSite();

describe("<bspline-demo> from standalone.js under a strict CSP", () => {
  it("draws the good figures, reports bad attributes as text, and injects nothing", async () => {
    const { context, page, errors, warnings, requests, dialogs } = await open("/t/figures.html");
    await page.evaluate(() =>
      Promise.all(
        ["good", "caption", "closed"].map(
          (id) => (document.getElementById(id) as HTMLElement & { ready: Promise<void> }).ready,
        ),
      ),
    );
    await page.waitForTimeout(100);

    const report = await page.evaluate(() => {
      const out: Record<string, unknown> = {};
      for (const el of document.querySelectorAll("bspline-demo")) {
        const root = el.shadowRoot as ShadowRoot;
        // Before the figure exists the element shows errors itself; afterwards the figure's
        // message area does (sticky). Either way it is the text a reader sees.
        const own = root.querySelector(".message") as HTMLElement;
        const figure = root.querySelector(".bspline-figure__message") as HTMLElement | null;
        out[el.id] = {
          message: !own.hidden && own.textContent ? own.textContent : (figure?.textContent ?? ""),
          canvas: root.querySelectorAll("canvas[part=canvas]").length,
          segmentCount: (el as unknown as { segmentCount: number }).segmentCount,
          caption: root.querySelector("[part=caption]")?.textContent,
          images: root.querySelectorAll("img").length,
          styleElements: root.querySelectorAll("style").length,
        };
      }
      return { figures: out, images: document.querySelectorAll("img").length };
    });
    const f = report.figures as Record<string, Record<string, unknown>>;
    expect(report.images).toBe(0);
    expect(dialogs).toEqual([]);
    for (const [id, r] of Object.entries(f)) {
      expect(r.images, id).toBe(0);
      expect(r.styleElements, id).toBe(0);
    }
    expect(f.good).toMatchObject({
      message: "",
      canvas: 1,
      segmentCount: 3,
      caption: "Good figure",
    });
    expect(f.html.message).toMatch(/^points: expected a JSON array of \[x, y\] pairs \(.+\)/);
    expect(f.json.message).toMatch(/^points: expected a JSON array of \[x, y\] pairs \(/);
    expect(f.few.message).toBe("points: 2 points make no segment; an open curve needs at least 4");
    expect(f.text.message).toBe('points: P0 y is the text "a", expected a number');
    expect(f.caption).toMatchObject({
      message: "",
      segmentCount: 4,
      caption: "<img src=y onerror=alert(2)>",
    });
    expect(f.closed).toMatchObject({ message: "", segmentCount: 4 });

    // The too-few figure still shows what it can: its two points, as handles.
    const fewHandles = await page
      .locator("#few")
      .getByRole("button", { name: /^Control point P/ })
      .count();
    expect(fewHandles).toBe(2);

    // Exactly one warning per bad figure, each naming the attribute.
    expect(warnings.filter((w) => w.includes("points:"))).toHaveLength(4);
    expect(warnings).toHaveLength(4);
    expect(errors).toEqual([]);
    expect(await violations(page)).toEqual([]);
    // The standalone bundle makes no request besides itself (the browser may ask for a favicon).
    expect(requests.filter((p) => p !== "/favicon.ico")).toEqual([
      "/t/figures.html",
      "/t/test.css",
      "/standalone.js",
    ]);
    await context.close();
  });

  it("clears the too-few message once there are enough points, and keeps it cleared", async () => {
    const { context, page, errors, warnings } = await open("/t/figures.html");
    const result = await page.evaluate(async () => {
      const el = document.getElementById("few") as HTMLElement & {
        ready: Promise<void>;
        points: number[][];
      };
      await el.ready;
      const message = el.shadowRoot?.querySelector(".bspline-figure__message") as HTMLElement;
      const before = message.textContent;
      el.points = [...el.points, [90, 10], [130, 50]];
      el.setAttribute("layers", "+comb");
      await new Promise((r) => setTimeout(r, 50));
      return { before, after: message.textContent };
    });
    expect(result).toEqual({
      before: "points: 2 points make no segment; an open curve needs at least 4",
      after: "",
    });
    expect(warnings).toHaveLength(4);
    expect(errors).toEqual([]);
    await context.close();
  });
});
