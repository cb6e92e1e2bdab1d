/**
 * The figure's message area, a live region: transient messages fade after 5 s (errors after
 * 10 s) and then give way to the sticky message, if any. The region is only written when its
 * text or kind changes, so that screen readers do not hear a message twice.
 * @module
 */

/** Info messages disappear after this many ms (errors after twice as long). */
const MESSAGE_MS = 5000;

export type MessageKind = "info" | "error";

export class MessageArea {
  readonly element: HTMLElement;
  #timer: ReturnType<typeof setTimeout> | undefined;
  /** The sticky message, shown whenever no transient one is. */
  #sticky: { text: string; kind: MessageKind } | undefined;

  constructor(element: HTMLElement) {
    this.element = element;
  }

  /** See `Figure.showMessage`. */
  show(text: string, kind: MessageKind, sticky: boolean): void {
    const k: MessageKind = kind === "error" ? "error" : "info";
    if (sticky) {
      this.#sticky = text ? { text, kind: k } : undefined;
      // A new sticky message shows at once; clearing it leaves a transient message showing.
      if (!text && this.#timer !== undefined) return;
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
    this.#timer = setTimeout(
      () => {
        this.#timer = undefined;
        this.#showSticky();
      },
      k === "error" ? 2 * MESSAGE_MS : MESSAGE_MS,
    );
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
    const sticky =
      this.#timer === undefined && this.#sticky !== undefined && this.#sticky.text === text;
    return { text, kind, sticky };
  }

  /** Stops the fade timer (the figure is going away). */
  destroy(): void {
    this.#stopTimer();
  }

  #showSticky(): void {
    this.#write(this.#sticky?.text ?? "", this.#sticky?.kind ?? "info");
  }

  #stopTimer(): void {
    clearTimeout(this.#timer);
    this.#timer = undefined;
  }

  #write(text: string, kind: MessageKind): void {
    if (this.element.textContent === text && this.element.dataset.kind === kind) return;
    this.element.textContent = text;
    this.element.dataset.kind = kind;
  }
}
