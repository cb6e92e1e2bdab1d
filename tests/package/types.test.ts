// The type test (#12): tests/package/types/consumer.mts uses every export of the PACKED package,
// installed into a temp project, and is type-checked with `tsc --noEmit --strict` under
// moduleResolution "bundler" and "node16" (libraries checked too: skipLibCheck off). Its
// `@ts-expect-error` lines are the mistakes the types must reject.
import { execFileSync } from "node:child_process";
import { cpSync, mkdirSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import ts from "typescript";
import { beforeAll, describe, expect, it } from "vitest";
import { ROOT } from "../browser/harness.js";
import { installTarball, packTarball } from "./tarball.js";

const WORK = join(ROOT, "tests", ".tmp", "types");
const PROJECT = join(WORK, "project");
const CONSUMER = join(PROJECT, "consumer.mts");
const TSC = join(ROOT, "node_modules", "typescript", "bin", "tsc");
const ENTRIES = ["bspline-lab", "bspline-lab/element", "bspline-lab/standalone"];
/** Lifecycle callbacks the browser calls; a page never does. */
const LIFECYCLE = [
  "observedAttributes",
  "connectedCallback",
  "disconnectedCallback",
  "attributeChangedCallback",
  "adoptedCallback",
];

const baseOptions = {
  strict: true,
  noEmit: true,
  target: "ES2022",
  lib: ["ES2022", "DOM", "DOM.Iterable"],
  // Nothing from the repository's node_modules/@types: only what the package brings.
  types: [],
  skipLibCheck: false,
};
const CONFIGS = {
  bundler: { ...baseOptions, module: "ESNext", moduleResolution: "bundler" },
  node16: { ...baseOptions, module: "node16", moduleResolution: "node16" },
};

beforeAll(() => {
  rmSync(WORK, { recursive: true, force: true });
  mkdirSync(PROJECT, { recursive: true });
  const tarball = packTarball(WORK);
  writeFileSync(
    join(PROJECT, "package.json"),
    JSON.stringify({ name: "types-consumer", private: true, type: "module" }, null, 2),
  );
  cpSync(join(ROOT, "tests", "package", "types", "consumer.mts"), CONSUMER);
  installTarball(PROJECT, tarball);
  for (const [name, compilerOptions] of Object.entries(CONFIGS)) {
    writeFileSync(
      join(PROJECT, `tsconfig.${name}.json`),
      JSON.stringify({ compilerOptions, files: ["consumer.mts"] }, null, 2),
    );
  }
}, 120_000);

describe("the packed package's types", () => {
  for (const name of Object.keys(CONFIGS)) {
    it(`type-check a consumer with moduleResolution "${name}" (tsc --noEmit --strict)`, () => {
      let output = "";
      try {
        execFileSync("node", [TSC, "-p", `tsconfig.${name}.json`, "--pretty", "false"], {
          cwd: PROJECT,
          encoding: "utf8",
          stdio: "pipe",
        });
      } catch (error) {
        output = String((error as { stdout?: string }).stdout ?? error);
      }
      // An unused @ts-expect-error means a mistake the types no longer reject.
      expect(output).toBe("");
    });
  }

  it("the consumer names every export and every public member of the classes", () => {
    const program = ts.createProgram([CONSUMER], {
      ...ts.convertCompilerOptionsFromJson(CONFIGS.bundler, PROJECT).options,
    });
    const checker = program.getTypeChecker();
    const source = program.getSourceFile(CONSUMER);
    if (!source) throw new Error("consumer.mts not in the program");
    const text = readFileSync(CONSUMER, "utf8");
    const named = (word: string) => new RegExp(`\\b${word}\\b`).test(text);
    const missing: string[] = [];
    const classes = new Map<string, ts.Symbol>();
    for (const statement of source.statements) {
      if (!ts.isImportDeclaration(statement)) continue;
      const entry = (statement.moduleSpecifier as ts.StringLiteral).text;
      const module = checker.getSymbolAtLocation(statement.moduleSpecifier);
      if (!module) throw new Error(`${entry} does not resolve`);
      for (const exported of checker.getExportsOfModule(module)) {
        if (!named(exported.name)) missing.push(`${entry}: ${exported.name}`);
        const target =
          exported.flags & ts.SymbolFlags.Alias ? checker.getAliasedSymbol(exported) : exported;
        if (target.flags & ts.SymbolFlags.Class) classes.set(target.name, target);
      }
    }
    expect(ENTRIES.every((e) => text.includes(`from "${e}"`))).toBe(true);
    for (const [className, symbol] of classes) {
      const instance = checker.getDeclaredTypeOfSymbol(symbol);
      const statics = checker.getTypeOfSymbol(symbol);
      const members = [
        ...checker.getPropertiesOfType(instance),
        ...checker.getPropertiesOfType(statics).filter((m) => m.name !== "prototype"),
      ];
      for (const member of members) {
        const ownDeclaration = member.declarations?.some((d) =>
          d.getSourceFile().fileName.includes("/node_modules/bspline-lab/"),
        );
        if (!ownDeclaration || member.name.startsWith("#") || member.name.startsWith("__@")) {
          continue;
        }
        if (LIFECYCLE.includes(member.name)) continue;
        if (!named(member.name)) missing.push(`${className}.${member.name}`);
      }
    }
    expect(missing, "exports or members that consumer.mts does not use").toEqual([]);
  });
});
