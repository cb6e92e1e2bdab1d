import { join } from "node:path";
import { describe, expect, it } from "vitest";
import { handle, LAYERS, open, SEVEN, SHOTS, startSite } from "./advanced-helpers.js";
import { axeViolations } from "./harness.js";

startSite();

describe("advanced mode", () => {
  it("has no serious or critical axe violations; screenshots light, dark and on a phone", async () => {
    for (const colorScheme of ["light", "dark"] as const) {
      const { page, errors, close } = await open(
        `#${SEVEN}&${LAYERS}.deBoor&a=1&deg=2&k=0,0,0,1,2,2,4,5,5,5&u=2.4`,
        {
          colorScheme,
        },
      );
      await handle(page, 3).click();
      expect(await axeViolations(page, { seriousOnly: true }), colorScheme).toEqual([]);
      await page.screenshot({ path: join(SHOTS, `advanced-${colorScheme}.png`) });
      await page
        .locator("#advanced-panel")
        .screenshot({ path: join(SHOTS, `advanced-panel-${colorScheme}.png`) });
      expect(errors).toEqual([]);
      await close();
    }
    const { page, errors, close } = await open(
      `#${SEVEN}&${LAYERS}&a=1&deg=2&k=0,0,0,1,2,3,4,5,5,5`,
      {
        viewport: { width: 390, height: 844 },
        hasTouch: true,
        isMobile: true,
        deviceScaleFactor: 2,
      },
    );
    const overflow = await page.evaluate(
      () => document.documentElement.scrollWidth - window.innerWidth,
    );
    expect(overflow).toBeLessThanOrEqual(0);
    await page.screenshot({ path: join(SHOTS, "advanced-phone.png") });
    await page
      .locator("#advanced-panel")
      .screenshot({ path: join(SHOTS, "advanced-panel-phone.png") });
    expect(errors).toEqual([]);
    await close();
  });
});
