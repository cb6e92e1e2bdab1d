// Refreshes the committed pictures in screenshots/ from the built site (run `npm run build` first):
// the demo on a desktop (light and dark), on a phone, a lesson, the affine preview, the course page.
//   npm run screenshots
import { createReadStream, existsSync, mkdirSync, statSync } from "node:fs";
import { createServer } from "node:http";
import { extname, join, normalize } from "node:path";
import { chromium } from "playwright-core";
import CHROMIUM_FLAGS from "./chromium-flags.json" with { type: "json" };
import { CHROMIUM, fail, root } from "./toolchain.mjs";

const site = join(root, "dist", "site");
if (!existsSync(join(site, "index.html")))
  fail("dist/site/ is missing: run `npm run build` first.");
const out = join(root, "screenshots");
mkdirSync(out, { recursive: true });

const types = {
  ".html": "text/html",
  ".js": "text/javascript",
  ".css": "text/css",
  ".wasm": "application/wasm",
  ".svg": "image/svg+xml",
};
const server = createServer((req, res) => {
  let file = normalize(join(site, decodeURIComponent(new URL(req.url, "http://x").pathname)));
  if (existsSync(file) && statSync(file).isDirectory()) file = join(file, "index.html");
  if (!file.startsWith(site) || !existsSync(file)) return res.writeHead(404).end();
  res.writeHead(200, { "content-type": types[extname(file)] ?? "application/octet-stream" });
  createReadStream(file).pipe(res);
});
await new Promise((done) => server.listen(0, "127.0.0.1", done));
const base = `http://127.0.0.1:${server.address().port}`;

const browser = await chromium.launch({
  executablePath: CHROMIUM,
  args: CHROMIUM_FLAGS,
});

const SEVEN = "p=60,280;120,90;230,70;300,250;420,290;500,100;590,170";
const shots = [
  {
    name: "demo-desktop-light",
    url: `/index.html#${SEVEN}`,
    viewport: { width: 1600, height: 1000 },
    colorScheme: "light",
  },
  {
    name: "demo-segment-matrix-dark",
    url: `/index.html#${SEVEN}`,
    viewport: { width: 1600, height: 1000 },
    colorScheme: "dark",
    prepare: async (page) => {
      await page.getByRole("combobox", { name: "Segment" }).selectOption({ index: 2 });
    },
  },
  {
    name: "demo-phone",
    url: `/index.html#${SEVEN}`,
    viewport: { width: 390, height: 844 },
    colorScheme: "light",
    deviceScaleFactor: 2,
  },
  {
    name: "demo-lesson-closed",
    url: "/index.html",
    viewport: { width: 1600, height: 1000 },
    colorScheme: "light",
    prepare: async (page) => {
      const select = page.getByRole("combobox", { name: /lesson/i }).first();
      const option = await select
        .locator("option", { hasText: /closed/i })
        .first()
        .getAttribute("value");
      if (option !== null) await select.selectOption(option);
    },
  },
  {
    // The affine-invariance preview on the figure itself, on a 1280 × 800 laptop screen.
    name: "demo-affine-preview",
    url: `/index.html#${SEVEN}`,
    viewport: { width: 1280, height: 800 },
    colorScheme: "light",
    prepare: async (page) => {
      await page.getByLabel("Rotate (°)").fill("20");
      await page.getByLabel("Scale x").fill("0.8");
      await page.getByLabel("Shear").fill("0.3");
      await page.locator("#affine-heading").scrollIntoViewIfNeeded();
    },
  },
  {
    name: "course",
    url: "/examples/course.html",
    viewport: { width: 1000, height: 1000 },
    colorScheme: "light",
    fullPage: true,
    // The figures load lazily, near the viewport: bring each one in and wait until it is drawn.
    prepare: async (page) => {
      const figures = page.locator("bspline-demo");
      for (let i = 0; i < (await figures.count()); i++)
        await figures.nth(i).scrollIntoViewIfNeeded();
      await page.evaluate(() =>
        Promise.all([...document.querySelectorAll("bspline-demo")].map((el) => el.ready)),
      );
      await page.evaluate(() => window.scrollTo(0, 0));
    },
  },
];

for (const shot of shots) {
  const context = await browser.newContext({
    viewport: shot.viewport,
    colorScheme: shot.colorScheme,
    deviceScaleFactor: shot.deviceScaleFactor ?? 1,
    reducedMotion: "reduce",
  });
  const page = await context.newPage();
  const errors = [];
  page.on("pageerror", (e) => errors.push(e.message));
  page.on("console", (m) => m.type() === "error" && errors.push(m.text()));
  await page.goto(base + shot.url);
  await page.waitForLoadState("networkidle");
  await shot.prepare?.(page);
  await page.waitForTimeout(400);
  await page.screenshot({ path: join(out, `${shot.name}.png`), fullPage: shot.fullPage ?? false });
  console.log(
    `screenshots/${shot.name}.png${errors.length ? `  (page errors: ${errors.join("; ")})` : ""}`,
  );
  await context.close();
}
await browser.close();
server.close();
