// One reader, one verdict (issue #20, items 2–6, 16 and 17): what a link or a saved session says
// is judged once, and nothing that is refused replaces the saved work; every stored format goes
// through the same validation; the messages cut what they echo and name what they ignore.
import { afterEach, beforeEach, describe, expect, it, vi } from "vitest";
import { LESSONS } from "../../../src/demo/page/course.js";
import { lessonSlug } from "../../../src/demo/page/deep-link.js";
import { initialState } from "../../../src/demo/page/persistence.js";
import { DEFAULT_POINTS, decodeState } from "../../../src/demo/page/state.js";

const KEY = "bspline-lab:demo:2";
const OLD_KEY = "bspline-lab:demo";
const MINE = "p=60,280;120,90;230,70;300,250;420,290;500,100;590,170;600,300;320,330";
const SESSION = `${MINE}&c=1&l=polygon.curve&d=0.05&m=bf&s=0.5`;
const NINE = decodeState(SESSION).points;
let store: Map<string, string>;

beforeEach(() => {
  store = new Map([[KEY, SESSION]]);
  vi.stubGlobal("localStorage", {
    getItem: (k: string) => store.get(k) ?? null,
    setItem: (k: string, v: string) => void store.set(k, v),
    removeItem: (k: string) => void store.delete(k),
  });
  vi.stubGlobal("location", { hash: "", href: "http://demo.test/index.html" });
});
afterEach(() => vi.unstubAllGlobals());

const said = (hash: string) => initialState(hash).problems.join(" ");

