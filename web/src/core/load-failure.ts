/**
 * What to tell a reader when the WebAssembly core did not load (the demo and every
 * `<bspline-demo>` say it where the figure would be): the cause, and what the page must allow.
 *
 * - a Content-Security-Policy that forbids compiling WebAssembly (no `'wasm-unsafe-eval'` in
 *   `script-src`): the engine's CompileError or EvalError names the policy;
 * - an HTTP error for the `.wasm` (the loader's error carries `url` and `status`);
 * - a fetch that failed (offline, blocked by `connect-src`, a bad address: `url`);
 * - a file that is not the core (a CompileError, with `url` when it was fetched).
 * Pure: no DOM.
 * @module
 */
import type { Translator } from "../i18n/index.js";

export type LoadFailure =
  | { kind: "csp" }
  | { kind: "http"; url: string; status: number }
  | { kind: "network"; url: string }
  | { kind: "compile"; url?: string }
  | { kind: "unknown" };

/** Engines word a CSP refusal differently; each names the policy or its directive. */
const CSP_WORDS = /content[- ]security[- ]policy|\bCSP\b|unsafe-eval/i;

function messageOf(error: unknown): string {
  return error instanceof Error ? error.message : String(error);
}

function urlOf(error: unknown): string | undefined {
  const url = (error as { url?: unknown } | null)?.url;
  return typeof url === "string" && url !== "" ? url : undefined;
}

/** The cause of a failed load, from the error `init()` rejected with. */
export function classifyLoadFailure(error: unknown): LoadFailure {
  const text = messageOf(error);
  const name = (error as { name?: unknown } | null)?.name;
  if ((name === "CompileError" || name === "EvalError") && CSP_WORDS.test(text)) {
    return { kind: "csp" };
  }
  const url = urlOf(error);
  const status = (error as { status?: unknown } | null)?.status;
  if (url && typeof status === "number") return { kind: "http", url, status };
  if (name === "CompileError") return url ? { kind: "compile", url } : { kind: "compile" };
  if (url && name === "TypeError") return { kind: "network", url };
  return { kind: "unknown" };
}

/** The engine's own words, short (they can quote a whole policy). */
function shortDetail(error: unknown): string {
  const cause = (error as { cause?: unknown } | null)?.cause;
  const text = messageOf(cause instanceof Error ? cause : error);
  return text.length > 160 ? `${text.slice(0, 159)}…` : text;
}

/** The sentence to show for a failed load, in `t`'s language. */
export function loadFailureMessage(error: unknown, t: Translator): string {
  const failure = classifyLoadFailure(error);
  switch (failure.kind) {
    case "csp":
      return t("load.csp");
    case "http":
      return t("load.http", { url: failure.url, status: String(failure.status) });
    case "network":
      return t("load.network", { url: failure.url, detail: shortDetail(error) });
    case "compile":
      return failure.url
        ? t("load.compile", { url: failure.url, detail: shortDetail(error) })
        : t("load.compile.inline", { detail: shortDetail(error) });
    default:
      return t("load.unknown", { detail: shortDetail(error) });
  }
}
