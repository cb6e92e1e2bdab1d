/**
 * What `<bspline-demo>` shows below its figure: the Play/Pause button, the slider for u with its
 * readout, and the blending-function panel; and the animation of u, by the same {@link Player} as
 * the demo page. The reader's Play/Pause choice wins over `autoplay`; nothing plays while the
 * figure is off screen, not ready, without segments or (for autoplay) under reduced motion.
 * @module
 */

import { element } from "../figure/csp-dom.js";
import { type Figure, readTheme } from "../figure/index.js";
import { type Translator, translator } from "../i18n/index.js";
import { subscript } from "../model/model.js";
import { browserScheduler, Player } from "../model/player.js";
import { BlendingPanel, type PanelTheme } from "./blending.js";

/** What the controls need to know about their element. */
export interface ControlsHost {
  /** The figure, once there is one. */
  figure(): Figure | undefined;
  /** The element (for the theme before there is a figure). */
  readonly element: HTMLElement;
}

/** What the controls show (from the element's attributes and state). */
export interface ControlsState {
  controls: boolean;
  autoplay: boolean;
  blending: boolean;
  speed: number;
  /** The core is loaded and the figure drawn. */
  ready: boolean;
  /** The figure is near the viewport. */
  visible: boolean;
  segments: number;
}

const part = <K extends keyof HTMLElementTagNameMap>(tag: K, className: string, name?: string) =>
  element(document, tag, className, name);

const reducedMotion = (): boolean =>
  typeof matchMedia === "function" &&
  (matchMedia("(prefers-reduced-motion: reduce)")?.matches ?? false);

export class ElementControls {
  /** The row under the figure (controls and blending panel). */
  readonly below = part("div", "below");
  readonly #host: ControlsHost;
  readonly #controls = part("div", "controls", "controls");
  readonly #play = part("button", "play");
  readonly #slider = part("input", "parameter");
  readonly #readout = part("output", "readout");
  readonly #blendingCanvas = part("canvas", "blending", "blending");
  readonly #player: Player;
  #panel: BlendingPanel | undefined;
  #state: ControlsState | undefined;
  /** The reader's choice (play/pause button); `undefined` until they choose. */
  #wantsPlay: boolean | undefined;
  /** Listeners outside the element (media queries), removed by {@link destroyPanel}. */
  #listeners = new AbortController();
  #t: Translator = translator("en");

