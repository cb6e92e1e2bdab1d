/**
 * Speed shown, not asserted: the operations per sample point of brute force, Horner, forward
 * differences and de Casteljau (counted by running them, evaluation.ts), and, on request, a
 * measurement on this device (speed.ts) drawn as a small bar chart: a table whose rows carry
 * their bars, so that it reads as numbers too. The measurement yields between runs and can be
 * stopped; the page stays usable meanwhile.
 * @module
 */

import type { StringKey } from "../../i18n/demo-translator.js";
import { t } from "../../i18n/demo-translator.js";
import { BSplineCurve } from "../../index.js";
import type { DemoApp } from "../app.js";
import { countOperations, EVALUATION_METHODS, type EvaluationMethod } from "../maths/evaluation.js";
import { measureSpeed, pageYield, SPEED_CASES, type SpeedResult } from "../maths/speed.js";
import { DEFAULT_POINTS } from "../page/state.js";
import { setHeading } from "./collapsible.js";
import { byId, fmt, h } from "./markup.js";

const METHOD_NAMES: Record<EvaluationMethod, StringKey> = {
  "brute-force": "speed.method.brute-force",
  horner: "speed.method.horner",
  "forward-differences": "speed.method.forward-differences",
  "de-casteljau": "speed.method.de-casteljau",
};

const SHORT_NAMES: Record<EvaluationMethod, StringKey> = {
  "brute-force": "speed.short.brute-force",
  horner: "speed.short.horner",
  "forward-differences": "speed.short.forward-differences",
  "de-casteljau": "speed.short.de-casteljau",
};

function operationsTable(): HTMLElement {
  const rows = EVALUATION_METHODS.map((m) => {
    const c = countOperations(m);
    const setUp =
      c.perSegment.multiplications + c.perSegment.additions === 0
        ? "—"
        : t("speed.ops.setUp", {
            mul: String(c.perSegment.multiplications),
            add: String(c.perSegment.additions),
          });
    return h(
      "tr",
      {},
      h("th", { scope: "row", text: t(METHOD_NAMES[m]) }),
      h("td", { text: String(c.perPoint.multiplications) }),
      h("td", { text: String(c.perPoint.additions) }),
      h("td", { text: setUp }),
    );
  });
  return h(
    "table",
    { class: "numbers", id: "operation-counts" },
    h("caption", { text: t("speed.ops.caption") }),
    h(
      "thead",
      {},
      h(
        "tr",
        {},
        h("th", { scope: "col", text: t("speed.ops.method") }),
        h("th", { scope: "col", text: "×" }),
        h("th", { scope: "col", text: "+ −" }),
        h("th", { scope: "col", text: t("speed.ops.perSegment") }),
      ),
    ),
    h("tbody", {}, ...rows),
  );
}

/** The chart: one row per case, its bar as long as its time relative to the slowest. */
export function resultRows(results: readonly SpeedResult[]): HTMLTableRowElement[] {
  const slowest = Math.max(...results.map((r) => r.milliseconds), 1e-9);
  return results.map((r) => {
    const bar = h("span", { class: "bar", "aria-hidden": "true" });
    bar.style.width = `${Math.max(1, (100 * r.milliseconds) / slowest)}%`;
    bar.dataset.where = r.case.where;
    const rate = r.milliseconds > 0 ? r.points / r.milliseconds / 1000 : Number.POSITIVE_INFINITY;
    return h(
      "tr",
      { "data-case": r.case.id },
      h(
        "th",
        { scope: "row" },
        t(r.case.where === "wasm" ? "speed.where.wasm" : "speed.where.js"),
        " · ",
        t(SHORT_NAMES[r.case.method]),
      ),
      h("td", { text: `${fmt(r.milliseconds, 1)} ms` }),
      h("td", { text: Number.isFinite(rate) ? fmt(rate, 0) : "—" }),
      h("td", { class: "bar-cell" }, h("span", { class: "bar-track" }, bar)),
    );
  });
}

export function mountSpeedPanel(app: DemoApp): void {
  const body = byId("speed-body");
  setHeading("speed-heading", t("speed.heading"));
  const button = h("button", { type: "button", id: "speed-run", text: t("speed.run") });
  const status = h("p", { class: "readout", id: "speed-status", "aria-live": "polite" });
  const chart = h("div", { class: "table-wrap", id: "speed-chart" });
  body.replaceChildren(
    h("p", { text: t("speed.intro") }),
    h("div", { class: "table-wrap" }, operationsTable()),
    h("p", { class: "caption", text: t("speed.ops.note") }),
    h("div", { class: "row" }, button),
    status,
    chart,
  );
  let running = false;
  let stop = false;
  button.addEventListener("click", async () => {
    if (running) {
      stop = true;
      return;
    }
    running = true;
    stop = false;
    button.textContent = t("speed.stop");
    chart.replaceChildren();
    const points = app.figure.curve ? app.figure.points : DEFAULT_POINTS;
    const curve = new BSplineCurve(points, {
      closed: app.figure.curve ? app.figure.closed : false,
    });
    const results: SpeedResult[] = [];
    const table = h("table", { class: "numbers speed" });
    try {
      await measureSpeed(curve, {
        now: () => performance.now(),
        yieldToPage: pageYield,
        cancelled: () => stop,
        progress: (done, total, result) => {
          results.push(result);
          status.textContent = t("speed.progress", { done: String(done), total: String(total) });
          table.replaceChildren(
            h("caption", {
              text: t("speed.caption", { points: t.count(result.points) }),
            }),
            h(
              "thead",
              {},
              h(
                "tr",
                {},
                h("th", { scope: "col", text: t("speed.ops.method") }),
                h("th", { scope: "col", text: t("speed.time") }),
                h("th", { scope: "col", text: t("speed.rate") }),
                h("th", { scope: "col", text: t("speed.bar") }),
              ),
            ),
            h("tbody", {}, ...resultRows(results)),
          );
          if (!table.isConnected) chart.append(table);
        },
      });
      status.textContent = stop
        ? t("speed.stopped")
        : t("speed.done", { cases: String(SPEED_CASES.length) });
      if (!stop) app.activity("speed-measured");
    } catch (e) {
      status.textContent = t("speed.failed", { message: (e as Error).message });
    } finally {
      curve.free();
      running = false;
      button.textContent = t("speed.run");
    }
  });
}
