// What the demo and <bspline-demo> say when the core does not load: the loader's errors carry
// the address (and status), and each cause gets its sentence (the browser tests load real pages).
import { createServer } from "node:http";
import type { AddressInfo } from "node:net";
import { describe, expect, it } from "vitest";
import { classifyLoadFailure, loadFailureMessage } from "../../src/core/load-failure.js";
import { initWith } from "../../src/core/loader.js";
import { translator } from "../../src/i18n/index.js";
import glue from "../../src/wasm/bspline_wasm.js";

const en = translator("en");
const de = translator("de");

async function failure(input: Parameters<typeof initWith>[0]): Promise<unknown> {
  try {
    await initWith(
      input,
      () => {
        throw new Error("no default in this test");
      },
      glue,
    );
  } catch (error) {
    return error;
  }
  throw new Error("init() succeeded");
}

/** A server that answers 404 for everything, or `body` with `type`. */
async function serve(status: number, body = "", type = "text/plain") {
  const server = createServer((_, res) =>
    res.writeHead(status, { "content-type": type }).end(body),
  );
  await new Promise<void>((done) => server.listen(0, "127.0.0.1", done));
  const { port } = server.address() as AddressInfo;
  return { url: `http://127.0.0.1:${port}/wasm/core.wasm`, close: () => server.close() };
}

describe("a failed load of the core", () => {
  it("a 404 names the address and the status", async () => {
    const server = await serve(404, "not found");
    try {
      const error = await failure(server.url);
      expect(error).toBeInstanceOf(Error);
      expect(classifyLoadFailure(error)).toEqual({ kind: "http", url: server.url, status: 404 });
      const text = loadFailureMessage(error, en);
      expect(text).toContain(server.url);
      expect(text).toContain("HTTP 404");
      expect(loadFailureMessage(error, de)).toContain(server.url);
    } finally {
      server.close();
    }
  });

  it("a file that is not the core is a CompileError naming its address", async () => {
    const server = await serve(200, "<!doctype html><p>a page, not wasm", "application/wasm");
    try {
      const error = await failure(server.url);
      expect(error).toBeInstanceOf(WebAssembly.CompileError);
      expect(classifyLoadFailure(error)).toEqual({ kind: "compile", url: server.url });
      expect(loadFailureMessage(error, en)).toMatch(
        new RegExp(`^The file at ${server.url} is not the B-spline core`),
      );
    } finally {
      server.close();
    }
  });

  it("a fetch that fails names the address", async () => {
    const server = await serve(200);
    const { url } = server;
    server.close(); // nothing listens there any more
    await new Promise((done) => setTimeout(done, 0));
    const error = await failure(url);
    expect(error).toBeInstanceOf(TypeError);
    expect(classifyLoadFailure(error)).toEqual({ kind: "network", url });
    expect(loadFailureMessage(error, en)).toContain(`fetched from ${url}`);
  });

  it("bytes that are not the core (the inlined case) are a compile failure without an address", async () => {
    const error = await failure(new Uint8Array([1, 2, 3, 4]));
    expect(classifyLoadFailure(error)).toEqual({ kind: "compile" });
    expect(loadFailureMessage(error, en)).toMatch(
      /^The B-spline core \(WebAssembly\) did not compile/,
    );
  });

  it("a Content-Security-Policy refusal says to add 'wasm-unsafe-eval' to script-src", () => {
    // Chromium's words (the browser tests see the real one); Firefox's and Safari's name CSP too.
    const chromium = new WebAssembly.CompileError(
      "WebAssembly.compileStreaming(): Refused to compile or instantiate WebAssembly module because 'unsafe-eval' is not an allowed source of script in the following Content Security Policy directive: \"script-src 'self'\"",
    );
    const firefox = new WebAssembly.CompileError("call to WebAssembly.compile() blocked by CSP");
    const safari = new EvalError(
      "Refused to create a WebAssembly object because 'unsafe-eval' or 'wasm-unsafe-eval' is not an allowed source of script in the following Content Security Policy directive",
    );
    for (const error of [chromium, firefox, safari]) {
      expect(classifyLoadFailure(error)).toEqual({ kind: "csp" });
      expect(loadFailureMessage(error, en)).toContain("add 'wasm-unsafe-eval' to script-src");
      expect(loadFailureMessage(error, de)).toContain("'wasm-unsafe-eval'");
    }
    // The loader's wrapper keeps the engine's words, so a wrapped refusal is still one.
    const wrapped = Object.assign(
      new WebAssembly.CompileError(
        `init(): the WebAssembly core from x did not compile: ${chromium.message}`,
      ),
      { url: "x" },
    );
    expect(classifyLoadFailure(wrapped)).toEqual({ kind: "csp" });
  });

  it("anything else is said with the engine's words, shortened", () => {
    const error = new Error("x".repeat(400));
    expect(classifyLoadFailure(error)).toEqual({ kind: "unknown" });
    const text = loadFailureMessage(error, en);
    expect(text.length).toBeLessThan(260);
    expect(text).toMatch(/^The B-spline core \(WebAssembly\) could not be loaded \(x+…\)\.$/);
  });
});
