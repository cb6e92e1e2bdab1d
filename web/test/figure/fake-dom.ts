/**
 * Just enough of a DOM to construct a `Figure` in Node (no jsdom): elements with attributes,
 * dataset, style, children and event listeners; canvases whose 2D context is a RecordingContext
 * (with the `setTransform` the figure calls). A document without a `defaultView`, so the figure
 * uses its light theme and observes nothing.
 */
import { RecordingContext } from "../../src/figure/recording-context.js";

/** A canvas 2D context for the figure: records drawing calls since the last `clear()`. */
export class FakeCanvasContext extends RecordingContext {
  setTransform(): void {}
  /** Forgets the recorded calls (e.g. before a redraw you want to inspect). */
  clear(): void {
    this.calls.length = 0;
  }
}

export class FakeElement extends EventTarget {
  readonly tagName: string;
  readonly ownerDocument: FakeDocument;
  readonly children: FakeElement[] = [];
  readonly dataset: Record<string, string> = {};
  readonly style: Record<string, string> = {};
  readonly #attributes = new Map<string, string>();
  parent: FakeElement | undefined;
  className = "";
  id = "";
  type = "";
  tabIndex = 0;
  textContent: string | null = "";
  width = 300;
  height = 150;
  clientWidth: number;
  #context: FakeCanvasContext | undefined;

  constructor(doc: FakeDocument, tagName: string, clientWidth = 0) {
    super();
    this.ownerDocument = doc;
    this.tagName = tagName.toUpperCase();
    this.clientWidth = clientWidth;
  }
  setAttribute(name: string, value: string): void {
    this.#attributes.set(name, String(value));
  }
  getAttribute(name: string): string | null {
    return this.#attributes.get(name) ?? null;
  }
  appendChild(child: FakeElement): FakeElement {
    this.append(child);
    return child;
  }
  append(...children: FakeElement[]): void {
    for (const c of children) {
      c.parent = this;
      this.children.push(c);
    }
  }
  remove(): void {
    const p = this.parent;
    if (!p) return;
    p.children.splice(p.children.indexOf(this), 1);
    this.parent = undefined;
  }
  get classList() {
    return { contains: (c: string) => this.className.split(/\s+/).includes(c) };
  }
  closest(selector: string): FakeElement | null {
    const cls = selector.replace(/^\./, "");
    for (let e: FakeElement | undefined = this; e; e = e.parent)
      if (e.classList.contains(cls)) return e;
    return null;
  }
  getRootNode(): FakeDocument {
    return this.ownerDocument;
  }
  focus(): void {
    this.ownerDocument.activeElement = this;
  }
  getBoundingClientRect() {
    return { left: 0, top: 0, width: this.clientWidth, height: 0 };
  }
  getContext(kind: string): FakeCanvasContext | null {
    if (kind !== "2d" || this.tagName !== "CANVAS") return null;
    this.#context ??= new FakeCanvasContext();
    return this.#context;
  }
  /** Descendants (depth first) whose class list contains `cls`. */
  find(cls: string): FakeElement | undefined {
    for (const c of this.children) {
      if (c.classList.contains(cls)) return c;
      const inner = c.find(cls);
      if (inner) return inner;
    }
    return undefined;
  }
}

export class FakeDocument {
  readonly defaultView = null;
  activeElement: FakeElement | null = null;
  createElement(tag: string): FakeElement {
    return new FakeElement(this, tag);
  }
}

/** A host element `width` CSS px wide (the figure lays out to it). */
export function fakeHost(width = 640): HTMLElement {
  const doc = new FakeDocument();
  return new FakeElement(doc, "div", width) as unknown as HTMLElement;
}
