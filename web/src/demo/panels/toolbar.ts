/**
 * The editing toolbar above the figure (Undo, Redo, Delete point, Move point…, Triplicate point,
 * Clamp the ends, Closed curve, Fit to view), the counts line under it and the segment chooser of the
 * selection panel.
 * @module
 */
import { segmentLabel } from "../../figure/index.js";
import { t } from "../../i18n/demo-translator.js";
import { subscript } from "../../model/model.js";
import type { DemoApp } from "../app.js";
import { fitByHand } from "../maths/fit.js";
import { byId, h, setDisabled } from "./markup.js";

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

/** Segments the segment menu lists at most. */
export const LISTED_SEGMENTS = 200;

/** The segments [from, to) the menu lists: all, or LISTED_SEGMENTS around the selected one. */
export function segmentWindow(count: number, selected: number): [number, number] {
  if (count <= LISTED_SEGMENTS) return [0, count];
  const from = Math.min(Math.max(0, selected - LISTED_SEGMENTS / 2), count - LISTED_SEGMENTS);
  // Whole windows, so that moving the selection by one rarely rebuilds the menu.
  const step = LISTED_SEGMENTS / 2;
  const start = Math.min(Math.floor(from / step) * step, count - LISTED_SEGMENTS);
  return [start, start + LISTED_SEGMENTS];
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

  let listed = "";
  // The segment menu lists every segment of a figure up to LISTED_SEGMENTS, else the
  // LISTED_SEGMENTS around the selected one (ten thousand options cost a long task each time
  // the menu is built); selecting outside them moves the window.
  const refreshSelection = () => {
    const sel = figure.selection;
    const count = figure.segmentCount;
    const selected = sel?.kind === "segment" ? sel.index : -1;
    const [from, to] = segmentWindow(count, selected);
    const key = `${count}/${t.locale}/${from}`; // the "none" entry is in the page's language
    if (listed !== key) {
      listed = key;
      const options = [h("option", { value: "", text: t("demo.segment.none") })];
      for (let k = from; k < to; k++)
        options.push(h("option", { value: String(k), text: segmentLabel(k) }));
      segmentSelect.replaceChildren(...options);
    }
    segmentSelect.value = selected >= 0 ? String(selected) : "";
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
  return {
    refresh() {
      counts.textContent = countsText(figure.points.length, figure.segmentCount, figure.closed);
      counts.dataset.segments = String(figure.segmentCount);
      refreshSelection();
      refreshButtons();
    },
    refreshButtons,
    refreshSelection,
  };
}