describe("a link never costs the saved work", () => {
  it("#p= (empty) and #p=&lesson=2 leave the saved figure, open no lesson and say why", () => {
    for (const hash of ["#p=", "#p=&lesson=2", "#lesson=2&p="]) {
      const start = initialState(hash);
      expect(start.state.points, hash).toEqual(NINE);
      expect(start.state.closed, hash).toBe(true);
      expect(start.lessonLink, hash).toBeUndefined();
      expect(start.problems.join(" "), hash).toMatch(/the points \(.*your figure is as it was\)/);
    }
  });

  it("a saved session without points is not used: the older key's figure, or the defaults, with a word", () => {
    store.set(KEY, "p=&c=1");
    expect(initialState("").state.points).toEqual(DEFAULT_POINTS);
    expect(initialState("").fresh).toBe(true);
    expect(said("")).toMatch(/the points/);
    store.set(OLD_KEY, SESSION);
    expect(initialState("").state.points).toEqual(NINE);
  });

  it("a good link with points over a saved figure keeps that figure one Undo away", () => {
    for (const hash of ["#p=40,250;100,110;180,7", "#p=1,1;2,2;3,3;4,4&lesson=2"]) {
      const start = initialState(hash);
      expect(start.state.points.length, hash).toBeLessThan(9);
      expect(start.replaced?.points, hash).toEqual(NINE);
      expect(start.replaced?.closed, hash).toBe(true);
    }
    // The saved figure itself (a reload of the page's own link) replaces nothing.
    expect(initialState(`#${SESSION}`).replaced).toBeUndefined();
    store.clear();
    expect(initialState("#p=40,250;100,110;180,7").replaced).toBeUndefined();
  });

  it("a repeated key is an error, reported, and nothing is replaced", () => {
    for (const hash of ["#p=zz&p=1,1;2,2;3,3;4,4", "#p=1,1;2,2;3,3;4,4&p=zz", "#p=1,1&p=1,1"]) {
      const start = initialState(hash);
      expect(start.state.points, hash).toEqual(NINE);
      expect(start.replaced, hash).toBeUndefined();
      expect(start.problems.join(" "), hash).toContain('the key "p", given 2 times');
    }
    const start = initialState("#p=1,1;2,2;3,3;4,4&d=0.1&d=0.3");
    expect(start.state.points).toHaveLength(4);
    expect(start.state.sampleStep).not.toBe(0.1);
    expect(start.state.sampleStep).not.toBe(0.3);
    expect(start.problems.join(" ")).toContain('the key "d", given 2 times');
  });

  it("a saved session of either key goes through the same validation: lesson=10 or 99 is named, not opened", () => {
    // The older key numbered lessons from 0 (10 is past the last of 10), the current one from 1.
    const past = [String(LESSONS.length), String(LESSONS.length + 1), "99", "123456789"];
    for (const lesson of past) {
      store.clear();
      store.set(OLD_KEY, `${SESSION}&lesson=${lesson}`);
      const old = initialState("");
      expect(old.state.points, lesson).toEqual(NINE);
      expect(old.state.lesson, lesson).toBeUndefined();
      expect(old.problems.join(" "), lesson).toContain(`lesson="${lesson}"`);
      if (lesson === past[0]) continue; // the current key's lesson 10 is the last one
      store.clear();
      store.set(KEY, `${SESSION}&lesson=${lesson}`);
      expect(initialState("").state.lesson, lesson).toBeUndefined();
      expect(said(""), lesson).toContain(`lesson="${lesson}"`);
    }
    store.clear();
    store.set(OLD_KEY, `${SESSION}&lesson=2`);
    expect(initialState("").state.lesson).toBe(2);
    store.set(KEY, `${SESSION}&lesson=2`);
    expect(initialState("").state.lesson).toBe(1);
  });

  it("subnormal knot spans in a link are refused before anything is saved, from the saved figure", () => {
    const hash = "#a=1&deg=3&k=0,0,0,0,5e-324,5e-324,5e-324,5e-324&p=40,250;100,110;180,70;250,200";
    const start = initialState(hash);
    expect(start.state.points).toEqual(NINE);
    expect(start.state.spline).toBeUndefined();
    expect(start.replaced).toBeUndefined();
    expect(start.problems.join(" ")).toMatch(/the knots \(every span is 0 or at least 1e-9/);
    // Spans of 1e-9 and more, and repeated knots, are read.
    const fine = initialState("#a=1&deg=1&k=0,0,1e-9,1,1&p=40,250;100,110;180,70");
    expect(fine.state.spline?.knots).toEqual([0, 0, 1e-9, 1, 1]);
  });
});

describe("the link's messages", () => {
  it("accept plain decimal numbers only in p=, d=, s= and u=", () => {
    for (const hash of [
      "#p=0x10,0b11;0o7,1e2",
      "#p=0x10,3;7,100",
      "#p=1e2,3;7,100",
      "#p= 1,2;3,4",
      "#p=Infinity,2;3,4",
    ]) {
      const start = initialState(hash);
      expect(start.state.points, hash).toEqual(NINE);
      expect(start.problems.join(" "), hash).toMatch(/the points/);
    }
    expect(initialState("#p=-1.5,.5;+2,3.").state.points).toEqual([
      { x: -1.5, y: 0.5 },
      { x: 2, y: 3 },
    ]);
    const start = initialState("#p=1,2;3,4&d=0x1&s=1e0&u=0b1");
    for (const part of ['d="0x1"', 's="1e0"', 'u="0b1"']) {
      expect(start.problems.join(" ")).toContain(part);
    }
  });

  it("cut what they echo", () => {
    const long = "x".repeat(1_000_000);
    for (const hash of [`#p=1,1;2,2;3,3;4,4&d=${long}`, `#p=1,1;2,2;3,3;4,4&${long}=1`]) {
      const text = said(hash);
      expect(text, hash.slice(0, 30)).toContain("xxxx");
      expect(text.length, hash.slice(0, 30)).toBeLessThan(300);
    }
  });

  it("name a bad lang= in a link without points, and a selection the figure does not have", () => {
    for (const [hash, part] of [
      ["#lang=<img src=x onerror=alert(1)>", 'lang="<img src=x onerror=alert(1)>"'],
      ["#lang=constructor", 'lang="constructor"'],
      ["#lang=__proto__&lesson=2", 'lang="__proto__"'],
      ["#p=1,1;2,2;3,3;4,4&sel=p999999", 'sel="p999999"'],
      ["#p=1,1;2,2;3,3;4,4&sel=s4", 'sel="s4"'],
      ["#sel=p3&lesson=2", "sel="],
    ] as const) {
      const start = initialState(hash);
      expect(start.problems.join(" "), hash).toContain(part);
      expect(start.state.locale, hash).toBeUndefined();
    }
    expect(initialState("#p=1,1;2,2;3,3;4,4&sel=p999999").state.selection).toBeNull();
    expect(initialState("#lang=de").state.locale).toBe("de");
    expect(said("#lang=de&lesson=2")).toBe("");
  });

  it("look names up as own keys only (a lesson id such as constructor)", () => {
    expect(lessonSlug({ id: "constructor", title: "x" })).toBe("constructor");
    expect(lessonSlug({ id: "__proto__", title: "x" })).toBe("__proto__");
  });
});
