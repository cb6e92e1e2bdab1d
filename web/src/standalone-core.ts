/**
 * Part of the standalone bundle: makes the core load from the bytes inlined in the script
 * (`web/src/generated/wasm-inline.ts`, written by scripts/build.mjs) instead of fetching a `.wasm`
 * file.
 * @module
 */
import { setCoreLoader } from "./core-source.js";
import { WASM_BASE64 } from "./generated/wasm-inline.js";
import { initWith, type WasmInput } from "./loader.js";

/** Decodes base64 without `fetch` (a `data:` URL fetch would be a request, and CSP may forbid it). */
export function decodeBase64(text: string): Uint8Array {
  const binary = atob(text);
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
  return bytes;
}

let bytes: Uint8Array | undefined;
const inlineBytes = (): Uint8Array => {
  bytes ??= decodeBase64(WASM_BASE64);
  return bytes;
};

/** Loads the core: from `input` if given, else from the inlined bytes. Idempotent. */
export function init(input?: WasmInput): Promise<void> {
  return initWith(input, inlineBytes);
}

/** Makes `<bspline-demo>` load the core from the inlined bytes. */
export function useInlinedCore(): void {
  setCoreLoader(() => init());
}
