/**
 * The editing toolbar above the figure (Undo, Redo, Delete point, Move point…, Triplicate point,
 * Clamp the ends, Closed curve), the counts line under it and the segment chooser of the
 * selection panel.
 * @module
 */
import { segmentLabel } from "../figure/index.js";
import { subscript } from "../model.js";
import type { DemoApp } from "./app.js";
import { byId, h, setDisabled } from "./dom.js";
import { t } from "./locale.js";

export interface Toolbar {
  /** After an edit: counts, segment chooser and buttons. */
  refresh(): void;
  /** After a selection or history change: which buttons apply. */
  refreshButtons(): void;
  /** After a selection change: the segment chooser shows the selected segment. */
  refreshSelection(): void;
}

export function mountToolbar(app: DemoApp): Toolbar {
  const { figure } = app;
  const undo = byId<HTMLButtonElement>("undo-button");
  const redo = byId<HTMLButtonElement>("redo-button");
  const del = byId<HTMLButtonElement>("delete-button");
  const move = byId<HTMLButtonElement>("move-button");
  const triplicate = byId<HTMLButtonElement>("triplicate-button");
  const clamp = byId<HTMLButtonElement>("clamp-button");
  const closedBox = byId<HTMLInputElement>("closed-checkbox");
  const counts = byId("counts");
  const segmentSelect = byId<HTMLSelectElement>("segment-select");

  const selectedPoint = (): number | undefined => {
    const sel = figure.selection;
    return sel?.kind === "point" ? sel.index : undefined;
  };
  const withPoint = (action: (i: number) => void) => () => {
    const i = selectedPoint();
    if (i !== undefined) action(i);
  };
  undo.addEventListener("click", () => figure.undo());
  redo.addEventListener("click", () => figure.redo());
  del.addEventListener(
    "click",
    withPoint((i) => figure.deletePoint(i)),
  );
  // The figure says "Click where P_i should go" in its live region.
  move.addEventListener(
    "click",
    withPoint((i) => figure.beginMoveMode(i)),
  );
  triplicate.addEventListener(
    "click",
    withPoint((i) => figure.triplicatePoint(i)),
  );
  clamp.addEventListener("click", () => figure.clampEnds());
  closedBox.addEventListener("change", () => figure.setClosed(closedBox.checked, { record: true }));
  segmentSelect.addEventListener("change", () => {
    const v = segmentSelect.value;
    figure.select(v === "" ? null : { kind: "segment", index: Number(v) });
  });

  const refreshSelection = () => {
    const sel = figure.selection;
    segmentSelect.value = sel?.kind === "segment" ? String(sel.index) : "";
  };
  const refreshButtons = () => {
    setDisabled(undo, !figure.canUndo);
    setDisabled(redo, !figure.canRedo);
    const point = figure.selection?.kind === "point";
    setDisabled(del, !point);
    setDisabled(move, !point);
    setDisabled(triplicate, !point);
    setDisabled(clamp, figure.points.length < 2 || figure.closed);
    closedBox.checked = figure.closed;
  };
  const refreshCounts = () => {
    const n = figure.points.length;
    const segs = figure.segmentCount;
    const range = segs > 0 ? ` (Q${subscript(3)}…Q${subscript(segs + 2)})` : "";
    const parts = [
      `${t.plural("count.points", n)}${n > 0 ? ` (m = ${n - 1})` : ""}`,
      `${t.plural("count.segments", segs)}${range}`,
    ];
    if (figure.closed) parts.push(t("demo.counts.closed"));
    counts.textContent = parts.join(" · ");
    counts.dataset.segments = String(segs);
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
      refreshCounts();
      refreshSegments();
      refreshButtons();
    },
    refreshButtons,
    refreshSelection,
  };
}
