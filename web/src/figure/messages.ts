/**
 * The figure's message area, a live region under the canvas (never over the figure's content):
 * transient messages fade after 5 s (errors after 10 s) and then give way to the sticky message,
 * if any; a lasting one (a prompt such as move mode's) stays until it is replaced or ended,
 * because it describes a state that lasts. The region is only written when its text or kind
 * changes, so that screen readers do not hear a message twice.
 * @module
 */

/** Info messages disappear after this many ms (errors after twice as long). */
const MESSAGE_MS = 5000;

export type MessageKind = "info" | "error";

export class MessageArea {
  readonly element: HTMLElement;
  #timer: ReturnType<typeof setTimeout> | undefined;
  /** A transient message shows (fading on #timer, or lasting without one). */
  #transient = false;
  /** The sticky message, shown whenever no transient one is. */
  #sticky: { text: string; kind: MessageKind } | undefined;

  constructor(element: HTMLElement) {
    this.element = element;
  }

  /** See `Figure.showMessage`. `lasting`: a transient message that does not fade (a prompt). */
  show(text: string, kind: MessageKind, sticky: boolean, lasting = false): void {
    const k: MessageKind = kind === "error" ? "error" : "info";
    if (sticky) {
      this.#sticky = text ? { text, kind: k } : undefined;
      // A new sticky message shows at once; clearing it leaves a transient message showing.
      if (!text && this.#transient) return;
      this.#stopTimer();
      this.#write(text, k);
      return;
    }
    this.#stopTimer();
    if (!text) {
      this.#showSticky();
      return;
    }
    this.#write(text, k);
    this.#transient = true;
    if (lasting) return;
    this.#timer = setTimeout(
      () => {
        this.#timer = undefined;
        this.#showSticky();
      },
      k === "error" ? 2 * MESSAGE_MS : MESSAGE_MS,
    );
  }

  /**
   * The figure changed: a fading message (said about the figure as it was) ends, unless it is
   * `keep`; a lasting prompt stays (its mode still holds).
   */
  withdrawFading(keep = ""): void {
    if (this.#timer === undefined || this.element.textContent === keep) return;
    this.show("", "info", false);
  }

  /** Ends the transient message if it is `text` (it no longer describes the figure). */
  withdraw(text: string): void {
    if (this.#transient && this.element.textContent === text) this.show("", "info", false);
  }

  /** Clears the sticky message and any transient one. */
  clear(): void {
    this.#stopTimer();
    this.#sticky = undefined;
    this.#write("", "info");
  }

  /** What is shown now, or null. */
  get current(): { text: string; kind: MessageKind; sticky: boolean } | null {
    const text = this.element.textContent ?? "";
    if (!text) return null;
    const kind = this.element.dataset.kind === "error" ? "error" : "info";
    const sticky = !this.#transient && this.#sticky !== undefined && this.#sticky.text === text;
    return { text, kind, sticky };
  }

  /** Stops the fade timer (the figure is going away). */
  destroy(): void {
    this.#stopTimer();
  }

  #showSticky(): void {
    this.#transient = false;
    this.#write(this.#sticky?.text ?? "", this.#sticky?.kind ?? "info");
  }

  #stopTimer(): void {
    clearTimeout(this.#timer);
    this.#timer = undefined;
    this.#transient = false;
  }

  #write(text: string, kind: MessageKind): void {
    if (this.element.textContent === text && this.element.dataset.kind === kind) return;
    this.element.textContent = text;
    this.element.dataset.kind = kind;
  }
}