  constructor(host: ControlsHost) {
    this.#host = host;
    this.#player = new Player({
      scheduler: browserScheduler,
      onChange: (u) => {
        this.#host.figure()?.setParameter(u);
        this.#show();
      },
    });
    this.#controls.hidden = true;
    this.#play.type = "button";
    this.#play.setAttribute("aria-pressed", "false");
    this.#play.addEventListener("click", () => {
      this.#wantsPlay = !this.#wants();
      this.#updatePlayback();
    });
    const slider = this.#slider;
    slider.type = "range";
    slider.min = "0";
    slider.max = "1";
    slider.step = "0.01";
    slider.value = "0";
    slider.addEventListener("input", () => {
      this.#wantsPlay = false;
      this.#updatePlayback();
      this.#player.set(Number(slider.value));
    });
    this.#readout.setAttribute("aria-live", "off");
    this.#controls.append(this.#play, slider, this.#readout);
    this.#blendingCanvas.hidden = true;
    this.below.append(this.#controls, this.#blendingCanvas);
    this.locale = this.#t;
  }

  /** The language of the controls' names and numbers. */
  set locale(t: Translator) {
    this.#t = t;
    this.#slider.setAttribute("aria-label", t("element.parameter"));
    if (this.#panel) this.#panel.t = t;
    this.#updatePlayback();
    this.#show();
  }

  /** The current parameter u ∈ [0, segments]. */
  get u(): number {
    return this.#player.u;
  }
  /** Moves u (clamped to the segments), on the figure too. */
  setU(u: number): void {
    this.#player.set(u);
  }

  /** Shows, hides and ranges the controls for `state`, and starts or stops the animation. */
  update(state: ControlsState): void {
    this.#state = state;
    this.#controls.hidden = !(state.controls || state.autoplay || state.blending);
    this.#blendingCanvas.hidden = !state.blending;
    this.#play.disabled = !state.ready;
    this.#slider.disabled = !state.ready;
    this.#slider.max = String(Math.max(state.segments, 0.01));
    this.#player.speed = state.speed;
    this.#player.setDomain(state.segments);
    if (state.ready && state.blending && !this.#panel) this.#createPanel();
    this.#show();
    this.#updatePlayback();
  }

  /** Re-reads the panel's colours and draws it at once (before and after printing). */
  drawNow(): void {
    if (!this.#panel) return;
    this.#panel.theme = this.#panelTheme();
    this.#panel.draw();
  }

  /** Stops the animation until the next {@link update} (the element left the page, maybe for a move). */
  pause(): void {
    this.#player.pause();
  }

  /** Stops the animation and frees the panel (the element left the page). */
  destroyPanel(): void {
    this.#player.pause();
    this.#panel?.destroy();
    this.#panel = undefined;
    this.#listeners.abort();
    this.#listeners = new AbortController();
  }

  #createPanel(): void {
    this.#panel = new BlendingPanel(this.#blendingCanvas, this.#panelTheme(), this.#t);
    // Follow a switch between light and dark (the figure re-reads its own theme).
    matchMedia("(prefers-color-scheme: dark)")?.addEventListener(
      "change",
      () => {
        requestAnimationFrame(() => {
          if (this.#panel) this.#panel.theme = this.#panelTheme();
        });
      },
      { signal: this.#listeners.signal },
    );
  }

  #wants(): boolean {
    return this.#wantsPlay ?? Boolean(this.#state?.autoplay && !reducedMotion());
  }

  #updatePlayback(): void {
    const wants = this.#wants();
    this.#play.textContent = this.#t(wants ? "element.pause" : "element.play");
    this.#play.setAttribute("aria-pressed", String(wants));
    const s = this.#state;
    if (wants && s?.ready && s.visible && s.segments > 0) this.#player.play();
    else this.#player.pause();
  }

  /** The slider, the readout "u = 1.25 · Q₄, t = 0.25" and the panel's cursor at u. */
  #show(): void {
    const u = this.#player.u;
    const segments = this.#state?.segments ?? 0;
    const figure = this.#host.figure();
    this.#slider.value = String(u);
    if (segments === 0 || !this.#state?.ready || !figure) {
      this.#readout.textContent = "";
      this.#slider.removeAttribute("aria-valuetext");
      return;
    }
    const k = Math.min(Math.floor(u), segments - 1);
    const t = u - k;
    const { num } = this.#t;
    const where = { u: num(u, 2), segment: `Q${subscript(k + 3)}`, t: num(t, 2) };
    this.#readout.textContent = this.#t("element.readout", where);
    this.#slider.setAttribute("aria-valuetext", this.#t("element.parameterValue", where));
    if (this.#panel && !this.#blendingCanvas.hidden) {
      const w = figure.curve?.weightsAt(u);
      this.#panel.update({ t: w ? w.t : t, indices: w ? w.indices : null });
    }
  }

  #panelTheme(): PanelTheme {
    const source = this.#host.figure()?.root ?? this.#host.element;
    // On paper: the light colours, whatever the screen's scheme.
    const dark =
      typeof matchMedia === "function" &&
      (matchMedia("(prefers-color-scheme: dark)")?.matches ?? false) &&
      !matchMedia("print")?.matches;
    const theme = readTheme(getComputedStyle(source), dark);
    const p = theme.palette;
    return {
      text: theme.text,
      axis: theme.polygon,
      font: theme.font,
      colours: [p[0 % p.length], p[1 % p.length], p[2 % p.length], p[3 % p.length]],
    };
  }
}
