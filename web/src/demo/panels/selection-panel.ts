/**
 * The selection panel: the live matrix equation of the selected segment (or the segments a
 * selected point shapes), and Q, Q′, Q″, Q‴ on both sides of the knot at the cursor or at the
 * selected segment's start.
 * @module
 */
import type { DemoApp } from "../app.js";
import { renderJoinPanel } from "./join-panel.js";
import { byId } from "./markup.js";
import { renderSelectionPanel } from "./matrix-panel.js";

export interface SelectionPanel {
  /** After an edit or a selection change. */
  refresh(): void;
  /** After u changed: the knot shown. */
  refreshJoin(): void;
}

export function mountSelectionPanel(app: DemoApp): SelectionPanel {
  const { figure, player } = app;
  const selectionBody = byId("selection-body");
  const joinBody = byId("join-body");
  const refreshJoin = () => {
    const curve = figure.curve;
    const u = curve ? Math.min(player.u, curve.segmentCount) : 0;
    renderJoinPanel(joinBody, curve, u, figure.selection);
  };
  return {
    refresh() {
      renderSelectionPanel(selectionBody, figure.curve, figure.points, figure.selection);
      refreshJoin();
    },
    refreshJoin,
  };
}
