import { describe, expect, it } from "vitest";
import { nextOnGrid, Player, type Scheduler } from "../../src/model/player.js";

function manualScheduler() {
  const pending = new Map<number, (t: number) => void>();
  let id = 0;
  const scheduler: Scheduler = {
    request(cb) {
      pending.set(++id, cb);
      return id;
    },
    cancel(i) {
      pending.delete(i);
    },
  };
  const frame = (t: number) => {
    const cbs = [...pending.values()];
    pending.clear();
    for (const cb of cbs) cb(t);
  };
  return { scheduler, frame, pending };
}

describe("Player", () => {
  it("advances at speed segments per second and wraps around", () => {
    const m = manualScheduler();
    const seen: number[] = [];
    const p = new Player({ scheduler: m.scheduler, onChange: (u) => seen.push(u) });
    p.setDomain(2);
    p.speed = 1;
    p.play();
    m.frame(0);
    m.frame(100);
    expect(p.u).toBeCloseTo(0.1, 12);
    for (let t = 200; t <= 2100; t += 100) m.frame(t);
    expect(p.u).toBeGreaterThanOrEqual(0);
    expect(p.u).toBeLessThanOrEqual(2);
    expect(p.u).toBeCloseTo(0.1, 9);
    expect(seen.length).toBeGreaterThan(10);
  });

  it("requests no frames while paused", () => {
    const m = manualScheduler();
    let playing: boolean[] = [];
    const p = new Player({
      scheduler: m.scheduler,
      onChange: () => {},
      onPlayingChange: (v) => playing.push(v),
    });
    p.setDomain(4);
    p.play();
    p.pause();
    expect(m.pending.size).toBe(0);
    expect(playing).toEqual([true, false]);
    const u = p.u;
    m.frame(1000);
    expect(p.u).toBe(u);
    playing = [];
    p.toggle();
    expect(p.playing).toBe(true);
  });

  it("steps, clamps and wraps", () => {
    const m = manualScheduler();
    const p = new Player({ scheduler: m.scheduler, onChange: () => {} });
    p.setDomain(1);
    p.step = 0.25;
    p.stepBy(1);
    expect(p.u).toBe(0.25);
    p.set(1);
    p.stepBy(1);
    expect(p.u).toBe(0);
    p.stepBy(-1);
    expect(p.u).toBe(1);
    p.set(7);
    expect(p.u).toBe(1);
    p.setDomain(0.5);
    expect(p.u).toBe(0.5);
  });

  it("steps land on the grid of the step: a step of 1 goes from anywhere to the next knot", () => {
    const p = new Player({ scheduler: manualScheduler().scheduler, onChange: () => {} });
    p.setDomain(4);
    p.step = 1;
    p.set(1.5);
    p.stepBy(1);
    expect(p.u).toBe(2);
    p.set(1.5);
    p.stepBy(-1);
    expect(p.u).toBe(1);
    p.step = 0.1;
    p.set(0.2);
    p.stepBy(1);
    expect(p.u).toBe(0.3);
    expect(nextOnGrid(0.30000000000000004, 0.1, 1)).toBe(0.4);
  });
});
