/**
 * `<bspline-demo>` across documents and under many attribute changes (#20, items 14 and 9): moved
 * into a same-origin iframe it keeps its styles (sheets made again for that document) and no
 * error; moved back, with the iframe removed, it still takes new points; 3,000 attribute changes
 * in one task are one update (counted as mutations of the shadow DOM, not timed).
 */
import type { Page } from "playwright-core";
import { describe, expect, it } from "vitest";
import {
  collectErrors,
  newPage,
  SITE,
  serveStatic,
  startTestSite,
  type TestSite,
} from "./harness.js";

const site = {} as TestSite;
const FIGURE = `<bspline-demo points="[[40,200],[120,60],[260,80],[340,240],[460,260],[560,90]]"></bspline-demo>`;
const ROUTES = {
  "/favicon.ico": { type: "image/x-icon", body: "" },
  "/t/frames.html": {
    body: `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>frames</title>
<script type="module" src="/standalone.js"></script></head><body>${FIGURE}
<iframe src="/t/inner.html" width="700" height="500"></iframe></body></html>`,
  },
  "/t/inner.html": {
    body: `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>inner</title></head><body></body></html>`,
  },
  "/t/tall.html": {
    body: `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>tall</title>
<script type="module" src="/standalone.js"></script></head><body><div style="width:700px">
<bspline-demo width="40" height="4000" points="[[5,100],[35,900],[5,2000],[35,3000],[20,3900]]"></bspline-demo>
</div></body></html>`,
  },
  "/t/one.html": {
    body: `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>one</title>
<script type="module" src="/standalone.js"></script></head><body>${FIGURE}</body></html>`,
  },
};
// Its own server (its pages are routes of this file), on the shared browser.
startTestSite(site, () => serveStatic(SITE, { routes: ROUTES }));

async function open(
  path: string,
): Promise<{ page: Page; errors: string[]; close: () => Promise<void> }> {
  const { context, page } = await newPage(site.browser);
  const errors = collectErrors(page);
  await page.goto(`${site.server.url}${path}`);
  await page.evaluate(async () => {
    await customElements.whenDefined("bspline-demo");
    await (document.querySelector("bspline-demo") as unknown as { ready: Promise<void> }).ready;
  });
  return { page, errors, close: () => context.close() };
}

describe("<bspline-demo> in another document (#20)", () => {
  it("moved into a same-origin iframe keeps its styles; moved back, the iframe removed, still works", async () => {
    const { page, errors, close } = await open("/t/frames.html");
    try {
      await page.waitForFunction(
        () => document.querySelector("iframe")?.contentDocument?.readyState === "complete",
      );
      const inFrame = await page.evaluate(async () => {
        const el = document.querySelector("bspline-demo") as HTMLElement;
        const frame = document.querySelector("iframe") as HTMLIFrameElement;
        const doc = frame.contentDocument as Document;
        doc.body.append(el);
        await new Promise((r) => setTimeout(r, 300));
        const root = el.shadowRoot as ShadowRoot;
        const view = frame.contentWindow as Window;
        return {
          sheets: root.adoptedStyleSheets.length,
          framePosition: view.getComputedStyle(root.querySelector(".frame") as Element).position,
          display: view.getComputedStyle(el).display,
        };
      });
      expect(inFrame.sheets).toBeGreaterThanOrEqual(2);
      expect(inFrame.framePosition).toBe("relative");
      expect(inFrame.display).toBe("block");
      const back = await page.evaluate(async () => {
        const frame = document.querySelector("iframe") as HTMLIFrameElement;
        const el = frame.contentDocument?.querySelector("bspline-demo") as HTMLElement & {
          points: [number, number][];
        };
        document.body.append(el);
        frame.remove();
        await new Promise((r) => setTimeout(r, 300));
        el.points = [
          [50, 50],
          [150, 250],
          [250, 50],
          [350, 250],
          [450, 50],
        ];
        await new Promise((r) => requestAnimationFrame(() => setTimeout(r, 100)));
        const root = el.shadowRoot as ShadowRoot;
        return {
          count: el.points.length,
          framePosition: getComputedStyle(root.querySelector(".frame") as Element).position,
        };
      });
      expect(back).toEqual({ count: 5, framePosition: "relative" });
      expect(errors).toEqual([]);
    } finally {
      await close();
    }
  }, 60_000);
});

describe("<bspline-demo> attribute changes (#20)", () => {
  it("3,000 changes in one task are one update", async () => {
    const { page, errors, close } = await open("/t/one.html");
    try {
      const result = await page.evaluate(async () => {
        const el = document.querySelector("bspline-demo") as HTMLElement & {
          caption: string;
          speed: number;
        };
        const root = el.shadowRoot as ShadowRoot;
        let mutations = 0;
        const observer = new MutationObserver((records) => {
          mutations += records.length;
        });
        observer.observe(root, {
          subtree: true,
          childList: true,
          characterData: true,
          attributes: true,
        });
        for (let i = 0; i < 3000; i++) {
          el.setAttribute("caption", `Caption ${i}`);
          el.setAttribute("speed", String(1 + (i % 3)));
        }
        const speed = el.speed; // a property read gives the latest value at once
        await new Promise((r) => requestAnimationFrame(() => setTimeout(r, 100)));
        observer.disconnect();
        return { mutations, speed, caption: root.querySelector(".caption")?.textContent };
      });
      expect(result.speed).toBe(1 + (2999 % 3));
      expect(result.caption).toBe("Caption 2999");
      expect(result.mutations).toBeLessThan(100);
      expect(errors).toEqual([]);
    } finally {
      await close();
    }
  }, 60_000);
});

describe("<bspline-demo> larger than a canvas can be (#20, item 8)", () => {
  it("width=40 height=4000 in a 700 px column: a drawn, reduced canvas and a message saying so", async () => {
    const { page, errors, close } = await open("/t/tall.html");
    try {
      const read = () =>
        page.evaluate(() => {
          const root = (document.querySelector("bspline-demo") as HTMLElement).shadowRoot;
          const canvas = root?.querySelector("canvas[part=canvas]") as HTMLCanvasElement;
          // The curve crosses every row band: count drawn pixels in the top band of the store.
          const band = canvas.getContext("2d")?.getImageData(0, 0, canvas.width, 2000).data;
          let drawn = 0;
          for (let i = 3; band && i < band.length; i += 4) if (band[i] > 0) drawn++;
          return {
            width: canvas.width,
            height: canvas.height,
            cssHeight: canvas.getBoundingClientRect().height,
            drawn,
            message: root?.querySelector(".bspline-figure__message")?.textContent ?? "",
          };
        });
      await expect
        .poll(async () => (await read()).message)
        .toMatch(/larger than a browser can draw/);
      const result = await read();
      expect(result.cssHeight).toBeGreaterThan(60_000);
      expect(result.height).toBeLessThanOrEqual(16_384);
      expect(result.width * result.height).toBeLessThanOrEqual(16_777_216);
      expect(result.drawn).toBeGreaterThan(0);
      expect(errors).toEqual([]);
    } finally {
      await close();
    }
  }, 60_000);
});
