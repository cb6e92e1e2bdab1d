/**
 * The figure has one overlay (`Figure.setOverlay`); several panels draw on it (the affine
 * preview, the notes' loop, the derivation's shifted segment, the knot weights). Each gets a
 * channel; the figure shows every channel's paths, in the order the channels were made.
 * @module
 */
import type { Figure, OverlayPath } from "../../figure/index.js";

/** What one panel draws on the figure. */
export interface OverlayChannel {
  /** Replaces this channel's paths (null or [] removes them). */
  set(paths: OverlayPath[] | null): void;
}

export class Overlays {
  readonly #figure: Pick<Figure, "setOverlay">;
  readonly #channels = new Map<string, OverlayPath[]>();

  constructor(figure: Pick<Figure, "setOverlay">) {
    this.#figure = figure;
  }

  /** Empties every channel (a general curve, #9: the uniform panels' drawings do not apply). */
  clear(): void {
    for (const name of this.#channels.keys()) this.#channels.set(name, []);
    this.#figure.setOverlay(null);
  }

  /** The channel named `name` (made on first use). */
  channel(name: string): OverlayChannel {
    if (!this.#channels.has(name)) this.#channels.set(name, []);
    return {
      set: (paths) => {
        this.#channels.set(name, paths ?? []);
        const all = [...this.#channels.values()].flat();
        this.#figure.setOverlay(all.length > 0 ? all : null);
      },
    };
  }
}
