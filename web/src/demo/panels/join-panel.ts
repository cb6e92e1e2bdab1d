/**
 * C² continuity in numbers: when the cursor u sits on a knot, or the selected segment starts at
 * one, the selection panel lists Q, Q′, Q″ of the two segments that meet there (equal) and the
 * jump of Q‴ (from `curve.joinDerivatives`). Names follow the notes: the join at u = j, where
 * segment j − 1 (Q_{j+2}) meets segment j (Q_{j+3}), is the knot t_{j+3}.
 * @module
 */

import { knotLabel, segmentLabel } from "../../figure/index.js";
import { t } from "../../i18n/demo-translator.js";
import type { BSplineCurve, JoinDerivatives, Vec2 } from "../../index.js";
import { subscript } from "../../model/model.js";
import { fmtSmall, h } from "./markup.js";

/** How close u must be to an integer to count as "at the knot". */
const KNOT_EPSILON = 1e-9;

/**
 * The join to show: the knot under the cursor u if there is one, else the start of the selected
 * segment; undefined when neither is a join (an open curve's ends u = 0 and u = segmentCount
 * are not joins, a closed curve's u = segmentCount is join 0).
 */
export function joinToShow(
  segmentCount: number,
  closed: boolean,
  u: number,
  selection: { kind: "point" | "segment"; index: number } | null,
): number | undefined {
  const isJoin = (j: number) => (closed ? j >= 0 && j < segmentCount : j >= 1 && j < segmentCount);
  const nearest = Math.round(u);
  if (Math.abs(u - nearest) <= KNOT_EPSILON) {
    const j = closed && nearest === segmentCount ? 0 : nearest;
    if (isJoin(j)) return j;
  }
  if (selection?.kind === "segment" && isJoin(selection.index)) return selection.index;
  return undefined;
}

const pair = (v: Vec2, digits = 2) => t.pair(v[0], v[1], digits);
const maxDiff = (a: Vec2, b: Vec2) => Math.max(Math.abs(a[0] - b[0]), Math.abs(a[1] - b[1]));

/** The panel's text for one join: a summary sentence and the closed form / verdict. */
export function describeJoin(
  d: JoinDerivatives,
  pointCount: number,
  closed: boolean,
): { summary: string; detail: string } {
  const { left, right } = d;
  const knot = knotLabel(d.join);
  const summary = t("demo.join.summary", {
    knot,
    u: d.join,
    left: segmentLabel(left.segment),
    right: segmentLabel(right.segment),
    d1l: pair(left.d1),
    d1r: pair(right.d1),
    d2l: pair(left.d2),
    d2r: pair(right.d2),
    jump: pair(d.thirdDerivativeJump),
    d3l: pair(left.d3),
    d3r: pair(right.d3),
  });
  const p = (i: number) => `P${subscript((((d.join + i) % pointCount) + pointCount) % pointCount)}`;
  const difference = Math.max(
    maxDiff(left.point, right.point),
    maxDiff(left.d1, right.d1),
    maxDiff(left.d2, right.d2),
  );
  const detail = t(closed ? "demo.join.detail.closed" : "demo.join.detail", {
    q: pair(right.point, 1),
    difference: fmtSmall(difference),
    formula: `${p(-1)} − 4${p(0)} + 6${p(1)} − 4${p(2)} + ${p(3)}`,
  });
  return { summary, detail };
}

/** Fills `host` with the join at the cursor or the selected segment's start, or empties it. */
export function renderJoinPanel(
  host: HTMLElement,
  curve: BSplineCurve | undefined,
  u: number,
  selection: { kind: "point" | "segment"; index: number } | null,
): void {
  const j = curve ? joinToShow(curve.segmentCount, curve.closed, u, selection) : undefined;
  if (!curve || j === undefined) {
    host.replaceChildren();
    host.hidden = true;
    return;
  }
  const { summary, detail } = describeJoin(
    curve.joinDerivatives(j),
    curve.pointCount,
    curve.closed,
  );
  host.hidden = false;
  host.dataset.join = String(j);
  // Called on every animation frame: touch the DOM only when the text changes.
  if (host.textContent === summary + detail) return;
  host.replaceChildren(
    h("p", { class: "join-summary", text: summary }),
    h("p", { class: "eq-caption", text: detail }),
  );
}
