/**
 * Which curves the core currently holds. Every curve keeps its points in its own `Float64Array`;
 * the core computes on resident copies in a few slots (an LRU cache). A curve is (re)loaded into
 * a slot when it is used and the slot does not hold its current version, so any number of curves
 * can exist, and be dropped without `free()`, at no cost in wasm memory.
 *
 * Invariant: `slots[s]` describes exactly what core slot `s` holds (or `undefined` if it holds
 * nothing we may use), and `selected` is the core's current slot.
 * @module
 */
import { type Core, core } from "./raw.js";

/** A curve as the core sees it: its identity, the version of its points, and the points. */
export interface CurveRecord {
  /** Unique per curve, never reused. */
  readonly id: number;
  /** Incremented by every change of `coords` made without the core. */
  version: number;
  /** Interleaved coordinates, owned by the curve. */
  readonly coords: Float64Array;
  readonly closed: boolean;
  /** For a general curve: its degree, and its knots and weights when given. */
  readonly general?: GeneralData;
}

/** What a general curve adds to its points. */
export interface GeneralData {
  readonly degree: number;
  readonly knots: Float64Array | undefined;
  readonly weights: Float64Array | undefined;
}

function load(c: Core, slot: number, record: CurveRecord): void {
  const { coords, closed, general } = record;
  if (!general) {
    c.writeInput(coords);
    c.check(c.raw.bs_load(slot, coords.length, closed ? 1 : 0));
    return;
  }
  const raw = c.requireGeneral("a curve of another degree, with knots or with weights");
  const knots = general.knots ?? new Float64Array(0);
  const weights = general.weights ?? new Float64Array(0);
  const input = new Float64Array(coords.length + knots.length + weights.length);
  input.set(coords);
  input.set(knots, coords.length);
  input.set(weights, coords.length + knots.length);
  c.writeInput(input);
  c.check(
    raw.bs_load_general(
      slot,
      coords.length,
      general.degree,
      knots.length,
      general.weights ? 1 : 0,
      weights.length,
      closed ? 1 : 0,
    ),
  );
}

const SLOT_COUNT = 4;

interface Slot {
  id: number;
  version: number;
  lastUse: number;
}

const slots: (Slot | undefined)[] = new Array(SLOT_COUNT).fill(undefined);
let selected = -1;
let clock = 0;
let nextId = 1;

/** A fresh curve identity. */
export function newCurveId(): number {
  return nextId++;
}

function slotOf(record: CurveRecord): number {
  return slots.findIndex((s) => s?.id === record.id);
}

function leastRecentlyUsed(): number {
  let best = 0;
  for (let s = 0; s < SLOT_COUNT; s++) {
    const slot = slots[s];
    if (!slot) return s;
    if (slot.lastUse < (slots[best]?.lastUse ?? 0)) best = s;
  }
  return best;
}

/**
 * Makes `record` the core's current curve, loading it if the core does not hold its current
 * version, and returns the core. Throws the core's error (e.g. too few points) if it is refused;
 * the slot is then empty.
 */
export function bind(record: CurveRecord): Core {
  const c = core();
  let s = slotOf(record);
  const slot = s >= 0 ? slots[s] : undefined;
  if (slot && slot.version === record.version) {
    if (selected !== s) {
      c.check(c.raw.bs_select(s));
      selected = s;
    }
  } else {
    if (s < 0) s = leastRecentlyUsed();
    slots[s] = undefined;
    selected = s;
    load(c, s, record);
    slots[s] = { id: record.id, version: record.version, lastUse: 0 };
  }
  const bound = slots[s];
  if (bound) bound.lastUse = ++clock;
  return c;
}

/** Records that the core applied the same change as the curve (e.g. `setPoint`). */
export function changedInCore(record: CurveRecord): void {
  record.version++;
  const s = slotOf(record);
  const slot = s >= 0 ? slots[s] : undefined;
  if (slot) slot.version = record.version;
}

/** Frees the slot that holds `record`, if any. */
export function release(record: CurveRecord): void {
  const s = slotOf(record);
  if (s < 0) return;
  slots[s] = undefined;
  core().raw.bs_release(s);
}
