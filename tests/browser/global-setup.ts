/**
 * Vitest's global setup for the browser and package tests (tests/browser/vitest.config.ts): once
 * per run, in Vitest's main process, one headless Chromium as a Playwright browser server and the
 * shared static servers; their addresses go to the test files through `provide` (harness.ts
 * reads them with `inject`). Everything is stopped when the run ends.
 */
import { existsSync } from "node:fs";
import { join } from "node:path";
import { chromium } from "playwright-core";
import type { TestProject } from "vitest/node";
import CHROMIUM_FLAGS from "../../scripts/chromium-flags.json" with { type: "json" };
import type { SharedServers } from "./harness.js";
import { TEST_PAGES } from "./pages.js";
import { CHROMIUM, cspHeaders, ROOT, SITE, type StaticServer, serveStatic } from "./server.js";

export default async function setup(project: TestProject): Promise<() => Promise<void>> {
  for (const file of [
    join(SITE, "index.html"),
    join(SITE, "standalone.js"),
    join(ROOT, "dist", "element.js"),
  ]) {
    if (!existsSync(file))
      throw new Error(`${file} is missing: run \`node scripts/build.mjs\` first`);
  }
  const browser = await chromium.launchServer({ executablePath: CHROMIUM, args: CHROMIUM_FLAGS });
  const site = await serveStatic(SITE);
  const started: StaticServer[] = [
    site,
    await serveStatic(SITE, { headers: cspHeaders, routes: TEST_PAGES }),
    await serveStatic(join(ROOT, "dist"), { headers: cspHeaders, routes: TEST_PAGES }),
  ];
  const demo = process.env.DEMO_SITE ? await serveStatic(process.env.DEMO_SITE) : site;
  if (demo !== site) started.push(demo);
  const servers: SharedServers = {
    site: site.url,
    demo: demo.url,
    siteCsp: started[1].url,
    distCsp: started[2].url,
  };
  project.provide("wsEndpoint", browser.wsEndpoint());
  project.provide("servers", servers);
  return async () => {
    await browser.close();
    await Promise.all(started.map((s) => s.close()));
  };
}
