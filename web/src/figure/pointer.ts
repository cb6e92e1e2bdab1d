/**
 * Pointer input of a figure: one code path for mouse, pen and touch (Pointer Events). A press on
 * a point drags it (one undo step at the end), a click selects, inserts on the polygon, or adds a
 * point at the nearer end (edits.newPointIndex); the current point Q(u) can be dragged along the
 * curve; in move mode (interaction.ts) the next click moves the point there. Hover feedback for
 * the renderer.
 * @module
 */
import type { BSplineCurve } from "../curve/bspline-curve.js";
import { screenPoint, type WorldPoint } from "../model/model.js";
import { newPointIndex } from "./edits.js";
import { type Hit, hitRadiusFor, hitTest, nearestCurveSegment } from "./hit-test.js";
import type { InteractionHost } from "./hosts.js";
import type { Hover } from "./render.js";
import { spanGeometry } from "./spans.js";

/** Curve samples per segment used for hit testing the curve. */
const HIT_SAMPLES_PER_SEGMENT = 24;
/** A press that moves less than this (CSS px) is a click, not a drag. */
const CLICK_SLOP = 6;
/** Focus moved because of a pointer press: no focus ring (where the browser supports the option). */
const POINTER_FOCUS = { preventScroll: true, focusVisible: false } as FocusOptions;

/** The move mode as the pointer sees it (interaction.ts keeps it). */
export interface MoveMode {
  /** The point the next click moves, if any. */
  readonly movingPoint: number | undefined;
  cancelMoveMode(): void;
}

interface Drag {
  pointerId: number;
  index: number;
  offset: WorldPoint;
  start: { x: number; y: number };
  moved: boolean;
  element: Element;
}

interface Press {
  pointerId: number;
  start: { x: number; y: number };
  pointerType: string;
}

function capture(el: Element, pointerId: number): void {
  try {
    el.setPointerCapture(pointerId);
  } catch {
    // capture is best effort (e.g. synthetic events)
  }
}

export class PointerInput {
  readonly #host: InteractionHost;
  readonly #mode: MoveMode;
  #drag: Drag | undefined;
  #parameterDrag: number | undefined;
  #press: Press | undefined;
  /**
   * The handle a drag that moved its point just ended on: the click the browser sends it after
   * the release is the end of the drag, not a click that selects the point (which would drop a
   * selected segment and its hull). Cleared by that click or the next press.
   */
  #draggedHandle: EventTarget | undefined;
  #hover: Hover = null;
  #hitSamples: Float64Array | undefined;

  constructor(host: InteractionHost, mode: MoveMode) {
    this.#host = host;
    this.#mode = mode;
  }

  /** Transient pointer feedback for the renderer. */
  get hover(): Hover {
    return this.#hover;
  }
  /** Whether a point is being dragged. */
  get dragging(): boolean {
    return this.#drag !== undefined;
  }

  /** Forgets the hit-test samples (the curve changed). */
  invalidate(): void {
    this.#hitSamples = undefined;
  }

