/**
 * The export and import panel: the figure as SVG, PNG or JSON, for slides optionally clean (no
 * selection, hover or preview), on a light or transparent background, the PNG at 1×, 2× or 4×;
 * points imported from a file or pasted text (one undo step; a bad file changes nothing and says
 * why); and the share link, copied to the clipboard or shown for copying by hand. Messages say
 * what is true now: they end with the next edit.
 * @module
 */
import type { ExportOptions } from "../../figure/index.js";
import { t } from "../../i18n/demo-translator.js";
import { readSplineFields, splineFields } from "../advanced/io.js";
import type { DemoApp } from "../app.js";
import { farOutside, fitAfter } from "../maths/fit.js";
import { download, parsePointsJSON, pointsToJSON } from "../page/points-file.js";
import { byId } from "./markup.js";

/** The export options chosen in the panel. */
export function exportChoice(): { options: ExportOptions; scale: number } {
  const background = byId<HTMLSelectElement>("export-background").value;
  const scale = Number(byId<HTMLSelectElement>("export-scale").value);
  return {
    options: {
      clean: byId<HTMLInputElement>("export-clean").checked,
      background: background === "transparent" || background === "page" ? background : "light",
    },
    scale: scale === 1 || scale === 4 ? scale : 2,
  };
}

export function mountIoPanel(app: DemoApp, options: { onImported(): void }): void {
  const { figure } = app;
  const ioMessage = byId("io-message");
  const message = byId("message");
  byId("export-svg").addEventListener("click", () => {
    const { options } = exportChoice();
    download(new Blob([figure.toSVG(options)], { type: "image/svg+xml" }), "bspline.svg");
  });
  byId("export-png").addEventListener("click", async () => {
    const { options, scale } = exportChoice();
    try {
      download(await figure.toPNGBlob(scale, options), `bspline@${scale}x.png`);
    } catch (e) {
      ioMessage.dataset.kind = "error";
      ioMessage.textContent = t("demo.export.pngFailed", { detail: (e as Error).message });
    }
  });
  byId("export-json").addEventListener("click", () => {
    const json = pointsToJSON(figure.points, figure.closed, splineFields(figure.spline));
    download(new Blob([json], { type: "application/json" }), "bspline-points.json");
  });
  const importText = (text: string, source: string) => {
    const result = parsePointsJSON(text, t);
    if (!result.ok) {
      ioMessage.dataset.kind = "error";
      ioMessage.textContent = t("demo.import.failed", { source, error: result.error });
      return;
    }
    const { points, closed } = result.value;
    // Degree, knots, weights (#9): a malformed field, or settings the core rejects, are ignored.
    const { spline, problems } = readSplineFields(JSON.parse(text));
    figure.batch("import", () => {
      if (closed !== undefined && closed !== figure.closed)
        figure.setClosed(closed, { record: true });
      if (!figure.setSpline(spline, { points })) {
        problems.push(t("advanced.state.rejected"));
        figure.setSpline(null, { points });
      }
    });
    options.onImported();
    const fitted = fitAfter(figure, true);
    ioMessage.dataset.kind =
      fitted && farOutside(points, figure.width, figure.height) ? "error" : "ok";
    ioMessage.textContent = t.plural("demo.import.done", points.length, { source });
    if (problems.length)
      ioMessage.textContent += ` ${t("advanced.io.ignored", { problems: problems.join(" ") })}`;
    if (fitted) ioMessage.textContent += ` ${fitted}`;
  };
  byId("import-button").addEventListener("click", () => {
    importText(byId<HTMLTextAreaElement>("import-text").value, t("demo.import.pasted"));
  });
  byId<HTMLInputElement>("import-file").addEventListener("change", async (e) => {
    const input = e.target as HTMLInputElement;
    const file = input.files?.[0];
    if (!file) return;
    importText(await file.text(), file.name);
    input.value = "";
  });
  byId("share-button").addEventListener("click", async () => {
    const url = app.shareLink();
    const field = byId<HTMLInputElement>("share-url");
    field.value = url;
    try {
      await navigator.clipboard.writeText(url);
      message.textContent = t("demo.share.copied");
    } catch {
      byId("share-fallback").hidden = false;
      field.focus();
      field.select();
      message.textContent = t("demo.share.manual");
    }
  });
}
