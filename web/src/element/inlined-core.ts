/**
 * Part of the standalone bundle: makes the core load from the bytes inlined in the script
 * (`web/src/generated/wasm-inline.ts`, written by scripts/build.mjs: gzip, then base64) instead
 * of fetching a `.wasm` file. The platform's `DecompressionStream` inflates them, so the script
 * makes no request (a `data:` URL fetch would be one, and CSP may forbid it).
 * @module
 */

import { initWith, type WasmInput } from "../core/loader.js";
import { WASM_GZIP_BASE64 } from "../generated/wasm-inline.js";
import glue from "../wasm/bspline_cubic.js";
import { setCoreLoader } from "./core-source.js";

/** Decodes base64 without `fetch`. */
export function decodeBase64(text: string): Uint8Array {
  const binary = atob(text);
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
  return bytes;
}

/** The inlined core, inflated. */
async function inlineBytes(): Promise<ArrayBuffer> {
  const gzipped = new Blob([decodeBase64(WASM_GZIP_BASE64) as BlobPart]);
  const inflated = gzipped.stream().pipeThrough(new DecompressionStream("gzip"));
  return new Response(inflated).arrayBuffer();
}

/** Loads the core: from `input` if given, else from the inlined bytes. Idempotent. */
export function init(input?: WasmInput): Promise<void> {
  return initWith(input, inlineBytes, glue);
}

/** Makes `<bspline-demo>` load the core from the inlined bytes. */
export function useInlinedCore(): void {
  setCoreLoader(() => init());
}