  /** The figure became read-only: no drag, no insertion hover. */
  lock(): void {
    this.#drag = undefined;
    if (this.#hover?.kind === "insert") this.#setHover(null);
  }

  /** Adds the pointer listeners (and the handles' click), removed when `signal` aborts. */
  listen(signal: AbortSignal): void {
    const { canvas, handleLayer, handles, doc } = this.#host;
    const on = <K extends keyof HTMLElementEventMap>(
      el: HTMLElement,
      type: K,
      fn: (e: HTMLElementEventMap[K]) => void,
    ) => el.addEventListener(type, fn, { signal });
    on(handleLayer, "click", (e) => {
      const dragged = this.#draggedHandle;
      this.#draggedHandle = undefined;
      if (dragged !== undefined && e.target === dragged) return;
      const i = handles.indexOf(e.target);
      if (i === undefined) return;
      if (this.#mode.movingPoint !== undefined) this.#canvasClick({ ...doc.points[i] }, "mouse");
      else this.#host.userSelect({ kind: "point", index: i });
    });
    on(handleLayer, "pointerdown", (e) => this.#onHandlePointerDown(e));
    for (const el of [handleLayer, canvas]) {
      on(el, "pointermove", (e) => this.#onPointerMove(e));
      on(el, "pointerup", (e) => this.#onPointerUp(e));
      on(el, "pointercancel", (e) => this.#onPointerCancel(e));
      on(el, "lostpointercapture", (e) => this.#onPointerCancel(e));
    }
    on(canvas, "pointerdown", (e) => this.#onCanvasPointerDown(e));
    on(canvas, "pointerleave", () => {
      if (!this.#drag) this.#setHover(null);
    });
  }

  /** Pointer position in CSS px of the canvas (robust to CSS scaling of the canvas). */
  #worldOf(e: PointerEvent): WorldPoint {
    const { canvas } = this.#host;
    const { viewport } = this.#host.view;
    const r = canvas.getBoundingClientRect();
    const fx = r.width > 0 ? viewport.cssWidth / r.width : 1;
    const fy = r.height > 0 ? viewport.cssHeight / r.height : 1;
    return viewport.toWorld(screenPoint((e.clientX - r.left) * fx, (e.clientY - r.top) * fy));
  }

  /** The curve's hit-test samples (cached until the curve changes). */
  #samples(curve: BSplineCurve | undefined): Float64Array | undefined {
    if (curve && !this.#hitSamples) {
      try {
        this.#hitSamples = curve.sample(HIT_SAMPLES_PER_SEGMENT);
      } catch {
        this.#hitSamples = undefined;
      }
    }
    return this.#hitSamples;
  }

  #hitAt(p: WorldPoint, pointerType: string): Hit {
    const { doc, view } = this.#host;
    return hitTest(
      {
        points: doc.points,
        closed: doc.closed,
        samples: this.#samples(doc.curve),
        samplesPerSegment: HIT_SAMPLES_PER_SEGMENT,
      },
      p,
      view.viewport.lengthToWorld(hitRadiusFor(pointerType)),
    );
  }

  #isPrimary(e: PointerEvent): boolean {
    return e.isPrimary !== false && (e.pointerType !== "mouse" || e.button === 0);
  }

  #startDrag(e: PointerEvent, index: number, element: Element): void {
    const w = this.#worldOf(e);
    const p = this.#host.doc.points[index];
    this.#drag = {
      pointerId: e.pointerId,
      index,
      offset: { x: p.x - w.x, y: p.y - w.y },
      start: { x: e.clientX, y: e.clientY },
      moved: false,
      element,
    };
    capture(element, e.pointerId);
  }

  #onHandlePointerDown(e: PointerEvent): void {
    this.#draggedHandle = undefined;
    const { handles } = this.#host;
    const i = handles.indexOf(e.target);
    if (i === undefined || !this.#isPrimary(e) || this.#drag) return;
    if (this.#mode.movingPoint !== undefined) return; // the click completes the move mode
    e.preventDefault(); // no text selection / compat mouse events; focus is set by hand
    const handle = handles.handleFor(i) as HTMLButtonElement;
    handle.focus(POINTER_FOCUS);
    if (this.#host.figure.readOnly) return; // the click selects
    this.#startDrag(e, i, handle);
  }

  #onCanvasPointerDown(e: PointerEvent): void {
    if (!this.#isPrimary(e) || this.#drag) return;
    e.preventDefault();
    const { handles, canvas, root } = this.#host;
    const { readOnly } = this.#host.figure;
    const w = this.#worldOf(e);
    const hit: Hit =
      this.#mode.movingPoint === undefined ? this.#hitAt(w, e.pointerType) : { kind: "empty" };
    if (hit.kind === "point" && !readOnly) {
      handles.handleFor(hit.index)?.focus(POINTER_FOCUS);
      this.#startDrag(e, hit.index, canvas);
      return;
    }
    root.focus(POINTER_FOCUS);
    if (this.#mode.movingPoint === undefined && this.#nearCurrentPoint(w, e.pointerType)) {
      this.#parameterDrag = e.pointerId; // drag Q(u) along the curve
      capture(canvas, e.pointerId);
      return;
    }
    this.#press = {
      pointerId: e.pointerId,
      start: { x: e.clientX, y: e.clientY },
      pointerType: e.pointerType,
    };
    capture(canvas, e.pointerId);
  }

  #onPointerMove(e: PointerEvent): void {
    const drag = this.#drag;
    if (drag && e.pointerId === drag.pointerId) {
      if (!drag.moved && Math.hypot(e.clientX - drag.start.x, e.clientY - drag.start.y) < 2) return;
      if (!drag.moved) this.#host.heat(drag.index);
      drag.moved = true;
      const w = this.#worldOf(e);
      const target = { x: w.x + drag.offset.x, y: w.y + drag.offset.y };
      this.#host.doc.drag(drag.index, this.#host.view.viewport.clamp(target));
      return;
    }
    if (this.#parameterDrag !== undefined) {
      if (e.pointerId === this.#parameterDrag) this.#dragParameter(this.#worldOf(e));
      return;
    }
    if (this.#press || e.target !== this.#host.canvas || e.pointerType === "touch") return;
    if (this.#mode.movingPoint !== undefined) {
      this.#setHover(null);
      return;
    }
    this.#setHover(this.#hoverAt(this.#worldOf(e), e.pointerType));
  }

  #hoverAt(w: WorldPoint, pointerType: string): Hover {
    const hit = this.#hitAt(w, pointerType);
    if (hit.kind !== "point" && this.#nearCurrentPoint(w, pointerType))
      return { kind: "parameter" };
    if (hit.kind === "point") return { kind: "point", index: hit.index };
    if (hit.kind === "segment") return { kind: "segment", index: hit.index };
    if (hit.kind === "edge" && !this.#host.figure.readOnly)
      return { kind: "insert", at: hit.at, index: hit.index };
    return null;
  }

  #setHover(hover: Hover): void {
    const prev = this.#hover;
    const same =
      prev === hover ||
      (prev !== null &&
        hover !== null &&
        prev.kind === hover.kind &&
        (prev.kind === "parameter" || (hover.kind !== "parameter" && prev.index === hover.index)) &&
        (prev.kind !== "insert" ||
          (hover.kind === "insert" && prev.at.x === hover.at.x && prev.at.y === hover.at.y)));
    if (same) return;
    this.#hover = hover;
    const { root } = this.#host;
    if (hover) root.dataset.hover = hover.kind;
    else delete root.dataset.hover;
    this.#host.view.requestRedraw();
  }

  #onPointerUp(e: PointerEvent): void {
    if (this.#parameterDrag !== undefined && e.pointerId === this.#parameterDrag) {
      this.#parameterDrag = undefined;
      return;
    }
    const drag = this.#drag;
    if (drag && e.pointerId === drag.pointerId) {
      this.#finishDrag();
      return;
    }
    const press = this.#press;
    if (!press || e.pointerId !== press.pointerId) return;
    this.#press = undefined;
    if (Math.hypot(e.clientX - press.start.x, e.clientY - press.start.y) > CLICK_SLOP) return;
    this.#canvasClick(this.#worldOf(e), press.pointerType);
  }

  #onPointerCancel(e: PointerEvent): void {
    if (e.pointerId === this.#parameterDrag) this.#parameterDrag = undefined;
    if (this.#drag && e.pointerId === this.#drag.pointerId) this.#finishDrag();
    if (this.#press && e.pointerId === this.#press.pointerId && e.type === "pointercancel")
      this.#press = undefined;
  }

  /** Whether p is on the current-point marker Q(u) (shown by the weights and derivatives layers). */
  #nearCurrentPoint(p: WorldPoint, pointerType: string): boolean {
    const { doc, display, view } = this.#host;
    const curve = doc.curve;
    if (!curve || !display.showsCurrentPoint) return false;
    try {
      const [x, y] = curve.pointAt(spanGeometry(curve).uAt(display.parameter));
      const r = view.viewport.lengthToWorld(hitRadiusFor(pointerType) + 4);
      return Math.hypot(p.x - x, p.y - y) <= r;
    } catch {
      return false;
    }
  }

  /** Moves u to the curve sample nearest to p. */
  #dragParameter(p: WorldPoint): void {
    const samples = this.#samples(this.#host.doc.curve);
    if (!samples) return;
    const near = nearestCurveSegment(samples, HIT_SAMPLES_PER_SEGMENT, p, Number.POSITIVE_INFINITY);
    if (near) this.#host.display.setParameter(near.u);
  }

  #finishDrag(): void {
    const drag = this.#drag;
    this.#drag = undefined;
    if (!drag) return;
    this.#host.cool();
    if (drag.moved) {
      this.#host.doc.endDrag();
      if (drag.element !== this.#host.canvas) this.#draggedHandle = drag.element;
    }
    // A press on a point without moving selects it (the handle's own click does this for handles).
    else if (drag.element === this.#host.canvas)
      this.#host.userSelect({ kind: "point", index: drag.index });
  }

  #canvasClick(w: WorldPoint, pointerType: string): void {
    const host = this.#host;
    const { figure } = host;
    const { viewport } = host.view;
    try {
      const moving = this.#mode.movingPoint;
      if (moving !== undefined) {
        this.#mode.cancelMoveMode();
        if (moving < host.doc.points.length) {
          figure.movePoint(moving, viewport.clamp(w));
          host.handles.focus(moving, host.root);
        }
        return;
      }
      const hit = this.#hitAt(w, pointerType);
      if (hit.kind === "point") host.userSelect({ kind: "point", index: hit.index });
      else if (hit.kind === "segment") {
        host.userSelect({ kind: "segment", index: hit.index });
        if (host.display.showsCurrentPoint) host.display.setParameter(hit.u);
      } else if (hit.kind === "edge") {
        if (figure.readOnly) figure.select(null);
        else figure.insertPoint(hit.index, hit.at);
      } else {
        figure.select(null);
        if (figure.readOnly) return;
        // Prepend near the start of an open curve, append near its end (see newPointIndex).
        const p = viewport.clamp(w);
        const index = newPointIndex(host.doc.points, host.doc.closed, p);
        if (index === host.doc.points.length) figure.appendPoint(p);
        else figure.insertPoint(index, p);
      }
    } catch (e) {
      host.reportError(e);
    }
  }
}
