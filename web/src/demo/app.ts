/**
 * What the demo's panels share: the figure, the parameter player, the open lesson and the
 * refreshes that every panel may trigger. Built by main.ts, handed to each panel's `mount`.
 * @module
 */
import type { Figure } from "../figure/index.js";
import type { Player } from "../model/player.js";

export interface DemoApp {
  readonly figure: Figure;
  readonly player: Player;
  /** The open lesson (an index into LESSONS), or undefined: "Your figure". */
  lesson: number | undefined;
  /** Saves points and settings to storage and the link (debounced). */
  save(): void;
  /** Writes the share link now and returns it. */
  shareLink(): string;
  /** Redraws every panel that depends on the points (after an edit or a lesson). */
  refreshAll(): void;
  /** Redraws what depends on u (readout, weights, blending plots, join). */
  showParameter(): void;
  /**
   * A lesson was opened (or came back with undo): every panel drops what it showed on the figure
   * for the figure before (the shifted d, the knot's weights, the notes' loop, an affine preview).
   */
  lessonOpened(): void;
  /** Sets the layer check boxes and the sampling controls from the figure. */
  syncControls(): void;
  /** Redraws what depends on the sample step δ and the method (plotting panels). */
  refreshSampling(): void;
  /**
   * Reports something the reader did outside the figure's edits (a panel's button, say
   * "d-pinned"), for the exercises that check it.
   */
  activity(name: string): void;
}
