/**
 * The packed package as a user gets it, for the tests that install it into temp projects (the
 * examples and the type test): `npm pack` at the root, then `npm install <tarball>` in a project.
 */
import { execFileSync } from "node:child_process";
import { mkdirSync } from "node:fs";
import { join } from "node:path";
import { ROOT } from "../browser/harness.js";

/** Runs npm in `cwd` and returns its stdout. */
export const npm = (args: string[], cwd: string): string =>
  execFileSync("npm", args, { cwd, encoding: "utf8", stdio: ["ignore", "pipe", "pipe"] });

/** Packs the root package into `dir` (created if needed) and returns the tarball's path. */
export function packTarball(dir: string): string {
  mkdirSync(dir, { recursive: true });
  const packed = JSON.parse(npm(["pack", "--json", "--pack-destination", dir], ROOT));
  return join(dir, packed[0].filename);
}

/** Installs the tarball (and any pinned extra packages) into the project at `project`. */
export function installTarball(project: string, tarball: string, extra: string[] = []): void {
  npm(["install", "--no-audit", "--no-fund", "--prefer-offline", tarball, ...extra], project);
}
