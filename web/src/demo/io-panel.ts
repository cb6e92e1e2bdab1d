/**
 * The export and import panel: the figure as SVG, PNG or JSON; points imported from a file or
 * pasted text (one undo step; a bad file changes nothing and says why); and the share link,
 * copied to the clipboard or shown for copying by hand.
 * @module
 */

import { readSplineFields, splineFields } from "./advanced/io.js";
import { say } from "./advanced/strings.js";
import type { DemoApp } from "./app.js";
import { byId } from "./dom.js";
import { download, parsePointsJSON, pointsToJSON } from "./io.js";

export function mountIoPanel(app: DemoApp, options: { onImported(): void }): void {
  const { figure } = app;
  const ioMessage = byId("io-message");
  const message = byId("message");
  byId("export-svg").addEventListener("click", () => {
    download(new Blob([figure.toSVG()], { type: "image/svg+xml" }), "bspline.svg");
  });
  byId("export-png").addEventListener("click", async () => {
    try {
      download(await figure.toPNGBlob(), "bspline.png");
    } catch (e) {
      ioMessage.textContent = `Could not make the PNG: ${(e as Error).message}`;
    }
  });
  byId("export-json").addEventListener("click", () => {
    const json = pointsToJSON(figure.points, figure.closed, splineFields(figure.spline));
    download(new Blob([json], { type: "application/json" }), "bspline-points.json");
  });
  const importText = (text: string, source: string) => {
    const result = parsePointsJSON(text);
    if (!result.ok) {
      ioMessage.dataset.kind = "error";
      ioMessage.textContent = `Could not import ${source}: ${result.error}. Your points are unchanged.`;
      return;
    }
    const { points, closed } = result.value;
    // Degree, knots, weights (#9): a malformed field, or settings the core rejects, are ignored.
    const { spline, problems } = readSplineFields(JSON.parse(text));
    figure.batch("import", () => {
      if (closed !== undefined && closed !== figure.closed)
        figure.setClosed(closed, { record: true });
      if (!figure.setSpline(spline, { points })) {
        problems.push(say("advanced.state.rejected"));
        figure.setSpline(null, { points });
      }
    });
    options.onImported();
    ioMessage.dataset.kind = "ok";
    ioMessage.textContent = `Imported ${points.length} points from ${source}. Undo brings back the previous ones.`;
    if (problems.length)
      ioMessage.textContent += ` ${say("advanced.io.ignored", { problems: problems.join(" ") })}`;
  };
  byId("import-button").addEventListener("click", () => {
    importText(byId<HTMLTextAreaElement>("import-text").value, "the pasted text");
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
      message.textContent = "Share link copied: it contains the points and the settings.";
    } catch {
      byId("share-fallback").hidden = false;
      field.focus();
      field.select();
      message.textContent = "Copy the share link from the Export & import panel.";
    }
  });
}
