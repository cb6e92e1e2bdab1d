// The npm contract of issue #2, this part: init with each accepted input kind (in child
// processes: init is once per process). The contract tests (curve/{domain,errors,point-input,references,sampling}.test.ts, core/{init,memory-bounds}.test.ts) together are the contract
// of #2 as an outside check would exercise it; bspline-curve.test.ts covers the basics.
import { execFileSync } from "node:child_process";
import { copyFileSync, mkdirSync, mkdtempSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { build } from "esbuild";
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import { init, isReady } from "../../src/node.js";
import { LEAK } from "../curve/curve-checks.js";

beforeAll(async () => {
  await init();
});

describe("init", () => {
  it("concurrent calls share one promise and every later call resolves at once", async () => {
    const calls = [init(), init(), init(undefined)];
    expect(new Set(calls).size).toBe(1);
    await Promise.all(calls);
    expect(isReady()).toBe(true);
    // Idempotent whatever the argument once loaded: nothing is fetched or compiled again.
    await init(new URL("file:///does/not/exist.wasm"));
    await init(new Uint8Array([1, 2, 3]));
  });

  describe("in a fresh Node process, with each accepted input kind", () => {
    let dir: string;
    beforeAll(async () => {
      // Bundle the Node entry with its glue so that a plain `node` child can import web/src as it
      // is now, with the .wasm next to it where node.ts looks by default.
      dir = mkdtempSync(join(tmpdir(), "bspline-contract-"));
      await build({
        entryPoints: [fileURLToPath(new URL("../../src/node.ts", import.meta.url))],
        bundle: true,
        platform: "node",
        format: "esm",
        outfile: join(dir, "node.js"),
        logLevel: "silent",
      });
      mkdirSync(join(dir, "wasm"));
      copyFileSync(
        fileURLToPath(new URL("../../src/wasm/bspline_wasm_bg.wasm", import.meta.url)),
        join(dir, "wasm", "bspline_wasm_bg.wasm"),
      );
    }, 60_000);
    afterAll(() => {
      if (dir) rmSync(dir, { recursive: true, force: true });
    });

    /** Runs `init(<input>)` in a new process; returns what happened and anything printed to stderr. */
    function child(input: string, before = "") {
      const script = `
        import { readFile } from "node:fs/promises";
        import { init, BSplineCurve, blendingFunctions, isReady } from "./node.js";
        const bytes = () => readFile(new URL("./wasm/bspline_wasm_bg.wasm", import.meta.url));
        const out = {};
        ${before}
        try {
          const input = ${input};
          const a = init(input), b = init(input);
          out.same = a === b;
          await a;
          out.point = new BSplineCurve([0, 0, 6, 0, 6, 6, 0, 6]).pointAt(0);
        } catch (e) {
          out.error = e.constructor.name + ": " + e.message;
        }
        out.ready = isReady();
        try { await init(); out.retry = new BSplineCurve([0, 0, 6, 0, 6, 6, 0, 6]).pointAt(1); }
        catch (e) { out.retry = "failed: " + e.message; }
        console.log(JSON.stringify(out));`;
      const file = join(dir, `child-${Math.random().toString(36).slice(2)}.mjs`);
      writeFileSync(file, script);
      const stderrFile = `${file}.err`;
      const stdout = execFileSync("sh", ["-c", `node "${file}" 2>"${stderrFile}"`], {
        cwd: dir,
        encoding: "utf8",
      });
      const stderr = execFileSync("cat", [stderrFile], { encoding: "utf8" });
      return { ...JSON.parse(stdout.trim().split("\n").at(-1) ?? "{}"), stderr };
    }

    const accepted: [string, string][] = [
      ["no argument", "undefined"],
      ["null (as no argument)", "null"],
      ["a file: URL", `new URL("./wasm/bspline_wasm_bg.wasm", import.meta.url)`],
      ["a file: URL string", `new URL("./wasm/bspline_wasm_bg.wasm", import.meta.url).href`],
      ["a path string", `"wasm/bspline_wasm_bg.wasm"`],
      ["a Buffer from readFile", "await bytes()"],
      [
        "an ArrayBuffer",
        "(b => b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength))(await bytes())",
      ],
      ["a Uint8Array", "new Uint8Array(await bytes())"],
      ["a DataView", "(b => new DataView(b.buffer, b.byteOffset, b.byteLength))(await bytes())"],
      ["a WebAssembly.Module", "await WebAssembly.compile(await bytes())"],
      ["a Response built from the bytes", "new Response(await bytes())"],
      [
        "a Response with the wasm MIME type",
        `new Response(await bytes(), { headers: { "Content-Type": "application/wasm" } })`,
      ],
      ["a Promise of a Response", "Promise.resolve(new Response(await bytes()))"],
    ];
    for (const [name, input] of accepted) {
      it(`accepts ${name}`, () => {
        const out = child(input);
        expect(out.error).toBeUndefined();
        expect(out.same).toBe(true);
        expect(out.point).toEqual([5, 1]); // (P0 + 4P1 + P2) / 6
        expect(out.retry).toEqual([5, 5]);
        expect(out.stderr).toBe(""); // no warnings either (e.g. about the MIME type)
      }, 20_000);
    }

    const refused: [string, string, RegExp][] = [
      ["a number", "42", /^TypeError: init\(input\)/],
      ["a plain object", "({})", /^TypeError: init\(input\)/],
      ["a Promise of a number", "Promise.resolve(42)", /^TypeError: init\(input\)/],
      ["bytes that are not wasm", "new Uint8Array([0, 97, 115, 109, 9])", /CompileError/],
      ["a missing file", `"no/such/file.wasm"`, /ENOENT/],
      ["a 404 Response", `new Response("missing", { status: 404 })`, /404/],
    ];
    for (const [name, input, pattern] of refused) {
      it(`rejects ${name}, then init() retries and works`, () => {
        const out = child(input);
        expect(out.error).toMatch(pattern);
        expect(out.error).not.toMatch(LEAK);
        expect(out.ready).toBe(false);
        expect(out.retry).toEqual([5, 5]);
      }, 20_000);
    }

    it("an input that never settles does not keep a later init() with a real input waiting", () => {
      for (const input of ["await bytes()", "undefined"]) {
        const out = child(input, "init({ then() {} }); init(new Promise(() => {}));");
        expect(out.error, input).toBeUndefined();
        expect(out.same, input).toBe(true);
        expect(out.point, input).toEqual([5, 1]);
        expect(out.retry, input).toEqual([5, 5]);
      }
    }, 40_000);

    it("before init, curves and blendingFunctions throw a clear Error that says to call init()", () => {
      const out = child(
        "undefined",
        `out.before = [];
         for (const f of [() => new BSplineCurve([0, 0, 1, 1, 2, 0, 3, 1]), () => blendingFunctions(0.5)]) {
           try { f(); out.before.push("no error"); } catch (e) { out.before.push(e.constructor.name + ": " + e.message); }
         }`,
      );
      expect(out.before).toHaveLength(2);
      for (const message of out.before) expect(message).toMatch(/^Error: .*init\(\)/);
      expect(out.point).toEqual([5, 1]);
    }, 20_000);
  });
});
