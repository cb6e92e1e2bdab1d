import { describe, expect, it } from "vitest";
import { openDemo, startSite } from "./lecturer-helpers.js";

startSite();

describe("names and status messages", () => {
  it("the parameter is the global u with segment and local t; the step controls have distinct names", async () => {
    const { context, page, errors } = await openDemo();
    const slider = page.getByRole("slider", { name: "Global parameter u", exact: true });
    await slider.fill("2.25");
    await expect(slider.getAttribute("aria-valuetext")).resolves.toBe(
      "u = 2.25, segment Q5, local t = 0.25",
    );
    await expect(page.locator("#parameter-readout").textContent()).resolves.toMatch(
      /^u = 2\.250 · segment Q₅ · local t = 0\.250 · Q\(u\) = /,
    );
    const names = await Promise.all(
      ["#step-back-button", "#step-forward-button", "#step-select", "#delta-input"].map((sel) =>
        page.locator(sel).evaluate((el) => {
          const label = el.getAttribute("aria-label");
          return label ?? (el as HTMLInputElement).labels?.[0]?.textContent?.trim() ?? "";
        }),
      ),
    );
    expect(names[0]).toBe("Step u back by Δu");
    expect(names[1]).toBe("Step u forward by Δu");
    expect(names[2]).toMatch(/^Step size Δu/);
    expect(names[3]).toMatch(/^Sample step δ/);
    expect(new Set(names.map((n) => n.split(/\s+0/)[0])).size).toBe(4);
    expect(errors).toEqual([]);
    await context.close();
  });

  it("a status message describes the current state: it goes when its selection goes", async () => {
    const { context, page, errors } = await openDemo();
    const message = page.locator(".bspline-figure__message");
    await page.getByRole("button", { name: /^Control point P4 / }).click();
    await expect(message.textContent()).resolves.toMatch(/^P₄ selected/);
    await page.getByRole("combobox", { name: "Segment" }).selectOption({ label: "Q₃" });
    await expect.poll(() => message.textContent()).toBe("");
    await page.getByRole("button", { name: /^Control point P1 / }).click();
    await expect(message.textContent()).resolves.toMatch(/^P₁ selected/);
    await page.keyboard.press("Delete"); // P₁ is gone: so is the message about it
    await expect.poll(() => message.textContent()).not.toMatch(/P₁ selected/);
    // Move mode's prompt lasts as long as the mode, and ends with it. (The page's timers run on
    // Playwright's clock from here, which the test moves on instead of waiting.)
    await page.clock.install();
    await page.getByRole("button", { name: /^Control point P2 / }).click();
    await page.getByRole("button", { name: "Move point…" }).click();
    await expect(message.textContent()).resolves.toMatch(/^Click where P₂ should go/);
    await page.clock.runFor(5600); // longer than a transient message lasts
    await expect(message.textContent()).resolves.toMatch(/^Click where P₂ should go/);
    await page.keyboard.press("Escape");
    await expect.poll(() => message.textContent()).toBe("");
    expect(errors).toEqual([]);
    await context.close();
  });
});
