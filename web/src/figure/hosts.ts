/**
 * What the parts of a figure get from above them, as narrow interfaces rather than the whole
 * `Figure` (figure.ts builds the parts, so they cannot import it without a cycle): the checked
 * options ({@link FigureConfig}), the figure's members the parts call back
 * ({@link FigureCallbacks}) and what the input reads and does ({@link InteractionHost}).
 * Types only; a file of its own because `types.ts` is imported by the parts named here.
 * @module
 */
import type { Locale, Translator } from "../i18n/index.js";
import type { Layers, SampleMethod, WorldPoint } from "../model/model.js";
import type { DisplayState } from "./display.js";
import type { PointDocument } from "./document.js";
import type { EditLimits } from "./edit-limits.js";
import type { ExportOptions } from "./export.js";
import type { PointHandles } from "./handles.js";
import type { SplineSettings } from "./spline.js";
import type { Selection } from "./types.js";
import type { Viewport } from "./viewport.js";

/** A figure's options, checked (see `FigureOptions`). */
export interface FigureConfig {
  width: number;
  height: number;
  label: string;
  readOnly: boolean;
  /** The language of the figure's text. */
  locale: Locale;
  points: WorldPoint[];
  closed: boolean;
  layers?: Partial<Layers>;
  sampleStep?: number;
  sampleMethod?: SampleMethod;
  spline?: SplineSettings;
  limits: EditLimits;
}

/** The members of the `Figure` (its public API) that user input calls. */
export interface FigureActions {
  readonly readOnly: boolean;
  select(sel: Selection): void;
  appendPoint(p: WorldPoint): void;
  insertPoint(index: number, p: WorldPoint): void;
  movePoint(i: number, p: WorldPoint): void;
  deletePoint(i: number): void;
  undo(): boolean;
  redo(): boolean;
  /** See `Figure.showMessage`. */
  showMessage(text: string, kind?: "info" | "error"): void;
}

/** The members of the `Figure` its parts call back: user input's, events, theme, export. */
export interface FigureCallbacks extends FigureActions {
  /** Fires one of the figure's events (the figure is the `EventTarget`). */
  dispatchEvent(event: Event): boolean;
  /** See `Figure.refreshTheme`. */
  refreshTheme(): void;
  /** See `Figure.toSVG`. */
  toSVG(options?: ExportOptions): string;
}

/** What the interaction reads from and does to its figure: its public API and some parts. */
export interface InteractionHost {
  readonly figure: FigureActions;
  readonly root: HTMLElement;
  readonly canvas: HTMLCanvasElement;
  readonly handleLayer: HTMLElement;
  readonly handles: PointHandles;
  readonly doc: PointDocument;
  readonly display: DisplayState;
  /** The figure's strings. */
  readonly t: Translator;
  readonly view: { readonly viewport: Viewport; requestRedraw(): void };
  /** Selects because of user input and says what the selection shows. */
  userSelect(sel: Selection): void;
  /** Shows a message that lasts until it is replaced or ended. */
  prompt(text: string): void;
  reportError(e: unknown): void;
  /** P_i is being moved (big figures redraw only what it touches), and when it no longer is. */
  heat(i: number): void;
  cool(): void;
}
