/**
 * The parameter animation: u runs over [0, domain] at `speed` segments per second and wraps
 * around. The scheduler is injected so that unit tests can drive frames by hand. Paused means no
 * frame is requested at all.
 * @module
 */

export interface Scheduler {
  request(cb: (time: number) => void): number;
  cancel(id: number): void;
}

export const browserScheduler: Scheduler = {
  request: (cb) => requestAnimationFrame(cb),
  cancel: (id) => cancelAnimationFrame(id),
};

/**
 * The next multiple of `step` after `u` in `direction` (±1): from 1.5 with a step of 1, 2 forward
 * and 1 back; from a multiple, the one after it. Rounded to the grid (no 0.30000000000000004).
 */
export function nextOnGrid(u: number, step: number, direction: number): number {
  if (!(step > 0)) return u;
  const k = u / step;
  const near = Math.abs(k - Math.round(k)) < 1e-9;
  const base = near ? Math.round(k) : direction > 0 ? Math.floor(k) : Math.ceil(k);
  const next = base + Math.sign(direction);
  return Math.round(next * step * 1e9) / 1e9;
}

export class Player {
  #u = 0;
  #domain = 0;
  #playing = false;
  #frame: number | undefined;
  #last: number | undefined;
  speed = 0.5;
  step = 0.05;
  readonly #scheduler: Scheduler;
  readonly #onChange: (u: number, source: "play" | "set") => void;
  readonly #onPlayingChange: (playing: boolean) => void;

  constructor(options: {
    scheduler: Scheduler;
    onChange: (u: number, source: "play" | "set") => void;
    onPlayingChange?: (playing: boolean) => void;
  }) {
    this.#scheduler = options.scheduler;
    this.#onChange = options.onChange;
    this.#onPlayingChange = options.onPlayingChange ?? (() => {});
  }

  get u(): number {
    return this.#u;
  }
  get domain(): number {
    return this.#domain;
  }
  get playing(): boolean {
    return this.#playing;
  }

  /** Sets the domain (segment count); u is clamped into it. */
  setDomain(domain: number): void {
    this.#domain = Math.max(0, domain);
    if (this.#u > this.#domain) this.set(this.#domain);
  }

  set(u: number): void {
    const v = Math.min(this.#domain, Math.max(0, Number.isFinite(u) ? u : 0));
    this.#u = v;
    this.#onChange(v, "set");
  }

  /**
   * Moves to the next multiple of the step in `direction` (±1), wrapping around the ends like
   * playback does: with a step of 1 (a segment) it lands on the next knot from anywhere.
   */
  stepBy(direction: number): void {
    if (this.#domain <= 0) {
      this.set(0);
      return;
    }
    let u = nextOnGrid(this.#u, this.step, direction);
    if (u > this.#domain + 1e-9) u = 0;
    else if (u < -1e-9) u = this.#domain;
    this.set(u);
  }

  play(): void {
    if (this.#playing) return;
    this.#playing = true;
    this.#last = undefined;
    this.#frame = this.#scheduler.request(this.#tick);
    this.#onPlayingChange(true);
  }

  pause(): void {
    if (!this.#playing) return;
    this.#playing = false;
    if (this.#frame !== undefined) this.#scheduler.cancel(this.#frame);
    this.#frame = undefined;
    this.#onPlayingChange(false);
  }

  toggle(): void {
    if (this.#playing) this.pause();
    else this.play();
  }

  #tick = (time: number): void => {
    this.#frame = undefined;
    if (!this.#playing) return;
    if (this.#last !== undefined && this.#domain > 0) {
      const dt = Math.min(0.1, Math.max(0, (time - this.#last) / 1000));
      let u = this.#u + this.speed * dt;
      if (u > this.#domain) u -= this.#domain * Math.floor(u / this.#domain);
      this.#u = u;
      this.#onChange(u, "play");
    }
    this.#last = time;
    this.#frame = this.#scheduler.request(this.#tick);
  };
}
