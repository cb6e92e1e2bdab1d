// init()'s check of a module, before any glue sees it: the export names and the interface version
// in the module's `bspline-abi` custom section. A refused module never reaches the glue (which
// would keep it for good), and an accepted one is instantiated once, by the glue.
import { readFileSync } from "node:fs";
import { describe, expect, it } from "vitest";
import { ABI_VERSION, type CoreGlue, instantiateCore } from "../../src/core/raw.js";

const bytes = readFileSync(new URL("../../src/wasm/bspline_wasm_bg.wasm", import.meta.url));

/** The core's bytes with the version in its `bspline-abi` section replaced by `version`. */
function withVersion(version: number): Uint8Array {
  const copy = new Uint8Array(bytes);
  const name = new TextEncoder().encode("bspline-abi");
  const at = copy.findIndex((_, i) => name.every((b, k) => copy[i + k] === b));
  expect(at).toBeGreaterThan(0);
  new DataView(copy.buffer).setUint32(at + name.length, version, true);
  return copy;
}

/** A glue that records what it was given and instantiates like wasm-bindgen's. */
function recordingGlue() {
  const given: WebAssembly.Module[] = [];
  const glue: CoreGlue = async ({ module_or_path }) => {
    given.push(module_or_path);
    const imports: Record<string, Record<string, () => void>> = {};
    for (const { module, name } of WebAssembly.Module.imports(module_or_path)) {
      imports[module] ??= {};
      imports[module][name] = () => {};
    }
    const instance = await WebAssembly.instantiate(module_or_path, imports);
    return instance.exports as unknown as Awaited<ReturnType<CoreGlue>>;
  };
  return { glue, given };
}

describe("init()'s check of a module before the glue", () => {
  it("refuses a module of another interface version, naming both versions", async () => {
    const { glue, given } = recordingGlue();
    const other = await WebAssembly.compile(withVersion(ABI_VERSION + 98) as BufferSource);
    await expect(instantiateCore(other, glue)).rejects.toThrow(
      new TypeError(
        `init(input): this bspline-lab core speaks version ${ABI_VERSION + 98} of the interface, this package version ${ABI_VERSION}`,
      ),
    );
    expect(given).toEqual([]);
  });

  it("refuses a module that is not the core", async () => {
    const { glue, given } = recordingGlue();
    // The smallest valid module: no exports at all.
    const empty = await WebAssembly.compile(new Uint8Array([0, 97, 115, 109, 1, 0, 0, 0]));
    await expect(instantiateCore(empty, glue)).rejects.toThrow(/is not the bspline-lab core/);
    expect(given).toEqual([]);
  });

  it("hands the core to the glue once, after both checks", async () => {
    const { glue, given } = recordingGlue();
    const module = await WebAssembly.compile(bytes as BufferSource);
    const core = await instantiateCore(module, glue);
    expect(given).toEqual([module]);
    expect(core.raw.bs_abi_version()).toBe(ABI_VERSION);
  });
});
