/**
 * The editing toolbar above the figure (Undo, Redo, Delete point, Move point…, Triplicate point,
 * Clamp the ends, Closed curve, Fit to view), the counts line under it and the segment chooser of the
 * selection panel.
 * @module
 */
import { segmentLabel } from "../figure/index.js";
import { subscript } from "../model.js";
import type { DemoApp } from "./app.js";
import { byId, h, setDisabled } from "./dom.js";
import { fitByHand } from "./fit.js";
import { t } from "./locale.js";

export interface Toolbar {
  /** After an edit: counts, segment chooser and buttons. */
  refresh(): void;
  /** After a selection or history change: which buttons apply. */
  refreshButtons(): void;
  /** After a selection change: the segment chooser shows the selected segment. */
  refreshSelection(): void;
}

/** The counts line: "7 control points (m = 6) · 4 segments (Q₃…Q₆)", in the page's language. */
function countsText(n: number, segs: number, closed: boolean): string {
  const range = segs > 0 ? ` (Q${subscript(3)}…Q${subscript(segs + 2)})` : "";
  const parts = [
    `${t.plural("count.points", n)}${n > 0 ? ` (m = ${n - 1})` : ""}`,
    `${t.plural("count.segments", segs)}${range}`,
  ];
  if (closed) parts.push(t("demo.counts.closed"));
  return parts.join(" · ");
}

/** The edit buttons act on the figure (those for a point on the selected one). */
function listenButtons(app: DemoApp, b: ReturnType<typeof buttons>): void {
  const { figure } = app;
  const withPoint = (action: (i: number) => void) => () => {
    const sel = figure.selection;
    if (sel?.kind === "point") action(sel.index);
  };
  b.undo.addEventListener("click", () => figure.undo());
  b.redo.addEventListener("click", () => figure.redo());
  b.del.addEventListener(
    "click",
    withPoint((i) => figure.deletePoint(i)),
  );
  // The figure says "Click where P_i should go" in its live region.
  b.move.addEventListener(
    "click",
    withPoint((i) => figure.beginMoveMode(i)),
  );
  b.triplicate.addEventListener(
    "click",
    withPoint((i) => figure.triplicatePoint(i)),
  );
  b.clamp.addEventListener("click", () => figure.clampEnds());
  b.closedBox.addEventListener("change", () =>
    figure.setClosed(b.closedBox.checked, { record: true }),
  );
  b.fit.textContent = t("view.fit");
  b.fit.addEventListener("click", () => {
    byId("message").textContent = fitByHand(figure);
  });
}

function buttons() {
  return {
    undo: byId<HTMLButtonElement>("undo-button"),
    redo: byId<HTMLButtonElement>("redo-button"),
    del: byId<HTMLButtonElement>("delete-button"),
    move: byId<HTMLButtonElement>("move-button"),
    triplicate: byId<HTMLButtonElement>("triplicate-button"),
    clamp: byId<HTMLButtonElement>("clamp-button"),
    closedBox: byId<HTMLInputElement>("closed-checkbox"),
    fit: byId<HTMLButtonElement>("fit-button"),
  };
}

export function mountToolbar(app: DemoApp): Toolbar {
  const { figure } = app;
  const b = buttons();
  const counts = byId("counts");
  const segmentSelect = byId<HTMLSelectElement>("segment-select");
  listenButtons(app, b);
  segmentSelect.addEventListener("change", () => {
    const v = segmentSelect.value;
    figure.select(v === "" ? null : { kind: "segment", index: Number(v) });
  });

  const refreshSelection = () => {
    const sel = figure.selection;
    segmentSelect.value = sel?.kind === "segment" ? String(sel.index) : "";
  };
  const refreshButtons = () => {
    setDisabled(b.undo, !figure.canUndo);
    setDisabled(b.redo, !figure.canRedo);
    const point = figure.selection?.kind === "point";
    setDisabled(b.del, !point);
    setDisabled(b.move, !point);
    setDisabled(b.triplicate, !point);
    setDisabled(b.clamp, figure.points.length < 2 || figure.closed);
    b.closedBox.checked = figure.closed;
  };
  let listed = "";
  const refreshSegments = () => {
    const key = `${figure.segmentCount}/${t.locale}`; // the "none" entry is in the page's language
    if (listed === key) {
      refreshSelection();
      return;
    }
    listed = key;
    const options = [h("option", { value: "", text: t("demo.segment.none") })];
    for (let k = 0; k < figure.segmentCount; k++)
      options.push(h("option", { value: String(k), text: segmentLabel(k) }));
    segmentSelect.replaceChildren(...options);
    refreshSelection();
  };
  return {
    refresh() {
      counts.textContent = countsText(figure.points.length, figure.segmentCount, figure.closed);
      counts.dataset.segments = String(figure.segmentCount);
      refreshSegments();
      refreshButtons();
    },
    refreshButtons,
    refreshSelection,
  };
}
